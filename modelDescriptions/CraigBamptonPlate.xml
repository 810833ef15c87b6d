<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="CraigBamptonPlate"
  guid="{c6c1921f-0625-8bfe-00fb-e7fb575aaedf}"
  description="Central plate of the MTR 122: Craig-Bampton reduced shell model, 20 interface ports"
  generationTool="mowersim"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CraigBamptonPlate" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="CraigBamptonPlate" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="State events such as tire lift-off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad calls and parameters"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-08" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="resource_path" valueReference="0" description="Folder of another reduced model (M.mtx, K.mtx, metadata.json) with the same interface and number of modes; empty: the FMU's own resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="rayleigh_alpha" valueReference="1" description="Mass-proportional damping, C = a M + b K" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="rayleigh_beta" valueReference="2" description="Stiffness-proportional damping, C = a M + b K" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="gravity" valueReference="3" description="Apply gravity (9.80665 m/s2 along -z) to the plate" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q.weld_L1.ux" valueReference="4" description="Displacement of DOF weld_L1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="der(q.weld_L1.ux)" valueReference="5" description="Time derivative of q.weld_L1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="q.weld_L1.uy" valueReference="6" description="Displacement of DOF weld_L1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="der(q.weld_L1.uy)" valueReference="7" description="Time derivative of q.weld_L1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="7"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="q.weld_L1.uz" valueReference="8" description="Displacement of DOF weld_L1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="der(q.weld_L1.uz)" valueReference="9" description="Time derivative of q.weld_L1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="9"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="q.weld_L1.rx" valueReference="10" description="Displacement of DOF weld_L1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="der(q.weld_L1.rx)" valueReference="11" description="Time derivative of q.weld_L1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="11"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q.weld_L1.ry" valueReference="12" description="Displacement of DOF weld_L1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="der(q.weld_L1.ry)" valueReference="13" description="Time derivative of q.weld_L1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="13"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="q.weld_L1.rz" valueReference="14" description="Displacement of DOF weld_L1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="der(q.weld_L1.rz)" valueReference="15" description="Time derivative of q.weld_L1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="15"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="q.weld_L2.ux" valueReference="16" description="Displacement of DOF weld_L2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="der(q.weld_L2.ux)" valueReference="17" description="Time derivative of q.weld_L2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="17"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="q.weld_L2.uy" valueReference="18" description="Displacement of DOF weld_L2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="der(q.weld_L2.uy)" valueReference="19" description="Time derivative of q.weld_L2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="q.weld_L2.uz" valueReference="20" description="Displacement of DOF weld_L2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="der(q.weld_L2.uz)" valueReference="21" description="Time derivative of q.weld_L2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="q.weld_L2.rx" valueReference="22" description="Displacement of DOF weld_L2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(q.weld_L2.rx)" valueReference="23" description="Time derivative of q.weld_L2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="23"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="q.weld_L2.ry" valueReference="24" description="Displacement of DOF weld_L2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="der(q.weld_L2.ry)" valueReference="25" description="Time derivative of q.weld_L2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="25"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="q.weld_L2.rz" valueReference="26" description="Displacement of DOF weld_L2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="der(q.weld_L2.rz)" valueReference="27" description="Time derivative of q.weld_L2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="27"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="q.weld_L3.ux" valueReference="28" description="Displacement of DOF weld_L3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="der(q.weld_L3.ux)" valueReference="29" description="Time derivative of q.weld_L3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="29"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="q.weld_L3.uy" valueReference="30" description="Displacement of DOF weld_L3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="der(q.weld_L3.uy)" valueReference="31" description="Time derivative of q.weld_L3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="31"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="q.weld_L3.uz" valueReference="32" description="Displacement of DOF weld_L3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="der(q.weld_L3.uz)" valueReference="33" description="Time derivative of q.weld_L3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="33"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="q.weld_L3.rx" valueReference="34" description="Displacement of DOF weld_L3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="der(q.weld_L3.rx)" valueReference="35" description="Time derivative of q.weld_L3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="35"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="q.weld_L3.ry" valueReference="36" description="Displacement of DOF weld_L3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(q.weld_L3.ry)" valueReference="37" description="Time derivative of q.weld_L3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="37"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="q.weld_L3.rz" valueReference="38" description="Displacement of DOF weld_L3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(q.weld_L3.rz)" valueReference="39" description="Time derivative of q.weld_L3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="39"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="q.weld_L4.ux" valueReference="40" description="Displacement of DOF weld_L4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="der(q.weld_L4.ux)" valueReference="41" description="Time derivative of q.weld_L4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="41"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="q.weld_L4.uy" valueReference="42" description="Displacement of DOF weld_L4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="der(q.weld_L4.uy)" valueReference="43" description="Time derivative of q.weld_L4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="43"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q.weld_L4.uz" valueReference="44" description="Displacement of DOF weld_L4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="der(q.weld_L4.uz)" valueReference="45" description="Time derivative of q.weld_L4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q.weld_L4.rx" valueReference="46" description="Displacement of DOF weld_L4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(q.weld_L4.rx)" valueReference="47" description="Time derivative of q.weld_L4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q.weld_L4.ry" valueReference="48" description="Displacement of DOF weld_L4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="der(q.weld_L4.ry)" valueReference="49" description="Time derivative of q.weld_L4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="49"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="q.weld_L4.rz" valueReference="50" description="Displacement of DOF weld_L4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="der(q.weld_L4.rz)" valueReference="51" description="Time derivative of q.weld_L4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="51"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="q.weld_L5.ux" valueReference="52" description="Displacement of DOF weld_L5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="der(q.weld_L5.ux)" valueReference="53" description="Time derivative of q.weld_L5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="53"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="q.weld_L5.uy" valueReference="54" description="Displacement of DOF weld_L5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="der(q.weld_L5.uy)" valueReference="55" description="Time derivative of q.weld_L5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="55"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q.weld_L5.uz" valueReference="56" description="Displacement of DOF weld_L5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(q.weld_L5.uz)" valueReference="57" description="Time derivative of q.weld_L5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="57"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q.weld_L5.rx" valueReference="58" description="Displacement of DOF weld_L5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(q.weld_L5.rx)" valueReference="59" description="Time derivative of q.weld_L5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="59"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="q.weld_L5.ry" valueReference="60" description="Displacement of DOF weld_L5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(q.weld_L5.ry)" valueReference="61" description="Time derivative of q.weld_L5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="61"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="q.weld_L5.rz" valueReference="62" description="Displacement of DOF weld_L5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(q.weld_L5.rz)" valueReference="63" description="Time derivative of q.weld_L5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="63"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="q.weld_L6.ux" valueReference="64" description="Displacement of DOF weld_L6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(q.weld_L6.ux)" valueReference="65" description="Time derivative of q.weld_L6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="65"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="q.weld_L6.uy" valueReference="66" description="Displacement of DOF weld_L6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="der(q.weld_L6.uy)" valueReference="67" description="Time derivative of q.weld_L6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="67"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="q.weld_L6.uz" valueReference="68" description="Displacement of DOF weld_L6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="der(q.weld_L6.uz)" valueReference="69" description="Time derivative of q.weld_L6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="69"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="q.weld_L6.rx" valueReference="70" description="Displacement of DOF weld_L6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="der(q.weld_L6.rx)" valueReference="71" description="Time derivative of q.weld_L6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="71"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="q.weld_L6.ry" valueReference="72" description="Displacement of DOF weld_L6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="der(q.weld_L6.ry)" valueReference="73" description="Time derivative of q.weld_L6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="73"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="q.weld_L6.rz" valueReference="74" description="Displacement of DOF weld_L6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="der(q.weld_L6.rz)" valueReference="75" description="Time derivative of q.weld_L6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="75"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="q.weld_L7.ux" valueReference="76" description="Displacement of DOF weld_L7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="der(q.weld_L7.ux)" valueReference="77" description="Time derivative of q.weld_L7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="77"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="q.weld_L7.uy" valueReference="78" description="Displacement of DOF weld_L7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(q.weld_L7.uy)" valueReference="79" description="Time derivative of q.weld_L7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="79"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="q.weld_L7.uz" valueReference="80" description="Displacement of DOF weld_L7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der(q.weld_L7.uz)" valueReference="81" description="Time derivative of q.weld_L7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="q.weld_L7.rx" valueReference="82" description="Displacement of DOF weld_L7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="der(q.weld_L7.rx)" valueReference="83" description="Time derivative of q.weld_L7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="83"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="q.weld_L7.ry" valueReference="84" description="Displacement of DOF weld_L7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="der(q.weld_L7.ry)" valueReference="85" description="Time derivative of q.weld_L7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="85"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="q.weld_L7.rz" valueReference="86" description="Displacement of DOF weld_L7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="der(q.weld_L7.rz)" valueReference="87" description="Time derivative of q.weld_L7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="87"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="q.weld_L8.ux" valueReference="88" description="Displacement of DOF weld_L8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="der(q.weld_L8.ux)" valueReference="89" description="Time derivative of q.weld_L8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="89"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="q.weld_L8.uy" valueReference="90" description="Displacement of DOF weld_L8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="der(q.weld_L8.uy)" valueReference="91" description="Time derivative of q.weld_L8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="91"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="q.weld_L8.uz" valueReference="92" description="Displacement of DOF weld_L8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="der(q.weld_L8.uz)" valueReference="93" description="Time derivative of q.weld_L8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="q.weld_L8.rx" valueReference="94" description="Displacement of DOF weld_L8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="der(q.weld_L8.rx)" valueReference="95" description="Time derivative of q.weld_L8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="95"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="q.weld_L8.ry" valueReference="96" description="Displacement of DOF weld_L8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="der(q.weld_L8.ry)" valueReference="97" description="Time derivative of q.weld_L8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="97"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="q.weld_L8.rz" valueReference="98" description="Displacement of DOF weld_L8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="der(q.weld_L8.rz)" valueReference="99" description="Time derivative of q.weld_L8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="99"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="q.weld_R1.ux" valueReference="100" description="Displacement of DOF weld_R1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="der(q.weld_R1.ux)" valueReference="101" description="Time derivative of q.weld_R1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="101"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="q.weld_R1.uy" valueReference="102" description="Displacement of DOF weld_R1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="der(q.weld_R1.uy)" valueReference="103" description="Time derivative of q.weld_R1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="q.weld_R1.uz" valueReference="104" description="Displacement of DOF weld_R1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="der(q.weld_R1.uz)" valueReference="105" description="Time derivative of q.weld_R1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="105"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="q.weld_R1.rx" valueReference="106" description="Displacement of DOF weld_R1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="der(q.weld_R1.rx)" valueReference="107" description="Time derivative of q.weld_R1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="107"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="q.weld_R1.ry" valueReference="108" description="Displacement of DOF weld_R1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="der(q.weld_R1.ry)" valueReference="109" description="Time derivative of q.weld_R1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="109"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="q.weld_R1.rz" valueReference="110" description="Displacement of DOF weld_R1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="der(q.weld_R1.rz)" valueReference="111" description="Time derivative of q.weld_R1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="111"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="q.weld_R2.ux" valueReference="112" description="Displacement of DOF weld_R2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="der(q.weld_R2.ux)" valueReference="113" description="Time derivative of q.weld_R2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="113"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="q.weld_R2.uy" valueReference="114" description="Displacement of DOF weld_R2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="der(q.weld_R2.uy)" valueReference="115" description="Time derivative of q.weld_R2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="115"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="q.weld_R2.uz" valueReference="116" description="Displacement of DOF weld_R2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="der(q.weld_R2.uz)" valueReference="117" description="Time derivative of q.weld_R2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="117"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="q.weld_R2.rx" valueReference="118" description="Displacement of DOF weld_R2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="der(q.weld_R2.rx)" valueReference="119" description="Time derivative of q.weld_R2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="119"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="q.weld_R2.ry" valueReference="120" description="Displacement of DOF weld_R2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="der(q.weld_R2.ry)" valueReference="121" description="Time derivative of q.weld_R2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="121"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="q.weld_R2.rz" valueReference="122" description="Displacement of DOF weld_R2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="der(q.weld_R2.rz)" valueReference="123" description="Time derivative of q.weld_R2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="123"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="q.weld_R3.ux" valueReference="124" description="Displacement of DOF weld_R3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="der(q.weld_R3.ux)" valueReference="125" description="Time derivative of q.weld_R3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="125"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="q.weld_R3.uy" valueReference="126" description="Displacement of DOF weld_R3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="der(q.weld_R3.uy)" valueReference="127" description="Time derivative of q.weld_R3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="127"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="q.weld_R3.uz" valueReference="128" description="Displacement of DOF weld_R3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(q.weld_R3.uz)" valueReference="129" description="Time derivative of q.weld_R3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="129"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="q.weld_R3.rx" valueReference="130" description="Displacement of DOF weld_R3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="der(q.weld_R3.rx)" valueReference="131" description="Time derivative of q.weld_R3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="131"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="q.weld_R3.ry" valueReference="132" description="Displacement of DOF weld_R3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="der(q.weld_R3.ry)" valueReference="133" description="Time derivative of q.weld_R3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="133"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="q.weld_R3.rz" valueReference="134" description="Displacement of DOF weld_R3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="der(q.weld_R3.rz)" valueReference="135" description="Time derivative of q.weld_R3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="135"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="q.weld_R4.ux" valueReference="136" description="Displacement of DOF weld_R4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="der(q.weld_R4.ux)" valueReference="137" description="Time derivative of q.weld_R4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="137"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="q.weld_R4.uy" valueReference="138" description="Displacement of DOF weld_R4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="der(q.weld_R4.uy)" valueReference="139" description="Time derivative of q.weld_R4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="139"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="q.weld_R4.uz" valueReference="140" description="Displacement of DOF weld_R4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="der(q.weld_R4.uz)" valueReference="141" description="Time derivative of q.weld_R4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="141"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="q.weld_R4.rx" valueReference="142" description="Displacement of DOF weld_R4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="der(q.weld_R4.rx)" valueReference="143" description="Time derivative of q.weld_R4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="143"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="q.weld_R4.ry" valueReference="144" description="Displacement of DOF weld_R4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="der(q.weld_R4.ry)" valueReference="145" description="Time derivative of q.weld_R4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="145"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="q.weld_R4.rz" valueReference="146" description="Displacement of DOF weld_R4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="der(q.weld_R4.rz)" valueReference="147" description="Time derivative of q.weld_R4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="147"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="q.weld_R5.ux" valueReference="148" description="Displacement of DOF weld_R5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(q.weld_R5.ux)" valueReference="149" description="Time derivative of q.weld_R5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="149"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="q.weld_R5.uy" valueReference="150" description="Displacement of DOF weld_R5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(q.weld_R5.uy)" valueReference="151" description="Time derivative of q.weld_R5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="151"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="q.weld_R5.uz" valueReference="152" description="Displacement of DOF weld_R5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(q.weld_R5.uz)" valueReference="153" description="Time derivative of q.weld_R5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="153"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="q.weld_R5.rx" valueReference="154" description="Displacement of DOF weld_R5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="der(q.weld_R5.rx)" valueReference="155" description="Time derivative of q.weld_R5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="155"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="q.weld_R5.ry" valueReference="156" description="Displacement of DOF weld_R5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="der(q.weld_R5.ry)" valueReference="157" description="Time derivative of q.weld_R5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="157"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="q.weld_R5.rz" valueReference="158" description="Displacement of DOF weld_R5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="der(q.weld_R5.rz)" valueReference="159" description="Time derivative of q.weld_R5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="159"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="q.weld_R6.ux" valueReference="160" description="Displacement of DOF weld_R6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="der(q.weld_R6.ux)" valueReference="161" description="Time derivative of q.weld_R6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="161"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="q.weld_R6.uy" valueReference="162" description="Displacement of DOF weld_R6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="der(q.weld_R6.uy)" valueReference="163" description="Time derivative of q.weld_R6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="163"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="q.weld_R6.uz" valueReference="164" description="Displacement of DOF weld_R6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="der(q.weld_R6.uz)" valueReference="165" description="Time derivative of q.weld_R6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="165"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="q.weld_R6.rx" valueReference="166" description="Displacement of DOF weld_R6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="der(q.weld_R6.rx)" valueReference="167" description="Time derivative of q.weld_R6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="167"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="q.weld_R6.ry" valueReference="168" description="Displacement of DOF weld_R6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="der(q.weld_R6.ry)" valueReference="169" description="Time derivative of q.weld_R6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="169"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="q.weld_R6.rz" valueReference="170" description="Displacement of DOF weld_R6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="der(q.weld_R6.rz)" valueReference="171" description="Time derivative of q.weld_R6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="171"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="q.weld_R7.ux" valueReference="172" description="Displacement of DOF weld_R7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="der(q.weld_R7.ux)" valueReference="173" description="Time derivative of q.weld_R7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="173"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="q.weld_R7.uy" valueReference="174" description="Displacement of DOF weld_R7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="der(q.weld_R7.uy)" valueReference="175" description="Time derivative of q.weld_R7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="175"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="q.weld_R7.uz" valueReference="176" description="Displacement of DOF weld_R7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="der(q.weld_R7.uz)" valueReference="177" description="Time derivative of q.weld_R7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="177"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="q.weld_R7.rx" valueReference="178" description="Displacement of DOF weld_R7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="der(q.weld_R7.rx)" valueReference="179" description="Time derivative of q.weld_R7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="179"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="q.weld_R7.ry" valueReference="180" description="Displacement of DOF weld_R7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="der(q.weld_R7.ry)" valueReference="181" description="Time derivative of q.weld_R7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="181"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="q.weld_R7.rz" valueReference="182" description="Displacement of DOF weld_R7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="der(q.weld_R7.rz)" valueReference="183" description="Time derivative of q.weld_R7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="183"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="q.weld_R8.ux" valueReference="184" description="Displacement of DOF weld_R8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="der(q.weld_R8.ux)" valueReference="185" description="Time derivative of q.weld_R8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="185"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="q.weld_R8.uy" valueReference="186" description="Displacement of DOF weld_R8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="der(q.weld_R8.uy)" valueReference="187" description="Time derivative of q.weld_R8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="187"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="q.weld_R8.uz" valueReference="188" description="Displacement of DOF weld_R8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="der(q.weld_R8.uz)" valueReference="189" description="Time derivative of q.weld_R8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="189"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="q.weld_R8.rx" valueReference="190" description="Displacement of DOF weld_R8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="der(q.weld_R8.rx)" valueReference="191" description="Time derivative of q.weld_R8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="191"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="q.weld_R8.ry" valueReference="192" description="Displacement of DOF weld_R8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="der(q.weld_R8.ry)" valueReference="193" description="Time derivative of q.weld_R8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="193"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="q.weld_R8.rz" valueReference="194" description="Displacement of DOF weld_R8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="der(q.weld_R8.rz)" valueReference="195" description="Time derivative of q.weld_R8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="195"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="q.bolt_RR.ux" valueReference="196" description="Displacement of DOF bolt_RR.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="der(q.bolt_RR.ux)" valueReference="197" description="Time derivative of q.bolt_RR.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="197"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="q.bolt_RR.uy" valueReference="198" description="Displacement of DOF bolt_RR.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="der(q.bolt_RR.uy)" valueReference="199" description="Time derivative of q.bolt_RR.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="199"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="q.bolt_RR.uz" valueReference="200" description="Displacement of DOF bolt_RR.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="der(q.bolt_RR.uz)" valueReference="201" description="Time derivative of q.bolt_RR.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="201"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="q.bolt_RR.rx" valueReference="202" description="Displacement of DOF bolt_RR.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="der(q.bolt_RR.rx)" valueReference="203" description="Time derivative of q.bolt_RR.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="203"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="q.bolt_RR.ry" valueReference="204" description="Displacement of DOF bolt_RR.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="der(q.bolt_RR.ry)" valueReference="205" description="Time derivative of q.bolt_RR.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="205"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="q.bolt_RR.rz" valueReference="206" description="Displacement of DOF bolt_RR.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="der(q.bolt_RR.rz)" valueReference="207" description="Time derivative of q.bolt_RR.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="207"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="q.bolt_RL.ux" valueReference="208" description="Displacement of DOF bolt_RL.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="der(q.bolt_RL.ux)" valueReference="209" description="Time derivative of q.bolt_RL.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="209"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="q.bolt_RL.uy" valueReference="210" description="Displacement of DOF bolt_RL.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="der(q.bolt_RL.uy)" valueReference="211" description="Time derivative of q.bolt_RL.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="211"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="q.bolt_RL.uz" valueReference="212" description="Displacement of DOF bolt_RL.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="der(q.bolt_RL.uz)" valueReference="213" description="Time derivative of q.bolt_RL.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="213"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="q.bolt_RL.rx" valueReference="214" description="Displacement of DOF bolt_RL.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="der(q.bolt_RL.rx)" valueReference="215" description="Time derivative of q.bolt_RL.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="215"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="q.bolt_RL.ry" valueReference="216" description="Displacement of DOF bolt_RL.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="der(q.bolt_RL.ry)" valueReference="217" description="Time derivative of q.bolt_RL.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="217"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="q.bolt_RL.rz" valueReference="218" description="Displacement of DOF bolt_RL.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="der(q.bolt_RL.rz)" valueReference="219" description="Time derivative of q.bolt_RL.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="219"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="q.bolt_FR.ux" valueReference="220" description="Displacement of DOF bolt_FR.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="der(q.bolt_FR.ux)" valueReference="221" description="Time derivative of q.bolt_FR.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="221"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="q.bolt_FR.uy" valueReference="222" description="Displacement of DOF bolt_FR.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="der(q.bolt_FR.uy)" valueReference="223" description="Time derivative of q.bolt_FR.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="223"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="q.bolt_FR.uz" valueReference="224" description="Displacement of DOF bolt_FR.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="der(q.bolt_FR.uz)" valueReference="225" description="Time derivative of q.bolt_FR.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="225"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="q.bolt_FR.rx" valueReference="226" description="Displacement of DOF bolt_FR.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="der(q.bolt_FR.rx)" valueReference="227" description="Time derivative of q.bolt_FR.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="227"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="q.bolt_FR.ry" valueReference="228" description="Displacement of DOF bolt_FR.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="der(q.bolt_FR.ry)" valueReference="229" description="Time derivative of q.bolt_FR.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="229"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="q.bolt_FR.rz" valueReference="230" description="Displacement of DOF bolt_FR.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="der(q.bolt_FR.rz)" valueReference="231" description="Time derivative of q.bolt_FR.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="231"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="q.bolt_FL.ux" valueReference="232" description="Displacement of DOF bolt_FL.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="der(q.bolt_FL.ux)" valueReference="233" description="Time derivative of q.bolt_FL.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="233"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="q.bolt_FL.uy" valueReference="234" description="Displacement of DOF bolt_FL.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="der(q.bolt_FL.uy)" valueReference="235" description="Time derivative of q.bolt_FL.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="235"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="q.bolt_FL.uz" valueReference="236" description="Displacement of DOF bolt_FL.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="der(q.bolt_FL.uz)" valueReference="237" description="Time derivative of q.bolt_FL.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="237"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="q.bolt_FL.rx" valueReference="238" description="Displacement of DOF bolt_FL.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="der(q.bolt_FL.rx)" valueReference="239" description="Time derivative of q.bolt_FL.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="239"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="q.bolt_FL.ry" valueReference="240" description="Displacement of DOF bolt_FL.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="der(q.bolt_FL.ry)" valueReference="241" description="Time derivative of q.bolt_FL.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="241"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="q.bolt_FL.rz" valueReference="242" description="Displacement of DOF bolt_FL.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="der(q.bolt_FL.rz)" valueReference="243" description="Time derivative of q.bolt_FL.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="243"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="q.mode1" valueReference="244" description="Displacement of DOF mode1" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="der(q.mode1)" valueReference="245" description="Time derivative of q.mode1" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="245"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="q.mode2" valueReference="246" description="Displacement of DOF mode2" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="der(q.mode2)" valueReference="247" description="Time derivative of q.mode2" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="247"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="q.mode3" valueReference="248" description="Displacement of DOF mode3" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="der(q.mode3)" valueReference="249" description="Time derivative of q.mode3" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="249"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="q.mode4" valueReference="250" description="Displacement of DOF mode4" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="der(q.mode4)" valueReference="251" description="Time derivative of q.mode4" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="251"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="q.mode5" valueReference="252" description="Displacement of DOF mode5" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="der(q.mode5)" valueReference="253" description="Time derivative of q.mode5" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="253"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="q.mode6" valueReference="254" description="Displacement of DOF mode6" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="der(q.mode6)" valueReference="255" description="Time derivative of q.mode6" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="255"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="q.mode7" valueReference="256" description="Displacement of DOF mode7" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="der(q.mode7)" valueReference="257" description="Time derivative of q.mode7" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="257"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="q.mode8" valueReference="258" description="Displacement of DOF mode8" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="der(q.mode8)" valueReference="259" description="Time derivative of q.mode8" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="259"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="q.mode9" valueReference="260" description="Displacement of DOF mode9" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="der(q.mode9)" valueReference="261" description="Time derivative of q.mode9" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="261"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="q.mode10" valueReference="262" description="Displacement of DOF mode10" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="der(q.mode10)" valueReference="263" description="Time derivative of q.mode10" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="263"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="q.mode11" valueReference="264" description="Displacement of DOF mode11" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="der(q.mode11)" valueReference="265" description="Time derivative of q.mode11" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="265"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="q.mode12" valueReference="266" description="Displacement of DOF mode12" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="der(q.mode12)" valueReference="267" description="Time derivative of q.mode12" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="267"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="q.mode13" valueReference="268" description="Displacement of DOF mode13" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="der(q.mode13)" valueReference="269" description="Time derivative of q.mode13" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="269"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="q.mode14" valueReference="270" description="Displacement of DOF mode14" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="der(q.mode14)" valueReference="271" description="Time derivative of q.mode14" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="271"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="q.mode15" valueReference="272" description="Displacement of DOF mode15" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="der(q.mode15)" valueReference="273" description="Time derivative of q.mode15" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="273"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="q.mode16" valueReference="274" description="Displacement of DOF mode16" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="der(q.mode16)" valueReference="275" description="Time derivative of q.mode16" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="275"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="q.mode17" valueReference="276" description="Displacement of DOF mode17" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="der(q.mode17)" valueReference="277" description="Time derivative of q.mode17" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="277"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="q.mode18" valueReference="278" description="Displacement of DOF mode18" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="der(q.mode18)" valueReference="279" description="Time derivative of q.mode18" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="279"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="q.mode19" valueReference="280" description="Displacement of DOF mode19" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="der(q.mode19)" valueReference="281" description="Time derivative of q.mode19" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="281"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="q.mode20" valueReference="282" description="Displacement of DOF mode20" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="der(q.mode20)" valueReference="283" description="Time derivative of q.mode20" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="283"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="q.mode21" valueReference="284" description="Displacement of DOF mode21" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="der(q.mode21)" valueReference="285" description="Time derivative of q.mode21" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="285"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="q.mode22" valueReference="286" description="Displacement of DOF mode22" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="der(q.mode22)" valueReference="287" description="Time derivative of q.mode22" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="287"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="q.mode23" valueReference="288" description="Displacement of DOF mode23" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="der(q.mode23)" valueReference="289" description="Time derivative of q.mode23" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="289"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="q.mode24" valueReference="290" description="Displacement of DOF mode24" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="der(q.mode24)" valueReference="291" description="Time derivative of q.mode24" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="291"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="q.mode25" valueReference="292" description="Displacement of DOF mode25" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="der(q.mode25)" valueReference="293" description="Time derivative of q.mode25" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="293"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="q.mode26" valueReference="294" description="Displacement of DOF mode26" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="der(q.mode26)" valueReference="295" description="Time derivative of q.mode26" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="295"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="q.mode27" valueReference="296" description="Displacement of DOF mode27" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="der(q.mode27)" valueReference="297" description="Time derivative of q.mode27" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="297"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="q.mode28" valueReference="298" description="Displacement of DOF mode28" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="der(q.mode28)" valueReference="299" description="Time derivative of q.mode28" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="299"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="q.mode29" valueReference="300" description="Displacement of DOF mode29" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="der(q.mode29)" valueReference="301" description="Time derivative of q.mode29" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="301"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="q.mode30" valueReference="302" description="Displacement of DOF mode30" causality="local" variability="continuous" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="der(q.mode30)" valueReference="303" description="Time derivative of q.mode30" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="303"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="v.weld_L1.ux" valueReference="304" description="Velocity of DOF weld_L1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="der(v.weld_L1.ux)" valueReference="305" description="Time derivative of v.weld_L1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="305"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="v.weld_L1.uy" valueReference="306" description="Velocity of DOF weld_L1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="der(v.weld_L1.uy)" valueReference="307" description="Time derivative of v.weld_L1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="307"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="v.weld_L1.uz" valueReference="308" description="Velocity of DOF weld_L1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="der(v.weld_L1.uz)" valueReference="309" description="Time derivative of v.weld_L1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="309"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="v.weld_L1.rx" valueReference="310" description="Velocity of DOF weld_L1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="der(v.weld_L1.rx)" valueReference="311" description="Time derivative of v.weld_L1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="311"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="v.weld_L1.ry" valueReference="312" description="Velocity of DOF weld_L1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="der(v.weld_L1.ry)" valueReference="313" description="Time derivative of v.weld_L1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="313"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="v.weld_L1.rz" valueReference="314" description="Velocity of DOF weld_L1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="der(v.weld_L1.rz)" valueReference="315" description="Time derivative of v.weld_L1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="315"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="v.weld_L2.ux" valueReference="316" description="Velocity of DOF weld_L2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="der(v.weld_L2.ux)" valueReference="317" description="Time derivative of v.weld_L2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="317"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="v.weld_L2.uy" valueReference="318" description="Velocity of DOF weld_L2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="der(v.weld_L2.uy)" valueReference="319" description="Time derivative of v.weld_L2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="319"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="v.weld_L2.uz" valueReference="320" description="Velocity of DOF weld_L2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="der(v.weld_L2.uz)" valueReference="321" description="Time derivative of v.weld_L2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="321"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="v.weld_L2.rx" valueReference="322" description="Velocity of DOF weld_L2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="der(v.weld_L2.rx)" valueReference="323" description="Time derivative of v.weld_L2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="323"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="v.weld_L2.ry" valueReference="324" description="Velocity of DOF weld_L2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="der(v.weld_L2.ry)" valueReference="325" description="Time derivative of v.weld_L2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="325"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="v.weld_L2.rz" valueReference="326" description="Velocity of DOF weld_L2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="der(v.weld_L2.rz)" valueReference="327" description="Time derivative of v.weld_L2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="327"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="v.weld_L3.ux" valueReference="328" description="Velocity of DOF weld_L3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="der(v.weld_L3.ux)" valueReference="329" description="Time derivative of v.weld_L3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="329"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="v.weld_L3.uy" valueReference="330" description="Velocity of DOF weld_L3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="der(v.weld_L3.uy)" valueReference="331" description="Time derivative of v.weld_L3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="331"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="v.weld_L3.uz" valueReference="332" description="Velocity of DOF weld_L3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="der(v.weld_L3.uz)" valueReference="333" description="Time derivative of v.weld_L3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="333"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="v.weld_L3.rx" valueReference="334" description="Velocity of DOF weld_L3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="der(v.weld_L3.rx)" valueReference="335" description="Time derivative of v.weld_L3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="335"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="v.weld_L3.ry" valueReference="336" description="Velocity of DOF weld_L3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="der(v.weld_L3.ry)" valueReference="337" description="Time derivative of v.weld_L3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="337"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="v.weld_L3.rz" valueReference="338" description="Velocity of DOF weld_L3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="der(v.weld_L3.rz)" valueReference="339" description="Time derivative of v.weld_L3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="339"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="v.weld_L4.ux" valueReference="340" description="Velocity of DOF weld_L4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="der(v.weld_L4.ux)" valueReference="341" description="Time derivative of v.weld_L4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="341"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="v.weld_L4.uy" valueReference="342" description="Velocity of DOF weld_L4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="der(v.weld_L4.uy)" valueReference="343" description="Time derivative of v.weld_L4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="343"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="v.weld_L4.uz" valueReference="344" description="Velocity of DOF weld_L4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="der(v.weld_L4.uz)" valueReference="345" description="Time derivative of v.weld_L4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="345"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="v.weld_L4.rx" valueReference="346" description="Velocity of DOF weld_L4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="der(v.weld_L4.rx)" valueReference="347" description="Time derivative of v.weld_L4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="347"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="v.weld_L4.ry" valueReference="348" description="Velocity of DOF weld_L4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="der(v.weld_L4.ry)" valueReference="349" description="Time derivative of v.weld_L4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="349"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="v.weld_L4.rz" valueReference="350" description="Velocity of DOF weld_L4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="der(v.weld_L4.rz)" valueReference="351" description="Time derivative of v.weld_L4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="351"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="v.weld_L5.ux" valueReference="352" description="Velocity of DOF weld_L5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="der(v.weld_L5.ux)" valueReference="353" description="Time derivative of v.weld_L5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="353"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="v.weld_L5.uy" valueReference="354" description="Velocity of DOF weld_L5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="der(v.weld_L5.uy)" valueReference="355" description="Time derivative of v.weld_L5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="355"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="v.weld_L5.uz" valueReference="356" description="Velocity of DOF weld_L5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="der(v.weld_L5.uz)" valueReference="357" description="Time derivative of v.weld_L5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="357"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="v.weld_L5.rx" valueReference="358" description="Velocity of DOF weld_L5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="der(v.weld_L5.rx)" valueReference="359" description="Time derivative of v.weld_L5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="359"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="v.weld_L5.ry" valueReference="360" description="Velocity of DOF weld_L5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="der(v.weld_L5.ry)" valueReference="361" description="Time derivative of v.weld_L5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="361"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="v.weld_L5.rz" valueReference="362" description="Velocity of DOF weld_L5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="der(v.weld_L5.rz)" valueReference="363" description="Time derivative of v.weld_L5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="363"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="v.weld_L6.ux" valueReference="364" description="Velocity of DOF weld_L6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="der(v.weld_L6.ux)" valueReference="365" description="Time derivative of v.weld_L6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="365"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="v.weld_L6.uy" valueReference="366" description="Velocity of DOF weld_L6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="der(v.weld_L6.uy)" valueReference="367" description="Time derivative of v.weld_L6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="367"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="v.weld_L6.uz" valueReference="368" description="Velocity of DOF weld_L6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="der(v.weld_L6.uz)" valueReference="369" description="Time derivative of v.weld_L6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="369"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="v.weld_L6.rx" valueReference="370" description="Velocity of DOF weld_L6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="der(v.weld_L6.rx)" valueReference="371" description="Time derivative of v.weld_L6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="371"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="v.weld_L6.ry" valueReference="372" description="Velocity of DOF weld_L6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="der(v.weld_L6.ry)" valueReference="373" description="Time derivative of v.weld_L6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="373"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="v.weld_L6.rz" valueReference="374" description="Velocity of DOF weld_L6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="der(v.weld_L6.rz)" valueReference="375" description="Time derivative of v.weld_L6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="375"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="v.weld_L7.ux" valueReference="376" description="Velocity of DOF weld_L7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="der(v.weld_L7.ux)" valueReference="377" description="Time derivative of v.weld_L7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="377"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="v.weld_L7.uy" valueReference="378" description="Velocity of DOF weld_L7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="der(v.weld_L7.uy)" valueReference="379" description="Time derivative of v.weld_L7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="379"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="v.weld_L7.uz" valueReference="380" description="Velocity of DOF weld_L7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="der(v.weld_L7.uz)" valueReference="381" description="Time derivative of v.weld_L7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="381"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="v.weld_L7.rx" valueReference="382" description="Velocity of DOF weld_L7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="der(v.weld_L7.rx)" valueReference="383" description="Time derivative of v.weld_L7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="383"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="v.weld_L7.ry" valueReference="384" description="Velocity of DOF weld_L7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="der(v.weld_L7.ry)" valueReference="385" description="Time derivative of v.weld_L7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="385"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="v.weld_L7.rz" valueReference="386" description="Velocity of DOF weld_L7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="der(v.weld_L7.rz)" valueReference="387" description="Time derivative of v.weld_L7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="387"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="v.weld_L8.ux" valueReference="388" description="Velocity of DOF weld_L8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="der(v.weld_L8.ux)" valueReference="389" description="Time derivative of v.weld_L8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="389"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="v.weld_L8.uy" valueReference="390" description="Velocity of DOF weld_L8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="der(v.weld_L8.uy)" valueReference="391" description="Time derivative of v.weld_L8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="391"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="v.weld_L8.uz" valueReference="392" description="Velocity of DOF weld_L8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="der(v.weld_L8.uz)" valueReference="393" description="Time derivative of v.weld_L8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="393"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="v.weld_L8.rx" valueReference="394" description="Velocity of DOF weld_L8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="der(v.weld_L8.rx)" valueReference="395" description="Time derivative of v.weld_L8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="395"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="v.weld_L8.ry" valueReference="396" description="Velocity of DOF weld_L8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="der(v.weld_L8.ry)" valueReference="397" description="Time derivative of v.weld_L8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="397"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="v.weld_L8.rz" valueReference="398" description="Velocity of DOF weld_L8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="der(v.weld_L8.rz)" valueReference="399" description="Time derivative of v.weld_L8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="399"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="v.weld_R1.ux" valueReference="400" description="Velocity of DOF weld_R1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="der(v.weld_R1.ux)" valueReference="401" description="Time derivative of v.weld_R1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="401"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="v.weld_R1.uy" valueReference="402" description="Velocity of DOF weld_R1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="der(v.weld_R1.uy)" valueReference="403" description="Time derivative of v.weld_R1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="403"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="v.weld_R1.uz" valueReference="404" description="Velocity of DOF weld_R1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="der(v.weld_R1.uz)" valueReference="405" description="Time derivative of v.weld_R1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="405"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="v.weld_R1.rx" valueReference="406" description="Velocity of DOF weld_R1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="der(v.weld_R1.rx)" valueReference="407" description="Time derivative of v.weld_R1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="407"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="v.weld_R1.ry" valueReference="408" description="Velocity of DOF weld_R1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="der(v.weld_R1.ry)" valueReference="409" description="Time derivative of v.weld_R1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="409"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="v.weld_R1.rz" valueReference="410" description="Velocity of DOF weld_R1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="der(v.weld_R1.rz)" valueReference="411" description="Time derivative of v.weld_R1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="411"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="v.weld_R2.ux" valueReference="412" description="Velocity of DOF weld_R2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="der(v.weld_R2.ux)" valueReference="413" description="Time derivative of v.weld_R2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="413"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="v.weld_R2.uy" valueReference="414" description="Velocity of DOF weld_R2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="der(v.weld_R2.uy)" valueReference="415" description="Time derivative of v.weld_R2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="415"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="v.weld_R2.uz" valueReference="416" description="Velocity of DOF weld_R2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="der(v.weld_R2.uz)" valueReference="417" description="Time derivative of v.weld_R2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="417"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="v.weld_R2.rx" valueReference="418" description="Velocity of DOF weld_R2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="der(v.weld_R2.rx)" valueReference="419" description="Time derivative of v.weld_R2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="419"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="v.weld_R2.ry" valueReference="420" description="Velocity of DOF weld_R2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="der(v.weld_R2.ry)" valueReference="421" description="Time derivative of v.weld_R2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="421"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="v.weld_R2.rz" valueReference="422" description="Velocity of DOF weld_R2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="der(v.weld_R2.rz)" valueReference="423" description="Time derivative of v.weld_R2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="423"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="v.weld_R3.ux" valueReference="424" description="Velocity of DOF weld_R3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="der(v.weld_R3.ux)" valueReference="425" description="Time derivative of v.weld_R3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="425"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="v.weld_R3.uy" valueReference="426" description="Velocity of DOF weld_R3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="der(v.weld_R3.uy)" valueReference="427" description="Time derivative of v.weld_R3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="427"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="v.weld_R3.uz" valueReference="428" description="Velocity of DOF weld_R3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="der(v.weld_R3.uz)" valueReference="429" description="Time derivative of v.weld_R3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="429"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="v.weld_R3.rx" valueReference="430" description="Velocity of DOF weld_R3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="der(v.weld_R3.rx)" valueReference="431" description="Time derivative of v.weld_R3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="431"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="v.weld_R3.ry" valueReference="432" description="Velocity of DOF weld_R3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="der(v.weld_R3.ry)" valueReference="433" description="Time derivative of v.weld_R3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="433"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="v.weld_R3.rz" valueReference="434" description="Velocity of DOF weld_R3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="der(v.weld_R3.rz)" valueReference="435" description="Time derivative of v.weld_R3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="435"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="v.weld_R4.ux" valueReference="436" description="Velocity of DOF weld_R4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="der(v.weld_R4.ux)" valueReference="437" description="Time derivative of v.weld_R4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="437"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="v.weld_R4.uy" valueReference="438" description="Velocity of DOF weld_R4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="der(v.weld_R4.uy)" valueReference="439" description="Time derivative of v.weld_R4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="439"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="v.weld_R4.uz" valueReference="440" description="Velocity of DOF weld_R4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="der(v.weld_R4.uz)" valueReference="441" description="Time derivative of v.weld_R4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="441"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="v.weld_R4.rx" valueReference="442" description="Velocity of DOF weld_R4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="der(v.weld_R4.rx)" valueReference="443" description="Time derivative of v.weld_R4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="443"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="v.weld_R4.ry" valueReference="444" description="Velocity of DOF weld_R4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="der(v.weld_R4.ry)" valueReference="445" description="Time derivative of v.weld_R4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="445"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="v.weld_R4.rz" valueReference="446" description="Velocity of DOF weld_R4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="der(v.weld_R4.rz)" valueReference="447" description="Time derivative of v.weld_R4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="447"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="v.weld_R5.ux" valueReference="448" description="Velocity of DOF weld_R5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="der(v.weld_R5.ux)" valueReference="449" description="Time derivative of v.weld_R5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="449"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="v.weld_R5.uy" valueReference="450" description="Velocity of DOF weld_R5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="der(v.weld_R5.uy)" valueReference="451" description="Time derivative of v.weld_R5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="451"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="v.weld_R5.uz" valueReference="452" description="Velocity of DOF weld_R5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="der(v.weld_R5.uz)" valueReference="453" description="Time derivative of v.weld_R5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="453"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="v.weld_R5.rx" valueReference="454" description="Velocity of DOF weld_R5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="der(v.weld_R5.rx)" valueReference="455" description="Time derivative of v.weld_R5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="455"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="v.weld_R5.ry" valueReference="456" description="Velocity of DOF weld_R5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="der(v.weld_R5.ry)" valueReference="457" description="Time derivative of v.weld_R5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="457"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="v.weld_R5.rz" valueReference="458" description="Velocity of DOF weld_R5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="der(v.weld_R5.rz)" valueReference="459" description="Time derivative of v.weld_R5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="459"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="v.weld_R6.ux" valueReference="460" description="Velocity of DOF weld_R6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="der(v.weld_R6.ux)" valueReference="461" description="Time derivative of v.weld_R6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="461"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="v.weld_R6.uy" valueReference="462" description="Velocity of DOF weld_R6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="der(v.weld_R6.uy)" valueReference="463" description="Time derivative of v.weld_R6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="463"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="v.weld_R6.uz" valueReference="464" description="Velocity of DOF weld_R6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="der(v.weld_R6.uz)" valueReference="465" description="Time derivative of v.weld_R6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="465"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="v.weld_R6.rx" valueReference="466" description="Velocity of DOF weld_R6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="der(v.weld_R6.rx)" valueReference="467" description="Time derivative of v.weld_R6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="467"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="v.weld_R6.ry" valueReference="468" description="Velocity of DOF weld_R6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="der(v.weld_R6.ry)" valueReference="469" description="Time derivative of v.weld_R6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="469"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="v.weld_R6.rz" valueReference="470" description="Velocity of DOF weld_R6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="der(v.weld_R6.rz)" valueReference="471" description="Time derivative of v.weld_R6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="471"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="v.weld_R7.ux" valueReference="472" description="Velocity of DOF weld_R7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="der(v.weld_R7.ux)" valueReference="473" description="Time derivative of v.weld_R7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="473"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="v.weld_R7.uy" valueReference="474" description="Velocity of DOF weld_R7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="der(v.weld_R7.uy)" valueReference="475" description="Time derivative of v.weld_R7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="475"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="v.weld_R7.uz" valueReference="476" description="Velocity of DOF weld_R7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="der(v.weld_R7.uz)" valueReference="477" description="Time derivative of v.weld_R7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="477"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="v.weld_R7.rx" valueReference="478" description="Velocity of DOF weld_R7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="der(v.weld_R7.rx)" valueReference="479" description="Time derivative of v.weld_R7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="479"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="v.weld_R7.ry" valueReference="480" description="Velocity of DOF weld_R7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="der(v.weld_R7.ry)" valueReference="481" description="Time derivative of v.weld_R7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="481"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="v.weld_R7.rz" valueReference="482" description="Velocity of DOF weld_R7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="der(v.weld_R7.rz)" valueReference="483" description="Time derivative of v.weld_R7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="483"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="v.weld_R8.ux" valueReference="484" description="Velocity of DOF weld_R8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="der(v.weld_R8.ux)" valueReference="485" description="Time derivative of v.weld_R8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="485"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="v.weld_R8.uy" valueReference="486" description="Velocity of DOF weld_R8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="der(v.weld_R8.uy)" valueReference="487" description="Time derivative of v.weld_R8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="487"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="v.weld_R8.uz" valueReference="488" description="Velocity of DOF weld_R8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="der(v.weld_R8.uz)" valueReference="489" description="Time derivative of v.weld_R8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="489"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="v.weld_R8.rx" valueReference="490" description="Velocity of DOF weld_R8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="der(v.weld_R8.rx)" valueReference="491" description="Time derivative of v.weld_R8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="491"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="v.weld_R8.ry" valueReference="492" description="Velocity of DOF weld_R8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="der(v.weld_R8.ry)" valueReference="493" description="Time derivative of v.weld_R8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="493"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="v.weld_R8.rz" valueReference="494" description="Velocity of DOF weld_R8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="der(v.weld_R8.rz)" valueReference="495" description="Time derivative of v.weld_R8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="495"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="v.bolt_RR.ux" valueReference="496" description="Velocity of DOF bolt_RR.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="der(v.bolt_RR.ux)" valueReference="497" description="Time derivative of v.bolt_RR.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="497"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="v.bolt_RR.uy" valueReference="498" description="Velocity of DOF bolt_RR.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="der(v.bolt_RR.uy)" valueReference="499" description="Time derivative of v.bolt_RR.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="499"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="v.bolt_RR.uz" valueReference="500" description="Velocity of DOF bolt_RR.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="der(v.bolt_RR.uz)" valueReference="501" description="Time derivative of v.bolt_RR.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="501"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="v.bolt_RR.rx" valueReference="502" description="Velocity of DOF bolt_RR.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="der(v.bolt_RR.rx)" valueReference="503" description="Time derivative of v.bolt_RR.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="503"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="v.bolt_RR.ry" valueReference="504" description="Velocity of DOF bolt_RR.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="der(v.bolt_RR.ry)" valueReference="505" description="Time derivative of v.bolt_RR.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="505"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="v.bolt_RR.rz" valueReference="506" description="Velocity of DOF bolt_RR.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="der(v.bolt_RR.rz)" valueReference="507" description="Time derivative of v.bolt_RR.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="507"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="v.bolt_RL.ux" valueReference="508" description="Velocity of DOF bolt_RL.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="der(v.bolt_RL.ux)" valueReference="509" description="Time derivative of v.bolt_RL.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="509"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="v.bolt_RL.uy" valueReference="510" description="Velocity of DOF bolt_RL.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="der(v.bolt_RL.uy)" valueReference="511" description="Time derivative of v.bolt_RL.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="511"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="v.bolt_RL.uz" valueReference="512" description="Velocity of DOF bolt_RL.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="der(v.bolt_RL.uz)" valueReference="513" description="Time derivative of v.bolt_RL.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="513"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="v.bolt_RL.rx" valueReference="514" description="Velocity of DOF bolt_RL.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="der(v.bolt_RL.rx)" valueReference="515" description="Time derivative of v.bolt_RL.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="515"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="v.bolt_RL.ry" valueReference="516" description="Velocity of DOF bolt_RL.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="der(v.bolt_RL.ry)" valueReference="517" description="Time derivative of v.bolt_RL.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="517"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="v.bolt_RL.rz" valueReference="518" description="Velocity of DOF bolt_RL.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="der(v.bolt_RL.rz)" valueReference="519" description="Time derivative of v.bolt_RL.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="519"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="v.bolt_FR.ux" valueReference="520" description="Velocity of DOF bolt_FR.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="der(v.bolt_FR.ux)" valueReference="521" description="Time derivative of v.bolt_FR.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="521"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="v.bolt_FR.uy" valueReference="522" description="Velocity of DOF bolt_FR.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="der(v.bolt_FR.uy)" valueReference="523" description="Time derivative of v.bolt_FR.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="523"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="v.bolt_FR.uz" valueReference="524" description="Velocity of DOF bolt_FR.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="der(v.bolt_FR.uz)" valueReference="525" description="Time derivative of v.bolt_FR.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="525"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="v.bolt_FR.rx" valueReference="526" description="Velocity of DOF bolt_FR.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="der(v.bolt_FR.rx)" valueReference="527" description="Time derivative of v.bolt_FR.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="527"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="v.bolt_FR.ry" valueReference="528" description="Velocity of DOF bolt_FR.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="der(v.bolt_FR.ry)" valueReference="529" description="Time derivative of v.bolt_FR.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="529"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="v.bolt_FR.rz" valueReference="530" description="Velocity of DOF bolt_FR.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="der(v.bolt_FR.rz)" valueReference="531" description="Time derivative of v.bolt_FR.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="531"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="v.bolt_FL.ux" valueReference="532" description="Velocity of DOF bolt_FL.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="der(v.bolt_FL.ux)" valueReference="533" description="Time derivative of v.bolt_FL.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="533"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="v.bolt_FL.uy" valueReference="534" description="Velocity of DOF bolt_FL.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="der(v.bolt_FL.uy)" valueReference="535" description="Time derivative of v.bolt_FL.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="535"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="v.bolt_FL.uz" valueReference="536" description="Velocity of DOF bolt_FL.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="der(v.bolt_FL.uz)" valueReference="537" description="Time derivative of v.bolt_FL.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="537"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="v.bolt_FL.rx" valueReference="538" description="Velocity of DOF bolt_FL.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="der(v.bolt_FL.rx)" valueReference="539" description="Time derivative of v.bolt_FL.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="539"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="v.bolt_FL.ry" valueReference="540" description="Velocity of DOF bolt_FL.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="der(v.bolt_FL.ry)" valueReference="541" description="Time derivative of v.bolt_FL.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="541"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="v.bolt_FL.rz" valueReference="542" description="Velocity of DOF bolt_FL.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="der(v.bolt_FL.rz)" valueReference="543" description="Time derivative of v.bolt_FL.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="543"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="v.mode1" valueReference="544" description="Velocity of DOF mode1" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="der(v.mode1)" valueReference="545" description="Time derivative of v.mode1" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="545"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="v.mode2" valueReference="546" description="Velocity of DOF mode2" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="der(v.mode2)" valueReference="547" description="Time derivative of v.mode2" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="547"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="v.mode3" valueReference="548" description="Velocity of DOF mode3" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="der(v.mode3)" valueReference="549" description="Time derivative of v.mode3" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="549"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="v.mode4" valueReference="550" description="Velocity of DOF mode4" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="der(v.mode4)" valueReference="551" description="Time derivative of v.mode4" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="551"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="v.mode5" valueReference="552" description="Velocity of DOF mode5" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="der(v.mode5)" valueReference="553" description="Time derivative of v.mode5" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="553"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="v.mode6" valueReference="554" description="Velocity of DOF mode6" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="der(v.mode6)" valueReference="555" description="Time derivative of v.mode6" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="555"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="v.mode7" valueReference="556" description="Velocity of DOF mode7" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="der(v.mode7)" valueReference="557" description="Time derivative of v.mode7" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="557"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="v.mode8" valueReference="558" description="Velocity of DOF mode8" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="der(v.mode8)" valueReference="559" description="Time derivative of v.mode8" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="559"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="v.mode9" valueReference="560" description="Velocity of DOF mode9" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="der(v.mode9)" valueReference="561" description="Time derivative of v.mode9" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="561"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="v.mode10" valueReference="562" description="Velocity of DOF mode10" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="der(v.mode10)" valueReference="563" description="Time derivative of v.mode10" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="563"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="v.mode11" valueReference="564" description="Velocity of DOF mode11" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="der(v.mode11)" valueReference="565" description="Time derivative of v.mode11" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="565"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="v.mode12" valueReference="566" description="Velocity of DOF mode12" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="der(v.mode12)" valueReference="567" description="Time derivative of v.mode12" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="567"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="v.mode13" valueReference="568" description="Velocity of DOF mode13" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="der(v.mode13)" valueReference="569" description="Time derivative of v.mode13" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="569"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="v.mode14" valueReference="570" description="Velocity of DOF mode14" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="der(v.mode14)" valueReference="571" description="Time derivative of v.mode14" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="571"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="v.mode15" valueReference="572" description="Velocity of DOF mode15" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="der(v.mode15)" valueReference="573" description="Time derivative of v.mode15" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="573"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="v.mode16" valueReference="574" description="Velocity of DOF mode16" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="der(v.mode16)" valueReference="575" description="Time derivative of v.mode16" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="575"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="v.mode17" valueReference="576" description="Velocity of DOF mode17" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="der(v.mode17)" valueReference="577" description="Time derivative of v.mode17" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="577"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="v.mode18" valueReference="578" description="Velocity of DOF mode18" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="der(v.mode18)" valueReference="579" description="Time derivative of v.mode18" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="579"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="v.mode19" valueReference="580" description="Velocity of DOF mode19" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="der(v.mode19)" valueReference="581" description="Time derivative of v.mode19" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="581"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="v.mode20" valueReference="582" description="Velocity of DOF mode20" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="der(v.mode20)" valueReference="583" description="Time derivative of v.mode20" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="583"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="v.mode21" valueReference="584" description="Velocity of DOF mode21" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="der(v.mode21)" valueReference="585" description="Time derivative of v.mode21" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="585"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="v.mode22" valueReference="586" description="Velocity of DOF mode22" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="der(v.mode22)" valueReference="587" description="Time derivative of v.mode22" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="587"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="v.mode23" valueReference="588" description="Velocity of DOF mode23" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="der(v.mode23)" valueReference="589" description="Time derivative of v.mode23" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="589"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="v.mode24" valueReference="590" description="Velocity of DOF mode24" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="der(v.mode24)" valueReference="591" description="Time derivative of v.mode24" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="591"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="v.mode25" valueReference="592" description="Velocity of DOF mode25" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="der(v.mode25)" valueReference="593" description="Time derivative of v.mode25" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="593"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="v.mode26" valueReference="594" description="Velocity of DOF mode26" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="der(v.mode26)" valueReference="595" description="Time derivative of v.mode26" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="595"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="v.mode27" valueReference="596" description="Velocity of DOF mode27" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="der(v.mode27)" valueReference="597" description="Time derivative of v.mode27" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="597"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="v.mode28" valueReference="598" description="Velocity of DOF mode28" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="der(v.mode28)" valueReference="599" description="Time derivative of v.mode28" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="599"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="v.mode29" valueReference="600" description="Velocity of DOF mode29" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="der(v.mode29)" valueReference="601" description="Time derivative of v.mode29" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="601"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="v.mode30" valueReference="602" description="Velocity of DOF mode30" causality="local" variability="continuous" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="der(v.mode30)" valueReference="603" description="Time derivative of v.mode30" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="603"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="weld_L1.x0" valueReference="604" description="Reference position of port weld_L1 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="weld_L1.y0" valueReference="605" description="Reference position of port weld_L1 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="weld_L1.z0" valueReference="606" description="Reference position of port weld_L1 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="weld_L1.fx" valueReference="607" description="Force applied at interface node of region weld_L1 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="weld_L1.fy" valueReference="608" description="Force applied at interface node of region weld_L1 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="weld_L1.fz" valueReference="609" description="Force applied at interface node of region weld_L1 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="weld_L1.mx" valueReference="610" description="Moment applied at interface node of region weld_L1 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="weld_L1.my" valueReference="611" description="Moment applied at interface node of region weld_L1 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="weld_L1.mz" valueReference="612" description="Moment applied at interface node of region weld_L1 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="weld_L1.x" valueReference="613" description="Displacement of interface node of region weld_L1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="weld_L1.y" valueReference="614" description="Displacement of interface node of region weld_L1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="weld_L1.z" valueReference="615" description="Displacement of interface node of region weld_L1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="weld_L1.rx" valueReference="616" description="Rotation of interface node of region weld_L1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="weld_L1.ry" valueReference="617" description="Rotation of interface node of region weld_L1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="weld_L1.rz" valueReference="618" description="Rotation of interface node of region weld_L1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="weld_L1.vx" valueReference="619" description="Velocity of interface node of region weld_L1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="weld_L1.vy" valueReference="620" description="Velocity of interface node of region weld_L1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="weld_L1.vz" valueReference="621" description="Velocity of interface node of region weld_L1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="weld_L1.wx" valueReference="622" description="Angular velocity of interface node of region weld_L1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="weld_L1.wy" valueReference="623" description="Angular velocity of interface node of region weld_L1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="weld_L1.wz" valueReference="624" description="Angular velocity of interface node of region weld_L1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="weld_L2.x0" valueReference="625" description="Reference position of port weld_L2 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="weld_L2.y0" valueReference="626" description="Reference position of port weld_L2 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="weld_L2.z0" valueReference="627" description="Reference position of port weld_L2 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="weld_L2.fx" valueReference="628" description="Force applied at interface node of region weld_L2 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="weld_L2.fy" valueReference="629" description="Force applied at interface node of region weld_L2 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="weld_L2.fz" valueReference="630" description="Force applied at interface node of region weld_L2 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="weld_L2.mx" valueReference="631" description="Moment applied at interface node of region weld_L2 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="weld_L2.my" valueReference="632" description="Moment applied at interface node of region weld_L2 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="weld_L2.mz" valueReference="633" description="Moment applied at interface node of region weld_L2 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="weld_L2.x" valueReference="634" description="Displacement of interface node of region weld_L2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="weld_L2.y" valueReference="635" description="Displacement of interface node of region weld_L2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="weld_L2.z" valueReference="636" description="Displacement of interface node of region weld_L2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="weld_L2.rx" valueReference="637" description="Rotation of interface node of region weld_L2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="weld_L2.ry" valueReference="638" description="Rotation of interface node of region weld_L2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="weld_L2.rz" valueReference="639" description="Rotation of interface node of region weld_L2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="weld_L2.vx" valueReference="640" description="Velocity of interface node of region weld_L2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="weld_L2.vy" valueReference="641" description="Velocity of interface node of region weld_L2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="weld_L2.vz" valueReference="642" description="Velocity of interface node of region weld_L2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="weld_L2.wx" valueReference="643" description="Angular velocity of interface node of region weld_L2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="weld_L2.wy" valueReference="644" description="Angular velocity of interface node of region weld_L2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="weld_L2.wz" valueReference="645" description="Angular velocity of interface node of region weld_L2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="weld_L3.x0" valueReference="646" description="Reference position of port weld_L3 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="weld_L3.y0" valueReference="647" description="Reference position of port weld_L3 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="weld_L3.z0" valueReference="648" description="Reference position of port weld_L3 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="weld_L3.fx" valueReference="649" description="Force applied at interface node of region weld_L3 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="weld_L3.fy" valueReference="650" description="Force applied at interface node of region weld_L3 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="weld_L3.fz" valueReference="651" description="Force applied at interface node of region weld_L3 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="weld_L3.mx" valueReference="652" description="Moment applied at interface node of region weld_L3 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="weld_L3.my" valueReference="653" description="Moment applied at interface node of region weld_L3 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="weld_L3.mz" valueReference="654" description="Moment applied at interface node of region weld_L3 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="weld_L3.x" valueReference="655" description="Displacement of interface node of region weld_L3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="weld_L3.y" valueReference="656" description="Displacement of interface node of region weld_L3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="weld_L3.z" valueReference="657" description="Displacement of interface node of region weld_L3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="weld_L3.rx" valueReference="658" description="Rotation of interface node of region weld_L3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="weld_L3.ry" valueReference="659" description="Rotation of interface node of region weld_L3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="weld_L3.rz" valueReference="660" description="Rotation of interface node of region weld_L3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="weld_L3.vx" valueReference="661" description="Velocity of interface node of region weld_L3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="weld_L3.vy" valueReference="662" description="Velocity of interface node of region weld_L3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="weld_L3.vz" valueReference="663" description="Velocity of interface node of region weld_L3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="weld_L3.wx" valueReference="664" description="Angular velocity of interface node of region weld_L3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="weld_L3.wy" valueReference="665" description="Angular velocity of interface node of region weld_L3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="weld_L3.wz" valueReference="666" description="Angular velocity of interface node of region weld_L3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="weld_L4.x0" valueReference="667" description="Reference position of port weld_L4 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="weld_L4.y0" valueReference="668" description="Reference position of port weld_L4 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="weld_L4.z0" valueReference="669" description="Reference position of port weld_L4 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="weld_L4.fx" valueReference="670" description="Force applied at interface node of region weld_L4 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="weld_L4.fy" valueReference="671" description="Force applied at interface node of region weld_L4 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="weld_L4.fz" valueReference="672" description="Force applied at interface node of region weld_L4 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="weld_L4.mx" valueReference="673" description="Moment applied at interface node of region weld_L4 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="weld_L4.my" valueReference="674" description="Moment applied at interface node of region weld_L4 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="weld_L4.mz" valueReference="675" description="Moment applied at interface node of region weld_L4 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="weld_L4.x" valueReference="676" description="Displacement of interface node of region weld_L4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="weld_L4.y" valueReference="677" description="Displacement of interface node of region weld_L4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="weld_L4.z" valueReference="678" description="Displacement of interface node of region weld_L4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="weld_L4.rx" valueReference="679" description="Rotation of interface node of region weld_L4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="weld_L4.ry" valueReference="680" description="Rotation of interface node of region weld_L4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="weld_L4.rz" valueReference="681" description="Rotation of interface node of region weld_L4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="weld_L4.vx" valueReference="682" description="Velocity of interface node of region weld_L4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="weld_L4.vy" valueReference="683" description="Velocity of interface node of region weld_L4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="weld_L4.vz" valueReference="684" description="Velocity of interface node of region weld_L4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="weld_L4.wx" valueReference="685" description="Angular velocity of interface node of region weld_L4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="weld_L4.wy" valueReference="686" description="Angular velocity of interface node of region weld_L4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="weld_L4.wz" valueReference="687" description="Angular velocity of interface node of region weld_L4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="weld_L5.x0" valueReference="688" description="Reference position of port weld_L5 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="weld_L5.y0" valueReference="689" description="Reference position of port weld_L5 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="weld_L5.z0" valueReference="690" description="Reference position of port weld_L5 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="weld_L5.fx" valueReference="691" description="Force applied at interface node of region weld_L5 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="weld_L5.fy" valueReference="692" description="Force applied at interface node of region weld_L5 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="weld_L5.fz" valueReference="693" description="Force applied at interface node of region weld_L5 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="weld_L5.mx" valueReference="694" description="Moment applied at interface node of region weld_L5 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="weld_L5.my" valueReference="695" description="Moment applied at interface node of region weld_L5 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="weld_L5.mz" valueReference="696" description="Moment applied at interface node of region weld_L5 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="weld_L5.x" valueReference="697" description="Displacement of interface node of region weld_L5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="weld_L5.y" valueReference="698" description="Displacement of interface node of region weld_L5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="weld_L5.z" valueReference="699" description="Displacement of interface node of region weld_L5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="weld_L5.rx" valueReference="700" description="Rotation of interface node of region weld_L5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="weld_L5.ry" valueReference="701" description="Rotation of interface node of region weld_L5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="weld_L5.rz" valueReference="702" description="Rotation of interface node of region weld_L5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="weld_L5.vx" valueReference="703" description="Velocity of interface node of region weld_L5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="weld_L5.vy" valueReference="704" description="Velocity of interface node of region weld_L5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="weld_L5.vz" valueReference="705" description="Velocity of interface node of region weld_L5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="weld_L5.wx" valueReference="706" description="Angular velocity of interface node of region weld_L5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="weld_L5.wy" valueReference="707" description="Angular velocity of interface node of region weld_L5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="weld_L5.wz" valueReference="708" description="Angular velocity of interface node of region weld_L5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="weld_L6.x0" valueReference="709" description="Reference position of port weld_L6 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="weld_L6.y0" valueReference="710" description="Reference position of port weld_L6 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="weld_L6.z0" valueReference="711" description="Reference position of port weld_L6 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="weld_L6.fx" valueReference="712" description="Force applied at interface node of region weld_L6 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="weld_L6.fy" valueReference="713" description="Force applied at interface node of region weld_L6 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="weld_L6.fz" valueReference="714" description="Force applied at interface node of region weld_L6 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="weld_L6.mx" valueReference="715" description="Moment applied at interface node of region weld_L6 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="weld_L6.my" valueReference="716" description="Moment applied at interface node of region weld_L6 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="weld_L6.mz" valueReference="717" description="Moment applied at interface node of region weld_L6 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="weld_L6.x" valueReference="718" description="Displacement of interface node of region weld_L6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="weld_L6.y" valueReference="719" description="Displacement of interface node of region weld_L6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="weld_L6.z" valueReference="720" description="Displacement of interface node of region weld_L6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="weld_L6.rx" valueReference="721" description="Rotation of interface node of region weld_L6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="weld_L6.ry" valueReference="722" description="Rotation of interface node of region weld_L6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="weld_L6.rz" valueReference="723" description="Rotation of interface node of region weld_L6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="weld_L6.vx" valueReference="724" description="Velocity of interface node of region weld_L6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="weld_L6.vy" valueReference="725" description="Velocity of interface node of region weld_L6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="weld_L6.vz" valueReference="726" description="Velocity of interface node of region weld_L6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="weld_L6.wx" valueReference="727" description="Angular velocity of interface node of region weld_L6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="weld_L6.wy" valueReference="728" description="Angular velocity of interface node of region weld_L6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="weld_L6.wz" valueReference="729" description="Angular velocity of interface node of region weld_L6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="weld_L7.x0" valueReference="730" description="Reference position of port weld_L7 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="weld_L7.y0" valueReference="731" description="Reference position of port weld_L7 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="weld_L7.z0" valueReference="732" description="Reference position of port weld_L7 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="weld_L7.fx" valueReference="733" description="Force applied at interface node of region weld_L7 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="weld_L7.fy" valueReference="734" description="Force applied at interface node of region weld_L7 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="weld_L7.fz" valueReference="735" description="Force applied at interface node of region weld_L7 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="weld_L7.mx" valueReference="736" description="Moment applied at interface node of region weld_L7 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="weld_L7.my" valueReference="737" description="Moment applied at interface node of region weld_L7 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="weld_L7.mz" valueReference="738" description="Moment applied at interface node of region weld_L7 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="weld_L7.x" valueReference="739" description="Displacement of interface node of region weld_L7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="weld_L7.y" valueReference="740" description="Displacement of interface node of region weld_L7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="weld_L7.z" valueReference="741" description="Displacement of interface node of region weld_L7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="weld_L7.rx" valueReference="742" description="Rotation of interface node of region weld_L7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="weld_L7.ry" valueReference="743" description="Rotation of interface node of region weld_L7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="weld_L7.rz" valueReference="744" description="Rotation of interface node of region weld_L7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="weld_L7.vx" valueReference="745" description="Velocity of interface node of region weld_L7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="weld_L7.vy" valueReference="746" description="Velocity of interface node of region weld_L7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="weld_L7.vz" valueReference="747" description="Velocity of interface node of region weld_L7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="weld_L7.wx" valueReference="748" description="Angular velocity of interface node of region weld_L7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="weld_L7.wy" valueReference="749" description="Angular velocity of interface node of region weld_L7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="weld_L7.wz" valueReference="750" description="Angular velocity of interface node of region weld_L7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="weld_L8.x0" valueReference="751" description="Reference position of port weld_L8 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="weld_L8.y0" valueReference="752" description="Reference position of port weld_L8 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="weld_L8.z0" valueReference="753" description="Reference position of port weld_L8 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="weld_L8.fx" valueReference="754" description="Force applied at interface node of region weld_L8 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="weld_L8.fy" valueReference="755" description="Force applied at interface node of region weld_L8 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="weld_L8.fz" valueReference="756" description="Force applied at interface node of region weld_L8 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="weld_L8.mx" valueReference="757" description="Moment applied at interface node of region weld_L8 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="weld_L8.my" valueReference="758" description="Moment applied at interface node of region weld_L8 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="weld_L8.mz" valueReference="759" description="Moment applied at interface node of region weld_L8 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="weld_L8.x" valueReference="760" description="Displacement of interface node of region weld_L8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="weld_L8.y" valueReference="761" description="Displacement of interface node of region weld_L8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="weld_L8.z" valueReference="762" description="Displacement of interface node of region weld_L8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="weld_L8.rx" valueReference="763" description="Rotation of interface node of region weld_L8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="weld_L8.ry" valueReference="764" description="Rotation of interface node of region weld_L8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="weld_L8.rz" valueReference="765" description="Rotation of interface node of region weld_L8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="weld_L8.vx" valueReference="766" description="Velocity of interface node of region weld_L8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="weld_L8.vy" valueReference="767" description="Velocity of interface node of region weld_L8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="weld_L8.vz" valueReference="768" description="Velocity of interface node of region weld_L8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="weld_L8.wx" valueReference="769" description="Angular velocity of interface node of region weld_L8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="weld_L8.wy" valueReference="770" description="Angular velocity of interface node of region weld_L8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="weld_L8.wz" valueReference="771" description="Angular velocity of interface node of region weld_L8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="weld_R1.x0" valueReference="772" description="Reference position of port weld_R1 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="weld_R1.y0" valueReference="773" description="Reference position of port weld_R1 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="weld_R1.z0" valueReference="774" description="Reference position of port weld_R1 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="weld_R1.fx" valueReference="775" description="Force applied at interface node of region weld_R1 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="weld_R1.fy" valueReference="776" description="Force applied at interface node of region weld_R1 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="weld_R1.fz" valueReference="777" description="Force applied at interface node of region weld_R1 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="weld_R1.mx" valueReference="778" description="Moment applied at interface node of region weld_R1 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="weld_R1.my" valueReference="779" description="Moment applied at interface node of region weld_R1 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="weld_R1.mz" valueReference="780" description="Moment applied at interface node of region weld_R1 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="weld_R1.x" valueReference="781" description="Displacement of interface node of region weld_R1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="weld_R1.y" valueReference="782" description="Displacement of interface node of region weld_R1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="weld_R1.z" valueReference="783" description="Displacement of interface node of region weld_R1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="weld_R1.rx" valueReference="784" description="Rotation of interface node of region weld_R1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="weld_R1.ry" valueReference="785" description="Rotation of interface node of region weld_R1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="weld_R1.rz" valueReference="786" description="Rotation of interface node of region weld_R1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="weld_R1.vx" valueReference="787" description="Velocity of interface node of region weld_R1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="weld_R1.vy" valueReference="788" description="Velocity of interface node of region weld_R1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="weld_R1.vz" valueReference="789" description="Velocity of interface node of region weld_R1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="weld_R1.wx" valueReference="790" description="Angular velocity of interface node of region weld_R1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="weld_R1.wy" valueReference="791" description="Angular velocity of interface node of region weld_R1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="weld_R1.wz" valueReference="792" description="Angular velocity of interface node of region weld_R1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="weld_R2.x0" valueReference="793" description="Reference position of port weld_R2 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="weld_R2.y0" valueReference="794" description="Reference position of port weld_R2 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="weld_R2.z0" valueReference="795" description="Reference position of port weld_R2 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="weld_R2.fx" valueReference="796" description="Force applied at interface node of region weld_R2 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="weld_R2.fy" valueReference="797" description="Force applied at interface node of region weld_R2 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="weld_R2.fz" valueReference="798" description="Force applied at interface node of region weld_R2 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="weld_R2.mx" valueReference="799" description="Moment applied at interface node of region weld_R2 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="weld_R2.my" valueReference="800" description="Moment applied at interface node of region weld_R2 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="weld_R2.mz" valueReference="801" description="Moment applied at interface node of region weld_R2 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="weld_R2.x" valueReference="802" description="Displacement of interface node of region weld_R2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="weld_R2.y" valueReference="803" description="Displacement of interface node of region weld_R2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="weld_R2.z" valueReference="804" description="Displacement of interface node of region weld_R2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="weld_R2.rx" valueReference="805" description="Rotation of interface node of region weld_R2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="weld_R2.ry" valueReference="806" description="Rotation of interface node of region weld_R2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="weld_R2.rz" valueReference="807" description="Rotation of interface node of region weld_R2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="weld_R2.vx" valueReference="808" description="Velocity of interface node of region weld_R2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="weld_R2.vy" valueReference="809" description="Velocity of interface node of region weld_R2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="weld_R2.vz" valueReference="810" description="Velocity of interface node of region weld_R2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="weld_R2.wx" valueReference="811" description="Angular velocity of interface node of region weld_R2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="weld_R2.wy" valueReference="812" description="Angular velocity of interface node of region weld_R2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="weld_R2.wz" valueReference="813" description="Angular velocity of interface node of region weld_R2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="weld_R3.x0" valueReference="814" description="Reference position of port weld_R3 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="weld_R3.y0" valueReference="815" description="Reference position of port weld_R3 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="weld_R3.z0" valueReference="816" description="Reference position of port weld_R3 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="weld_R3.fx" valueReference="817" description="Force applied at interface node of region weld_R3 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="weld_R3.fy" valueReference="818" description="Force applied at interface node of region weld_R3 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="weld_R3.fz" valueReference="819" description="Force applied at interface node of region weld_R3 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="weld_R3.mx" valueReference="820" description="Moment applied at interface node of region weld_R3 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="weld_R3.my" valueReference="821" description="Moment applied at interface node of region weld_R3 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="weld_R3.mz" valueReference="822" description="Moment applied at interface node of region weld_R3 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="weld_R3.x" valueReference="823" description="Displacement of interface node of region weld_R3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="weld_R3.y" valueReference="824" description="Displacement of interface node of region weld_R3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="weld_R3.z" valueReference="825" description="Displacement of interface node of region weld_R3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="weld_R3.rx" valueReference="826" description="Rotation of interface node of region weld_R3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="weld_R3.ry" valueReference="827" description="Rotation of interface node of region weld_R3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="weld_R3.rz" valueReference="828" description="Rotation of interface node of region weld_R3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="weld_R3.vx" valueReference="829" description="Velocity of interface node of region weld_R3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="weld_R3.vy" valueReference="830" description="Velocity of interface node of region weld_R3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="weld_R3.vz" valueReference="831" description="Velocity of interface node of region weld_R3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="weld_R3.wx" valueReference="832" description="Angular velocity of interface node of region weld_R3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="weld_R3.wy" valueReference="833" description="Angular velocity of interface node of region weld_R3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="weld_R3.wz" valueReference="834" description="Angular velocity of interface node of region weld_R3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="weld_R4.x0" valueReference="835" description="Reference position of port weld_R4 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="weld_R4.y0" valueReference="836" description="Reference position of port weld_R4 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="weld_R4.z0" valueReference="837" description="Reference position of port weld_R4 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="weld_R4.fx" valueReference="838" description="Force applied at interface node of region weld_R4 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="weld_R4.fy" valueReference="839" description="Force applied at interface node of region weld_R4 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="weld_R4.fz" valueReference="840" description="Force applied at interface node of region weld_R4 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="weld_R4.mx" valueReference="841" description="Moment applied at interface node of region weld_R4 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="weld_R4.my" valueReference="842" description="Moment applied at interface node of region weld_R4 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="weld_R4.mz" valueReference="843" description="Moment applied at interface node of region weld_R4 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="weld_R4.x" valueReference="844" description="Displacement of interface node of region weld_R4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="weld_R4.y" valueReference="845" description="Displacement of interface node of region weld_R4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="weld_R4.z" valueReference="846" description="Displacement of interface node of region weld_R4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="weld_R4.rx" valueReference="847" description="Rotation of interface node of region weld_R4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="weld_R4.ry" valueReference="848" description="Rotation of interface node of region weld_R4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="weld_R4.rz" valueReference="849" description="Rotation of interface node of region weld_R4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="weld_R4.vx" valueReference="850" description="Velocity of interface node of region weld_R4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="weld_R4.vy" valueReference="851" description="Velocity of interface node of region weld_R4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="weld_R4.vz" valueReference="852" description="Velocity of interface node of region weld_R4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="weld_R4.wx" valueReference="853" description="Angular velocity of interface node of region weld_R4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="weld_R4.wy" valueReference="854" description="Angular velocity of interface node of region weld_R4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="weld_R4.wz" valueReference="855" description="Angular velocity of interface node of region weld_R4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="weld_R5.x0" valueReference="856" description="Reference position of port weld_R5 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="weld_R5.y0" valueReference="857" description="Reference position of port weld_R5 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="weld_R5.z0" valueReference="858" description="Reference position of port weld_R5 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="weld_R5.fx" valueReference="859" description="Force applied at interface node of region weld_R5 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="weld_R5.fy" valueReference="860" description="Force applied at interface node of region weld_R5 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="weld_R5.fz" valueReference="861" description="Force applied at interface node of region weld_R5 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="weld_R5.mx" valueReference="862" description="Moment applied at interface node of region weld_R5 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="weld_R5.my" valueReference="863" description="Moment applied at interface node of region weld_R5 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="weld_R5.mz" valueReference="864" description="Moment applied at interface node of region weld_R5 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="weld_R5.x" valueReference="865" description="Displacement of interface node of region weld_R5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="weld_R5.y" valueReference="866" description="Displacement of interface node of region weld_R5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="weld_R5.z" valueReference="867" description="Displacement of interface node of region weld_R5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="weld_R5.rx" valueReference="868" description="Rotation of interface node of region weld_R5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="weld_R5.ry" valueReference="869" description="Rotation of interface node of region weld_R5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="weld_R5.rz" valueReference="870" description="Rotation of interface node of region weld_R5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="weld_R5.vx" valueReference="871" description="Velocity of interface node of region weld_R5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="weld_R5.vy" valueReference="872" description="Velocity of interface node of region weld_R5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="weld_R5.vz" valueReference="873" description="Velocity of interface node of region weld_R5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="weld_R5.wx" valueReference="874" description="Angular velocity of interface node of region weld_R5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="weld_R5.wy" valueReference="875" description="Angular velocity of interface node of region weld_R5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="weld_R5.wz" valueReference="876" description="Angular velocity of interface node of region weld_R5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="weld_R6.x0" valueReference="877" description="Reference position of port weld_R6 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="weld_R6.y0" valueReference="878" description="Reference position of port weld_R6 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="weld_R6.z0" valueReference="879" description="Reference position of port weld_R6 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="weld_R6.fx" valueReference="880" description="Force applied at interface node of region weld_R6 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="weld_R6.fy" valueReference="881" description="Force applied at interface node of region weld_R6 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="weld_R6.fz" valueReference="882" description="Force applied at interface node of region weld_R6 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="weld_R6.mx" valueReference="883" description="Moment applied at interface node of region weld_R6 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="weld_R6.my" valueReference="884" description="Moment applied at interface node of region weld_R6 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="weld_R6.mz" valueReference="885" description="Moment applied at interface node of region weld_R6 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="weld_R6.x" valueReference="886" description="Displacement of interface node of region weld_R6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="weld_R6.y" valueReference="887" description="Displacement of interface node of region weld_R6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="weld_R6.z" valueReference="888" description="Displacement of interface node of region weld_R6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="weld_R6.rx" valueReference="889" description="Rotation of interface node of region weld_R6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="weld_R6.ry" valueReference="890" description="Rotation of interface node of region weld_R6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="weld_R6.rz" valueReference="891" description="Rotation of interface node of region weld_R6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="weld_R6.vx" valueReference="892" description="Velocity of interface node of region weld_R6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="weld_R6.vy" valueReference="893" description="Velocity of interface node of region weld_R6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="weld_R6.vz" valueReference="894" description="Velocity of interface node of region weld_R6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="weld_R6.wx" valueReference="895" description="Angular velocity of interface node of region weld_R6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="weld_R6.wy" valueReference="896" description="Angular velocity of interface node of region weld_R6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="weld_R6.wz" valueReference="897" description="Angular velocity of interface node of region weld_R6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="weld_R7.x0" valueReference="898" description="Reference position of port weld_R7 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="weld_R7.y0" valueReference="899" description="Reference position of port weld_R7 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="weld_R7.z0" valueReference="900" description="Reference position of port weld_R7 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="weld_R7.fx" valueReference="901" description="Force applied at interface node of region weld_R7 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="weld_R7.fy" valueReference="902" description="Force applied at interface node of region weld_R7 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="weld_R7.fz" valueReference="903" description="Force applied at interface node of region weld_R7 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="weld_R7.mx" valueReference="904" description="Moment applied at interface node of region weld_R7 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="weld_R7.my" valueReference="905" description="Moment applied at interface node of region weld_R7 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="weld_R7.mz" valueReference="906" description="Moment applied at interface node of region weld_R7 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="weld_R7.x" valueReference="907" description="Displacement of interface node of region weld_R7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="weld_R7.y" valueReference="908" description="Displacement of interface node of region weld_R7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="weld_R7.z" valueReference="909" description="Displacement of interface node of region weld_R7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="weld_R7.rx" valueReference="910" description="Rotation of interface node of region weld_R7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="weld_R7.ry" valueReference="911" description="Rotation of interface node of region weld_R7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="weld_R7.rz" valueReference="912" description="Rotation of interface node of region weld_R7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="weld_R7.vx" valueReference="913" description="Velocity of interface node of region weld_R7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="weld_R7.vy" valueReference="914" description="Velocity of interface node of region weld_R7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="weld_R7.vz" valueReference="915" description="Velocity of interface node of region weld_R7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="weld_R7.wx" valueReference="916" description="Angular velocity of interface node of region weld_R7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="weld_R7.wy" valueReference="917" description="Angular velocity of interface node of region weld_R7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="weld_R7.wz" valueReference="918" description="Angular velocity of interface node of region weld_R7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="weld_R8.x0" valueReference="919" description="Reference position of port weld_R8 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="weld_R8.y0" valueReference="920" description="Reference position of port weld_R8 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="weld_R8.z0" valueReference="921" description="Reference position of port weld_R8 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="weld_R8.fx" valueReference="922" description="Force applied at interface node of region weld_R8 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="weld_R8.fy" valueReference="923" description="Force applied at interface node of region weld_R8 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="weld_R8.fz" valueReference="924" description="Force applied at interface node of region weld_R8 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="weld_R8.mx" valueReference="925" description="Moment applied at interface node of region weld_R8 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="weld_R8.my" valueReference="926" description="Moment applied at interface node of region weld_R8 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="weld_R8.mz" valueReference="927" description="Moment applied at interface node of region weld_R8 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="weld_R8.x" valueReference="928" description="Displacement of interface node of region weld_R8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="weld_R8.y" valueReference="929" description="Displacement of interface node of region weld_R8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="weld_R8.z" valueReference="930" description="Displacement of interface node of region weld_R8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="weld_R8.rx" valueReference="931" description="Rotation of interface node of region weld_R8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="weld_R8.ry" valueReference="932" description="Rotation of interface node of region weld_R8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="weld_R8.rz" valueReference="933" description="Rotation of interface node of region weld_R8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="weld_R8.vx" valueReference="934" description="Velocity of interface node of region weld_R8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="weld_R8.vy" valueReference="935" description="Velocity of interface node of region weld_R8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="weld_R8.vz" valueReference="936" description="Velocity of interface node of region weld_R8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="weld_R8.wx" valueReference="937" description="Angular velocity of interface node of region weld_R8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="weld_R8.wy" valueReference="938" description="Angular velocity of interface node of region weld_R8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="weld_R8.wz" valueReference="939" description="Angular velocity of interface node of region weld_R8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="bolt_RR.x0" valueReference="940" description="Reference position of port bolt_RR along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="bolt_RR.y0" valueReference="941" description="Reference position of port bolt_RR along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="bolt_RR.z0" valueReference="942" description="Reference position of port bolt_RR along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="bolt_RR.fx" valueReference="943" description="Force applied at interface node of region bolt_RR about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="bolt_RR.fy" valueReference="944" description="Force applied at interface node of region bolt_RR about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="bolt_RR.fz" valueReference="945" description="Force applied at interface node of region bolt_RR about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="bolt_RR.mx" valueReference="946" description="Moment applied at interface node of region bolt_RR about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="bolt_RR.my" valueReference="947" description="Moment applied at interface node of region bolt_RR about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="bolt_RR.mz" valueReference="948" description="Moment applied at interface node of region bolt_RR about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="bolt_RR.x" valueReference="949" description="Displacement of interface node of region bolt_RR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="bolt_RR.y" valueReference="950" description="Displacement of interface node of region bolt_RR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="bolt_RR.z" valueReference="951" description="Displacement of interface node of region bolt_RR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="bolt_RR.rx" valueReference="952" description="Rotation of interface node of region bolt_RR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="bolt_RR.ry" valueReference="953" description="Rotation of interface node of region bolt_RR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="bolt_RR.rz" valueReference="954" description="Rotation of interface node of region bolt_RR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="bolt_RR.vx" valueReference="955" description="Velocity of interface node of region bolt_RR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="bolt_RR.vy" valueReference="956" description="Velocity of interface node of region bolt_RR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="bolt_RR.vz" valueReference="957" description="Velocity of interface node of region bolt_RR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="bolt_RR.wx" valueReference="958" description="Angular velocity of interface node of region bolt_RR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="bolt_RR.wy" valueReference="959" description="Angular velocity of interface node of region bolt_RR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="bolt_RR.wz" valueReference="960" description="Angular velocity of interface node of region bolt_RR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="bolt_RL.x0" valueReference="961" description="Reference position of port bolt_RL along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="bolt_RL.y0" valueReference="962" description="Reference position of port bolt_RL along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="bolt_RL.z0" valueReference="963" description="Reference position of port bolt_RL along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="bolt_RL.fx" valueReference="964" description="Force applied at interface node of region bolt_RL about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="bolt_RL.fy" valueReference="965" description="Force applied at interface node of region bolt_RL about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="bolt_RL.fz" valueReference="966" description="Force applied at interface node of region bolt_RL about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="bolt_RL.mx" valueReference="967" description="Moment applied at interface node of region bolt_RL about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="bolt_RL.my" valueReference="968" description="Moment applied at interface node of region bolt_RL about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="bolt_RL.mz" valueReference="969" description="Moment applied at interface node of region bolt_RL about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="bolt_RL.x" valueReference="970" description="Displacement of interface node of region bolt_RL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="bolt_RL.y" valueReference="971" description="Displacement of interface node of region bolt_RL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="bolt_RL.z" valueReference="972" description="Displacement of interface node of region bolt_RL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="bolt_RL.rx" valueReference="973" description="Rotation of interface node of region bolt_RL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="bolt_RL.ry" valueReference="974" description="Rotation of interface node of region bolt_RL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="bolt_RL.rz" valueReference="975" description="Rotation of interface node of region bolt_RL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="bolt_RL.vx" valueReference="976" description="Velocity of interface node of region bolt_RL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="bolt_RL.vy" valueReference="977" description="Velocity of interface node of region bolt_RL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="bolt_RL.vz" valueReference="978" description="Velocity of interface node of region bolt_RL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="bolt_RL.wx" valueReference="979" description="Angular velocity of interface node of region bolt_RL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="bolt_RL.wy" valueReference="980" description="Angular velocity of interface node of region bolt_RL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="bolt_RL.wz" valueReference="981" description="Angular velocity of interface node of region bolt_RL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="bolt_FR.x0" valueReference="982" description="Reference position of port bolt_FR along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="bolt_FR.y0" valueReference="983" description="Reference position of port bolt_FR along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="bolt_FR.z0" valueReference="984" description="Reference position of port bolt_FR along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="bolt_FR.fx" valueReference="985" description="Force applied at interface node of region bolt_FR about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="bolt_FR.fy" valueReference="986" description="Force applied at interface node of region bolt_FR about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="bolt_FR.fz" valueReference="987" description="Force applied at interface node of region bolt_FR about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="bolt_FR.mx" valueReference="988" description="Moment applied at interface node of region bolt_FR about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="bolt_FR.my" valueReference="989" description="Moment applied at interface node of region bolt_FR about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="bolt_FR.mz" valueReference="990" description="Moment applied at interface node of region bolt_FR about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="bolt_FR.x" valueReference="991" description="Displacement of interface node of region bolt_FR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="bolt_FR.y" valueReference="992" description="Displacement of interface node of region bolt_FR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="bolt_FR.z" valueReference="993" description="Displacement of interface node of region bolt_FR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="bolt_FR.rx" valueReference="994" description="Rotation of interface node of region bolt_FR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="bolt_FR.ry" valueReference="995" description="Rotation of interface node of region bolt_FR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="bolt_FR.rz" valueReference="996" description="Rotation of interface node of region bolt_FR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="bolt_FR.vx" valueReference="997" description="Velocity of interface node of region bolt_FR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="bolt_FR.vy" valueReference="998" description="Velocity of interface node of region bolt_FR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="bolt_FR.vz" valueReference="999" description="Velocity of interface node of region bolt_FR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="bolt_FR.wx" valueReference="1000" description="Angular velocity of interface node of region bolt_FR along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="bolt_FR.wy" valueReference="1001" description="Angular velocity of interface node of region bolt_FR along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="bolt_FR.wz" valueReference="1002" description="Angular velocity of interface node of region bolt_FR along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="bolt_FL.x0" valueReference="1003" description="Reference position of port bolt_FL along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="bolt_FL.y0" valueReference="1004" description="Reference position of port bolt_FL along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="bolt_FL.z0" valueReference="1005" description="Reference position of port bolt_FL along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="bolt_FL.fx" valueReference="1006" description="Force applied at interface node of region bolt_FL about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="bolt_FL.fy" valueReference="1007" description="Force applied at interface node of region bolt_FL about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="bolt_FL.fz" valueReference="1008" description="Force applied at interface node of region bolt_FL about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="bolt_FL.mx" valueReference="1009" description="Moment applied at interface node of region bolt_FL about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="bolt_FL.my" valueReference="1010" description="Moment applied at interface node of region bolt_FL about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="bolt_FL.mz" valueReference="1011" description="Moment applied at interface node of region bolt_FL about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="bolt_FL.x" valueReference="1012" description="Displacement of interface node of region bolt_FL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="bolt_FL.y" valueReference="1013" description="Displacement of interface node of region bolt_FL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="bolt_FL.z" valueReference="1014" description="Displacement of interface node of region bolt_FL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="bolt_FL.rx" valueReference="1015" description="Rotation of interface node of region bolt_FL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="bolt_FL.ry" valueReference="1016" description="Rotation of interface node of region bolt_FL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="bolt_FL.rz" valueReference="1017" description="Rotation of interface node of region bolt_FL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="bolt_FL.vx" valueReference="1018" description="Velocity of interface node of region bolt_FL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="bolt_FL.vy" valueReference="1019" description="Velocity of interface node of region bolt_FL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="bolt_FL.vz" valueReference="1020" description="Velocity of interface node of region bolt_FL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="bolt_FL.wx" valueReference="1021" description="Angular velocity of interface node of region bolt_FL along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="bolt_FL.wy" valueReference="1022" description="Angular velocity of interface node of region bolt_FL along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="bolt_FL.wz" valueReference="1023" description="Angular velocity of interface node of region bolt_FL along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="614" dependencies="5"/>
      <Unknown index="615" dependencies="7"/>
      <Unknown index="616" dependencies="9"/>
      <Unknown index="617" dependencies="11"/>
      <Unknown index="618" dependencies="13"/>
      <Unknown index="619" dependencies="15"/>
      <Unknown index="620" dependencies="305"/>
      <Unknown index="621" dependencies="307"/>
      <Unknown index="622" dependencies="309"/>
      <Unknown index="623" dependencies="311"/>
      <Unknown index="624" dependencies="313"/>
      <Unknown index="625" dependencies="315"/>
      <Unknown index="635" dependencies="17"/>
      <Unknown index="636" dependencies="19"/>
      <Unknown index="637" dependencies="21"/>
      <Unknown index="638" dependencies="23"/>
      <Unknown index="639" dependencies="25"/>
      <Unknown index="640" dependencies="27"/>
      <Unknown index="641" dependencies="317"/>
      <Unknown index="642" dependencies="319"/>
      <Unknown index="643" dependencies="321"/>
      <Unknown index="644" dependencies="323"/>
      <Unknown index="645" dependencies="325"/>
      <Unknown index="646" dependencies="327"/>
      <Unknown index="656" dependencies="29"/>
      <Unknown index="657" dependencies="31"/>
      <Unknown index="658" dependencies="33"/>
      <Unknown index="659" dependencies="35"/>
      <Unknown index="660" dependencies="37"/>
      <Unknown index="661" dependencies="39"/>
      <Unknown index="662" dependencies="329"/>
      <Unknown index="663" dependencies="331"/>
      <Unknown index="664" dependencies="333"/>
      <Unknown index="665" dependencies="335"/>
      <Unknown index="666" dependencies="337"/>
      <Unknown index="667" dependencies="339"/>
      <Unknown index="677" dependencies="41"/>
      <Unknown index="678" dependencies="43"/>
      <Unknown index="679" dependencies="45"/>
      <Unknown index="680" dependencies="47"/>
      <Unknown index="681" dependencies="49"/>
      <Unknown index="682" dependencies="51"/>
      <Unknown index="683" dependencies="341"/>
      <Unknown index="684" dependencies="343"/>
      <Unknown index="685" dependencies="345"/>
      <Unknown index="686" dependencies="347"/>
      <Unknown index="687" dependencies="349"/>
      <Unknown index="688" dependencies="351"/>
      <Unknown index="698" dependencies="53"/>
      <Unknown index="699" dependencies="55"/>
      <Unknown index="700" dependencies="57"/>
      <Unknown index="701" dependencies="59"/>
      <Unknown index="702" dependencies="61"/>
      <Unknown index="703" dependencies="63"/>
      <Unknown index="704" dependencies="353"/>
      <Unknown index="705" dependencies="355"/>
      <Unknown index="706" dependencies="357"/>
      <Unknown index="707" dependencies="359"/>
      <Unknown index="708" dependencies="361"/>
      <Unknown index="709" dependencies="363"/>
      <Unknown index="719" dependencies="65"/>
      <Unknown index="720" dependencies="67"/>
      <Unknown index="721" dependencies="69"/>
      <Unknown index="722" dependencies="71"/>
      <Unknown index="723" dependencies="73"/>
      <Unknown index="724" dependencies="75"/>
      <Unknown index="725" dependencies="365"/>
      <Unknown index="726" dependencies="367"/>
      <Unknown index="727" dependencies="369"/>
      <Unknown index="728" dependencies="371"/>
      <Unknown index="729" dependencies="373"/>
      <Unknown index="730" dependencies="375"/>
      <Unknown index="740" dependencies="77"/>
      <Unknown index="741" dependencies="79"/>
      <Unknown index="742" dependencies="81"/>
      <Unknown index="743" dependencies="83"/>
      <Unknown index="744" dependencies="85"/>
      <Unknown index="745" dependencies="87"/>
      <Unknown index="746" dependencies="377"/>
      <Unknown index="747" dependencies="379"/>
      <Unknown index="748" dependencies="381"/>
      <Unknown index="749" dependencies="383"/>
      <Unknown index="750" dependencies="385"/>
      <Unknown index="751" dependencies="387"/>
      <Unknown index="761" dependencies="89"/>
      <Unknown index="762" dependencies="91"/>
      <Unknown index="763" dependencies="93"/>
      <Unknown index="764" dependencies="95"/>
      <Unknown index="765" dependencies="97"/>
      <Unknown index="766" dependencies="99"/>
      <Unknown index="767" dependencies="389"/>
      <Unknown index="768" dependencies="391"/>
      <Unknown index="769" dependencies="393"/>
      <Unknown index="770" dependencies="395"/>
      <Unknown index="771" dependencies="397"/>
      <Unknown index="772" dependencies="399"/>
      <Unknown index="782" dependencies="101"/>
      <Unknown index="783" dependencies="103"/>
      <Unknown index="784" dependencies="105"/>
      <Unknown index="785" dependencies="107"/>
      <Unknown index="786" dependencies="109"/>
      <Unknown index="787" dependencies="111"/>
      <Unknown index="788" dependencies="401"/>
      <Unknown index="789" dependencies="403"/>
      <Unknown index="790" dependencies="405"/>
      <Unknown index="791" dependencies="407"/>
      <Unknown index="792" dependencies="409"/>
      <Unknown index="793" dependencies="411"/>
      <Unknown index="803" dependencies="113"/>
      <Unknown index="804" dependencies="115"/>
      <Unknown index="805" dependencies="117"/>
      <Unknown index="806" dependencies="119"/>
      <Unknown index="807" dependencies="121"/>
      <Unknown index="808" dependencies="123"/>
      <Unknown index="809" dependencies="413"/>
      <Unknown index="810" dependencies="415"/>
      <Unknown index="811" dependencies="417"/>
      <Unknown index="812" dependencies="419"/>
      <Unknown index="813" dependencies="421"/>
      <Unknown index="814" dependencies="423"/>
      <Unknown index="824" dependencies="125"/>
      <Unknown index="825" dependencies="127"/>
      <Unknown index="826" dependencies="129"/>
      <Unknown index="827" dependencies="131"/>
      <Unknown index="828" dependencies="133"/>
      <Unknown index="829" dependencies="135"/>
      <Unknown index="830" dependencies="425"/>
      <Unknown index="831" dependencies="427"/>
      <Unknown index="832" dependencies="429"/>
      <Unknown index="833" dependencies="431"/>
      <Unknown index="834" dependencies="433"/>
      <Unknown index="835" dependencies="435"/>
      <Unknown index="845" dependencies="137"/>
      <Unknown index="846" dependencies="139"/>
      <Unknown index="847" dependencies="141"/>
      <Unknown index="848" dependencies="143"/>
      <Unknown index="849" dependencies="145"/>
      <Unknown index="850" dependencies="147"/>
      <Unknown index="851" dependencies="437"/>
      <Unknown index="852" dependencies="439"/>
      <Unknown index="853" dependencies="441"/>
      <Unknown index="854" dependencies="443"/>
      <Unknown index="855" dependencies="445"/>
      <Unknown index="856" dependencies="447"/>
      <Unknown index="866" dependencies="149"/>
      <Unknown index="867" dependencies="151"/>
      <Unknown index="868" dependencies="153"/>
      <Unknown index="869" dependencies="155"/>
      <Unknown index="870" dependencies="157"/>
      <Unknown index="871" dependencies="159"/>
      <Unknown index="872" dependencies="449"/>
      <Unknown index="873" dependencies="451"/>
      <Unknown index="874" dependencies="453"/>
      <Unknown index="875" dependencies="455"/>
      <Unknown index="876" dependencies="457"/>
      <Unknown index="877" dependencies="459"/>
      <Unknown index="887" dependencies="161"/>
      <Unknown index="888" dependencies="163"/>
      <Unknown index="889" dependencies="165"/>
      <Unknown index="890" dependencies="167"/>
      <Unknown index="891" dependencies="169"/>
      <Unknown index="892" dependencies="171"/>
      <Unknown index="893" dependencies="461"/>
      <Unknown index="894" dependencies="463"/>
      <Unknown index="895" dependencies="465"/>
      <Unknown index="896" dependencies="467"/>
      <Unknown index="897" dependencies="469"/>
      <Unknown index="898" dependencies="471"/>
      <Unknown index="908" dependencies="173"/>
      <Unknown index="909" dependencies="175"/>
      <Unknown index="910" dependencies="177"/>
      <Unknown index="911" dependencies="179"/>
      <Unknown index="912" dependencies="181"/>
      <Unknown index="913" dependencies="183"/>
      <Unknown index="914" dependencies="473"/>
      <Unknown index="915" dependencies="475"/>
      <Unknown index="916" dependencies="477"/>
      <Unknown index="917" dependencies="479"/>
      <Unknown index="918" dependencies="481"/>
      <Unknown index="919" dependencies="483"/>
      <Unknown index="929" dependencies="185"/>
      <Unknown index="930" dependencies="187"/>
      <Unknown index="931" dependencies="189"/>
      <Unknown index="932" dependencies="191"/>
      <Unknown index="933" dependencies="193"/>
      <Unknown index="934" dependencies="195"/>
      <Unknown index="935" dependencies="485"/>
      <Unknown index="936" dependencies="487"/>
      <Unknown index="937" dependencies="489"/>
      <Unknown index="938" dependencies="491"/>
      <Unknown index="939" dependencies="493"/>
      <Unknown index="940" dependencies="495"/>
      <Unknown index="950" dependencies="197"/>
      <Unknown index="951" dependencies="199"/>
      <Unknown index="952" dependencies="201"/>
      <Unknown index="953" dependencies="203"/>
      <Unknown index="954" dependencies="205"/>
      <Unknown index="955" dependencies="207"/>
      <Unknown index="956" dependencies="497"/>
      <Unknown index="957" dependencies="499"/>
      <Unknown index="958" dependencies="501"/>
      <Unknown index="959" dependencies="503"/>
      <Unknown index="960" dependencies="505"/>
      <Unknown index="961" dependencies="507"/>
      <Unknown index="971" dependencies="209"/>
      <Unknown index="972" dependencies="211"/>
      <Unknown index="973" dependencies="213"/>
      <Unknown index="974" dependencies="215"/>
      <Unknown index="975" dependencies="217"/>
      <Unknown index="976" dependencies="219"/>
      <Unknown index="977" dependencies="509"/>
      <Unknown index="978" dependencies="511"/>
      <Unknown index="979" dependencies="513"/>
      <Unknown index="980" dependencies="515"/>
      <Unknown index="981" dependencies="517"/>
      <Unknown index="982" dependencies="519"/>
      <Unknown index="992" dependencies="221"/>
      <Unknown index="993" dependencies="223"/>
      <Unknown index="994" dependencies="225"/>
      <Unknown index="995" dependencies="227"/>
      <Unknown index="996" dependencies="229"/>
      <Unknown index="997" dependencies="231"/>
      <Unknown index="998" dependencies="521"/>
      <Unknown index="999" dependencies="523"/>
      <Unknown index="1000" dependencies="525"/>
      <Unknown index="1001" dependencies="527"/>
      <Unknown index="1002" dependencies="529"/>
      <Unknown index="1003" dependencies="531"/>
      <Unknown index="1013" dependencies="233"/>
      <Unknown index="1014" dependencies="235"/>
      <Unknown index="1015" dependencies="237"/>
      <Unknown index="1016" dependencies="239"/>
      <Unknown index="1017" dependencies="241"/>
      <Unknown index="1018" dependencies="243"/>
      <Unknown index="1019" dependencies="533"/>
      <Unknown index="1020" dependencies="535"/>
      <Unknown index="1021" dependencies="537"/>
      <Unknown index="1022" dependencies="539"/>
      <Unknown index="1023" dependencies="541"/>
      <Unknown index="1024" dependencies="543"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6" dependencies="305"/>
      <Unknown index="8" dependencies="307"/>
      <Unknown index="10" dependencies="309"/>
      <Unknown index="12" dependencies="311"/>
      <Unknown index="14" dependencies="313"/>
      <Unknown index="16" dependencies="315"/>
      <Unknown index="18" dependencies="317"/>
      <Unknown index="20" dependencies="319"/>
      <Unknown index="22" dependencies="321"/>
      <Unknown index="24" dependencies="323"/>
      <Unknown index="26" dependencies="325"/>
      <Unknown index="28" dependencies="327"/>
      <Unknown index="30" dependencies="329"/>
      <Unknown index="32" dependencies="331"/>
      <Unknown index="34" dependencies="333"/>
      <Unknown index="36" dependencies="335"/>
      <Unknown index="38" dependencies="337"/>
      <Unknown index="40" dependencies="339"/>
      <Unknown index="42" dependencies="341"/>
      <Unknown index="44" dependencies="343"/>
      <Unknown index="46" dependencies="345"/>
      <Unknown index="48" dependencies="347"/>
      <Unknown index="50" dependencies="349"/>
      <Unknown index="52" dependencies="351"/>
      <Unknown index="54" dependencies="353"/>
      <Unknown index="56" dependencies="355"/>
      <Unknown index="58" dependencies="357"/>
      <Unknown index="60" dependencies="359"/>
      <Unknown index="62" dependencies="361"/>
      <Unknown index="64" dependencies="363"/>
      <Unknown index="66" dependencies="365"/>
      <Unknown index="68" dependencies="367"/>
      <Unknown index="70" dependencies="369"/>
      <Unknown index="72" dependencies="371"/>
      <Unknown index="74" dependencies="373"/>
      <Unknown index="76" dependencies="375"/>
      <Unknown index="78" dependencies="377"/>
      <Unknown index="80" dependencies="379"/>
      <Unknown index="82" dependencies="381"/>
      <Unknown index="84" dependencies="383"/>
      <Unknown index="86" dependencies="385"/>
      <Unknown index="88" dependencies="387"/>
      <Unknown index="90" dependencies="389"/>
      <Unknown index="92" dependencies="391"/>
      <Unknown index="94" dependencies="393"/>
      <Unknown index="96" dependencies="395"/>
      <Unknown index="98" dependencies="397"/>
      <Unknown index="100" dependencies="399"/>
      <Unknown index="102" dependencies="401"/>
      <Unknown index="104" dependencies="403"/>
      <Unknown index="106" dependencies="405"/>
      <Unknown index="108" dependencies="407"/>
      <Unknown index="110" dependencies="409"/>
      <Unknown index="112" dependencies="411"/>
      <Unknown index="114" dependencies="413"/>
      <Unknown index="116" dependencies="415"/>
      <Unknown index="118" dependencies="417"/>
      <Unknown index="120" dependencies="419"/>
      <Unknown index="122" dependencies="421"/>
      <Unknown index="124" dependencies="423"/>
      <Unknown index="126" dependencies="425"/>
      <Unknown index="128" dependencies="427"/>
      <Unknown index="130" dependencies="429"/>
      <Unknown index="132" dependencies="431"/>
      <Unknown index="134" dependencies="433"/>
      <Unknown index="136" dependencies="435"/>
      <Unknown index="138" dependencies="437"/>
      <Unknown index="140" dependencies="439"/>
      <Unknown index="142" dependencies="441"/>
      <Unknown index="144" dependencies="443"/>
      <Unknown index="146" dependencies="445"/>
      <Unknown index="148" dependencies="447"/>
      <Unknown index="150" dependencies="449"/>
      <Unknown index="152" dependencies="451"/>
      <Unknown index="154" dependencies="453"/>
      <Unknown index="156" dependencies="455"/>
      <Unknown index="158" dependencies="457"/>
      <Unknown index="160" dependencies="459"/>
      <Unknown index="162" dependencies="461"/>
      <Unknown index="164" dependencies="463"/>
      <Unknown index="166" dependencies="465"/>
      <Unknown index="168" dependencies="467"/>
      <Unknown index="170" dependencies="469"/>
      <Unknown index="172" dependencies="471"/>
      <Unknown index="174" dependencies="473"/>
      <Unknown index="176" dependencies="475"/>
      <Unknown index="178" dependencies="477"/>
      <Unknown index="180" dependencies="479"/>
      <Unknown index="182" dependencies="481"/>
      <Unknown index="184" dependencies="483"/>
      <Unknown index="186" dependencies="485"/>
      <Unknown index="188" dependencies="487"/>
      <Unknown index="190" dependencies="489"/>
      <Unknown index="192" dependencies="491"/>
      <Unknown index="194" dependencies="493"/>
      <Unknown index="196" dependencies="495"/>
      <Unknown index="198" dependencies="497"/>
      <Unknown index="200" dependencies="499"/>
      <Unknown index="202" dependencies="501"/>
      <Unknown index="204" dependencies="503"/>
      <Unknown index="206" dependencies="505"/>
      <Unknown index="208" dependencies="507"/>
      <Unknown index="210" dependencies="509"/>
      <Unknown index="212" dependencies="511"/>
      <Unknown index="214" dependencies="513"/>
      <Unknown index="216" dependencies="515"/>
      <Unknown index="218" dependencies="517"/>
      <Unknown index="220" dependencies="519"/>
      <Unknown index="222" dependencies="521"/>
      <Unknown index="224" dependencies="523"/>
      <Unknown index="226" dependencies="525"/>
      <Unknown index="228" dependencies="527"/>
      <Unknown index="230" dependencies="529"/>
      <Unknown index="232" dependencies="531"/>
      <Unknown index="234" dependencies="533"/>
      <Unknown index="236" dependencies="535"/>
      <Unknown index="238" dependencies="537"/>
      <Unknown index="240" dependencies="539"/>
      <Unknown index="242" dependencies="541"/>
      <Unknown index="244" dependencies="543"/>
      <Unknown index="246" dependencies="545"/>
      <Unknown index="248" dependencies="547"/>
      <Unknown index="250" dependencies="549"/>
      <Unknown index="252" dependencies="551"/>
      <Unknown index="254" dependencies="553"/>
      <Unknown index="256" dependencies="555"/>
      <Unknown index="258" dependencies="557"/>
      <Unknown index="260" dependencies="559"/>
      <Unknown index="262" dependencies="561"/>
      <Unknown index="264" dependencies="563"/>
      <Unknown index="266" dependencies="565"/>
      <Unknown index="268" dependencies="567"/>
      <Unknown index="270" dependencies="569"/>
      <Unknown index="272" dependencies="571"/>
      <Unknown index="274" dependencies="573"/>
      <Unknown index="276" dependencies="575"/>
      <Unknown index="278" dependencies="577"/>
      <Unknown index="280" dependencies="579"/>
      <Unknown index="282" dependencies="581"/>
      <Unknown index="284" dependencies="583"/>
      <Unknown index="286" dependencies="585"/>
      <Unknown index="288" dependencies="587"/>
      <Unknown index="290" dependencies="589"/>
      <Unknown index="292" dependencies="591"/>
      <Unknown index="294" dependencies="593"/>
      <Unknown index="296" dependencies="595"/>
      <Unknown index="298" dependencies="597"/>
      <Unknown index="300" dependencies="599"/>
      <Unknown index="302" dependencies="601"/>
      <Unknown index="304" dependencies="603"/>
      <Unknown index="306" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="308" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="310" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="312" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="314" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="316" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="318" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="320" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="322" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="324" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="326" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="328" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="330" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="332" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="334" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="336" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="338" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="340" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="342" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="344" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="346" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="348" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="350" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="352" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="354" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="356" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="358" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="360" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="362" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="364" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="366" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="368" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="370" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="372" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="374" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="376" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="378" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="380" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="382" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="384" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="386" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="388" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="390" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="392" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="394" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="396" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="398" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="400" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="402" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="404" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="406" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="408" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="410" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="412" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="414" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="416" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="418" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="420" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="422" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="424" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="426" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="428" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="430" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="432" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="434" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="436" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="438" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="440" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="442" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="444" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="446" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="448" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="450" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="452" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="454" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="456" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="458" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="460" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="462" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="464" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="466" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="468" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="470" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="472" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="474" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="476" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="478" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="480" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="482" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="484" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="486" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="488" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="490" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="492" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="494" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="496" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="498" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="500" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="502" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="504" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="506" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="508" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="510" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="512" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="514" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="516" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="518" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="520" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="522" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="524" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="526" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="528" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="530" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="532" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="534" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="536" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="538" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="540" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="542" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="544" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="546" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="548" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="550" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="552" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="554" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="556" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="558" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="560" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="562" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="564" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="566" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="568" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="570" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="572" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="574" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="576" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="578" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="580" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="582" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="584" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="586" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="588" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="590" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="592" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="594" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="596" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="598" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="600" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="602" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="604" dependencies="5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 305"/>
      <Unknown index="8" dependencies="1 2 3 4 307"/>
      <Unknown index="10" dependencies="1 2 3 4 309"/>
      <Unknown index="12" dependencies="1 2 3 4 311"/>
      <Unknown index="14" dependencies="1 2 3 4 313"/>
      <Unknown index="16" dependencies="1 2 3 4 315"/>
      <Unknown index="18" dependencies="1 2 3 4 317"/>
      <Unknown index="20" dependencies="1 2 3 4 319"/>
      <Unknown index="22" dependencies="1 2 3 4 321"/>
      <Unknown index="24" dependencies="1 2 3 4 323"/>
      <Unknown index="26" dependencies="1 2 3 4 325"/>
      <Unknown index="28" dependencies="1 2 3 4 327"/>
      <Unknown index="30" dependencies="1 2 3 4 329"/>
      <Unknown index="32" dependencies="1 2 3 4 331"/>
      <Unknown index="34" dependencies="1 2 3 4 333"/>
      <Unknown index="36" dependencies="1 2 3 4 335"/>
      <Unknown index="38" dependencies="1 2 3 4 337"/>
      <Unknown index="40" dependencies="1 2 3 4 339"/>
      <Unknown index="42" dependencies="1 2 3 4 341"/>
      <Unknown index="44" dependencies="1 2 3 4 343"/>
      <Unknown index="46" dependencies="1 2 3 4 345"/>
      <Unknown index="48" dependencies="1 2 3 4 347"/>
      <Unknown index="50" dependencies="1 2 3 4 349"/>
      <Unknown index="52" dependencies="1 2 3 4 351"/>
      <Unknown index="54" dependencies="1 2 3 4 353"/>
      <Unknown index="56" dependencies="1 2 3 4 355"/>
      <Unknown index="58" dependencies="1 2 3 4 357"/>
      <Unknown index="60" dependencies="1 2 3 4 359"/>
      <Unknown index="62" dependencies="1 2 3 4 361"/>
      <Unknown index="64" dependencies="1 2 3 4 363"/>
      <Unknown index="66" dependencies="1 2 3 4 365"/>
      <Unknown index="68" dependencies="1 2 3 4 367"/>
      <Unknown index="70" dependencies="1 2 3 4 369"/>
      <Unknown index="72" dependencies="1 2 3 4 371"/>
      <Unknown index="74" dependencies="1 2 3 4 373"/>
      <Unknown index="76" dependencies="1 2 3 4 375"/>
      <Unknown index="78" dependencies="1 2 3 4 377"/>
      <Unknown index="80" dependencies="1 2 3 4 379"/>
      <Unknown index="82" dependencies="1 2 3 4 381"/>
      <Unknown index="84" dependencies="1 2 3 4 383"/>
      <Unknown index="86" dependencies="1 2 3 4 385"/>
      <Unknown index="88" dependencies="1 2 3 4 387"/>
      <Unknown index="90" dependencies="1 2 3 4 389"/>
      <Unknown index="92" dependencies="1 2 3 4 391"/>
      <Unknown index="94" dependencies="1 2 3 4 393"/>
      <Unknown index="96" dependencies="1 2 3 4 395"/>
      <Unknown index="98" dependencies="1 2 3 4 397"/>
      <Unknown index="100" dependencies="1 2 3 4 399"/>
      <Unknown index="102" dependencies="1 2 3 4 401"/>
      <Unknown index="104" dependencies="1 2 3 4 403"/>
      <Unknown index="106" dependencies="1 2 3 4 405"/>
      <Unknown index="108" dependencies="1 2 3 4 407"/>
      <Unknown index="110" dependencies="1 2 3 4 409"/>
      <Unknown index="112" dependencies="1 2 3 4 411"/>
      <Unknown index="114" dependencies="1 2 3 4 413"/>
      <Unknown index="116" dependencies="1 2 3 4 415"/>
      <Unknown index="118" dependencies="1 2 3 4 417"/>
      <Unknown index="120" dependencies="1 2 3 4 419"/>
      <Unknown index="122" dependencies="1 2 3 4 421"/>
      <Unknown index="124" dependencies="1 2 3 4 423"/>
      <Unknown index="126" dependencies="1 2 3 4 425"/>
      <Unknown index="128" dependencies="1 2 3 4 427"/>
      <Unknown index="130" dependencies="1 2 3 4 429"/>
      <Unknown index="132" dependencies="1 2 3 4 431"/>
      <Unknown index="134" dependencies="1 2 3 4 433"/>
      <Unknown index="136" dependencies="1 2 3 4 435"/>
      <Unknown index="138" dependencies="1 2 3 4 437"/>
      <Unknown index="140" dependencies="1 2 3 4 439"/>
      <Unknown index="142" dependencies="1 2 3 4 441"/>
      <Unknown index="144" dependencies="1 2 3 4 443"/>
      <Unknown index="146" dependencies="1 2 3 4 445"/>
      <Unknown index="148" dependencies="1 2 3 4 447"/>
      <Unknown index="150" dependencies="1 2 3 4 449"/>
      <Unknown index="152" dependencies="1 2 3 4 451"/>
      <Unknown index="154" dependencies="1 2 3 4 453"/>
      <Unknown index="156" dependencies="1 2 3 4 455"/>
      <Unknown index="158" dependencies="1 2 3 4 457"/>
      <Unknown index="160" dependencies="1 2 3 4 459"/>
      <Unknown index="162" dependencies="1 2 3 4 461"/>
      <Unknown index="164" dependencies="1 2 3 4 463"/>
      <Unknown index="166" dependencies="1 2 3 4 465"/>
      <Unknown index="168" dependencies="1 2 3 4 467"/>
      <Unknown index="170" dependencies="1 2 3 4 469"/>
      <Unknown index="172" dependencies="1 2 3 4 471"/>
      <Unknown index="174" dependencies="1 2 3 4 473"/>
      <Unknown index="176" dependencies="1 2 3 4 475"/>
      <Unknown index="178" dependencies="1 2 3 4 477"/>
      <Unknown index="180" dependencies="1 2 3 4 479"/>
      <Unknown index="182" dependencies="1 2 3 4 481"/>
      <Unknown index="184" dependencies="1 2 3 4 483"/>
      <Unknown index="186" dependencies="1 2 3 4 485"/>
      <Unknown index="188" dependencies="1 2 3 4 487"/>
      <Unknown index="190" dependencies="1 2 3 4 489"/>
      <Unknown index="192" dependencies="1 2 3 4 491"/>
      <Unknown index="194" dependencies="1 2 3 4 493"/>
      <Unknown index="196" dependencies="1 2 3 4 495"/>
      <Unknown index="198" dependencies="1 2 3 4 497"/>
      <Unknown index="200" dependencies="1 2 3 4 499"/>
      <Unknown index="202" dependencies="1 2 3 4 501"/>
      <Unknown index="204" dependencies="1 2 3 4 503"/>
      <Unknown index="206" dependencies="1 2 3 4 505"/>
      <Unknown index="208" dependencies="1 2 3 4 507"/>
      <Unknown index="210" dependencies="1 2 3 4 509"/>
      <Unknown index="212" dependencies="1 2 3 4 511"/>
      <Unknown index="214" dependencies="1 2 3 4 513"/>
      <Unknown index="216" dependencies="1 2 3 4 515"/>
      <Unknown index="218" dependencies="1 2 3 4 517"/>
      <Unknown index="220" dependencies="1 2 3 4 519"/>
      <Unknown index="222" dependencies="1 2 3 4 521"/>
      <Unknown index="224" dependencies="1 2 3 4 523"/>
      <Unknown index="226" dependencies="1 2 3 4 525"/>
      <Unknown index="228" dependencies="1 2 3 4 527"/>
      <Unknown index="230" dependencies="1 2 3 4 529"/>
      <Unknown index="232" dependencies="1 2 3 4 531"/>
      <Unknown index="234" dependencies="1 2 3 4 533"/>
      <Unknown index="236" dependencies="1 2 3 4 535"/>
      <Unknown index="238" dependencies="1 2 3 4 537"/>
      <Unknown index="240" dependencies="1 2 3 4 539"/>
      <Unknown index="242" dependencies="1 2 3 4 541"/>
      <Unknown index="244" dependencies="1 2 3 4 543"/>
      <Unknown index="246" dependencies="1 2 3 4 545"/>
      <Unknown index="248" dependencies="1 2 3 4 547"/>
      <Unknown index="250" dependencies="1 2 3 4 549"/>
      <Unknown index="252" dependencies="1 2 3 4 551"/>
      <Unknown index="254" dependencies="1 2 3 4 553"/>
      <Unknown index="256" dependencies="1 2 3 4 555"/>
      <Unknown index="258" dependencies="1 2 3 4 557"/>
      <Unknown index="260" dependencies="1 2 3 4 559"/>
      <Unknown index="262" dependencies="1 2 3 4 561"/>
      <Unknown index="264" dependencies="1 2 3 4 563"/>
      <Unknown index="266" dependencies="1 2 3 4 565"/>
      <Unknown index="268" dependencies="1 2 3 4 567"/>
      <Unknown index="270" dependencies="1 2 3 4 569"/>
      <Unknown index="272" dependencies="1 2 3 4 571"/>
      <Unknown index="274" dependencies="1 2 3 4 573"/>
      <Unknown index="276" dependencies="1 2 3 4 575"/>
      <Unknown index="278" dependencies="1 2 3 4 577"/>
      <Unknown index="280" dependencies="1 2 3 4 579"/>
      <Unknown index="282" dependencies="1 2 3 4 581"/>
      <Unknown index="284" dependencies="1 2 3 4 583"/>
      <Unknown index="286" dependencies="1 2 3 4 585"/>
      <Unknown index="288" dependencies="1 2 3 4 587"/>
      <Unknown index="290" dependencies="1 2 3 4 589"/>
      <Unknown index="292" dependencies="1 2 3 4 591"/>
      <Unknown index="294" dependencies="1 2 3 4 593"/>
      <Unknown index="296" dependencies="1 2 3 4 595"/>
      <Unknown index="298" dependencies="1 2 3 4 597"/>
      <Unknown index="300" dependencies="1 2 3 4 599"/>
      <Unknown index="302" dependencies="1 2 3 4 601"/>
      <Unknown index="304" dependencies="1 2 3 4 603"/>
      <Unknown index="306" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="308" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="310" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="312" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="314" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="316" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="318" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="320" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="322" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="324" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="326" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="328" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="330" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="332" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="334" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="336" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="338" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="340" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="342" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="344" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="346" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="348" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="350" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="352" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="354" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="356" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="358" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="360" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="362" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="364" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="366" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="368" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="370" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="372" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="374" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="376" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="378" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="380" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="382" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="384" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="386" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="388" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="390" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="392" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="394" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="396" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="398" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="400" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="402" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="404" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="406" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="408" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="410" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="412" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="414" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="416" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="418" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="420" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="422" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="424" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="426" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="428" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="430" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="432" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="434" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="436" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="438" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="440" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="442" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="444" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="446" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="448" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="450" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="452" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="454" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="456" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="458" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="460" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="462" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="464" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="466" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="468" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="470" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="472" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="474" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="476" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="478" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="480" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="482" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="484" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="486" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="488" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="490" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="492" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="494" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="496" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="498" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="500" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="502" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="504" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="506" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="508" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="510" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="512" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="514" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="516" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="518" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="520" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="522" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="524" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="526" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="528" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="530" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="532" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="534" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="536" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="538" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="540" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="542" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="544" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="546" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="548" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="550" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="552" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="554" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="556" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="558" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="560" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="562" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="564" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="566" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="568" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="570" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="572" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="574" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="576" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="578" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="580" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="582" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="584" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="586" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="588" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="590" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="592" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="594" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="596" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="598" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="600" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="602" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="604" dependencies="1 2 3 4 5 7 9 11 13 15 17 19 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 608 609 610 611 612 613 629 630 631 632 633 634 650 651 652 653 654 655 671 672 673 674 675 676 692 693 694 695 696 697 713 714 715 716 717 718 734 735 736 737 738 739 755 756 757 758 759 760 776 777 778 779 780 781 797 798 799 800 801 802 818 819 820 821 822 823 839 840 841 842 843 844 860 861 862 863 864 865 881 882 883 884 885 886 902 903 904 905 906 907 923 924 925 926 927 928 944 945 946 947 948 949 965 966 967 968 969 970 986 987 988 989 990 991 1007 1008 1009 1010 1011 1012"/>
      <Unknown index="605" dependencies="1 2 3 4"/>
      <Unknown index="606" dependencies="1 2 3 4"/>
      <Unknown index="607" dependencies="1 2 3 4"/>
      <Unknown index="614" dependencies="1 2 3 4 5"/>
      <Unknown index="615" dependencies="1 2 3 4 7"/>
      <Unknown index="616" dependencies="1 2 3 4 9"/>
      <Unknown index="617" dependencies="1 2 3 4 11"/>
      <Unknown index="618" dependencies="1 2 3 4 13"/>
      <Unknown index="619" dependencies="1 2 3 4 15"/>
      <Unknown index="620" dependencies="1 2 3 4 305"/>
      <Unknown index="621" dependencies="1 2 3 4 307"/>
      <Unknown index="622" dependencies="1 2 3 4 309"/>
      <Unknown index="623" dependencies="1 2 3 4 311"/>
      <Unknown index="624" dependencies="1 2 3 4 313"/>
      <Unknown index="625" dependencies="1 2 3 4 315"/>
      <Unknown index="626" dependencies="1 2 3 4"/>
      <Unknown index="627" dependencies="1 2 3 4"/>
      <Unknown index="628" dependencies="1 2 3 4"/>
      <Unknown index="635" dependencies="1 2 3 4 17"/>
      <Unknown index="636" dependencies="1 2 3 4 19"/>
      <Unknown index="637" dependencies="1 2 3 4 21"/>
      <Unknown index="638" dependencies="1 2 3 4 23"/>
      <Unknown index="639" dependencies="1 2 3 4 25"/>
      <Unknown index="640" dependencies="1 2 3 4 27"/>
      <Unknown index="641" dependencies="1 2 3 4 317"/>
      <Unknown index="642" dependencies="1 2 3 4 319"/>
      <Unknown index="643" dependencies="1 2 3 4 321"/>
      <Unknown index="644" dependencies="1 2 3 4 323"/>
      <Unknown index="645" dependencies="1 2 3 4 325"/>
      <Unknown index="646" dependencies="1 2 3 4 327"/>
      <Unknown index="647" dependencies="1 2 3 4"/>
      <Unknown index="648" dependencies="1 2 3 4"/>
      <Unknown index="649" dependencies="1 2 3 4"/>
      <Unknown index="656" dependencies="1 2 3 4 29"/>
      <Unknown index="657" dependencies="1 2 3 4 31"/>
      <Unknown index="658" dependencies="1 2 3 4 33"/>
      <Unknown index="659" dependencies="1 2 3 4 35"/>
      <Unknown index="660" dependencies="1 2 3 4 37"/>
      <Unknown index="661" dependencies="1 2 3 4 39"/>
      <Unknown index="662" dependencies="1 2 3 4 329"/>
      <Unknown index="663" dependencies="1 2 3 4 331"/>
      <Unknown index="664" dependencies="1 2 3 4 333"/>
      <Unknown index="665" dependencies="1 2 3 4 335"/>
      <Unknown index="666" dependencies="1 2 3 4 337"/>
      <Unknown index="667" dependencies="1 2 3 4 339"/>
      <Unknown index="668" dependencies="1 2 3 4"/>
      <Unknown index="669" dependencies="1 2 3 4"/>
      <Unknown index="670" dependencies="1 2 3 4"/>
      <Unknown index="677" dependencies="1 2 3 4 41"/>
      <Unknown index="678" dependencies="1 2 3 4 43"/>
      <Unknown index="679" dependencies="1 2 3 4 45"/>
      <Unknown index="680" dependencies="1 2 3 4 47"/>
      <Unknown index="681" dependencies="1 2 3 4 49"/>
      <Unknown index="682" dependencies="1 2 3 4 51"/>
      <Unknown index="683" dependencies="1 2 3 4 341"/>
      <Unknown index="684" dependencies="1 2 3 4 343"/>
      <Unknown index="685" dependencies="1 2 3 4 345"/>
      <Unknown index="686" dependencies="1 2 3 4 347"/>
      <Unknown index="687" dependencies="1 2 3 4 349"/>
      <Unknown index="688" dependencies="1 2 3 4 351"/>
      <Unknown index="689" dependencies="1 2 3 4"/>
      <Unknown index="690" dependencies="1 2 3 4"/>
      <Unknown index="691" dependencies="1 2 3 4"/>
      <Unknown index="698" dependencies="1 2 3 4 53"/>
      <Unknown index="699" dependencies="1 2 3 4 55"/>
      <Unknown index="700" dependencies="1 2 3 4 57"/>
      <Unknown index="701" dependencies="1 2 3 4 59"/>
      <Unknown index="702" dependencies="1 2 3 4 61"/>
      <Unknown index="703" dependencies="1 2 3 4 63"/>
      <Unknown index="704" dependencies="1 2 3 4 353"/>
      <Unknown index="705" dependencies="1 2 3 4 355"/>
      <Unknown index="706" dependencies="1 2 3 4 357"/>
      <Unknown index="707" dependencies="1 2 3 4 359"/>
      <Unknown index="708" dependencies="1 2 3 4 361"/>
      <Unknown index="709" dependencies="1 2 3 4 363"/>
      <Unknown index="710" dependencies="1 2 3 4"/>
      <Unknown index="711" dependencies="1 2 3 4"/>
      <Unknown index="712" dependencies="1 2 3 4"/>
      <Unknown index="719" dependencies="1 2 3 4 65"/>
      <Unknown index="720" dependencies="1 2 3 4 67"/>
      <Unknown index="721" dependencies="1 2 3 4 69"/>
      <Unknown index="722" dependencies="1 2 3 4 71"/>
      <Unknown index="723" dependencies="1 2 3 4 73"/>
      <Unknown index="724" dependencies="1 2 3 4 75"/>
      <Unknown index="725" dependencies="1 2 3 4 365"/>
      <Unknown index="726" dependencies="1 2 3 4 367"/>
      <Unknown index="727" dependencies="1 2 3 4 369"/>
      <Unknown index="728" dependencies="1 2 3 4 371"/>
      <Unknown index="729" dependencies="1 2 3 4 373"/>
      <Unknown index="730" dependencies="1 2 3 4 375"/>
      <Unknown index="731" dependencies="1 2 3 4"/>
      <Unknown index="732" dependencies="1 2 3 4"/>
      <Unknown index="733" dependencies="1 2 3 4"/>
      <Unknown index="740" dependencies="1 2 3 4 77"/>
      <Unknown index="741" dependencies="1 2 3 4 79"/>
      <Unknown index="742" dependencies="1 2 3 4 81"/>
      <Unknown index="743" dependencies="1 2 3 4 83"/>
      <Unknown index="744" dependencies="1 2 3 4 85"/>
      <Unknown index="745" dependencies="1 2 3 4 87"/>
      <Unknown index="746" dependencies="1 2 3 4 377"/>
      <Unknown index="747" dependencies="1 2 3 4 379"/>
      <Unknown index="748" dependencies="1 2 3 4 381"/>
      <Unknown index="749" dependencies="1 2 3 4 383"/>
      <Unknown index="750" dependencies="1 2 3 4 385"/>
      <Unknown index="751" dependencies="1 2 3 4 387"/>
      <Unknown index="752" dependencies="1 2 3 4"/>
      <Unknown index="753" dependencies="1 2 3 4"/>
      <Unknown index="754" dependencies="1 2 3 4"/>
      <Unknown index="761" dependencies="1 2 3 4 89"/>
      <Unknown index="762" dependencies="1 2 3 4 91"/>
      <Unknown index="763" dependencies="1 2 3 4 93"/>
      <Unknown index="764" dependencies="1 2 3 4 95"/>
      <Unknown index="765" dependencies="1 2 3 4 97"/>
      <Unknown index="766" dependencies="1 2 3 4 99"/>
      <Unknown index="767" dependencies="1 2 3 4 389"/>
      <Unknown index="768" dependencies="1 2 3 4 391"/>
      <Unknown index="769" dependencies="1 2 3 4 393"/>
      <Unknown index="770" dependencies="1 2 3 4 395"/>
      <Unknown index="771" dependencies="1 2 3 4 397"/>
      <Unknown index="772" dependencies="1 2 3 4 399"/>
      <Unknown index="773" dependencies="1 2 3 4"/>
      <Unknown index="774" dependencies="1 2 3 4"/>
      <Unknown index="775" dependencies="1 2 3 4"/>
      <Unknown index="782" dependencies="1 2 3 4 101"/>
      <Unknown index="783" dependencies="1 2 3 4 103"/>
      <Unknown index="784" dependencies="1 2 3 4 105"/>
      <Unknown index="785" dependencies="1 2 3 4 107"/>
      <Unknown index="786" dependencies="1 2 3 4 109"/>
      <Unknown index="787" dependencies="1 2 3 4 111"/>
      <Unknown index="788" dependencies="1 2 3 4 401"/>
      <Unknown index="789" dependencies="1 2 3 4 403"/>
      <Unknown index="790" dependencies="1 2 3 4 405"/>
      <Unknown index="791" dependencies="1 2 3 4 407"/>
      <Unknown index="792" dependencies="1 2 3 4 409"/>
      <Unknown index="793" dependencies="1 2 3 4 411"/>
      <Unknown index="794" dependencies="1 2 3 4"/>
      <Unknown index="795" dependencies="1 2 3 4"/>
      <Unknown index="796" dependencies="1 2 3 4"/>
      <Unknown index="803" dependencies="1 2 3 4 113"/>
      <Unknown index="804" dependencies="1 2 3 4 115"/>
      <Unknown index="805" dependencies="1 2 3 4 117"/>
      <Unknown index="806" dependencies="1 2 3 4 119"/>
      <Unknown index="807" dependencies="1 2 3 4 121"/>
      <Unknown index="808" dependencies="1 2 3 4 123"/>
      <Unknown index="809" dependencies="1 2 3 4 413"/>
      <Unknown index="810" dependencies="1 2 3 4 415"/>
      <Unknown index="811" dependencies="1 2 3 4 417"/>
      <Unknown index="812" dependencies="1 2 3 4 419"/>
      <Unknown index="813" dependencies="1 2 3 4 421"/>
      <Unknown index="814" dependencies="1 2 3 4 423"/>
      <Unknown index="815" dependencies="1 2 3 4"/>
      <Unknown index="816" dependencies="1 2 3 4"/>
      <Unknown index="817" dependencies="1 2 3 4"/>
      <Unknown index="824" dependencies="1 2 3 4 125"/>
      <Unknown index="825" dependencies="1 2 3 4 127"/>
      <Unknown index="826" dependencies="1 2 3 4 129"/>
      <Unknown index="827" dependencies="1 2 3 4 131"/>
      <Unknown index="828" dependencies="1 2 3 4 133"/>
      <Unknown index="829" dependencies="1 2 3 4 135"/>
      <Unknown index="830" dependencies="1 2 3 4 425"/>
      <Unknown index="831" dependencies="1 2 3 4 427"/>
      <Unknown index="832" dependencies="1 2 3 4 429"/>
      <Unknown index="833" dependencies="1 2 3 4 431"/>
      <Unknown index="834" dependencies="1 2 3 4 433"/>
      <Unknown index="835" dependencies="1 2 3 4 435"/>
      <Unknown index="836" dependencies="1 2 3 4"/>
      <Unknown index="837" dependencies="1 2 3 4"/>
      <Unknown index="838" dependencies="1 2 3 4"/>
      <Unknown index="845" dependencies="1 2 3 4 137"/>
      <Unknown index="846" dependencies="1 2 3 4 139"/>
      <Unknown index="847" dependencies="1 2 3 4 141"/>
      <Unknown index="848" dependencies="1 2 3 4 143"/>
      <Unknown index="849" dependencies="1 2 3 4 145"/>
      <Unknown index="850" dependencies="1 2 3 4 147"/>
      <Unknown index="851" dependencies="1 2 3 4 437"/>
      <Unknown index="852" dependencies="1 2 3 4 439"/>
      <Unknown index="853" dependencies="1 2 3 4 441"/>
      <Unknown index="854" dependencies="1 2 3 4 443"/>
      <Unknown index="855" dependencies="1 2 3 4 445"/>
      <Unknown index="856" dependencies="1 2 3 4 447"/>
      <Unknown index="857" dependencies="1 2 3 4"/>
      <Unknown index="858" dependencies="1 2 3 4"/>
      <Unknown index="859" dependencies="1 2 3 4"/>
      <Unknown index="866" dependencies="1 2 3 4 149"/>
      <Unknown index="867" dependencies="1 2 3 4 151"/>
      <Unknown index="868" dependencies="1 2 3 4 153"/>
      <Unknown index="869" dependencies="1 2 3 4 155"/>
      <Unknown index="870" dependencies="1 2 3 4 157"/>
      <Unknown index="871" dependencies="1 2 3 4 159"/>
      <Unknown index="872" dependencies="1 2 3 4 449"/>
      <Unknown index="873" dependencies="1 2 3 4 451"/>
      <Unknown index="874" dependencies="1 2 3 4 453"/>
      <Unknown index="875" dependencies="1 2 3 4 455"/>
      <Unknown index="876" dependencies="1 2 3 4 457"/>
      <Unknown index="877" dependencies="1 2 3 4 459"/>
      <Unknown index="878" dependencies="1 2 3 4"/>
      <Unknown index="879" dependencies="1 2 3 4"/>
      <Unknown index="880" dependencies="1 2 3 4"/>
      <Unknown index="887" dependencies="1 2 3 4 161"/>
      <Unknown index="888" dependencies="1 2 3 4 163"/>
      <Unknown index="889" dependencies="1 2 3 4 165"/>
      <Unknown index="890" dependencies="1 2 3 4 167"/>
      <Unknown index="891" dependencies="1 2 3 4 169"/>
      <Unknown index="892" dependencies="1 2 3 4 171"/>
      <Unknown index="893" dependencies="1 2 3 4 461"/>
      <Unknown index="894" dependencies="1 2 3 4 463"/>
      <Unknown index="895" dependencies="1 2 3 4 465"/>
      <Unknown index="896" dependencies="1 2 3 4 467"/>
      <Unknown index="897" dependencies="1 2 3 4 469"/>
      <Unknown index="898" dependencies="1 2 3 4 471"/>
      <Unknown index="899" dependencies="1 2 3 4"/>
      <Unknown index="900" dependencies="1 2 3 4"/>
      <Unknown index="901" dependencies="1 2 3 4"/>
      <Unknown index="908" dependencies="1 2 3 4 173"/>
      <Unknown index="909" dependencies="1 2 3 4 175"/>
      <Unknown index="910" dependencies="1 2 3 4 177"/>
      <Unknown index="911" dependencies="1 2 3 4 179"/>
      <Unknown index="912" dependencies="1 2 3 4 181"/>
      <Unknown index="913" dependencies="1 2 3 4 183"/>
      <Unknown index="914" dependencies="1 2 3 4 473"/>
      <Unknown index="915" dependencies="1 2 3 4 475"/>
      <Unknown index="916" dependencies="1 2 3 4 477"/>
      <Unknown index="917" dependencies="1 2 3 4 479"/>
      <Unknown index="918" dependencies="1 2 3 4 481"/>
      <Unknown index="919" dependencies="1 2 3 4 483"/>
      <Unknown index="920" dependencies="1 2 3 4"/>
      <Unknown index="921" dependencies="1 2 3 4"/>
      <Unknown index="922" dependencies="1 2 3 4"/>
      <Unknown index="929" dependencies="1 2 3 4 185"/>
      <Unknown index="930" dependencies="1 2 3 4 187"/>
      <Unknown index="931" dependencies="1 2 3 4 189"/>
      <Unknown index="932" dependencies="1 2 3 4 191"/>
      <Unknown index="933" dependencies="1 2 3 4 193"/>
      <Unknown index="934" dependencies="1 2 3 4 195"/>
      <Unknown index="935" dependencies="1 2 3 4 485"/>
      <Unknown index="936" dependencies="1 2 3 4 487"/>
      <Unknown index="937" dependencies="1 2 3 4 489"/>
      <Unknown index="938" dependencies="1 2 3 4 491"/>
      <Unknown index="939" dependencies="1 2 3 4 493"/>
      <Unknown index="940" dependencies="1 2 3 4 495"/>
      <Unknown index="941" dependencies="1 2 3 4"/>
      <Unknown index="942" dependencies="1 2 3 4"/>
      <Unknown index="943" dependencies="1 2 3 4"/>
      <Unknown index="950" dependencies="1 2 3 4 197"/>
      <Unknown index="951" dependencies="1 2 3 4 199"/>
      <Unknown index="952" dependencies="1 2 3 4 201"/>
      <Unknown index="953" dependencies="1 2 3 4 203"/>
      <Unknown index="954" dependencies="1 2 3 4 205"/>
      <Unknown index="955" dependencies="1 2 3 4 207"/>
      <Unknown index="956" dependencies="1 2 3 4 497"/>
      <Unknown index="957" dependencies="1 2 3 4 499"/>
      <Unknown index="958" dependencies="1 2 3 4 501"/>
      <Unknown index="959" dependencies="1 2 3 4 503"/>
      <Unknown index="960" dependencies="1 2 3 4 505"/>
      <Unknown index="961" dependencies="1 2 3 4 507"/>
      <Unknown index="962" dependencies="1 2 3 4"/>
      <Unknown index="963" dependencies="1 2 3 4"/>
      <Unknown index="964" dependencies="1 2 3 4"/>
      <Unknown index="971" dependencies="1 2 3 4 209"/>
      <Unknown index="972" dependencies="1 2 3 4 211"/>
      <Unknown index="973" dependencies="1 2 3 4 213"/>
      <Unknown index="974" dependencies="1 2 3 4 215"/>
      <Unknown index="975" dependencies="1 2 3 4 217"/>
      <Unknown index="976" dependencies="1 2 3 4 219"/>
      <Unknown index="977" dependencies="1 2 3 4 509"/>
      <Unknown index="978" dependencies="1 2 3 4 511"/>
      <Unknown index="979" dependencies="1 2 3 4 513"/>
      <Unknown index="980" dependencies="1 2 3 4 515"/>
      <Unknown index="981" dependencies="1 2 3 4 517"/>
      <Unknown index="982" dependencies="1 2 3 4 519"/>
      <Unknown index="983" dependencies="1 2 3 4"/>
      <Unknown index="984" dependencies="1 2 3 4"/>
      <Unknown index="985" dependencies="1 2 3 4"/>
      <Unknown index="992" dependencies="1 2 3 4 221"/>
      <Unknown index="993" dependencies="1 2 3 4 223"/>
      <Unknown index="994" dependencies="1 2 3 4 225"/>
      <Unknown index="995" dependencies="1 2 3 4 227"/>
      <Unknown index="996" dependencies="1 2 3 4 229"/>
      <Unknown index="997" dependencies="1 2 3 4 231"/>
      <Unknown index="998" dependencies="1 2 3 4 521"/>
      <Unknown index="999" dependencies="1 2 3 4 523"/>
      <Unknown index="1000" dependencies="1 2 3 4 525"/>
      <Unknown index="1001" dependencies="1 2 3 4 527"/>
      <Unknown index="1002" dependencies="1 2 3 4 529"/>
      <Unknown index="1003" dependencies="1 2 3 4 531"/>
      <Unknown index="1004" dependencies="1 2 3 4"/>
      <Unknown index="1005" dependencies="1 2 3 4"/>
      <Unknown index="1006" dependencies="1 2 3 4"/>
      <Unknown index="1013" dependencies="1 2 3 4 233"/>
      <Unknown index="1014" dependencies="1 2 3 4 235"/>
      <Unknown index="1015" dependencies="1 2 3 4 237"/>
      <Unknown index="1016" dependencies="1 2 3 4 239"/>
      <Unknown index="1017" dependencies="1 2 3 4 241"/>
      <Unknown index="1018" dependencies="1 2 3 4 243"/>
      <Unknown index="1019" dependencies="1 2 3 4 533"/>
      <Unknown index="1020" dependencies="1 2 3 4 535"/>
      <Unknown index="1021" dependencies="1 2 3 4 537"/>
      <Unknown index="1022" dependencies="1 2 3 4 539"/>
      <Unknown index="1023" dependencies="1 2 3 4 541"/>
      <Unknown index="1024" dependencies="1 2 3 4 543"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
