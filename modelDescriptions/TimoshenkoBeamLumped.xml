<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TimoshenkoBeamLumped"
  guid="{ee525b6b-097a-1591-f1a7-dd9b12a43fcc}"
  description="Longeron: straight thin-walled rectangular steel tube of 3D Timoshenko beam elements"
  generationTool="mowersim"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TimoshenkoBeamLumped" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="TimoshenkoBeamLumped" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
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
    <ScalarVariable name="length" valueReference="0" description="Length of the beam" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.584"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="width" valueReference="1" description="Outer width of the tube section (along the local y axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="height" valueReference="2" description="Outer height of the tube section (along the local z axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wall_thickness" valueReference="3" description="Wall thickness of the tube" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.003"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="youngs_modulus" valueReference="4" description="Young's modulus E" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="2.1e+11"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="poissons_ratio" valueReference="5" description="Poisson's ratio; G = E / (2 (1 + nu))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.29"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="density" valueReference="6" description="Mass density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="start_x" valueReference="7" description="Position of node n0, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="start_y" valueReference="8" description="Position of node n0, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="start_z" valueReference="9" description="Position of node n0, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="axis_x" valueReference="10" description="Direction of the beam axis (normalized), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="axis_y" valueReference="11" description="Direction of the beam axis (normalized), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="axis_z" valueReference="12" description="Direction of the beam axis (normalized), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="orientation_x" valueReference="13" description="Vector in the local x-z plane that fixes the section's height direction, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="orientation_y" valueReference="14" description="Vector in the local x-z plane that fixes the section's height direction, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="orientation_z" valueReference="15" description="Vector in the local x-z plane that fixes the section's height direction, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="rayleigh_alpha" valueReference="16" description="Mass-proportional damping, C = a M + b K" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rayleigh_beta" valueReference="17" description="Stiffness-proportional damping, C = a M + b K" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="gravity" valueReference="18" description="Apply gravity (9.80665 m/s2 along -z) to the beam" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cs_modal_cutoff" valueReference="19" description="Co-simulation steps: modes above this frequency take their quasi-static response (0: the Nyquist frequency 1/(2h) of each step; 1e30: resolve all)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="q.n0.ux" valueReference="20" description="Displacement of DOF n0.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="der(q.n0.ux)" valueReference="21" description="Time derivative of q.n0.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="q.n0.uy" valueReference="22" description="Displacement of DOF n0.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(q.n0.uy)" valueReference="23" description="Time derivative of q.n0.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="23"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="q.n0.uz" valueReference="24" description="Displacement of DOF n0.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="der(q.n0.uz)" valueReference="25" description="Time derivative of q.n0.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="25"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="q.n0.rx" valueReference="26" description="Displacement of DOF n0.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="der(q.n0.rx)" valueReference="27" description="Time derivative of q.n0.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="27"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="q.n0.ry" valueReference="28" description="Displacement of DOF n0.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="der(q.n0.ry)" valueReference="29" description="Time derivative of q.n0.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="29"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="q.n0.rz" valueReference="30" description="Displacement of DOF n0.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="der(q.n0.rz)" valueReference="31" description="Time derivative of q.n0.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="31"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="q.n1.ux" valueReference="32" description="Displacement of DOF n1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="der(q.n1.ux)" valueReference="33" description="Time derivative of q.n1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="33"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="q.n1.uy" valueReference="34" description="Displacement of DOF n1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="der(q.n1.uy)" valueReference="35" description="Time derivative of q.n1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="35"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="q.n1.uz" valueReference="36" description="Displacement of DOF n1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(q.n1.uz)" valueReference="37" description="Time derivative of q.n1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="37"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="q.n1.rx" valueReference="38" description="Displacement of DOF n1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(q.n1.rx)" valueReference="39" description="Time derivative of q.n1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="39"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="q.n1.ry" valueReference="40" description="Displacement of DOF n1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="der(q.n1.ry)" valueReference="41" description="Time derivative of q.n1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="41"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="q.n1.rz" valueReference="42" description="Displacement of DOF n1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="der(q.n1.rz)" valueReference="43" description="Time derivative of q.n1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="43"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q.n2.ux" valueReference="44" description="Displacement of DOF n2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="der(q.n2.ux)" valueReference="45" description="Time derivative of q.n2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q.n2.uy" valueReference="46" description="Displacement of DOF n2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(q.n2.uy)" valueReference="47" description="Time derivative of q.n2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q.n2.uz" valueReference="48" description="Displacement of DOF n2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="der(q.n2.uz)" valueReference="49" description="Time derivative of q.n2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="49"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="q.n2.rx" valueReference="50" description="Displacement of DOF n2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="der(q.n2.rx)" valueReference="51" description="Time derivative of q.n2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="51"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="q.n2.ry" valueReference="52" description="Displacement of DOF n2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="der(q.n2.ry)" valueReference="53" description="Time derivative of q.n2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="53"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="q.n2.rz" valueReference="54" description="Displacement of DOF n2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="der(q.n2.rz)" valueReference="55" description="Time derivative of q.n2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="55"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q.n3.ux" valueReference="56" description="Displacement of DOF n3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(q.n3.ux)" valueReference="57" description="Time derivative of q.n3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="57"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q.n3.uy" valueReference="58" description="Displacement of DOF n3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(q.n3.uy)" valueReference="59" description="Time derivative of q.n3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="59"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="q.n3.uz" valueReference="60" description="Displacement of DOF n3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(q.n3.uz)" valueReference="61" description="Time derivative of q.n3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="61"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="q.n3.rx" valueReference="62" description="Displacement of DOF n3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(q.n3.rx)" valueReference="63" description="Time derivative of q.n3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="63"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="q.n3.ry" valueReference="64" description="Displacement of DOF n3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(q.n3.ry)" valueReference="65" description="Time derivative of q.n3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="65"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="q.n3.rz" valueReference="66" description="Displacement of DOF n3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="der(q.n3.rz)" valueReference="67" description="Time derivative of q.n3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="67"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="q.n4.ux" valueReference="68" description="Displacement of DOF n4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="der(q.n4.ux)" valueReference="69" description="Time derivative of q.n4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="69"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="q.n4.uy" valueReference="70" description="Displacement of DOF n4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="der(q.n4.uy)" valueReference="71" description="Time derivative of q.n4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="71"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="q.n4.uz" valueReference="72" description="Displacement of DOF n4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="der(q.n4.uz)" valueReference="73" description="Time derivative of q.n4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="73"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="q.n4.rx" valueReference="74" description="Displacement of DOF n4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="der(q.n4.rx)" valueReference="75" description="Time derivative of q.n4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="75"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="q.n4.ry" valueReference="76" description="Displacement of DOF n4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="der(q.n4.ry)" valueReference="77" description="Time derivative of q.n4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="77"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="q.n4.rz" valueReference="78" description="Displacement of DOF n4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(q.n4.rz)" valueReference="79" description="Time derivative of q.n4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="79"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="q.n5.ux" valueReference="80" description="Displacement of DOF n5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der(q.n5.ux)" valueReference="81" description="Time derivative of q.n5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="q.n5.uy" valueReference="82" description="Displacement of DOF n5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="der(q.n5.uy)" valueReference="83" description="Time derivative of q.n5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="q.n5.uz" valueReference="84" description="Displacement of DOF n5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="der(q.n5.uz)" valueReference="85" description="Time derivative of q.n5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="85"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="q.n5.rx" valueReference="86" description="Displacement of DOF n5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="der(q.n5.rx)" valueReference="87" description="Time derivative of q.n5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="87"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="q.n5.ry" valueReference="88" description="Displacement of DOF n5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="der(q.n5.ry)" valueReference="89" description="Time derivative of q.n5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="89"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="q.n5.rz" valueReference="90" description="Displacement of DOF n5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="der(q.n5.rz)" valueReference="91" description="Time derivative of q.n5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="91"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="q.n6.ux" valueReference="92" description="Displacement of DOF n6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="der(q.n6.ux)" valueReference="93" description="Time derivative of q.n6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="q.n6.uy" valueReference="94" description="Displacement of DOF n6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="der(q.n6.uy)" valueReference="95" description="Time derivative of q.n6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="95"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="q.n6.uz" valueReference="96" description="Displacement of DOF n6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="der(q.n6.uz)" valueReference="97" description="Time derivative of q.n6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="97"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="q.n6.rx" valueReference="98" description="Displacement of DOF n6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="der(q.n6.rx)" valueReference="99" description="Time derivative of q.n6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="99"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="q.n6.ry" valueReference="100" description="Displacement of DOF n6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="der(q.n6.ry)" valueReference="101" description="Time derivative of q.n6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="101"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="q.n6.rz" valueReference="102" description="Displacement of DOF n6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="der(q.n6.rz)" valueReference="103" description="Time derivative of q.n6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="q.n7.ux" valueReference="104" description="Displacement of DOF n7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="der(q.n7.ux)" valueReference="105" description="Time derivative of q.n7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="105"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="q.n7.uy" valueReference="106" description="Displacement of DOF n7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="der(q.n7.uy)" valueReference="107" description="Time derivative of q.n7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="107"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="q.n7.uz" valueReference="108" description="Displacement of DOF n7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="der(q.n7.uz)" valueReference="109" description="Time derivative of q.n7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="109"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="q.n7.rx" valueReference="110" description="Displacement of DOF n7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="der(q.n7.rx)" valueReference="111" description="Time derivative of q.n7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="111"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="q.n7.ry" valueReference="112" description="Displacement of DOF n7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="der(q.n7.ry)" valueReference="113" description="Time derivative of q.n7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="113"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="q.n7.rz" valueReference="114" description="Displacement of DOF n7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="der(q.n7.rz)" valueReference="115" description="Time derivative of q.n7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="115"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="q.n8.ux" valueReference="116" description="Displacement of DOF n8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="der(q.n8.ux)" valueReference="117" description="Time derivative of q.n8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="117"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="q.n8.uy" valueReference="118" description="Displacement of DOF n8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="der(q.n8.uy)" valueReference="119" description="Time derivative of q.n8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="119"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="q.n8.uz" valueReference="120" description="Displacement of DOF n8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="der(q.n8.uz)" valueReference="121" description="Time derivative of q.n8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="121"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="q.n8.rx" valueReference="122" description="Displacement of DOF n8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="der(q.n8.rx)" valueReference="123" description="Time derivative of q.n8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="123"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="q.n8.ry" valueReference="124" description="Displacement of DOF n8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="der(q.n8.ry)" valueReference="125" description="Time derivative of q.n8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="125"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="q.n8.rz" valueReference="126" description="Displacement of DOF n8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="der(q.n8.rz)" valueReference="127" description="Time derivative of q.n8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="127"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="q.n9.ux" valueReference="128" description="Displacement of DOF n9.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(q.n9.ux)" valueReference="129" description="Time derivative of q.n9.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="129"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="q.n9.uy" valueReference="130" description="Displacement of DOF n9.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="der(q.n9.uy)" valueReference="131" description="Time derivative of q.n9.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="131"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="q.n9.uz" valueReference="132" description="Displacement of DOF n9.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="der(q.n9.uz)" valueReference="133" description="Time derivative of q.n9.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="133"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="q.n9.rx" valueReference="134" description="Displacement of DOF n9.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="der(q.n9.rx)" valueReference="135" description="Time derivative of q.n9.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="135"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="q.n9.ry" valueReference="136" description="Displacement of DOF n9.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="der(q.n9.ry)" valueReference="137" description="Time derivative of q.n9.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="137"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="q.n9.rz" valueReference="138" description="Displacement of DOF n9.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="der(q.n9.rz)" valueReference="139" description="Time derivative of q.n9.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="139"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="q.n10.ux" valueReference="140" description="Displacement of DOF n10.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="der(q.n10.ux)" valueReference="141" description="Time derivative of q.n10.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="141"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="q.n10.uy" valueReference="142" description="Displacement of DOF n10.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="der(q.n10.uy)" valueReference="143" description="Time derivative of q.n10.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="143"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="q.n10.uz" valueReference="144" description="Displacement of DOF n10.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="der(q.n10.uz)" valueReference="145" description="Time derivative of q.n10.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="145"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="q.n10.rx" valueReference="146" description="Displacement of DOF n10.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="der(q.n10.rx)" valueReference="147" description="Time derivative of q.n10.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="147"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="q.n10.ry" valueReference="148" description="Displacement of DOF n10.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(q.n10.ry)" valueReference="149" description="Time derivative of q.n10.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="149"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="q.n10.rz" valueReference="150" description="Displacement of DOF n10.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(q.n10.rz)" valueReference="151" description="Time derivative of q.n10.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="151"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="q.n11.ux" valueReference="152" description="Displacement of DOF n11.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(q.n11.ux)" valueReference="153" description="Time derivative of q.n11.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="153"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="q.n11.uy" valueReference="154" description="Displacement of DOF n11.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="der(q.n11.uy)" valueReference="155" description="Time derivative of q.n11.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="155"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="q.n11.uz" valueReference="156" description="Displacement of DOF n11.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="der(q.n11.uz)" valueReference="157" description="Time derivative of q.n11.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="157"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="q.n11.rx" valueReference="158" description="Displacement of DOF n11.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="der(q.n11.rx)" valueReference="159" description="Time derivative of q.n11.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="159"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="q.n11.ry" valueReference="160" description="Displacement of DOF n11.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="der(q.n11.ry)" valueReference="161" description="Time derivative of q.n11.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="161"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="q.n11.rz" valueReference="162" description="Displacement of DOF n11.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="der(q.n11.rz)" valueReference="163" description="Time derivative of q.n11.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="163"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="q.n12.ux" valueReference="164" description="Displacement of DOF n12.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="der(q.n12.ux)" valueReference="165" description="Time derivative of q.n12.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="165"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="q.n12.uy" valueReference="166" description="Displacement of DOF n12.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="der(q.n12.uy)" valueReference="167" description="Time derivative of q.n12.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="167"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="q.n12.uz" valueReference="168" description="Displacement of DOF n12.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="der(q.n12.uz)" valueReference="169" description="Time derivative of q.n12.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="169"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="q.n12.rx" valueReference="170" description="Displacement of DOF n12.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="der(q.n12.rx)" valueReference="171" description="Time derivative of q.n12.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="171"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="q.n12.ry" valueReference="172" description="Displacement of DOF n12.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="der(q.n12.ry)" valueReference="173" description="Time derivative of q.n12.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="173"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="q.n12.rz" valueReference="174" description="Displacement of DOF n12.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="der(q.n12.rz)" valueReference="175" description="Time derivative of q.n12.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="175"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="q.n13.ux" valueReference="176" description="Displacement of DOF n13.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="der(q.n13.ux)" valueReference="177" description="Time derivative of q.n13.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="177"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="q.n13.uy" valueReference="178" description="Displacement of DOF n13.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="der(q.n13.uy)" valueReference="179" description="Time derivative of q.n13.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="179"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="q.n13.uz" valueReference="180" description="Displacement of DOF n13.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="der(q.n13.uz)" valueReference="181" description="Time derivative of q.n13.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="181"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="q.n13.rx" valueReference="182" description="Displacement of DOF n13.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="der(q.n13.rx)" valueReference="183" description="Time derivative of q.n13.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="183"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="q.n13.ry" valueReference="184" description="Displacement of DOF n13.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="der(q.n13.ry)" valueReference="185" description="Time derivative of q.n13.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="185"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="q.n13.rz" valueReference="186" description="Displacement of DOF n13.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="der(q.n13.rz)" valueReference="187" description="Time derivative of q.n13.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="187"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="q.n14.ux" valueReference="188" description="Displacement of DOF n14.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="der(q.n14.ux)" valueReference="189" description="Time derivative of q.n14.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="189"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="q.n14.uy" valueReference="190" description="Displacement of DOF n14.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="der(q.n14.uy)" valueReference="191" description="Time derivative of q.n14.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="191"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="q.n14.uz" valueReference="192" description="Displacement of DOF n14.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="der(q.n14.uz)" valueReference="193" description="Time derivative of q.n14.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="193"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="q.n14.rx" valueReference="194" description="Displacement of DOF n14.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="der(q.n14.rx)" valueReference="195" description="Time derivative of q.n14.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="195"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="q.n14.ry" valueReference="196" description="Displacement of DOF n14.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="der(q.n14.ry)" valueReference="197" description="Time derivative of q.n14.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="197"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="q.n14.rz" valueReference="198" description="Displacement of DOF n14.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="der(q.n14.rz)" valueReference="199" description="Time derivative of q.n14.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="199"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="q.n15.ux" valueReference="200" description="Displacement of DOF n15.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="der(q.n15.ux)" valueReference="201" description="Time derivative of q.n15.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="201"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="q.n15.uy" valueReference="202" description="Displacement of DOF n15.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="der(q.n15.uy)" valueReference="203" description="Time derivative of q.n15.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="203"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="q.n15.uz" valueReference="204" description="Displacement of DOF n15.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="der(q.n15.uz)" valueReference="205" description="Time derivative of q.n15.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="205"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="q.n15.rx" valueReference="206" description="Displacement of DOF n15.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="der(q.n15.rx)" valueReference="207" description="Time derivative of q.n15.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="207"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="q.n15.ry" valueReference="208" description="Displacement of DOF n15.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="der(q.n15.ry)" valueReference="209" description="Time derivative of q.n15.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="209"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="q.n15.rz" valueReference="210" description="Displacement of DOF n15.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="der(q.n15.rz)" valueReference="211" description="Time derivative of q.n15.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="211"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="q.n16.ux" valueReference="212" description="Displacement of DOF n16.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="der(q.n16.ux)" valueReference="213" description="Time derivative of q.n16.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="213"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="q.n16.uy" valueReference="214" description="Displacement of DOF n16.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="der(q.n16.uy)" valueReference="215" description="Time derivative of q.n16.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="215"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="q.n16.uz" valueReference="216" description="Displacement of DOF n16.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="der(q.n16.uz)" valueReference="217" description="Time derivative of q.n16.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="217"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="q.n16.rx" valueReference="218" description="Displacement of DOF n16.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="der(q.n16.rx)" valueReference="219" description="Time derivative of q.n16.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="219"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="q.n16.ry" valueReference="220" description="Displacement of DOF n16.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="der(q.n16.ry)" valueReference="221" description="Time derivative of q.n16.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="221"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="q.n16.rz" valueReference="222" description="Displacement of DOF n16.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="der(q.n16.rz)" valueReference="223" description="Time derivative of q.n16.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="223"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="q.n17.ux" valueReference="224" description="Displacement of DOF n17.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="der(q.n17.ux)" valueReference="225" description="Time derivative of q.n17.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="225"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="q.n17.uy" valueReference="226" description="Displacement of DOF n17.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="der(q.n17.uy)" valueReference="227" description="Time derivative of q.n17.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="227"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="q.n17.uz" valueReference="228" description="Displacement of DOF n17.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="der(q.n17.uz)" valueReference="229" description="Time derivative of q.n17.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="229"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="q.n17.rx" valueReference="230" description="Displacement of DOF n17.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="der(q.n17.rx)" valueReference="231" description="Time derivative of q.n17.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="231"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="q.n17.ry" valueReference="232" description="Displacement of DOF n17.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="der(q.n17.ry)" valueReference="233" description="Time derivative of q.n17.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="233"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="q.n17.rz" valueReference="234" description="Displacement of DOF n17.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="der(q.n17.rz)" valueReference="235" description="Time derivative of q.n17.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="235"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="q.n18.ux" valueReference="236" description="Displacement of DOF n18.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="der(q.n18.ux)" valueReference="237" description="Time derivative of q.n18.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="237"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="q.n18.uy" valueReference="238" description="Displacement of DOF n18.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="der(q.n18.uy)" valueReference="239" description="Time derivative of q.n18.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="239"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="q.n18.uz" valueReference="240" description="Displacement of DOF n18.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="der(q.n18.uz)" valueReference="241" description="Time derivative of q.n18.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="241"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="q.n18.rx" valueReference="242" description="Displacement of DOF n18.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="der(q.n18.rx)" valueReference="243" description="Time derivative of q.n18.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="243"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="q.n18.ry" valueReference="244" description="Displacement of DOF n18.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="der(q.n18.ry)" valueReference="245" description="Time derivative of q.n18.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="245"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="q.n18.rz" valueReference="246" description="Displacement of DOF n18.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="der(q.n18.rz)" valueReference="247" description="Time derivative of q.n18.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="247"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="q.n19.ux" valueReference="248" description="Displacement of DOF n19.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="der(q.n19.ux)" valueReference="249" description="Time derivative of q.n19.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="249"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="q.n19.uy" valueReference="250" description="Displacement of DOF n19.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="der(q.n19.uy)" valueReference="251" description="Time derivative of q.n19.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="251"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="q.n19.uz" valueReference="252" description="Displacement of DOF n19.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="der(q.n19.uz)" valueReference="253" description="Time derivative of q.n19.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="253"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="q.n19.rx" valueReference="254" description="Displacement of DOF n19.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="der(q.n19.rx)" valueReference="255" description="Time derivative of q.n19.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="255"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="q.n19.ry" valueReference="256" description="Displacement of DOF n19.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="der(q.n19.ry)" valueReference="257" description="Time derivative of q.n19.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="257"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="q.n19.rz" valueReference="258" description="Displacement of DOF n19.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="der(q.n19.rz)" valueReference="259" description="Time derivative of q.n19.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="259"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="q.n20.ux" valueReference="260" description="Displacement of DOF n20.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="der(q.n20.ux)" valueReference="261" description="Time derivative of q.n20.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="261"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="q.n20.uy" valueReference="262" description="Displacement of DOF n20.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="der(q.n20.uy)" valueReference="263" description="Time derivative of q.n20.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="263"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="q.n20.uz" valueReference="264" description="Displacement of DOF n20.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="der(q.n20.uz)" valueReference="265" description="Time derivative of q.n20.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="265"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="q.n20.rx" valueReference="266" description="Displacement of DOF n20.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="der(q.n20.rx)" valueReference="267" description="Time derivative of q.n20.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="267"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="q.n20.ry" valueReference="268" description="Displacement of DOF n20.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="der(q.n20.ry)" valueReference="269" description="Time derivative of q.n20.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="269"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="q.n20.rz" valueReference="270" description="Displacement of DOF n20.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="der(q.n20.rz)" valueReference="271" description="Time derivative of q.n20.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="271"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="q.n21.ux" valueReference="272" description="Displacement of DOF n21.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="der(q.n21.ux)" valueReference="273" description="Time derivative of q.n21.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="273"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="q.n21.uy" valueReference="274" description="Displacement of DOF n21.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="der(q.n21.uy)" valueReference="275" description="Time derivative of q.n21.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="275"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="q.n21.uz" valueReference="276" description="Displacement of DOF n21.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="der(q.n21.uz)" valueReference="277" description="Time derivative of q.n21.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="277"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="q.n21.rx" valueReference="278" description="Displacement of DOF n21.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="der(q.n21.rx)" valueReference="279" description="Time derivative of q.n21.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="279"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="q.n21.ry" valueReference="280" description="Displacement of DOF n21.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="der(q.n21.ry)" valueReference="281" description="Time derivative of q.n21.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="281"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="q.n21.rz" valueReference="282" description="Displacement of DOF n21.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="der(q.n21.rz)" valueReference="283" description="Time derivative of q.n21.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="283"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="q.n22.ux" valueReference="284" description="Displacement of DOF n22.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="der(q.n22.ux)" valueReference="285" description="Time derivative of q.n22.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="285"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="q.n22.uy" valueReference="286" description="Displacement of DOF n22.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="der(q.n22.uy)" valueReference="287" description="Time derivative of q.n22.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="287"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="q.n22.uz" valueReference="288" description="Displacement of DOF n22.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="der(q.n22.uz)" valueReference="289" description="Time derivative of q.n22.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="289"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="q.n22.rx" valueReference="290" description="Displacement of DOF n22.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="der(q.n22.rx)" valueReference="291" description="Time derivative of q.n22.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="291"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="q.n22.ry" valueReference="292" description="Displacement of DOF n22.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="der(q.n22.ry)" valueReference="293" description="Time derivative of q.n22.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="293"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="q.n22.rz" valueReference="294" description="Displacement of DOF n22.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="der(q.n22.rz)" valueReference="295" description="Time derivative of q.n22.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="295"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="q.n23.ux" valueReference="296" description="Displacement of DOF n23.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="der(q.n23.ux)" valueReference="297" description="Time derivative of q.n23.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="297"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="q.n23.uy" valueReference="298" description="Displacement of DOF n23.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="der(q.n23.uy)" valueReference="299" description="Time derivative of q.n23.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="299"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="q.n23.uz" valueReference="300" description="Displacement of DOF n23.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="der(q.n23.uz)" valueReference="301" description="Time derivative of q.n23.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="301"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="q.n23.rx" valueReference="302" description="Displacement of DOF n23.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="der(q.n23.rx)" valueReference="303" description="Time derivative of q.n23.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="303"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="q.n23.ry" valueReference="304" description="Displacement of DOF n23.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="der(q.n23.ry)" valueReference="305" description="Time derivative of q.n23.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="305"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="q.n23.rz" valueReference="306" description="Displacement of DOF n23.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="der(q.n23.rz)" valueReference="307" description="Time derivative of q.n23.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="307"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="q.n24.ux" valueReference="308" description="Displacement of DOF n24.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="der(q.n24.ux)" valueReference="309" description="Time derivative of q.n24.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="309"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="q.n24.uy" valueReference="310" description="Displacement of DOF n24.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="der(q.n24.uy)" valueReference="311" description="Time derivative of q.n24.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="311"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="q.n24.uz" valueReference="312" description="Displacement of DOF n24.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="der(q.n24.uz)" valueReference="313" description="Time derivative of q.n24.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="313"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="q.n24.rx" valueReference="314" description="Displacement of DOF n24.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="der(q.n24.rx)" valueReference="315" description="Time derivative of q.n24.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="315"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="q.n24.ry" valueReference="316" description="Displacement of DOF n24.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="der(q.n24.ry)" valueReference="317" description="Time derivative of q.n24.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="317"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="q.n24.rz" valueReference="318" description="Displacement of DOF n24.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="der(q.n24.rz)" valueReference="319" description="Time derivative of q.n24.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="319"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="q.n25.ux" valueReference="320" description="Displacement of DOF n25.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="der(q.n25.ux)" valueReference="321" description="Time derivative of q.n25.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="321"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="q.n25.uy" valueReference="322" description="Displacement of DOF n25.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="der(q.n25.uy)" valueReference="323" description="Time derivative of q.n25.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="323"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="q.n25.uz" valueReference="324" description="Displacement of DOF n25.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="der(q.n25.uz)" valueReference="325" description="Time derivative of q.n25.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="325"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="q.n25.rx" valueReference="326" description="Displacement of DOF n25.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="der(q.n25.rx)" valueReference="327" description="Time derivative of q.n25.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="327"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="q.n25.ry" valueReference="328" description="Displacement of DOF n25.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="der(q.n25.ry)" valueReference="329" description="Time derivative of q.n25.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="329"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="q.n25.rz" valueReference="330" description="Displacement of DOF n25.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="der(q.n25.rz)" valueReference="331" description="Time derivative of q.n25.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="331"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="q.n26.ux" valueReference="332" description="Displacement of DOF n26.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="der(q.n26.ux)" valueReference="333" description="Time derivative of q.n26.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="333"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="q.n26.uy" valueReference="334" description="Displacement of DOF n26.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="der(q.n26.uy)" valueReference="335" description="Time derivative of q.n26.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="335"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="q.n26.uz" valueReference="336" description="Displacement of DOF n26.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="der(q.n26.uz)" valueReference="337" description="Time derivative of q.n26.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="337"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="q.n26.rx" valueReference="338" description="Displacement of DOF n26.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="der(q.n26.rx)" valueReference="339" description="Time derivative of q.n26.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="339"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="q.n26.ry" valueReference="340" description="Displacement of DOF n26.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="der(q.n26.ry)" valueReference="341" description="Time derivative of q.n26.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="341"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="q.n26.rz" valueReference="342" description="Displacement of DOF n26.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="der(q.n26.rz)" valueReference="343" description="Time derivative of q.n26.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="343"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="q.n27.ux" valueReference="344" description="Displacement of DOF n27.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="der(q.n27.ux)" valueReference="345" description="Time derivative of q.n27.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="345"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="q.n27.uy" valueReference="346" description="Displacement of DOF n27.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="der(q.n27.uy)" valueReference="347" description="Time derivative of q.n27.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="347"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="q.n27.uz" valueReference="348" description="Displacement of DOF n27.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="der(q.n27.uz)" valueReference="349" description="Time derivative of q.n27.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="349"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="q.n27.rx" valueReference="350" description="Displacement of DOF n27.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="der(q.n27.rx)" valueReference="351" description="Time derivative of q.n27.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="351"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="q.n27.ry" valueReference="352" description="Displacement of DOF n27.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="der(q.n27.ry)" valueReference="353" description="Time derivative of q.n27.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="353"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="q.n27.rz" valueReference="354" description="Displacement of DOF n27.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="der(q.n27.rz)" valueReference="355" description="Time derivative of q.n27.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="355"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="q.n28.ux" valueReference="356" description="Displacement of DOF n28.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="der(q.n28.ux)" valueReference="357" description="Time derivative of q.n28.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="357"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="q.n28.uy" valueReference="358" description="Displacement of DOF n28.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="der(q.n28.uy)" valueReference="359" description="Time derivative of q.n28.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="359"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="q.n28.uz" valueReference="360" description="Displacement of DOF n28.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="der(q.n28.uz)" valueReference="361" description="Time derivative of q.n28.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="361"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="q.n28.rx" valueReference="362" description="Displacement of DOF n28.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="der(q.n28.rx)" valueReference="363" description="Time derivative of q.n28.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="363"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="q.n28.ry" valueReference="364" description="Displacement of DOF n28.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="der(q.n28.ry)" valueReference="365" description="Time derivative of q.n28.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="365"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="q.n28.rz" valueReference="366" description="Displacement of DOF n28.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="der(q.n28.rz)" valueReference="367" description="Time derivative of q.n28.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="367"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="q.n29.ux" valueReference="368" description="Displacement of DOF n29.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="der(q.n29.ux)" valueReference="369" description="Time derivative of q.n29.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="369"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="q.n29.uy" valueReference="370" description="Displacement of DOF n29.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="der(q.n29.uy)" valueReference="371" description="Time derivative of q.n29.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="371"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="q.n29.uz" valueReference="372" description="Displacement of DOF n29.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="der(q.n29.uz)" valueReference="373" description="Time derivative of q.n29.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="373"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="q.n29.rx" valueReference="374" description="Displacement of DOF n29.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="der(q.n29.rx)" valueReference="375" description="Time derivative of q.n29.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="375"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="q.n29.ry" valueReference="376" description="Displacement of DOF n29.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="der(q.n29.ry)" valueReference="377" description="Time derivative of q.n29.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="377"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="q.n29.rz" valueReference="378" description="Displacement of DOF n29.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="der(q.n29.rz)" valueReference="379" description="Time derivative of q.n29.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="379"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="q.n30.ux" valueReference="380" description="Displacement of DOF n30.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="der(q.n30.ux)" valueReference="381" description="Time derivative of q.n30.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="381"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="q.n30.uy" valueReference="382" description="Displacement of DOF n30.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="der(q.n30.uy)" valueReference="383" description="Time derivative of q.n30.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="383"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="q.n30.uz" valueReference="384" description="Displacement of DOF n30.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="der(q.n30.uz)" valueReference="385" description="Time derivative of q.n30.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="385"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="q.n30.rx" valueReference="386" description="Displacement of DOF n30.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="der(q.n30.rx)" valueReference="387" description="Time derivative of q.n30.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="387"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="q.n30.ry" valueReference="388" description="Displacement of DOF n30.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="der(q.n30.ry)" valueReference="389" description="Time derivative of q.n30.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="389"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="q.n30.rz" valueReference="390" description="Displacement of DOF n30.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="der(q.n30.rz)" valueReference="391" description="Time derivative of q.n30.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="391"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="q.n31.ux" valueReference="392" description="Displacement of DOF n31.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="der(q.n31.ux)" valueReference="393" description="Time derivative of q.n31.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="393"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="q.n31.uy" valueReference="394" description="Displacement of DOF n31.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="der(q.n31.uy)" valueReference="395" description="Time derivative of q.n31.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="395"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="q.n31.uz" valueReference="396" description="Displacement of DOF n31.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="der(q.n31.uz)" valueReference="397" description="Time derivative of q.n31.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="397"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="q.n31.rx" valueReference="398" description="Displacement of DOF n31.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="der(q.n31.rx)" valueReference="399" description="Time derivative of q.n31.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="399"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="q.n31.ry" valueReference="400" description="Displacement of DOF n31.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="der(q.n31.ry)" valueReference="401" description="Time derivative of q.n31.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="401"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="q.n31.rz" valueReference="402" description="Displacement of DOF n31.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="der(q.n31.rz)" valueReference="403" description="Time derivative of q.n31.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="403"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="q.n32.ux" valueReference="404" description="Displacement of DOF n32.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="der(q.n32.ux)" valueReference="405" description="Time derivative of q.n32.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="405"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="q.n32.uy" valueReference="406" description="Displacement of DOF n32.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="der(q.n32.uy)" valueReference="407" description="Time derivative of q.n32.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="407"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="q.n32.uz" valueReference="408" description="Displacement of DOF n32.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="der(q.n32.uz)" valueReference="409" description="Time derivative of q.n32.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="409"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="q.n32.rx" valueReference="410" description="Displacement of DOF n32.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="der(q.n32.rx)" valueReference="411" description="Time derivative of q.n32.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="411"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="q.n32.ry" valueReference="412" description="Displacement of DOF n32.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="der(q.n32.ry)" valueReference="413" description="Time derivative of q.n32.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="413"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="q.n32.rz" valueReference="414" description="Displacement of DOF n32.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="der(q.n32.rz)" valueReference="415" description="Time derivative of q.n32.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="415"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="q.n33.ux" valueReference="416" description="Displacement of DOF n33.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="der(q.n33.ux)" valueReference="417" description="Time derivative of q.n33.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="417"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="q.n33.uy" valueReference="418" description="Displacement of DOF n33.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="der(q.n33.uy)" valueReference="419" description="Time derivative of q.n33.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="419"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="q.n33.uz" valueReference="420" description="Displacement of DOF n33.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="der(q.n33.uz)" valueReference="421" description="Time derivative of q.n33.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="421"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="q.n33.rx" valueReference="422" description="Displacement of DOF n33.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="der(q.n33.rx)" valueReference="423" description="Time derivative of q.n33.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="423"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="q.n33.ry" valueReference="424" description="Displacement of DOF n33.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="der(q.n33.ry)" valueReference="425" description="Time derivative of q.n33.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="425"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="q.n33.rz" valueReference="426" description="Displacement of DOF n33.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="der(q.n33.rz)" valueReference="427" description="Time derivative of q.n33.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="427"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="q.n34.ux" valueReference="428" description="Displacement of DOF n34.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="der(q.n34.ux)" valueReference="429" description="Time derivative of q.n34.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="429"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="q.n34.uy" valueReference="430" description="Displacement of DOF n34.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="der(q.n34.uy)" valueReference="431" description="Time derivative of q.n34.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="431"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="q.n34.uz" valueReference="432" description="Displacement of DOF n34.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="der(q.n34.uz)" valueReference="433" description="Time derivative of q.n34.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="433"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="q.n34.rx" valueReference="434" description="Displacement of DOF n34.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="der(q.n34.rx)" valueReference="435" description="Time derivative of q.n34.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="435"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="q.n34.ry" valueReference="436" description="Displacement of DOF n34.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="der(q.n34.ry)" valueReference="437" description="Time derivative of q.n34.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="437"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="q.n34.rz" valueReference="438" description="Displacement of DOF n34.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="der(q.n34.rz)" valueReference="439" description="Time derivative of q.n34.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="439"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="q.n35.ux" valueReference="440" description="Displacement of DOF n35.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="der(q.n35.ux)" valueReference="441" description="Time derivative of q.n35.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="441"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="q.n35.uy" valueReference="442" description="Displacement of DOF n35.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="der(q.n35.uy)" valueReference="443" description="Time derivative of q.n35.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="443"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="q.n35.uz" valueReference="444" description="Displacement of DOF n35.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="der(q.n35.uz)" valueReference="445" description="Time derivative of q.n35.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="445"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="q.n35.rx" valueReference="446" description="Displacement of DOF n35.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="der(q.n35.rx)" valueReference="447" description="Time derivative of q.n35.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="447"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="q.n35.ry" valueReference="448" description="Displacement of DOF n35.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="der(q.n35.ry)" valueReference="449" description="Time derivative of q.n35.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="449"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="q.n35.rz" valueReference="450" description="Displacement of DOF n35.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="der(q.n35.rz)" valueReference="451" description="Time derivative of q.n35.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="451"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="q.n36.ux" valueReference="452" description="Displacement of DOF n36.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="der(q.n36.ux)" valueReference="453" description="Time derivative of q.n36.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="453"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="q.n36.uy" valueReference="454" description="Displacement of DOF n36.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="der(q.n36.uy)" valueReference="455" description="Time derivative of q.n36.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="455"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="q.n36.uz" valueReference="456" description="Displacement of DOF n36.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="der(q.n36.uz)" valueReference="457" description="Time derivative of q.n36.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="457"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="q.n36.rx" valueReference="458" description="Displacement of DOF n36.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="der(q.n36.rx)" valueReference="459" description="Time derivative of q.n36.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="459"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="q.n36.ry" valueReference="460" description="Displacement of DOF n36.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="der(q.n36.ry)" valueReference="461" description="Time derivative of q.n36.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="461"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="q.n36.rz" valueReference="462" description="Displacement of DOF n36.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="der(q.n36.rz)" valueReference="463" description="Time derivative of q.n36.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="463"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="q.n37.ux" valueReference="464" description="Displacement of DOF n37.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="der(q.n37.ux)" valueReference="465" description="Time derivative of q.n37.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="465"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="q.n37.uy" valueReference="466" description="Displacement of DOF n37.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="der(q.n37.uy)" valueReference="467" description="Time derivative of q.n37.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="467"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="q.n37.uz" valueReference="468" description="Displacement of DOF n37.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="der(q.n37.uz)" valueReference="469" description="Time derivative of q.n37.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="469"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="q.n37.rx" valueReference="470" description="Displacement of DOF n37.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="der(q.n37.rx)" valueReference="471" description="Time derivative of q.n37.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="471"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="q.n37.ry" valueReference="472" description="Displacement of DOF n37.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="der(q.n37.ry)" valueReference="473" description="Time derivative of q.n37.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="473"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="q.n37.rz" valueReference="474" description="Displacement of DOF n37.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="der(q.n37.rz)" valueReference="475" description="Time derivative of q.n37.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="475"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="q.n38.ux" valueReference="476" description="Displacement of DOF n38.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="der(q.n38.ux)" valueReference="477" description="Time derivative of q.n38.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="477"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="q.n38.uy" valueReference="478" description="Displacement of DOF n38.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="der(q.n38.uy)" valueReference="479" description="Time derivative of q.n38.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="479"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="q.n38.uz" valueReference="480" description="Displacement of DOF n38.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="der(q.n38.uz)" valueReference="481" description="Time derivative of q.n38.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="481"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="q.n38.rx" valueReference="482" description="Displacement of DOF n38.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="der(q.n38.rx)" valueReference="483" description="Time derivative of q.n38.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="483"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="q.n38.ry" valueReference="484" description="Displacement of DOF n38.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="der(q.n38.ry)" valueReference="485" description="Time derivative of q.n38.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="485"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="q.n38.rz" valueReference="486" description="Displacement of DOF n38.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="der(q.n38.rz)" valueReference="487" description="Time derivative of q.n38.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="487"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="q.n39.ux" valueReference="488" description="Displacement of DOF n39.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="der(q.n39.ux)" valueReference="489" description="Time derivative of q.n39.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="489"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="q.n39.uy" valueReference="490" description="Displacement of DOF n39.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="der(q.n39.uy)" valueReference="491" description="Time derivative of q.n39.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="491"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="q.n39.uz" valueReference="492" description="Displacement of DOF n39.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="der(q.n39.uz)" valueReference="493" description="Time derivative of q.n39.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="493"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="q.n39.rx" valueReference="494" description="Displacement of DOF n39.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="der(q.n39.rx)" valueReference="495" description="Time derivative of q.n39.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="495"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="q.n39.ry" valueReference="496" description="Displacement of DOF n39.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="der(q.n39.ry)" valueReference="497" description="Time derivative of q.n39.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="497"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="q.n39.rz" valueReference="498" description="Displacement of DOF n39.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="der(q.n39.rz)" valueReference="499" description="Time derivative of q.n39.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="499"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="q.n40.ux" valueReference="500" description="Displacement of DOF n40.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="der(q.n40.ux)" valueReference="501" description="Time derivative of q.n40.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="501"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="q.n40.uy" valueReference="502" description="Displacement of DOF n40.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="der(q.n40.uy)" valueReference="503" description="Time derivative of q.n40.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="503"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="q.n40.uz" valueReference="504" description="Displacement of DOF n40.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="der(q.n40.uz)" valueReference="505" description="Time derivative of q.n40.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="505"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="q.n40.rx" valueReference="506" description="Displacement of DOF n40.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="der(q.n40.rx)" valueReference="507" description="Time derivative of q.n40.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="507"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="q.n40.ry" valueReference="508" description="Displacement of DOF n40.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="der(q.n40.ry)" valueReference="509" description="Time derivative of q.n40.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="509"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="q.n40.rz" valueReference="510" description="Displacement of DOF n40.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="der(q.n40.rz)" valueReference="511" description="Time derivative of q.n40.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="511"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="q.n41.ux" valueReference="512" description="Displacement of DOF n41.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="der(q.n41.ux)" valueReference="513" description="Time derivative of q.n41.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="513"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="q.n41.uy" valueReference="514" description="Displacement of DOF n41.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="der(q.n41.uy)" valueReference="515" description="Time derivative of q.n41.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="515"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="q.n41.uz" valueReference="516" description="Displacement of DOF n41.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="der(q.n41.uz)" valueReference="517" description="Time derivative of q.n41.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="517"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="q.n41.rx" valueReference="518" description="Displacement of DOF n41.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="der(q.n41.rx)" valueReference="519" description="Time derivative of q.n41.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="519"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="q.n41.ry" valueReference="520" description="Displacement of DOF n41.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="der(q.n41.ry)" valueReference="521" description="Time derivative of q.n41.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="521"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="q.n41.rz" valueReference="522" description="Displacement of DOF n41.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="der(q.n41.rz)" valueReference="523" description="Time derivative of q.n41.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="523"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="q.n42.ux" valueReference="524" description="Displacement of DOF n42.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="der(q.n42.ux)" valueReference="525" description="Time derivative of q.n42.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="525"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="q.n42.uy" valueReference="526" description="Displacement of DOF n42.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="der(q.n42.uy)" valueReference="527" description="Time derivative of q.n42.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="527"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="q.n42.uz" valueReference="528" description="Displacement of DOF n42.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="der(q.n42.uz)" valueReference="529" description="Time derivative of q.n42.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="529"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="q.n42.rx" valueReference="530" description="Displacement of DOF n42.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="der(q.n42.rx)" valueReference="531" description="Time derivative of q.n42.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="531"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="q.n42.ry" valueReference="532" description="Displacement of DOF n42.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="der(q.n42.ry)" valueReference="533" description="Time derivative of q.n42.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="533"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="q.n42.rz" valueReference="534" description="Displacement of DOF n42.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="der(q.n42.rz)" valueReference="535" description="Time derivative of q.n42.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="535"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="q.n43.ux" valueReference="536" description="Displacement of DOF n43.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="der(q.n43.ux)" valueReference="537" description="Time derivative of q.n43.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="537"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="q.n43.uy" valueReference="538" description="Displacement of DOF n43.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="der(q.n43.uy)" valueReference="539" description="Time derivative of q.n43.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="539"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="q.n43.uz" valueReference="540" description="Displacement of DOF n43.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="der(q.n43.uz)" valueReference="541" description="Time derivative of q.n43.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="541"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="q.n43.rx" valueReference="542" description="Displacement of DOF n43.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="der(q.n43.rx)" valueReference="543" description="Time derivative of q.n43.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="543"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="q.n43.ry" valueReference="544" description="Displacement of DOF n43.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="der(q.n43.ry)" valueReference="545" description="Time derivative of q.n43.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="545"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="q.n43.rz" valueReference="546" description="Displacement of DOF n43.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="der(q.n43.rz)" valueReference="547" description="Time derivative of q.n43.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="547"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="q.n44.ux" valueReference="548" description="Displacement of DOF n44.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="der(q.n44.ux)" valueReference="549" description="Time derivative of q.n44.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="549"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="q.n44.uy" valueReference="550" description="Displacement of DOF n44.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="der(q.n44.uy)" valueReference="551" description="Time derivative of q.n44.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="551"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="q.n44.uz" valueReference="552" description="Displacement of DOF n44.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="der(q.n44.uz)" valueReference="553" description="Time derivative of q.n44.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="553"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="q.n44.rx" valueReference="554" description="Displacement of DOF n44.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="der(q.n44.rx)" valueReference="555" description="Time derivative of q.n44.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="555"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="q.n44.ry" valueReference="556" description="Displacement of DOF n44.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="der(q.n44.ry)" valueReference="557" description="Time derivative of q.n44.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="557"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="q.n44.rz" valueReference="558" description="Displacement of DOF n44.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="der(q.n44.rz)" valueReference="559" description="Time derivative of q.n44.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="559"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="q.n45.ux" valueReference="560" description="Displacement of DOF n45.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="der(q.n45.ux)" valueReference="561" description="Time derivative of q.n45.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="561"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="q.n45.uy" valueReference="562" description="Displacement of DOF n45.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="der(q.n45.uy)" valueReference="563" description="Time derivative of q.n45.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="563"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="q.n45.uz" valueReference="564" description="Displacement of DOF n45.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="der(q.n45.uz)" valueReference="565" description="Time derivative of q.n45.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="565"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="q.n45.rx" valueReference="566" description="Displacement of DOF n45.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="der(q.n45.rx)" valueReference="567" description="Time derivative of q.n45.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="567"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="q.n45.ry" valueReference="568" description="Displacement of DOF n45.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="der(q.n45.ry)" valueReference="569" description="Time derivative of q.n45.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="569"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="q.n45.rz" valueReference="570" description="Displacement of DOF n45.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="der(q.n45.rz)" valueReference="571" description="Time derivative of q.n45.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="571"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="q.n46.ux" valueReference="572" description="Displacement of DOF n46.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="der(q.n46.ux)" valueReference="573" description="Time derivative of q.n46.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="573"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="q.n46.uy" valueReference="574" description="Displacement of DOF n46.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="der(q.n46.uy)" valueReference="575" description="Time derivative of q.n46.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="575"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="q.n46.uz" valueReference="576" description="Displacement of DOF n46.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="der(q.n46.uz)" valueReference="577" description="Time derivative of q.n46.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="577"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="q.n46.rx" valueReference="578" description="Displacement of DOF n46.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="der(q.n46.rx)" valueReference="579" description="Time derivative of q.n46.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="579"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="q.n46.ry" valueReference="580" description="Displacement of DOF n46.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="der(q.n46.ry)" valueReference="581" description="Time derivative of q.n46.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="581"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="q.n46.rz" valueReference="582" description="Displacement of DOF n46.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="der(q.n46.rz)" valueReference="583" description="Time derivative of q.n46.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="583"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="q.n47.ux" valueReference="584" description="Displacement of DOF n47.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="der(q.n47.ux)" valueReference="585" description="Time derivative of q.n47.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="585"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="q.n47.uy" valueReference="586" description="Displacement of DOF n47.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="der(q.n47.uy)" valueReference="587" description="Time derivative of q.n47.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="587"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="q.n47.uz" valueReference="588" description="Displacement of DOF n47.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="der(q.n47.uz)" valueReference="589" description="Time derivative of q.n47.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="589"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="q.n47.rx" valueReference="590" description="Displacement of DOF n47.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="der(q.n47.rx)" valueReference="591" description="Time derivative of q.n47.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="591"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="q.n47.ry" valueReference="592" description="Displacement of DOF n47.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="der(q.n47.ry)" valueReference="593" description="Time derivative of q.n47.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="593"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="q.n47.rz" valueReference="594" description="Displacement of DOF n47.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="der(q.n47.rz)" valueReference="595" description="Time derivative of q.n47.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="595"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="q.n48.ux" valueReference="596" description="Displacement of DOF n48.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="der(q.n48.ux)" valueReference="597" description="Time derivative of q.n48.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="597"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="q.n48.uy" valueReference="598" description="Displacement of DOF n48.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="der(q.n48.uy)" valueReference="599" description="Time derivative of q.n48.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="599"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="q.n48.uz" valueReference="600" description="Displacement of DOF n48.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="der(q.n48.uz)" valueReference="601" description="Time derivative of q.n48.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="601"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="q.n48.rx" valueReference="602" description="Displacement of DOF n48.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="der(q.n48.rx)" valueReference="603" description="Time derivative of q.n48.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="603"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="q.n48.ry" valueReference="604" description="Displacement of DOF n48.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="der(q.n48.ry)" valueReference="605" description="Time derivative of q.n48.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="605"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="q.n48.rz" valueReference="606" description="Displacement of DOF n48.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="der(q.n48.rz)" valueReference="607" description="Time derivative of q.n48.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="607"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="v.n0.ux" valueReference="608" description="Velocity of DOF n0.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="der(v.n0.ux)" valueReference="609" description="Time derivative of v.n0.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="609"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="v.n0.uy" valueReference="610" description="Velocity of DOF n0.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="der(v.n0.uy)" valueReference="611" description="Time derivative of v.n0.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="611"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="v.n0.uz" valueReference="612" description="Velocity of DOF n0.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="der(v.n0.uz)" valueReference="613" description="Time derivative of v.n0.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="613"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="v.n0.rx" valueReference="614" description="Velocity of DOF n0.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="der(v.n0.rx)" valueReference="615" description="Time derivative of v.n0.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="615"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="v.n0.ry" valueReference="616" description="Velocity of DOF n0.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="der(v.n0.ry)" valueReference="617" description="Time derivative of v.n0.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="617"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="v.n0.rz" valueReference="618" description="Velocity of DOF n0.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="der(v.n0.rz)" valueReference="619" description="Time derivative of v.n0.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="619"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="v.n1.ux" valueReference="620" description="Velocity of DOF n1.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="der(v.n1.ux)" valueReference="621" description="Time derivative of v.n1.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="621"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="v.n1.uy" valueReference="622" description="Velocity of DOF n1.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="der(v.n1.uy)" valueReference="623" description="Time derivative of v.n1.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="623"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="v.n1.uz" valueReference="624" description="Velocity of DOF n1.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="der(v.n1.uz)" valueReference="625" description="Time derivative of v.n1.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="625"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="v.n1.rx" valueReference="626" description="Velocity of DOF n1.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="der(v.n1.rx)" valueReference="627" description="Time derivative of v.n1.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="627"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="v.n1.ry" valueReference="628" description="Velocity of DOF n1.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="der(v.n1.ry)" valueReference="629" description="Time derivative of v.n1.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="629"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="v.n1.rz" valueReference="630" description="Velocity of DOF n1.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="der(v.n1.rz)" valueReference="631" description="Time derivative of v.n1.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="631"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="v.n2.ux" valueReference="632" description="Velocity of DOF n2.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="der(v.n2.ux)" valueReference="633" description="Time derivative of v.n2.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="633"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="v.n2.uy" valueReference="634" description="Velocity of DOF n2.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="der(v.n2.uy)" valueReference="635" description="Time derivative of v.n2.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="635"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="v.n2.uz" valueReference="636" description="Velocity of DOF n2.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="der(v.n2.uz)" valueReference="637" description="Time derivative of v.n2.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="637"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="v.n2.rx" valueReference="638" description="Velocity of DOF n2.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="der(v.n2.rx)" valueReference="639" description="Time derivative of v.n2.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="639"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="v.n2.ry" valueReference="640" description="Velocity of DOF n2.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="der(v.n2.ry)" valueReference="641" description="Time derivative of v.n2.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="641"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="v.n2.rz" valueReference="642" description="Velocity of DOF n2.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="der(v.n2.rz)" valueReference="643" description="Time derivative of v.n2.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="643"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="v.n3.ux" valueReference="644" description="Velocity of DOF n3.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="der(v.n3.ux)" valueReference="645" description="Time derivative of v.n3.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="645"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="v.n3.uy" valueReference="646" description="Velocity of DOF n3.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="der(v.n3.uy)" valueReference="647" description="Time derivative of v.n3.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="647"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="v.n3.uz" valueReference="648" description="Velocity of DOF n3.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="der(v.n3.uz)" valueReference="649" description="Time derivative of v.n3.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="649"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="v.n3.rx" valueReference="650" description="Velocity of DOF n3.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="der(v.n3.rx)" valueReference="651" description="Time derivative of v.n3.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="651"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="v.n3.ry" valueReference="652" description="Velocity of DOF n3.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="der(v.n3.ry)" valueReference="653" description="Time derivative of v.n3.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="653"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="v.n3.rz" valueReference="654" description="Velocity of DOF n3.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="der(v.n3.rz)" valueReference="655" description="Time derivative of v.n3.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="655"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="v.n4.ux" valueReference="656" description="Velocity of DOF n4.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="der(v.n4.ux)" valueReference="657" description="Time derivative of v.n4.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="657"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="v.n4.uy" valueReference="658" description="Velocity of DOF n4.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="der(v.n4.uy)" valueReference="659" description="Time derivative of v.n4.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="659"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="v.n4.uz" valueReference="660" description="Velocity of DOF n4.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="der(v.n4.uz)" valueReference="661" description="Time derivative of v.n4.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="661"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="v.n4.rx" valueReference="662" description="Velocity of DOF n4.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="der(v.n4.rx)" valueReference="663" description="Time derivative of v.n4.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="663"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="v.n4.ry" valueReference="664" description="Velocity of DOF n4.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="der(v.n4.ry)" valueReference="665" description="Time derivative of v.n4.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="665"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="v.n4.rz" valueReference="666" description="Velocity of DOF n4.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="der(v.n4.rz)" valueReference="667" description="Time derivative of v.n4.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="667"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="v.n5.ux" valueReference="668" description="Velocity of DOF n5.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="der(v.n5.ux)" valueReference="669" description="Time derivative of v.n5.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="669"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="v.n5.uy" valueReference="670" description="Velocity of DOF n5.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="der(v.n5.uy)" valueReference="671" description="Time derivative of v.n5.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="671"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="v.n5.uz" valueReference="672" description="Velocity of DOF n5.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="der(v.n5.uz)" valueReference="673" description="Time derivative of v.n5.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="673"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="v.n5.rx" valueReference="674" description="Velocity of DOF n5.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="der(v.n5.rx)" valueReference="675" description="Time derivative of v.n5.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="675"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="v.n5.ry" valueReference="676" description="Velocity of DOF n5.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="der(v.n5.ry)" valueReference="677" description="Time derivative of v.n5.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="677"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="v.n5.rz" valueReference="678" description="Velocity of DOF n5.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="der(v.n5.rz)" valueReference="679" description="Time derivative of v.n5.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="679"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="v.n6.ux" valueReference="680" description="Velocity of DOF n6.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="der(v.n6.ux)" valueReference="681" description="Time derivative of v.n6.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="681"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="v.n6.uy" valueReference="682" description="Velocity of DOF n6.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="der(v.n6.uy)" valueReference="683" description="Time derivative of v.n6.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="683"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="v.n6.uz" valueReference="684" description="Velocity of DOF n6.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="der(v.n6.uz)" valueReference="685" description="Time derivative of v.n6.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="685"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="v.n6.rx" valueReference="686" description="Velocity of DOF n6.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="der(v.n6.rx)" valueReference="687" description="Time derivative of v.n6.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="687"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="v.n6.ry" valueReference="688" description="Velocity of DOF n6.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="der(v.n6.ry)" valueReference="689" description="Time derivative of v.n6.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="689"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="v.n6.rz" valueReference="690" description="Velocity of DOF n6.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="der(v.n6.rz)" valueReference="691" description="Time derivative of v.n6.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="691"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="v.n7.ux" valueReference="692" description="Velocity of DOF n7.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="der(v.n7.ux)" valueReference="693" description="Time derivative of v.n7.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="693"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="v.n7.uy" valueReference="694" description="Velocity of DOF n7.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="der(v.n7.uy)" valueReference="695" description="Time derivative of v.n7.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="695"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="v.n7.uz" valueReference="696" description="Velocity of DOF n7.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="der(v.n7.uz)" valueReference="697" description="Time derivative of v.n7.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="697"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="v.n7.rx" valueReference="698" description="Velocity of DOF n7.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="der(v.n7.rx)" valueReference="699" description="Time derivative of v.n7.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="699"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="v.n7.ry" valueReference="700" description="Velocity of DOF n7.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="der(v.n7.ry)" valueReference="701" description="Time derivative of v.n7.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="701"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="v.n7.rz" valueReference="702" description="Velocity of DOF n7.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="der(v.n7.rz)" valueReference="703" description="Time derivative of v.n7.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="703"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="v.n8.ux" valueReference="704" description="Velocity of DOF n8.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="der(v.n8.ux)" valueReference="705" description="Time derivative of v.n8.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="705"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="v.n8.uy" valueReference="706" description="Velocity of DOF n8.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="der(v.n8.uy)" valueReference="707" description="Time derivative of v.n8.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="707"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="v.n8.uz" valueReference="708" description="Velocity of DOF n8.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="der(v.n8.uz)" valueReference="709" description="Time derivative of v.n8.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="709"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="v.n8.rx" valueReference="710" description="Velocity of DOF n8.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="der(v.n8.rx)" valueReference="711" description="Time derivative of v.n8.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="711"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="v.n8.ry" valueReference="712" description="Velocity of DOF n8.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="der(v.n8.ry)" valueReference="713" description="Time derivative of v.n8.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="713"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="v.n8.rz" valueReference="714" description="Velocity of DOF n8.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="der(v.n8.rz)" valueReference="715" description="Time derivative of v.n8.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="715"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="v.n9.ux" valueReference="716" description="Velocity of DOF n9.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="der(v.n9.ux)" valueReference="717" description="Time derivative of v.n9.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="717"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="v.n9.uy" valueReference="718" description="Velocity of DOF n9.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="der(v.n9.uy)" valueReference="719" description="Time derivative of v.n9.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="719"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="v.n9.uz" valueReference="720" description="Velocity of DOF n9.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="der(v.n9.uz)" valueReference="721" description="Time derivative of v.n9.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="721"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="v.n9.rx" valueReference="722" description="Velocity of DOF n9.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="der(v.n9.rx)" valueReference="723" description="Time derivative of v.n9.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="723"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="v.n9.ry" valueReference="724" description="Velocity of DOF n9.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="der(v.n9.ry)" valueReference="725" description="Time derivative of v.n9.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="725"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="v.n9.rz" valueReference="726" description="Velocity of DOF n9.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="der(v.n9.rz)" valueReference="727" description="Time derivative of v.n9.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="727"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="v.n10.ux" valueReference="728" description="Velocity of DOF n10.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="der(v.n10.ux)" valueReference="729" description="Time derivative of v.n10.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="729"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="v.n10.uy" valueReference="730" description="Velocity of DOF n10.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="der(v.n10.uy)" valueReference="731" description="Time derivative of v.n10.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="731"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="v.n10.uz" valueReference="732" description="Velocity of DOF n10.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="der(v.n10.uz)" valueReference="733" description="Time derivative of v.n10.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="733"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="v.n10.rx" valueReference="734" description="Velocity of DOF n10.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="der(v.n10.rx)" valueReference="735" description="Time derivative of v.n10.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="735"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="v.n10.ry" valueReference="736" description="Velocity of DOF n10.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="der(v.n10.ry)" valueReference="737" description="Time derivative of v.n10.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="737"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="v.n10.rz" valueReference="738" description="Velocity of DOF n10.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="der(v.n10.rz)" valueReference="739" description="Time derivative of v.n10.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="739"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="v.n11.ux" valueReference="740" description="Velocity of DOF n11.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="der(v.n11.ux)" valueReference="741" description="Time derivative of v.n11.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="741"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="v.n11.uy" valueReference="742" description="Velocity of DOF n11.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="der(v.n11.uy)" valueReference="743" description="Time derivative of v.n11.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="743"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="v.n11.uz" valueReference="744" description="Velocity of DOF n11.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="der(v.n11.uz)" valueReference="745" description="Time derivative of v.n11.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="745"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="v.n11.rx" valueReference="746" description="Velocity of DOF n11.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="der(v.n11.rx)" valueReference="747" description="Time derivative of v.n11.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="747"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="v.n11.ry" valueReference="748" description="Velocity of DOF n11.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="der(v.n11.ry)" valueReference="749" description="Time derivative of v.n11.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="749"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="v.n11.rz" valueReference="750" description="Velocity of DOF n11.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="der(v.n11.rz)" valueReference="751" description="Time derivative of v.n11.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="751"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="v.n12.ux" valueReference="752" description="Velocity of DOF n12.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="der(v.n12.ux)" valueReference="753" description="Time derivative of v.n12.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="753"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="v.n12.uy" valueReference="754" description="Velocity of DOF n12.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="der(v.n12.uy)" valueReference="755" description="Time derivative of v.n12.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="755"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="v.n12.uz" valueReference="756" description="Velocity of DOF n12.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="der(v.n12.uz)" valueReference="757" description="Time derivative of v.n12.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="757"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="v.n12.rx" valueReference="758" description="Velocity of DOF n12.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="der(v.n12.rx)" valueReference="759" description="Time derivative of v.n12.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="759"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="v.n12.ry" valueReference="760" description="Velocity of DOF n12.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="der(v.n12.ry)" valueReference="761" description="Time derivative of v.n12.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="761"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="v.n12.rz" valueReference="762" description="Velocity of DOF n12.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="der(v.n12.rz)" valueReference="763" description="Time derivative of v.n12.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="763"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="v.n13.ux" valueReference="764" description="Velocity of DOF n13.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="der(v.n13.ux)" valueReference="765" description="Time derivative of v.n13.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="765"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="v.n13.uy" valueReference="766" description="Velocity of DOF n13.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="der(v.n13.uy)" valueReference="767" description="Time derivative of v.n13.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="767"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="v.n13.uz" valueReference="768" description="Velocity of DOF n13.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="der(v.n13.uz)" valueReference="769" description="Time derivative of v.n13.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="769"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="v.n13.rx" valueReference="770" description="Velocity of DOF n13.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="der(v.n13.rx)" valueReference="771" description="Time derivative of v.n13.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="771"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="v.n13.ry" valueReference="772" description="Velocity of DOF n13.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="der(v.n13.ry)" valueReference="773" description="Time derivative of v.n13.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="773"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="v.n13.rz" valueReference="774" description="Velocity of DOF n13.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="der(v.n13.rz)" valueReference="775" description="Time derivative of v.n13.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="775"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="v.n14.ux" valueReference="776" description="Velocity of DOF n14.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="der(v.n14.ux)" valueReference="777" description="Time derivative of v.n14.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="777"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="v.n14.uy" valueReference="778" description="Velocity of DOF n14.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="der(v.n14.uy)" valueReference="779" description="Time derivative of v.n14.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="779"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="v.n14.uz" valueReference="780" description="Velocity of DOF n14.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="der(v.n14.uz)" valueReference="781" description="Time derivative of v.n14.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="781"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="v.n14.rx" valueReference="782" description="Velocity of DOF n14.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="der(v.n14.rx)" valueReference="783" description="Time derivative of v.n14.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="783"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="v.n14.ry" valueReference="784" description="Velocity of DOF n14.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="der(v.n14.ry)" valueReference="785" description="Time derivative of v.n14.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="785"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="v.n14.rz" valueReference="786" description="Velocity of DOF n14.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="der(v.n14.rz)" valueReference="787" description="Time derivative of v.n14.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="787"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="v.n15.ux" valueReference="788" description="Velocity of DOF n15.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="der(v.n15.ux)" valueReference="789" description="Time derivative of v.n15.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="789"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="v.n15.uy" valueReference="790" description="Velocity of DOF n15.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="der(v.n15.uy)" valueReference="791" description="Time derivative of v.n15.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="791"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="v.n15.uz" valueReference="792" description="Velocity of DOF n15.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="der(v.n15.uz)" valueReference="793" description="Time derivative of v.n15.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="793"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="v.n15.rx" valueReference="794" description="Velocity of DOF n15.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="der(v.n15.rx)" valueReference="795" description="Time derivative of v.n15.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="795"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="v.n15.ry" valueReference="796" description="Velocity of DOF n15.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="der(v.n15.ry)" valueReference="797" description="Time derivative of v.n15.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="797"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="v.n15.rz" valueReference="798" description="Velocity of DOF n15.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="der(v.n15.rz)" valueReference="799" description="Time derivative of v.n15.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="799"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="v.n16.ux" valueReference="800" description="Velocity of DOF n16.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="der(v.n16.ux)" valueReference="801" description="Time derivative of v.n16.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="801"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="v.n16.uy" valueReference="802" description="Velocity of DOF n16.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="der(v.n16.uy)" valueReference="803" description="Time derivative of v.n16.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="803"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="v.n16.uz" valueReference="804" description="Velocity of DOF n16.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="der(v.n16.uz)" valueReference="805" description="Time derivative of v.n16.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="805"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="v.n16.rx" valueReference="806" description="Velocity of DOF n16.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="der(v.n16.rx)" valueReference="807" description="Time derivative of v.n16.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="807"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="v.n16.ry" valueReference="808" description="Velocity of DOF n16.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="der(v.n16.ry)" valueReference="809" description="Time derivative of v.n16.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="809"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="v.n16.rz" valueReference="810" description="Velocity of DOF n16.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="der(v.n16.rz)" valueReference="811" description="Time derivative of v.n16.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="811"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="v.n17.ux" valueReference="812" description="Velocity of DOF n17.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="der(v.n17.ux)" valueReference="813" description="Time derivative of v.n17.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="813"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="v.n17.uy" valueReference="814" description="Velocity of DOF n17.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="der(v.n17.uy)" valueReference="815" description="Time derivative of v.n17.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="815"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="v.n17.uz" valueReference="816" description="Velocity of DOF n17.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="der(v.n17.uz)" valueReference="817" description="Time derivative of v.n17.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="817"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="v.n17.rx" valueReference="818" description="Velocity of DOF n17.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="der(v.n17.rx)" valueReference="819" description="Time derivative of v.n17.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="819"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="v.n17.ry" valueReference="820" description="Velocity of DOF n17.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="der(v.n17.ry)" valueReference="821" description="Time derivative of v.n17.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="821"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="v.n17.rz" valueReference="822" description="Velocity of DOF n17.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="der(v.n17.rz)" valueReference="823" description="Time derivative of v.n17.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="823"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="v.n18.ux" valueReference="824" description="Velocity of DOF n18.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="der(v.n18.ux)" valueReference="825" description="Time derivative of v.n18.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="825"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="v.n18.uy" valueReference="826" description="Velocity of DOF n18.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="der(v.n18.uy)" valueReference="827" description="Time derivative of v.n18.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="827"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="v.n18.uz" valueReference="828" description="Velocity of DOF n18.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="der(v.n18.uz)" valueReference="829" description="Time derivative of v.n18.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="829"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="v.n18.rx" valueReference="830" description="Velocity of DOF n18.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="der(v.n18.rx)" valueReference="831" description="Time derivative of v.n18.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="831"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="v.n18.ry" valueReference="832" description="Velocity of DOF n18.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="der(v.n18.ry)" valueReference="833" description="Time derivative of v.n18.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="833"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="v.n18.rz" valueReference="834" description="Velocity of DOF n18.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="der(v.n18.rz)" valueReference="835" description="Time derivative of v.n18.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="835"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="v.n19.ux" valueReference="836" description="Velocity of DOF n19.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="der(v.n19.ux)" valueReference="837" description="Time derivative of v.n19.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="837"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="v.n19.uy" valueReference="838" description="Velocity of DOF n19.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="der(v.n19.uy)" valueReference="839" description="Time derivative of v.n19.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="839"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="v.n19.uz" valueReference="840" description="Velocity of DOF n19.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="der(v.n19.uz)" valueReference="841" description="Time derivative of v.n19.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="841"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="v.n19.rx" valueReference="842" description="Velocity of DOF n19.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="der(v.n19.rx)" valueReference="843" description="Time derivative of v.n19.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="843"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="v.n19.ry" valueReference="844" description="Velocity of DOF n19.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="der(v.n19.ry)" valueReference="845" description="Time derivative of v.n19.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="845"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="v.n19.rz" valueReference="846" description="Velocity of DOF n19.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="der(v.n19.rz)" valueReference="847" description="Time derivative of v.n19.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="847"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="v.n20.ux" valueReference="848" description="Velocity of DOF n20.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="der(v.n20.ux)" valueReference="849" description="Time derivative of v.n20.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="849"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="v.n20.uy" valueReference="850" description="Velocity of DOF n20.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="der(v.n20.uy)" valueReference="851" description="Time derivative of v.n20.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="851"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="v.n20.uz" valueReference="852" description="Velocity of DOF n20.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="der(v.n20.uz)" valueReference="853" description="Time derivative of v.n20.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="853"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="v.n20.rx" valueReference="854" description="Velocity of DOF n20.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="der(v.n20.rx)" valueReference="855" description="Time derivative of v.n20.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="855"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="v.n20.ry" valueReference="856" description="Velocity of DOF n20.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="der(v.n20.ry)" valueReference="857" description="Time derivative of v.n20.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="857"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="v.n20.rz" valueReference="858" description="Velocity of DOF n20.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="der(v.n20.rz)" valueReference="859" description="Time derivative of v.n20.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="859"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="v.n21.ux" valueReference="860" description="Velocity of DOF n21.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="der(v.n21.ux)" valueReference="861" description="Time derivative of v.n21.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="861"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="v.n21.uy" valueReference="862" description="Velocity of DOF n21.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="der(v.n21.uy)" valueReference="863" description="Time derivative of v.n21.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="863"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="v.n21.uz" valueReference="864" description="Velocity of DOF n21.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="der(v.n21.uz)" valueReference="865" description="Time derivative of v.n21.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="865"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="v.n21.rx" valueReference="866" description="Velocity of DOF n21.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="der(v.n21.rx)" valueReference="867" description="Time derivative of v.n21.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="867"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="v.n21.ry" valueReference="868" description="Velocity of DOF n21.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="der(v.n21.ry)" valueReference="869" description="Time derivative of v.n21.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="869"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="v.n21.rz" valueReference="870" description="Velocity of DOF n21.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="der(v.n21.rz)" valueReference="871" description="Time derivative of v.n21.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="871"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="v.n22.ux" valueReference="872" description="Velocity of DOF n22.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="der(v.n22.ux)" valueReference="873" description="Time derivative of v.n22.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="873"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="v.n22.uy" valueReference="874" description="Velocity of DOF n22.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="der(v.n22.uy)" valueReference="875" description="Time derivative of v.n22.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="875"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="v.n22.uz" valueReference="876" description="Velocity of DOF n22.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="der(v.n22.uz)" valueReference="877" description="Time derivative of v.n22.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="877"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="v.n22.rx" valueReference="878" description="Velocity of DOF n22.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="der(v.n22.rx)" valueReference="879" description="Time derivative of v.n22.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="879"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="v.n22.ry" valueReference="880" description="Velocity of DOF n22.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="der(v.n22.ry)" valueReference="881" description="Time derivative of v.n22.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="881"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="v.n22.rz" valueReference="882" description="Velocity of DOF n22.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="der(v.n22.rz)" valueReference="883" description="Time derivative of v.n22.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="883"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="v.n23.ux" valueReference="884" description="Velocity of DOF n23.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="der(v.n23.ux)" valueReference="885" description="Time derivative of v.n23.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="885"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="v.n23.uy" valueReference="886" description="Velocity of DOF n23.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="der(v.n23.uy)" valueReference="887" description="Time derivative of v.n23.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="887"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="v.n23.uz" valueReference="888" description="Velocity of DOF n23.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="der(v.n23.uz)" valueReference="889" description="Time derivative of v.n23.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="889"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="v.n23.rx" valueReference="890" description="Velocity of DOF n23.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="der(v.n23.rx)" valueReference="891" description="Time derivative of v.n23.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="891"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="v.n23.ry" valueReference="892" description="Velocity of DOF n23.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="der(v.n23.ry)" valueReference="893" description="Time derivative of v.n23.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="893"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="v.n23.rz" valueReference="894" description="Velocity of DOF n23.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="der(v.n23.rz)" valueReference="895" description="Time derivative of v.n23.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="895"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="v.n24.ux" valueReference="896" description="Velocity of DOF n24.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="der(v.n24.ux)" valueReference="897" description="Time derivative of v.n24.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="897"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="v.n24.uy" valueReference="898" description="Velocity of DOF n24.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="der(v.n24.uy)" valueReference="899" description="Time derivative of v.n24.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="899"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="v.n24.uz" valueReference="900" description="Velocity of DOF n24.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="der(v.n24.uz)" valueReference="901" description="Time derivative of v.n24.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="901"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="v.n24.rx" valueReference="902" description="Velocity of DOF n24.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="der(v.n24.rx)" valueReference="903" description="Time derivative of v.n24.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="903"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="v.n24.ry" valueReference="904" description="Velocity of DOF n24.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="der(v.n24.ry)" valueReference="905" description="Time derivative of v.n24.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="905"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="v.n24.rz" valueReference="906" description="Velocity of DOF n24.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="der(v.n24.rz)" valueReference="907" description="Time derivative of v.n24.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="907"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="v.n25.ux" valueReference="908" description="Velocity of DOF n25.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="der(v.n25.ux)" valueReference="909" description="Time derivative of v.n25.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="909"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="v.n25.uy" valueReference="910" description="Velocity of DOF n25.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="der(v.n25.uy)" valueReference="911" description="Time derivative of v.n25.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="911"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="v.n25.uz" valueReference="912" description="Velocity of DOF n25.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="der(v.n25.uz)" valueReference="913" description="Time derivative of v.n25.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="913"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="v.n25.rx" valueReference="914" description="Velocity of DOF n25.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="der(v.n25.rx)" valueReference="915" description="Time derivative of v.n25.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="915"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="v.n25.ry" valueReference="916" description="Velocity of DOF n25.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="der(v.n25.ry)" valueReference="917" description="Time derivative of v.n25.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="917"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="v.n25.rz" valueReference="918" description="Velocity of DOF n25.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="der(v.n25.rz)" valueReference="919" description="Time derivative of v.n25.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="919"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="v.n26.ux" valueReference="920" description="Velocity of DOF n26.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="der(v.n26.ux)" valueReference="921" description="Time derivative of v.n26.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="921"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="v.n26.uy" valueReference="922" description="Velocity of DOF n26.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="der(v.n26.uy)" valueReference="923" description="Time derivative of v.n26.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="923"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="v.n26.uz" valueReference="924" description="Velocity of DOF n26.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="der(v.n26.uz)" valueReference="925" description="Time derivative of v.n26.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="925"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="v.n26.rx" valueReference="926" description="Velocity of DOF n26.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="der(v.n26.rx)" valueReference="927" description="Time derivative of v.n26.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="927"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="v.n26.ry" valueReference="928" description="Velocity of DOF n26.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="der(v.n26.ry)" valueReference="929" description="Time derivative of v.n26.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="929"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="v.n26.rz" valueReference="930" description="Velocity of DOF n26.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="der(v.n26.rz)" valueReference="931" description="Time derivative of v.n26.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="931"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="v.n27.ux" valueReference="932" description="Velocity of DOF n27.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="der(v.n27.ux)" valueReference="933" description="Time derivative of v.n27.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="933"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="v.n27.uy" valueReference="934" description="Velocity of DOF n27.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="der(v.n27.uy)" valueReference="935" description="Time derivative of v.n27.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="935"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="v.n27.uz" valueReference="936" description="Velocity of DOF n27.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="der(v.n27.uz)" valueReference="937" description="Time derivative of v.n27.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="937"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="v.n27.rx" valueReference="938" description="Velocity of DOF n27.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="der(v.n27.rx)" valueReference="939" description="Time derivative of v.n27.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="939"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="v.n27.ry" valueReference="940" description="Velocity of DOF n27.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="der(v.n27.ry)" valueReference="941" description="Time derivative of v.n27.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="941"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="v.n27.rz" valueReference="942" description="Velocity of DOF n27.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="der(v.n27.rz)" valueReference="943" description="Time derivative of v.n27.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="943"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="v.n28.ux" valueReference="944" description="Velocity of DOF n28.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="der(v.n28.ux)" valueReference="945" description="Time derivative of v.n28.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="945"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="v.n28.uy" valueReference="946" description="Velocity of DOF n28.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="der(v.n28.uy)" valueReference="947" description="Time derivative of v.n28.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="947"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="v.n28.uz" valueReference="948" description="Velocity of DOF n28.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="der(v.n28.uz)" valueReference="949" description="Time derivative of v.n28.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="949"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="v.n28.rx" valueReference="950" description="Velocity of DOF n28.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="der(v.n28.rx)" valueReference="951" description="Time derivative of v.n28.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="951"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="v.n28.ry" valueReference="952" description="Velocity of DOF n28.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="der(v.n28.ry)" valueReference="953" description="Time derivative of v.n28.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="953"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="v.n28.rz" valueReference="954" description="Velocity of DOF n28.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="der(v.n28.rz)" valueReference="955" description="Time derivative of v.n28.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="955"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="v.n29.ux" valueReference="956" description="Velocity of DOF n29.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="der(v.n29.ux)" valueReference="957" description="Time derivative of v.n29.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="957"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="v.n29.uy" valueReference="958" description="Velocity of DOF n29.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="der(v.n29.uy)" valueReference="959" description="Time derivative of v.n29.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="959"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="v.n29.uz" valueReference="960" description="Velocity of DOF n29.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="der(v.n29.uz)" valueReference="961" description="Time derivative of v.n29.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="961"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="v.n29.rx" valueReference="962" description="Velocity of DOF n29.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="der(v.n29.rx)" valueReference="963" description="Time derivative of v.n29.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="963"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="v.n29.ry" valueReference="964" description="Velocity of DOF n29.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="der(v.n29.ry)" valueReference="965" description="Time derivative of v.n29.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="965"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="v.n29.rz" valueReference="966" description="Velocity of DOF n29.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="der(v.n29.rz)" valueReference="967" description="Time derivative of v.n29.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="967"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="v.n30.ux" valueReference="968" description="Velocity of DOF n30.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="der(v.n30.ux)" valueReference="969" description="Time derivative of v.n30.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="969"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="v.n30.uy" valueReference="970" description="Velocity of DOF n30.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="der(v.n30.uy)" valueReference="971" description="Time derivative of v.n30.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="971"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="v.n30.uz" valueReference="972" description="Velocity of DOF n30.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="der(v.n30.uz)" valueReference="973" description="Time derivative of v.n30.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="973"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="v.n30.rx" valueReference="974" description="Velocity of DOF n30.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="der(v.n30.rx)" valueReference="975" description="Time derivative of v.n30.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="975"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="v.n30.ry" valueReference="976" description="Velocity of DOF n30.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="der(v.n30.ry)" valueReference="977" description="Time derivative of v.n30.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="977"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="v.n30.rz" valueReference="978" description="Velocity of DOF n30.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="der(v.n30.rz)" valueReference="979" description="Time derivative of v.n30.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="979"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="v.n31.ux" valueReference="980" description="Velocity of DOF n31.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="der(v.n31.ux)" valueReference="981" description="Time derivative of v.n31.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="981"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="v.n31.uy" valueReference="982" description="Velocity of DOF n31.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="der(v.n31.uy)" valueReference="983" description="Time derivative of v.n31.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="983"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="v.n31.uz" valueReference="984" description="Velocity of DOF n31.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="der(v.n31.uz)" valueReference="985" description="Time derivative of v.n31.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="985"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="v.n31.rx" valueReference="986" description="Velocity of DOF n31.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="der(v.n31.rx)" valueReference="987" description="Time derivative of v.n31.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="987"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="v.n31.ry" valueReference="988" description="Velocity of DOF n31.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="der(v.n31.ry)" valueReference="989" description="Time derivative of v.n31.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="989"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="v.n31.rz" valueReference="990" description="Velocity of DOF n31.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="der(v.n31.rz)" valueReference="991" description="Time derivative of v.n31.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="991"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="v.n32.ux" valueReference="992" description="Velocity of DOF n32.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="der(v.n32.ux)" valueReference="993" description="Time derivative of v.n32.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="993"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="v.n32.uy" valueReference="994" description="Velocity of DOF n32.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="der(v.n32.uy)" valueReference="995" description="Time derivative of v.n32.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="995"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="v.n32.uz" valueReference="996" description="Velocity of DOF n32.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="der(v.n32.uz)" valueReference="997" description="Time derivative of v.n32.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="997"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="v.n32.rx" valueReference="998" description="Velocity of DOF n32.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="der(v.n32.rx)" valueReference="999" description="Time derivative of v.n32.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="999"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="v.n32.ry" valueReference="1000" description="Velocity of DOF n32.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="der(v.n32.ry)" valueReference="1001" description="Time derivative of v.n32.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1001"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="v.n32.rz" valueReference="1002" description="Velocity of DOF n32.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="der(v.n32.rz)" valueReference="1003" description="Time derivative of v.n32.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1003"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="v.n33.ux" valueReference="1004" description="Velocity of DOF n33.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="der(v.n33.ux)" valueReference="1005" description="Time derivative of v.n33.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1005"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="v.n33.uy" valueReference="1006" description="Velocity of DOF n33.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="der(v.n33.uy)" valueReference="1007" description="Time derivative of v.n33.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1007"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="v.n33.uz" valueReference="1008" description="Velocity of DOF n33.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="der(v.n33.uz)" valueReference="1009" description="Time derivative of v.n33.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1009"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="v.n33.rx" valueReference="1010" description="Velocity of DOF n33.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="der(v.n33.rx)" valueReference="1011" description="Time derivative of v.n33.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1011"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="v.n33.ry" valueReference="1012" description="Velocity of DOF n33.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="der(v.n33.ry)" valueReference="1013" description="Time derivative of v.n33.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1013"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="v.n33.rz" valueReference="1014" description="Velocity of DOF n33.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="der(v.n33.rz)" valueReference="1015" description="Time derivative of v.n33.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1015"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="v.n34.ux" valueReference="1016" description="Velocity of DOF n34.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="der(v.n34.ux)" valueReference="1017" description="Time derivative of v.n34.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1017"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="v.n34.uy" valueReference="1018" description="Velocity of DOF n34.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="der(v.n34.uy)" valueReference="1019" description="Time derivative of v.n34.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1019"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="v.n34.uz" valueReference="1020" description="Velocity of DOF n34.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="der(v.n34.uz)" valueReference="1021" description="Time derivative of v.n34.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1021"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="v.n34.rx" valueReference="1022" description="Velocity of DOF n34.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="der(v.n34.rx)" valueReference="1023" description="Time derivative of v.n34.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1023"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="v.n34.ry" valueReference="1024" description="Velocity of DOF n34.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="der(v.n34.ry)" valueReference="1025" description="Time derivative of v.n34.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1025"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="v.n34.rz" valueReference="1026" description="Velocity of DOF n34.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="der(v.n34.rz)" valueReference="1027" description="Time derivative of v.n34.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1027"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="v.n35.ux" valueReference="1028" description="Velocity of DOF n35.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="der(v.n35.ux)" valueReference="1029" description="Time derivative of v.n35.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1029"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="v.n35.uy" valueReference="1030" description="Velocity of DOF n35.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="der(v.n35.uy)" valueReference="1031" description="Time derivative of v.n35.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1031"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="v.n35.uz" valueReference="1032" description="Velocity of DOF n35.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="der(v.n35.uz)" valueReference="1033" description="Time derivative of v.n35.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1033"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="v.n35.rx" valueReference="1034" description="Velocity of DOF n35.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="der(v.n35.rx)" valueReference="1035" description="Time derivative of v.n35.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1035"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="v.n35.ry" valueReference="1036" description="Velocity of DOF n35.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="der(v.n35.ry)" valueReference="1037" description="Time derivative of v.n35.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1037"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="v.n35.rz" valueReference="1038" description="Velocity of DOF n35.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="der(v.n35.rz)" valueReference="1039" description="Time derivative of v.n35.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1039"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="v.n36.ux" valueReference="1040" description="Velocity of DOF n36.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="der(v.n36.ux)" valueReference="1041" description="Time derivative of v.n36.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1041"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="v.n36.uy" valueReference="1042" description="Velocity of DOF n36.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="der(v.n36.uy)" valueReference="1043" description="Time derivative of v.n36.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1043"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="v.n36.uz" valueReference="1044" description="Velocity of DOF n36.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="der(v.n36.uz)" valueReference="1045" description="Time derivative of v.n36.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1045"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="v.n36.rx" valueReference="1046" description="Velocity of DOF n36.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="der(v.n36.rx)" valueReference="1047" description="Time derivative of v.n36.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1047"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="v.n36.ry" valueReference="1048" description="Velocity of DOF n36.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="der(v.n36.ry)" valueReference="1049" description="Time derivative of v.n36.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1049"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="v.n36.rz" valueReference="1050" description="Velocity of DOF n36.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="der(v.n36.rz)" valueReference="1051" description="Time derivative of v.n36.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1051"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="v.n37.ux" valueReference="1052" description="Velocity of DOF n37.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="der(v.n37.ux)" valueReference="1053" description="Time derivative of v.n37.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1053"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="v.n37.uy" valueReference="1054" description="Velocity of DOF n37.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="der(v.n37.uy)" valueReference="1055" description="Time derivative of v.n37.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1055"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="v.n37.uz" valueReference="1056" description="Velocity of DOF n37.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="der(v.n37.uz)" valueReference="1057" description="Time derivative of v.n37.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1057"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="v.n37.rx" valueReference="1058" description="Velocity of DOF n37.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="der(v.n37.rx)" valueReference="1059" description="Time derivative of v.n37.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1059"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="v.n37.ry" valueReference="1060" description="Velocity of DOF n37.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="der(v.n37.ry)" valueReference="1061" description="Time derivative of v.n37.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1061"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="v.n37.rz" valueReference="1062" description="Velocity of DOF n37.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="der(v.n37.rz)" valueReference="1063" description="Time derivative of v.n37.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1063"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="v.n38.ux" valueReference="1064" description="Velocity of DOF n38.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="der(v.n38.ux)" valueReference="1065" description="Time derivative of v.n38.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1065"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="v.n38.uy" valueReference="1066" description="Velocity of DOF n38.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="der(v.n38.uy)" valueReference="1067" description="Time derivative of v.n38.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1067"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="v.n38.uz" valueReference="1068" description="Velocity of DOF n38.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="der(v.n38.uz)" valueReference="1069" description="Time derivative of v.n38.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1069"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="v.n38.rx" valueReference="1070" description="Velocity of DOF n38.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="der(v.n38.rx)" valueReference="1071" description="Time derivative of v.n38.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1071"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="v.n38.ry" valueReference="1072" description="Velocity of DOF n38.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="der(v.n38.ry)" valueReference="1073" description="Time derivative of v.n38.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1073"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="v.n38.rz" valueReference="1074" description="Velocity of DOF n38.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="der(v.n38.rz)" valueReference="1075" description="Time derivative of v.n38.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1075"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="v.n39.ux" valueReference="1076" description="Velocity of DOF n39.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="der(v.n39.ux)" valueReference="1077" description="Time derivative of v.n39.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1077"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="v.n39.uy" valueReference="1078" description="Velocity of DOF n39.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="der(v.n39.uy)" valueReference="1079" description="Time derivative of v.n39.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1079"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="v.n39.uz" valueReference="1080" description="Velocity of DOF n39.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="der(v.n39.uz)" valueReference="1081" description="Time derivative of v.n39.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1081"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="v.n39.rx" valueReference="1082" description="Velocity of DOF n39.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="der(v.n39.rx)" valueReference="1083" description="Time derivative of v.n39.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1083"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="v.n39.ry" valueReference="1084" description="Velocity of DOF n39.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="der(v.n39.ry)" valueReference="1085" description="Time derivative of v.n39.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1085"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="v.n39.rz" valueReference="1086" description="Velocity of DOF n39.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="der(v.n39.rz)" valueReference="1087" description="Time derivative of v.n39.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1087"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="v.n40.ux" valueReference="1088" description="Velocity of DOF n40.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="der(v.n40.ux)" valueReference="1089" description="Time derivative of v.n40.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1089"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="v.n40.uy" valueReference="1090" description="Velocity of DOF n40.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="der(v.n40.uy)" valueReference="1091" description="Time derivative of v.n40.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1091"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="v.n40.uz" valueReference="1092" description="Velocity of DOF n40.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="der(v.n40.uz)" valueReference="1093" description="Time derivative of v.n40.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1093"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="v.n40.rx" valueReference="1094" description="Velocity of DOF n40.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="der(v.n40.rx)" valueReference="1095" description="Time derivative of v.n40.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1095"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="v.n40.ry" valueReference="1096" description="Velocity of DOF n40.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="der(v.n40.ry)" valueReference="1097" description="Time derivative of v.n40.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1097"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="v.n40.rz" valueReference="1098" description="Velocity of DOF n40.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="der(v.n40.rz)" valueReference="1099" description="Time derivative of v.n40.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1099"/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="v.n41.ux" valueReference="1100" description="Velocity of DOF n41.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="der(v.n41.ux)" valueReference="1101" description="Time derivative of v.n41.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1101"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="v.n41.uy" valueReference="1102" description="Velocity of DOF n41.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="der(v.n41.uy)" valueReference="1103" description="Time derivative of v.n41.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1103"/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="v.n41.uz" valueReference="1104" description="Velocity of DOF n41.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="der(v.n41.uz)" valueReference="1105" description="Time derivative of v.n41.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1105"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="v.n41.rx" valueReference="1106" description="Velocity of DOF n41.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="der(v.n41.rx)" valueReference="1107" description="Time derivative of v.n41.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1107"/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="v.n41.ry" valueReference="1108" description="Velocity of DOF n41.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="der(v.n41.ry)" valueReference="1109" description="Time derivative of v.n41.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1109"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="v.n41.rz" valueReference="1110" description="Velocity of DOF n41.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="der(v.n41.rz)" valueReference="1111" description="Time derivative of v.n41.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1111"/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="v.n42.ux" valueReference="1112" description="Velocity of DOF n42.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="der(v.n42.ux)" valueReference="1113" description="Time derivative of v.n42.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1113"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="v.n42.uy" valueReference="1114" description="Velocity of DOF n42.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="der(v.n42.uy)" valueReference="1115" description="Time derivative of v.n42.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1115"/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="v.n42.uz" valueReference="1116" description="Velocity of DOF n42.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="der(v.n42.uz)" valueReference="1117" description="Time derivative of v.n42.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1117"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="v.n42.rx" valueReference="1118" description="Velocity of DOF n42.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="der(v.n42.rx)" valueReference="1119" description="Time derivative of v.n42.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1119"/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="v.n42.ry" valueReference="1120" description="Velocity of DOF n42.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="der(v.n42.ry)" valueReference="1121" description="Time derivative of v.n42.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1121"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="v.n42.rz" valueReference="1122" description="Velocity of DOF n42.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="der(v.n42.rz)" valueReference="1123" description="Time derivative of v.n42.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1123"/>
    </ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="v.n43.ux" valueReference="1124" description="Velocity of DOF n43.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="der(v.n43.ux)" valueReference="1125" description="Time derivative of v.n43.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1125"/>
    </ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="v.n43.uy" valueReference="1126" description="Velocity of DOF n43.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="der(v.n43.uy)" valueReference="1127" description="Time derivative of v.n43.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1127"/>
    </ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="v.n43.uz" valueReference="1128" description="Velocity of DOF n43.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="der(v.n43.uz)" valueReference="1129" description="Time derivative of v.n43.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1129"/>
    </ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="v.n43.rx" valueReference="1130" description="Velocity of DOF n43.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="der(v.n43.rx)" valueReference="1131" description="Time derivative of v.n43.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1131"/>
    </ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="v.n43.ry" valueReference="1132" description="Velocity of DOF n43.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="der(v.n43.ry)" valueReference="1133" description="Time derivative of v.n43.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1133"/>
    </ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="v.n43.rz" valueReference="1134" description="Velocity of DOF n43.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="der(v.n43.rz)" valueReference="1135" description="Time derivative of v.n43.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1135"/>
    </ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="v.n44.ux" valueReference="1136" description="Velocity of DOF n44.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="der(v.n44.ux)" valueReference="1137" description="Time derivative of v.n44.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1137"/>
    </ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="v.n44.uy" valueReference="1138" description="Velocity of DOF n44.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="der(v.n44.uy)" valueReference="1139" description="Time derivative of v.n44.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1139"/>
    </ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="v.n44.uz" valueReference="1140" description="Velocity of DOF n44.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="der(v.n44.uz)" valueReference="1141" description="Time derivative of v.n44.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1141"/>
    </ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="v.n44.rx" valueReference="1142" description="Velocity of DOF n44.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="der(v.n44.rx)" valueReference="1143" description="Time derivative of v.n44.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1143"/>
    </ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="v.n44.ry" valueReference="1144" description="Velocity of DOF n44.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="der(v.n44.ry)" valueReference="1145" description="Time derivative of v.n44.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1145"/>
    </ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="v.n44.rz" valueReference="1146" description="Velocity of DOF n44.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="der(v.n44.rz)" valueReference="1147" description="Time derivative of v.n44.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1147"/>
    </ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="v.n45.ux" valueReference="1148" description="Velocity of DOF n45.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="der(v.n45.ux)" valueReference="1149" description="Time derivative of v.n45.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1149"/>
    </ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="v.n45.uy" valueReference="1150" description="Velocity of DOF n45.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="der(v.n45.uy)" valueReference="1151" description="Time derivative of v.n45.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1151"/>
    </ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="v.n45.uz" valueReference="1152" description="Velocity of DOF n45.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="der(v.n45.uz)" valueReference="1153" description="Time derivative of v.n45.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1153"/>
    </ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="v.n45.rx" valueReference="1154" description="Velocity of DOF n45.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="der(v.n45.rx)" valueReference="1155" description="Time derivative of v.n45.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1155"/>
    </ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="v.n45.ry" valueReference="1156" description="Velocity of DOF n45.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="der(v.n45.ry)" valueReference="1157" description="Time derivative of v.n45.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1157"/>
    </ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="v.n45.rz" valueReference="1158" description="Velocity of DOF n45.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="der(v.n45.rz)" valueReference="1159" description="Time derivative of v.n45.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1159"/>
    </ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="v.n46.ux" valueReference="1160" description="Velocity of DOF n46.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="der(v.n46.ux)" valueReference="1161" description="Time derivative of v.n46.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1161"/>
    </ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="v.n46.uy" valueReference="1162" description="Velocity of DOF n46.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="der(v.n46.uy)" valueReference="1163" description="Time derivative of v.n46.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1163"/>
    </ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="v.n46.uz" valueReference="1164" description="Velocity of DOF n46.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="der(v.n46.uz)" valueReference="1165" description="Time derivative of v.n46.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1165"/>
    </ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="v.n46.rx" valueReference="1166" description="Velocity of DOF n46.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="der(v.n46.rx)" valueReference="1167" description="Time derivative of v.n46.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1167"/>
    </ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="v.n46.ry" valueReference="1168" description="Velocity of DOF n46.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="der(v.n46.ry)" valueReference="1169" description="Time derivative of v.n46.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1169"/>
    </ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="v.n46.rz" valueReference="1170" description="Velocity of DOF n46.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="der(v.n46.rz)" valueReference="1171" description="Time derivative of v.n46.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1171"/>
    </ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="v.n47.ux" valueReference="1172" description="Velocity of DOF n47.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="der(v.n47.ux)" valueReference="1173" description="Time derivative of v.n47.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1173"/>
    </ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="v.n47.uy" valueReference="1174" description="Velocity of DOF n47.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="der(v.n47.uy)" valueReference="1175" description="Time derivative of v.n47.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1175"/>
    </ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="v.n47.uz" valueReference="1176" description="Velocity of DOF n47.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="der(v.n47.uz)" valueReference="1177" description="Time derivative of v.n47.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1177"/>
    </ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="v.n47.rx" valueReference="1178" description="Velocity of DOF n47.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="der(v.n47.rx)" valueReference="1179" description="Time derivative of v.n47.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1179"/>
    </ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="v.n47.ry" valueReference="1180" description="Velocity of DOF n47.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="der(v.n47.ry)" valueReference="1181" description="Time derivative of v.n47.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1181"/>
    </ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="v.n47.rz" valueReference="1182" description="Velocity of DOF n47.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="der(v.n47.rz)" valueReference="1183" description="Time derivative of v.n47.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1183"/>
    </ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="v.n48.ux" valueReference="1184" description="Velocity of DOF n48.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="der(v.n48.ux)" valueReference="1185" description="Time derivative of v.n48.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1185"/>
    </ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="v.n48.uy" valueReference="1186" description="Velocity of DOF n48.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="der(v.n48.uy)" valueReference="1187" description="Time derivative of v.n48.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1187"/>
    </ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="v.n48.uz" valueReference="1188" description="Velocity of DOF n48.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="der(v.n48.uz)" valueReference="1189" description="Time derivative of v.n48.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1189"/>
    </ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="v.n48.rx" valueReference="1190" description="Velocity of DOF n48.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="der(v.n48.rx)" valueReference="1191" description="Time derivative of v.n48.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1191"/>
    </ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="v.n48.ry" valueReference="1192" description="Velocity of DOF n48.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="der(v.n48.ry)" valueReference="1193" description="Time derivative of v.n48.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1193"/>
    </ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="v.n48.rz" valueReference="1194" description="Velocity of DOF n48.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="der(v.n48.rz)" valueReference="1195" description="Time derivative of v.n48.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1195"/>
    </ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="n0.x0" valueReference="1196" description="Reference position of port n0 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="n0.y0" valueReference="1197" description="Reference position of port n0 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="n0.z0" valueReference="1198" description="Reference position of port n0 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="n0.fx" valueReference="1199" description="Force applied at node n0 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="n0.fy" valueReference="1200" description="Force applied at node n0 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="n0.fz" valueReference="1201" description="Force applied at node n0 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="n0.mx" valueReference="1202" description="Moment applied at node n0 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="n0.my" valueReference="1203" description="Moment applied at node n0 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="n0.mz" valueReference="1204" description="Moment applied at node n0 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="n0.x" valueReference="1205" description="Displacement of node n0 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="n0.y" valueReference="1206" description="Displacement of node n0 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="n0.z" valueReference="1207" description="Displacement of node n0 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="n0.rx" valueReference="1208" description="Rotation of node n0 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="n0.ry" valueReference="1209" description="Rotation of node n0 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="n0.rz" valueReference="1210" description="Rotation of node n0 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="n0.vx" valueReference="1211" description="Velocity of node n0 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="n0.vy" valueReference="1212" description="Velocity of node n0 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="n0.vz" valueReference="1213" description="Velocity of node n0 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="n0.wx" valueReference="1214" description="Angular velocity of node n0 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="n0.wy" valueReference="1215" description="Angular velocity of node n0 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="n0.wz" valueReference="1216" description="Angular velocity of node n0 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="n1.x0" valueReference="1217" description="Reference position of port n1 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="n1.y0" valueReference="1218" description="Reference position of port n1 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="n1.z0" valueReference="1219" description="Reference position of port n1 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="n1.fx" valueReference="1220" description="Force applied at node n1 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="n1.fy" valueReference="1221" description="Force applied at node n1 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="n1.fz" valueReference="1222" description="Force applied at node n1 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="n1.mx" valueReference="1223" description="Moment applied at node n1 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="n1.my" valueReference="1224" description="Moment applied at node n1 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="n1.mz" valueReference="1225" description="Moment applied at node n1 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="n1.x" valueReference="1226" description="Displacement of node n1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="n1.y" valueReference="1227" description="Displacement of node n1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="n1.z" valueReference="1228" description="Displacement of node n1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="n1.rx" valueReference="1229" description="Rotation of node n1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="n1.ry" valueReference="1230" description="Rotation of node n1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="n1.rz" valueReference="1231" description="Rotation of node n1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="n1.vx" valueReference="1232" description="Velocity of node n1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="n1.vy" valueReference="1233" description="Velocity of node n1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="n1.vz" valueReference="1234" description="Velocity of node n1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="n1.wx" valueReference="1235" description="Angular velocity of node n1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="n1.wy" valueReference="1236" description="Angular velocity of node n1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="n1.wz" valueReference="1237" description="Angular velocity of node n1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="n2.x0" valueReference="1238" description="Reference position of port n2 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="n2.y0" valueReference="1239" description="Reference position of port n2 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="n2.z0" valueReference="1240" description="Reference position of port n2 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="n2.fx" valueReference="1241" description="Force applied at node n2 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="n2.fy" valueReference="1242" description="Force applied at node n2 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="n2.fz" valueReference="1243" description="Force applied at node n2 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="n2.mx" valueReference="1244" description="Moment applied at node n2 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="n2.my" valueReference="1245" description="Moment applied at node n2 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="n2.mz" valueReference="1246" description="Moment applied at node n2 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="n2.x" valueReference="1247" description="Displacement of node n2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="n2.y" valueReference="1248" description="Displacement of node n2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="n2.z" valueReference="1249" description="Displacement of node n2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="n2.rx" valueReference="1250" description="Rotation of node n2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="n2.ry" valueReference="1251" description="Rotation of node n2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1253 -->
    <ScalarVariable name="n2.rz" valueReference="1252" description="Rotation of node n2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1254 -->
    <ScalarVariable name="n2.vx" valueReference="1253" description="Velocity of node n2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1255 -->
    <ScalarVariable name="n2.vy" valueReference="1254" description="Velocity of node n2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1256 -->
    <ScalarVariable name="n2.vz" valueReference="1255" description="Velocity of node n2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1257 -->
    <ScalarVariable name="n2.wx" valueReference="1256" description="Angular velocity of node n2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1258 -->
    <ScalarVariable name="n2.wy" valueReference="1257" description="Angular velocity of node n2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1259 -->
    <ScalarVariable name="n2.wz" valueReference="1258" description="Angular velocity of node n2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1260 -->
    <ScalarVariable name="n3.x0" valueReference="1259" description="Reference position of port n3 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1261 -->
    <ScalarVariable name="n3.y0" valueReference="1260" description="Reference position of port n3 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1262 -->
    <ScalarVariable name="n3.z0" valueReference="1261" description="Reference position of port n3 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1263 -->
    <ScalarVariable name="n3.fx" valueReference="1262" description="Force applied at node n3 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1264 -->
    <ScalarVariable name="n3.fy" valueReference="1263" description="Force applied at node n3 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1265 -->
    <ScalarVariable name="n3.fz" valueReference="1264" description="Force applied at node n3 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1266 -->
    <ScalarVariable name="n3.mx" valueReference="1265" description="Moment applied at node n3 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1267 -->
    <ScalarVariable name="n3.my" valueReference="1266" description="Moment applied at node n3 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1268 -->
    <ScalarVariable name="n3.mz" valueReference="1267" description="Moment applied at node n3 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1269 -->
    <ScalarVariable name="n3.x" valueReference="1268" description="Displacement of node n3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1270 -->
    <ScalarVariable name="n3.y" valueReference="1269" description="Displacement of node n3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1271 -->
    <ScalarVariable name="n3.z" valueReference="1270" description="Displacement of node n3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1272 -->
    <ScalarVariable name="n3.rx" valueReference="1271" description="Rotation of node n3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1273 -->
    <ScalarVariable name="n3.ry" valueReference="1272" description="Rotation of node n3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1274 -->
    <ScalarVariable name="n3.rz" valueReference="1273" description="Rotation of node n3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1275 -->
    <ScalarVariable name="n3.vx" valueReference="1274" description="Velocity of node n3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1276 -->
    <ScalarVariable name="n3.vy" valueReference="1275" description="Velocity of node n3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1277 -->
    <ScalarVariable name="n3.vz" valueReference="1276" description="Velocity of node n3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1278 -->
    <ScalarVariable name="n3.wx" valueReference="1277" description="Angular velocity of node n3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1279 -->
    <ScalarVariable name="n3.wy" valueReference="1278" description="Angular velocity of node n3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1280 -->
    <ScalarVariable name="n3.wz" valueReference="1279" description="Angular velocity of node n3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1281 -->
    <ScalarVariable name="n4.x0" valueReference="1280" description="Reference position of port n4 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1282 -->
    <ScalarVariable name="n4.y0" valueReference="1281" description="Reference position of port n4 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1283 -->
    <ScalarVariable name="n4.z0" valueReference="1282" description="Reference position of port n4 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1284 -->
    <ScalarVariable name="n4.fx" valueReference="1283" description="Force applied at node n4 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1285 -->
    <ScalarVariable name="n4.fy" valueReference="1284" description="Force applied at node n4 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1286 -->
    <ScalarVariable name="n4.fz" valueReference="1285" description="Force applied at node n4 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1287 -->
    <ScalarVariable name="n4.mx" valueReference="1286" description="Moment applied at node n4 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1288 -->
    <ScalarVariable name="n4.my" valueReference="1287" description="Moment applied at node n4 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1289 -->
    <ScalarVariable name="n4.mz" valueReference="1288" description="Moment applied at node n4 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1290 -->
    <ScalarVariable name="n4.x" valueReference="1289" description="Displacement of node n4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1291 -->
    <ScalarVariable name="n4.y" valueReference="1290" description="Displacement of node n4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1292 -->
    <ScalarVariable name="n4.z" valueReference="1291" description="Displacement of node n4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1293 -->
    <ScalarVariable name="n4.rx" valueReference="1292" description="Rotation of node n4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1294 -->
    <ScalarVariable name="n4.ry" valueReference="1293" description="Rotation of node n4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1295 -->
    <ScalarVariable name="n4.rz" valueReference="1294" description="Rotation of node n4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1296 -->
    <ScalarVariable name="n4.vx" valueReference="1295" description="Velocity of node n4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1297 -->
    <ScalarVariable name="n4.vy" valueReference="1296" description="Velocity of node n4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1298 -->
    <ScalarVariable name="n4.vz" valueReference="1297" description="Velocity of node n4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1299 -->
    <ScalarVariable name="n4.wx" valueReference="1298" description="Angular velocity of node n4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1300 -->
    <ScalarVariable name="n4.wy" valueReference="1299" description="Angular velocity of node n4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1301 -->
    <ScalarVariable name="n4.wz" valueReference="1300" description="Angular velocity of node n4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1302 -->
    <ScalarVariable name="n5.x0" valueReference="1301" description="Reference position of port n5 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1303 -->
    <ScalarVariable name="n5.y0" valueReference="1302" description="Reference position of port n5 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1304 -->
    <ScalarVariable name="n5.z0" valueReference="1303" description="Reference position of port n5 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1305 -->
    <ScalarVariable name="n5.fx" valueReference="1304" description="Force applied at node n5 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1306 -->
    <ScalarVariable name="n5.fy" valueReference="1305" description="Force applied at node n5 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1307 -->
    <ScalarVariable name="n5.fz" valueReference="1306" description="Force applied at node n5 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1308 -->
    <ScalarVariable name="n5.mx" valueReference="1307" description="Moment applied at node n5 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1309 -->
    <ScalarVariable name="n5.my" valueReference="1308" description="Moment applied at node n5 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1310 -->
    <ScalarVariable name="n5.mz" valueReference="1309" description="Moment applied at node n5 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1311 -->
    <ScalarVariable name="n5.x" valueReference="1310" description="Displacement of node n5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1312 -->
    <ScalarVariable name="n5.y" valueReference="1311" description="Displacement of node n5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1313 -->
    <ScalarVariable name="n5.z" valueReference="1312" description="Displacement of node n5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1314 -->
    <ScalarVariable name="n5.rx" valueReference="1313" description="Rotation of node n5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1315 -->
    <ScalarVariable name="n5.ry" valueReference="1314" description="Rotation of node n5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1316 -->
    <ScalarVariable name="n5.rz" valueReference="1315" description="Rotation of node n5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1317 -->
    <ScalarVariable name="n5.vx" valueReference="1316" description="Velocity of node n5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1318 -->
    <ScalarVariable name="n5.vy" valueReference="1317" description="Velocity of node n5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1319 -->
    <ScalarVariable name="n5.vz" valueReference="1318" description="Velocity of node n5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1320 -->
    <ScalarVariable name="n5.wx" valueReference="1319" description="Angular velocity of node n5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1321 -->
    <ScalarVariable name="n5.wy" valueReference="1320" description="Angular velocity of node n5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1322 -->
    <ScalarVariable name="n5.wz" valueReference="1321" description="Angular velocity of node n5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1323 -->
    <ScalarVariable name="n6.x0" valueReference="1322" description="Reference position of port n6 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1324 -->
    <ScalarVariable name="n6.y0" valueReference="1323" description="Reference position of port n6 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1325 -->
    <ScalarVariable name="n6.z0" valueReference="1324" description="Reference position of port n6 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1326 -->
    <ScalarVariable name="n6.fx" valueReference="1325" description="Force applied at node n6 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1327 -->
    <ScalarVariable name="n6.fy" valueReference="1326" description="Force applied at node n6 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1328 -->
    <ScalarVariable name="n6.fz" valueReference="1327" description="Force applied at node n6 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1329 -->
    <ScalarVariable name="n6.mx" valueReference="1328" description="Moment applied at node n6 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1330 -->
    <ScalarVariable name="n6.my" valueReference="1329" description="Moment applied at node n6 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1331 -->
    <ScalarVariable name="n6.mz" valueReference="1330" description="Moment applied at node n6 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1332 -->
    <ScalarVariable name="n6.x" valueReference="1331" description="Displacement of node n6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1333 -->
    <ScalarVariable name="n6.y" valueReference="1332" description="Displacement of node n6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1334 -->
    <ScalarVariable name="n6.z" valueReference="1333" description="Displacement of node n6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1335 -->
    <ScalarVariable name="n6.rx" valueReference="1334" description="Rotation of node n6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1336 -->
    <ScalarVariable name="n6.ry" valueReference="1335" description="Rotation of node n6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1337 -->
    <ScalarVariable name="n6.rz" valueReference="1336" description="Rotation of node n6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1338 -->
    <ScalarVariable name="n6.vx" valueReference="1337" description="Velocity of node n6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1339 -->
    <ScalarVariable name="n6.vy" valueReference="1338" description="Velocity of node n6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1340 -->
    <ScalarVariable name="n6.vz" valueReference="1339" description="Velocity of node n6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1341 -->
    <ScalarVariable name="n6.wx" valueReference="1340" description="Angular velocity of node n6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1342 -->
    <ScalarVariable name="n6.wy" valueReference="1341" description="Angular velocity of node n6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1343 -->
    <ScalarVariable name="n6.wz" valueReference="1342" description="Angular velocity of node n6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1344 -->
    <ScalarVariable name="n7.x0" valueReference="1343" description="Reference position of port n7 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1345 -->
    <ScalarVariable name="n7.y0" valueReference="1344" description="Reference position of port n7 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1346 -->
    <ScalarVariable name="n7.z0" valueReference="1345" description="Reference position of port n7 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1347 -->
    <ScalarVariable name="n7.fx" valueReference="1346" description="Force applied at node n7 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1348 -->
    <ScalarVariable name="n7.fy" valueReference="1347" description="Force applied at node n7 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1349 -->
    <ScalarVariable name="n7.fz" valueReference="1348" description="Force applied at node n7 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1350 -->
    <ScalarVariable name="n7.mx" valueReference="1349" description="Moment applied at node n7 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1351 -->
    <ScalarVariable name="n7.my" valueReference="1350" description="Moment applied at node n7 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1352 -->
    <ScalarVariable name="n7.mz" valueReference="1351" description="Moment applied at node n7 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1353 -->
    <ScalarVariable name="n7.x" valueReference="1352" description="Displacement of node n7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1354 -->
    <ScalarVariable name="n7.y" valueReference="1353" description="Displacement of node n7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1355 -->
    <ScalarVariable name="n7.z" valueReference="1354" description="Displacement of node n7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1356 -->
    <ScalarVariable name="n7.rx" valueReference="1355" description="Rotation of node n7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1357 -->
    <ScalarVariable name="n7.ry" valueReference="1356" description="Rotation of node n7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1358 -->
    <ScalarVariable name="n7.rz" valueReference="1357" description="Rotation of node n7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1359 -->
    <ScalarVariable name="n7.vx" valueReference="1358" description="Velocity of node n7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1360 -->
    <ScalarVariable name="n7.vy" valueReference="1359" description="Velocity of node n7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1361 -->
    <ScalarVariable name="n7.vz" valueReference="1360" description="Velocity of node n7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1362 -->
    <ScalarVariable name="n7.wx" valueReference="1361" description="Angular velocity of node n7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1363 -->
    <ScalarVariable name="n7.wy" valueReference="1362" description="Angular velocity of node n7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1364 -->
    <ScalarVariable name="n7.wz" valueReference="1363" description="Angular velocity of node n7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1365 -->
    <ScalarVariable name="n8.x0" valueReference="1364" description="Reference position of port n8 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1366 -->
    <ScalarVariable name="n8.y0" valueReference="1365" description="Reference position of port n8 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1367 -->
    <ScalarVariable name="n8.z0" valueReference="1366" description="Reference position of port n8 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1368 -->
    <ScalarVariable name="n8.fx" valueReference="1367" description="Force applied at node n8 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1369 -->
    <ScalarVariable name="n8.fy" valueReference="1368" description="Force applied at node n8 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1370 -->
    <ScalarVariable name="n8.fz" valueReference="1369" description="Force applied at node n8 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1371 -->
    <ScalarVariable name="n8.mx" valueReference="1370" description="Moment applied at node n8 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1372 -->
    <ScalarVariable name="n8.my" valueReference="1371" description="Moment applied at node n8 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1373 -->
    <ScalarVariable name="n8.mz" valueReference="1372" description="Moment applied at node n8 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1374 -->
    <ScalarVariable name="n8.x" valueReference="1373" description="Displacement of node n8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1375 -->
    <ScalarVariable name="n8.y" valueReference="1374" description="Displacement of node n8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1376 -->
    <ScalarVariable name="n8.z" valueReference="1375" description="Displacement of node n8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1377 -->
    <ScalarVariable name="n8.rx" valueReference="1376" description="Rotation of node n8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1378 -->
    <ScalarVariable name="n8.ry" valueReference="1377" description="Rotation of node n8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1379 -->
    <ScalarVariable name="n8.rz" valueReference="1378" description="Rotation of node n8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1380 -->
    <ScalarVariable name="n8.vx" valueReference="1379" description="Velocity of node n8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1381 -->
    <ScalarVariable name="n8.vy" valueReference="1380" description="Velocity of node n8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1382 -->
    <ScalarVariable name="n8.vz" valueReference="1381" description="Velocity of node n8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1383 -->
    <ScalarVariable name="n8.wx" valueReference="1382" description="Angular velocity of node n8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1384 -->
    <ScalarVariable name="n8.wy" valueReference="1383" description="Angular velocity of node n8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1385 -->
    <ScalarVariable name="n8.wz" valueReference="1384" description="Angular velocity of node n8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1386 -->
    <ScalarVariable name="n9.x0" valueReference="1385" description="Reference position of port n9 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1387 -->
    <ScalarVariable name="n9.y0" valueReference="1386" description="Reference position of port n9 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1388 -->
    <ScalarVariable name="n9.z0" valueReference="1387" description="Reference position of port n9 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1389 -->
    <ScalarVariable name="n9.fx" valueReference="1388" description="Force applied at node n9 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1390 -->
    <ScalarVariable name="n9.fy" valueReference="1389" description="Force applied at node n9 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1391 -->
    <ScalarVariable name="n9.fz" valueReference="1390" description="Force applied at node n9 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1392 -->
    <ScalarVariable name="n9.mx" valueReference="1391" description="Moment applied at node n9 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1393 -->
    <ScalarVariable name="n9.my" valueReference="1392" description="Moment applied at node n9 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1394 -->
    <ScalarVariable name="n9.mz" valueReference="1393" description="Moment applied at node n9 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1395 -->
    <ScalarVariable name="n9.x" valueReference="1394" description="Displacement of node n9 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1396 -->
    <ScalarVariable name="n9.y" valueReference="1395" description="Displacement of node n9 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1397 -->
    <ScalarVariable name="n9.z" valueReference="1396" description="Displacement of node n9 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1398 -->
    <ScalarVariable name="n9.rx" valueReference="1397" description="Rotation of node n9 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1399 -->
    <ScalarVariable name="n9.ry" valueReference="1398" description="Rotation of node n9 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1400 -->
    <ScalarVariable name="n9.rz" valueReference="1399" description="Rotation of node n9 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1401 -->
    <ScalarVariable name="n9.vx" valueReference="1400" description="Velocity of node n9 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1402 -->
    <ScalarVariable name="n9.vy" valueReference="1401" description="Velocity of node n9 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1403 -->
    <ScalarVariable name="n9.vz" valueReference="1402" description="Velocity of node n9 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1404 -->
    <ScalarVariable name="n9.wx" valueReference="1403" description="Angular velocity of node n9 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1405 -->
    <ScalarVariable name="n9.wy" valueReference="1404" description="Angular velocity of node n9 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1406 -->
    <ScalarVariable name="n9.wz" valueReference="1405" description="Angular velocity of node n9 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1407 -->
    <ScalarVariable name="n10.x0" valueReference="1406" description="Reference position of port n10 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1408 -->
    <ScalarVariable name="n10.y0" valueReference="1407" description="Reference position of port n10 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1409 -->
    <ScalarVariable name="n10.z0" valueReference="1408" description="Reference position of port n10 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1410 -->
    <ScalarVariable name="n10.fx" valueReference="1409" description="Force applied at node n10 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1411 -->
    <ScalarVariable name="n10.fy" valueReference="1410" description="Force applied at node n10 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1412 -->
    <ScalarVariable name="n10.fz" valueReference="1411" description="Force applied at node n10 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1413 -->
    <ScalarVariable name="n10.mx" valueReference="1412" description="Moment applied at node n10 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1414 -->
    <ScalarVariable name="n10.my" valueReference="1413" description="Moment applied at node n10 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1415 -->
    <ScalarVariable name="n10.mz" valueReference="1414" description="Moment applied at node n10 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1416 -->
    <ScalarVariable name="n10.x" valueReference="1415" description="Displacement of node n10 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1417 -->
    <ScalarVariable name="n10.y" valueReference="1416" description="Displacement of node n10 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1418 -->
    <ScalarVariable name="n10.z" valueReference="1417" description="Displacement of node n10 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1419 -->
    <ScalarVariable name="n10.rx" valueReference="1418" description="Rotation of node n10 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1420 -->
    <ScalarVariable name="n10.ry" valueReference="1419" description="Rotation of node n10 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1421 -->
    <ScalarVariable name="n10.rz" valueReference="1420" description="Rotation of node n10 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1422 -->
    <ScalarVariable name="n10.vx" valueReference="1421" description="Velocity of node n10 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1423 -->
    <ScalarVariable name="n10.vy" valueReference="1422" description="Velocity of node n10 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1424 -->
    <ScalarVariable name="n10.vz" valueReference="1423" description="Velocity of node n10 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1425 -->
    <ScalarVariable name="n10.wx" valueReference="1424" description="Angular velocity of node n10 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1426 -->
    <ScalarVariable name="n10.wy" valueReference="1425" description="Angular velocity of node n10 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1427 -->
    <ScalarVariable name="n10.wz" valueReference="1426" description="Angular velocity of node n10 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1428 -->
    <ScalarVariable name="n11.x0" valueReference="1427" description="Reference position of port n11 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1429 -->
    <ScalarVariable name="n11.y0" valueReference="1428" description="Reference position of port n11 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1430 -->
    <ScalarVariable name="n11.z0" valueReference="1429" description="Reference position of port n11 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1431 -->
    <ScalarVariable name="n11.fx" valueReference="1430" description="Force applied at node n11 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1432 -->
    <ScalarVariable name="n11.fy" valueReference="1431" description="Force applied at node n11 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1433 -->
    <ScalarVariable name="n11.fz" valueReference="1432" description="Force applied at node n11 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1434 -->
    <ScalarVariable name="n11.mx" valueReference="1433" description="Moment applied at node n11 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1435 -->
    <ScalarVariable name="n11.my" valueReference="1434" description="Moment applied at node n11 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1436 -->
    <ScalarVariable name="n11.mz" valueReference="1435" description="Moment applied at node n11 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1437 -->
    <ScalarVariable name="n11.x" valueReference="1436" description="Displacement of node n11 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1438 -->
    <ScalarVariable name="n11.y" valueReference="1437" description="Displacement of node n11 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1439 -->
    <ScalarVariable name="n11.z" valueReference="1438" description="Displacement of node n11 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1440 -->
    <ScalarVariable name="n11.rx" valueReference="1439" description="Rotation of node n11 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1441 -->
    <ScalarVariable name="n11.ry" valueReference="1440" description="Rotation of node n11 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1442 -->
    <ScalarVariable name="n11.rz" valueReference="1441" description="Rotation of node n11 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1443 -->
    <ScalarVariable name="n11.vx" valueReference="1442" description="Velocity of node n11 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1444 -->
    <ScalarVariable name="n11.vy" valueReference="1443" description="Velocity of node n11 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1445 -->
    <ScalarVariable name="n11.vz" valueReference="1444" description="Velocity of node n11 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1446 -->
    <ScalarVariable name="n11.wx" valueReference="1445" description="Angular velocity of node n11 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1447 -->
    <ScalarVariable name="n11.wy" valueReference="1446" description="Angular velocity of node n11 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1448 -->
    <ScalarVariable name="n11.wz" valueReference="1447" description="Angular velocity of node n11 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1449 -->
    <ScalarVariable name="n12.x0" valueReference="1448" description="Reference position of port n12 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1450 -->
    <ScalarVariable name="n12.y0" valueReference="1449" description="Reference position of port n12 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1451 -->
    <ScalarVariable name="n12.z0" valueReference="1450" description="Reference position of port n12 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1452 -->
    <ScalarVariable name="n12.fx" valueReference="1451" description="Force applied at node n12 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1453 -->
    <ScalarVariable name="n12.fy" valueReference="1452" description="Force applied at node n12 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1454 -->
    <ScalarVariable name="n12.fz" valueReference="1453" description="Force applied at node n12 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1455 -->
    <ScalarVariable name="n12.mx" valueReference="1454" description="Moment applied at node n12 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1456 -->
    <ScalarVariable name="n12.my" valueReference="1455" description="Moment applied at node n12 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1457 -->
    <ScalarVariable name="n12.mz" valueReference="1456" description="Moment applied at node n12 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1458 -->
    <ScalarVariable name="n12.x" valueReference="1457" description="Displacement of node n12 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1459 -->
    <ScalarVariable name="n12.y" valueReference="1458" description="Displacement of node n12 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1460 -->
    <ScalarVariable name="n12.z" valueReference="1459" description="Displacement of node n12 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1461 -->
    <ScalarVariable name="n12.rx" valueReference="1460" description="Rotation of node n12 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1462 -->
    <ScalarVariable name="n12.ry" valueReference="1461" description="Rotation of node n12 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1463 -->
    <ScalarVariable name="n12.rz" valueReference="1462" description="Rotation of node n12 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1464 -->
    <ScalarVariable name="n12.vx" valueReference="1463" description="Velocity of node n12 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1465 -->
    <ScalarVariable name="n12.vy" valueReference="1464" description="Velocity of node n12 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1466 -->
    <ScalarVariable name="n12.vz" valueReference="1465" description="Velocity of node n12 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1467 -->
    <ScalarVariable name="n12.wx" valueReference="1466" description="Angular velocity of node n12 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1468 -->
    <ScalarVariable name="n12.wy" valueReference="1467" description="Angular velocity of node n12 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1469 -->
    <ScalarVariable name="n12.wz" valueReference="1468" description="Angular velocity of node n12 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1470 -->
    <ScalarVariable name="n13.x0" valueReference="1469" description="Reference position of port n13 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1471 -->
    <ScalarVariable name="n13.y0" valueReference="1470" description="Reference position of port n13 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1472 -->
    <ScalarVariable name="n13.z0" valueReference="1471" description="Reference position of port n13 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1473 -->
    <ScalarVariable name="n13.fx" valueReference="1472" description="Force applied at node n13 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1474 -->
    <ScalarVariable name="n13.fy" valueReference="1473" description="Force applied at node n13 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1475 -->
    <ScalarVariable name="n13.fz" valueReference="1474" description="Force applied at node n13 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1476 -->
    <ScalarVariable name="n13.mx" valueReference="1475" description="Moment applied at node n13 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1477 -->
    <ScalarVariable name="n13.my" valueReference="1476" description="Moment applied at node n13 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1478 -->
    <ScalarVariable name="n13.mz" valueReference="1477" description="Moment applied at node n13 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1479 -->
    <ScalarVariable name="n13.x" valueReference="1478" description="Displacement of node n13 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1480 -->
    <ScalarVariable name="n13.y" valueReference="1479" description="Displacement of node n13 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1481 -->
    <ScalarVariable name="n13.z" valueReference="1480" description="Displacement of node n13 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1482 -->
    <ScalarVariable name="n13.rx" valueReference="1481" description="Rotation of node n13 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1483 -->
    <ScalarVariable name="n13.ry" valueReference="1482" description="Rotation of node n13 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1484 -->
    <ScalarVariable name="n13.rz" valueReference="1483" description="Rotation of node n13 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1485 -->
    <ScalarVariable name="n13.vx" valueReference="1484" description="Velocity of node n13 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1486 -->
    <ScalarVariable name="n13.vy" valueReference="1485" description="Velocity of node n13 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1487 -->
    <ScalarVariable name="n13.vz" valueReference="1486" description="Velocity of node n13 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1488 -->
    <ScalarVariable name="n13.wx" valueReference="1487" description="Angular velocity of node n13 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1489 -->
    <ScalarVariable name="n13.wy" valueReference="1488" description="Angular velocity of node n13 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1490 -->
    <ScalarVariable name="n13.wz" valueReference="1489" description="Angular velocity of node n13 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1491 -->
    <ScalarVariable name="n14.x0" valueReference="1490" description="Reference position of port n14 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1492 -->
    <ScalarVariable name="n14.y0" valueReference="1491" description="Reference position of port n14 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1493 -->
    <ScalarVariable name="n14.z0" valueReference="1492" description="Reference position of port n14 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1494 -->
    <ScalarVariable name="n14.fx" valueReference="1493" description="Force applied at node n14 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1495 -->
    <ScalarVariable name="n14.fy" valueReference="1494" description="Force applied at node n14 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1496 -->
    <ScalarVariable name="n14.fz" valueReference="1495" description="Force applied at node n14 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1497 -->
    <ScalarVariable name="n14.mx" valueReference="1496" description="Moment applied at node n14 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1498 -->
    <ScalarVariable name="n14.my" valueReference="1497" description="Moment applied at node n14 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1499 -->
    <ScalarVariable name="n14.mz" valueReference="1498" description="Moment applied at node n14 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1500 -->
    <ScalarVariable name="n14.x" valueReference="1499" description="Displacement of node n14 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1501 -->
    <ScalarVariable name="n14.y" valueReference="1500" description="Displacement of node n14 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1502 -->
    <ScalarVariable name="n14.z" valueReference="1501" description="Displacement of node n14 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1503 -->
    <ScalarVariable name="n14.rx" valueReference="1502" description="Rotation of node n14 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1504 -->
    <ScalarVariable name="n14.ry" valueReference="1503" description="Rotation of node n14 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1505 -->
    <ScalarVariable name="n14.rz" valueReference="1504" description="Rotation of node n14 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1506 -->
    <ScalarVariable name="n14.vx" valueReference="1505" description="Velocity of node n14 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1507 -->
    <ScalarVariable name="n14.vy" valueReference="1506" description="Velocity of node n14 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1508 -->
    <ScalarVariable name="n14.vz" valueReference="1507" description="Velocity of node n14 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1509 -->
    <ScalarVariable name="n14.wx" valueReference="1508" description="Angular velocity of node n14 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1510 -->
    <ScalarVariable name="n14.wy" valueReference="1509" description="Angular velocity of node n14 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1511 -->
    <ScalarVariable name="n14.wz" valueReference="1510" description="Angular velocity of node n14 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1512 -->
    <ScalarVariable name="n15.x0" valueReference="1511" description="Reference position of port n15 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1513 -->
    <ScalarVariable name="n15.y0" valueReference="1512" description="Reference position of port n15 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1514 -->
    <ScalarVariable name="n15.z0" valueReference="1513" description="Reference position of port n15 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1515 -->
    <ScalarVariable name="n15.fx" valueReference="1514" description="Force applied at node n15 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1516 -->
    <ScalarVariable name="n15.fy" valueReference="1515" description="Force applied at node n15 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1517 -->
    <ScalarVariable name="n15.fz" valueReference="1516" description="Force applied at node n15 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1518 -->
    <ScalarVariable name="n15.mx" valueReference="1517" description="Moment applied at node n15 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1519 -->
    <ScalarVariable name="n15.my" valueReference="1518" description="Moment applied at node n15 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1520 -->
    <ScalarVariable name="n15.mz" valueReference="1519" description="Moment applied at node n15 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1521 -->
    <ScalarVariable name="n15.x" valueReference="1520" description="Displacement of node n15 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1522 -->
    <ScalarVariable name="n15.y" valueReference="1521" description="Displacement of node n15 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1523 -->
    <ScalarVariable name="n15.z" valueReference="1522" description="Displacement of node n15 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1524 -->
    <ScalarVariable name="n15.rx" valueReference="1523" description="Rotation of node n15 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1525 -->
    <ScalarVariable name="n15.ry" valueReference="1524" description="Rotation of node n15 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1526 -->
    <ScalarVariable name="n15.rz" valueReference="1525" description="Rotation of node n15 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1527 -->
    <ScalarVariable name="n15.vx" valueReference="1526" description="Velocity of node n15 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1528 -->
    <ScalarVariable name="n15.vy" valueReference="1527" description="Velocity of node n15 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1529 -->
    <ScalarVariable name="n15.vz" valueReference="1528" description="Velocity of node n15 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1530 -->
    <ScalarVariable name="n15.wx" valueReference="1529" description="Angular velocity of node n15 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1531 -->
    <ScalarVariable name="n15.wy" valueReference="1530" description="Angular velocity of node n15 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1532 -->
    <ScalarVariable name="n15.wz" valueReference="1531" description="Angular velocity of node n15 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1533 -->
    <ScalarVariable name="n16.x0" valueReference="1532" description="Reference position of port n16 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1534 -->
    <ScalarVariable name="n16.y0" valueReference="1533" description="Reference position of port n16 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1535 -->
    <ScalarVariable name="n16.z0" valueReference="1534" description="Reference position of port n16 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1536 -->
    <ScalarVariable name="n16.fx" valueReference="1535" description="Force applied at node n16 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1537 -->
    <ScalarVariable name="n16.fy" valueReference="1536" description="Force applied at node n16 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1538 -->
    <ScalarVariable name="n16.fz" valueReference="1537" description="Force applied at node n16 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1539 -->
    <ScalarVariable name="n16.mx" valueReference="1538" description="Moment applied at node n16 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1540 -->
    <ScalarVariable name="n16.my" valueReference="1539" description="Moment applied at node n16 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1541 -->
    <ScalarVariable name="n16.mz" valueReference="1540" description="Moment applied at node n16 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1542 -->
    <ScalarVariable name="n16.x" valueReference="1541" description="Displacement of node n16 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1543 -->
    <ScalarVariable name="n16.y" valueReference="1542" description="Displacement of node n16 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1544 -->
    <ScalarVariable name="n16.z" valueReference="1543" description="Displacement of node n16 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1545 -->
    <ScalarVariable name="n16.rx" valueReference="1544" description="Rotation of node n16 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1546 -->
    <ScalarVariable name="n16.ry" valueReference="1545" description="Rotation of node n16 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1547 -->
    <ScalarVariable name="n16.rz" valueReference="1546" description="Rotation of node n16 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1548 -->
    <ScalarVariable name="n16.vx" valueReference="1547" description="Velocity of node n16 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1549 -->
    <ScalarVariable name="n16.vy" valueReference="1548" description="Velocity of node n16 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1550 -->
    <ScalarVariable name="n16.vz" valueReference="1549" description="Velocity of node n16 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1551 -->
    <ScalarVariable name="n16.wx" valueReference="1550" description="Angular velocity of node n16 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1552 -->
    <ScalarVariable name="n16.wy" valueReference="1551" description="Angular velocity of node n16 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1553 -->
    <ScalarVariable name="n16.wz" valueReference="1552" description="Angular velocity of node n16 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1554 -->
    <ScalarVariable name="n17.x0" valueReference="1553" description="Reference position of port n17 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1555 -->
    <ScalarVariable name="n17.y0" valueReference="1554" description="Reference position of port n17 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1556 -->
    <ScalarVariable name="n17.z0" valueReference="1555" description="Reference position of port n17 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1557 -->
    <ScalarVariable name="n17.fx" valueReference="1556" description="Force applied at node n17 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1558 -->
    <ScalarVariable name="n17.fy" valueReference="1557" description="Force applied at node n17 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1559 -->
    <ScalarVariable name="n17.fz" valueReference="1558" description="Force applied at node n17 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1560 -->
    <ScalarVariable name="n17.mx" valueReference="1559" description="Moment applied at node n17 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1561 -->
    <ScalarVariable name="n17.my" valueReference="1560" description="Moment applied at node n17 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1562 -->
    <ScalarVariable name="n17.mz" valueReference="1561" description="Moment applied at node n17 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1563 -->
    <ScalarVariable name="n17.x" valueReference="1562" description="Displacement of node n17 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1564 -->
    <ScalarVariable name="n17.y" valueReference="1563" description="Displacement of node n17 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1565 -->
    <ScalarVariable name="n17.z" valueReference="1564" description="Displacement of node n17 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1566 -->
    <ScalarVariable name="n17.rx" valueReference="1565" description="Rotation of node n17 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1567 -->
    <ScalarVariable name="n17.ry" valueReference="1566" description="Rotation of node n17 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1568 -->
    <ScalarVariable name="n17.rz" valueReference="1567" description="Rotation of node n17 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1569 -->
    <ScalarVariable name="n17.vx" valueReference="1568" description="Velocity of node n17 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1570 -->
    <ScalarVariable name="n17.vy" valueReference="1569" description="Velocity of node n17 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1571 -->
    <ScalarVariable name="n17.vz" valueReference="1570" description="Velocity of node n17 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1572 -->
    <ScalarVariable name="n17.wx" valueReference="1571" description="Angular velocity of node n17 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1573 -->
    <ScalarVariable name="n17.wy" valueReference="1572" description="Angular velocity of node n17 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1574 -->
    <ScalarVariable name="n17.wz" valueReference="1573" description="Angular velocity of node n17 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1575 -->
    <ScalarVariable name="n18.x0" valueReference="1574" description="Reference position of port n18 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1576 -->
    <ScalarVariable name="n18.y0" valueReference="1575" description="Reference position of port n18 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1577 -->
    <ScalarVariable name="n18.z0" valueReference="1576" description="Reference position of port n18 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1578 -->
    <ScalarVariable name="n18.fx" valueReference="1577" description="Force applied at node n18 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1579 -->
    <ScalarVariable name="n18.fy" valueReference="1578" description="Force applied at node n18 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1580 -->
    <ScalarVariable name="n18.fz" valueReference="1579" description="Force applied at node n18 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1581 -->
    <ScalarVariable name="n18.mx" valueReference="1580" description="Moment applied at node n18 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1582 -->
    <ScalarVariable name="n18.my" valueReference="1581" description="Moment applied at node n18 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1583 -->
    <ScalarVariable name="n18.mz" valueReference="1582" description="Moment applied at node n18 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1584 -->
    <ScalarVariable name="n18.x" valueReference="1583" description="Displacement of node n18 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1585 -->
    <ScalarVariable name="n18.y" valueReference="1584" description="Displacement of node n18 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1586 -->
    <ScalarVariable name="n18.z" valueReference="1585" description="Displacement of node n18 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1587 -->
    <ScalarVariable name="n18.rx" valueReference="1586" description="Rotation of node n18 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1588 -->
    <ScalarVariable name="n18.ry" valueReference="1587" description="Rotation of node n18 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1589 -->
    <ScalarVariable name="n18.rz" valueReference="1588" description="Rotation of node n18 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1590 -->
    <ScalarVariable name="n18.vx" valueReference="1589" description="Velocity of node n18 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1591 -->
    <ScalarVariable name="n18.vy" valueReference="1590" description="Velocity of node n18 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1592 -->
    <ScalarVariable name="n18.vz" valueReference="1591" description="Velocity of node n18 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1593 -->
    <ScalarVariable name="n18.wx" valueReference="1592" description="Angular velocity of node n18 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1594 -->
    <ScalarVariable name="n18.wy" valueReference="1593" description="Angular velocity of node n18 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1595 -->
    <ScalarVariable name="n18.wz" valueReference="1594" description="Angular velocity of node n18 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1596 -->
    <ScalarVariable name="n19.x0" valueReference="1595" description="Reference position of port n19 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1597 -->
    <ScalarVariable name="n19.y0" valueReference="1596" description="Reference position of port n19 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1598 -->
    <ScalarVariable name="n19.z0" valueReference="1597" description="Reference position of port n19 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1599 -->
    <ScalarVariable name="n19.fx" valueReference="1598" description="Force applied at node n19 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1600 -->
    <ScalarVariable name="n19.fy" valueReference="1599" description="Force applied at node n19 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1601 -->
    <ScalarVariable name="n19.fz" valueReference="1600" description="Force applied at node n19 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1602 -->
    <ScalarVariable name="n19.mx" valueReference="1601" description="Moment applied at node n19 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1603 -->
    <ScalarVariable name="n19.my" valueReference="1602" description="Moment applied at node n19 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1604 -->
    <ScalarVariable name="n19.mz" valueReference="1603" description="Moment applied at node n19 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1605 -->
    <ScalarVariable name="n19.x" valueReference="1604" description="Displacement of node n19 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1606 -->
    <ScalarVariable name="n19.y" valueReference="1605" description="Displacement of node n19 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1607 -->
    <ScalarVariable name="n19.z" valueReference="1606" description="Displacement of node n19 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1608 -->
    <ScalarVariable name="n19.rx" valueReference="1607" description="Rotation of node n19 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1609 -->
    <ScalarVariable name="n19.ry" valueReference="1608" description="Rotation of node n19 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1610 -->
    <ScalarVariable name="n19.rz" valueReference="1609" description="Rotation of node n19 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1611 -->
    <ScalarVariable name="n19.vx" valueReference="1610" description="Velocity of node n19 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1612 -->
    <ScalarVariable name="n19.vy" valueReference="1611" description="Velocity of node n19 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1613 -->
    <ScalarVariable name="n19.vz" valueReference="1612" description="Velocity of node n19 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1614 -->
    <ScalarVariable name="n19.wx" valueReference="1613" description="Angular velocity of node n19 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1615 -->
    <ScalarVariable name="n19.wy" valueReference="1614" description="Angular velocity of node n19 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1616 -->
    <ScalarVariable name="n19.wz" valueReference="1615" description="Angular velocity of node n19 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1617 -->
    <ScalarVariable name="n20.x0" valueReference="1616" description="Reference position of port n20 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1618 -->
    <ScalarVariable name="n20.y0" valueReference="1617" description="Reference position of port n20 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1619 -->
    <ScalarVariable name="n20.z0" valueReference="1618" description="Reference position of port n20 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1620 -->
    <ScalarVariable name="n20.fx" valueReference="1619" description="Force applied at node n20 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1621 -->
    <ScalarVariable name="n20.fy" valueReference="1620" description="Force applied at node n20 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1622 -->
    <ScalarVariable name="n20.fz" valueReference="1621" description="Force applied at node n20 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1623 -->
    <ScalarVariable name="n20.mx" valueReference="1622" description="Moment applied at node n20 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1624 -->
    <ScalarVariable name="n20.my" valueReference="1623" description="Moment applied at node n20 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1625 -->
    <ScalarVariable name="n20.mz" valueReference="1624" description="Moment applied at node n20 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1626 -->
    <ScalarVariable name="n20.x" valueReference="1625" description="Displacement of node n20 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1627 -->
    <ScalarVariable name="n20.y" valueReference="1626" description="Displacement of node n20 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1628 -->
    <ScalarVariable name="n20.z" valueReference="1627" description="Displacement of node n20 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1629 -->
    <ScalarVariable name="n20.rx" valueReference="1628" description="Rotation of node n20 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1630 -->
    <ScalarVariable name="n20.ry" valueReference="1629" description="Rotation of node n20 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1631 -->
    <ScalarVariable name="n20.rz" valueReference="1630" description="Rotation of node n20 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1632 -->
    <ScalarVariable name="n20.vx" valueReference="1631" description="Velocity of node n20 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1633 -->
    <ScalarVariable name="n20.vy" valueReference="1632" description="Velocity of node n20 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1634 -->
    <ScalarVariable name="n20.vz" valueReference="1633" description="Velocity of node n20 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1635 -->
    <ScalarVariable name="n20.wx" valueReference="1634" description="Angular velocity of node n20 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1636 -->
    <ScalarVariable name="n20.wy" valueReference="1635" description="Angular velocity of node n20 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1637 -->
    <ScalarVariable name="n20.wz" valueReference="1636" description="Angular velocity of node n20 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1638 -->
    <ScalarVariable name="n21.x0" valueReference="1637" description="Reference position of port n21 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1639 -->
    <ScalarVariable name="n21.y0" valueReference="1638" description="Reference position of port n21 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1640 -->
    <ScalarVariable name="n21.z0" valueReference="1639" description="Reference position of port n21 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1641 -->
    <ScalarVariable name="n21.fx" valueReference="1640" description="Force applied at node n21 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1642 -->
    <ScalarVariable name="n21.fy" valueReference="1641" description="Force applied at node n21 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1643 -->
    <ScalarVariable name="n21.fz" valueReference="1642" description="Force applied at node n21 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1644 -->
    <ScalarVariable name="n21.mx" valueReference="1643" description="Moment applied at node n21 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1645 -->
    <ScalarVariable name="n21.my" valueReference="1644" description="Moment applied at node n21 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1646 -->
    <ScalarVariable name="n21.mz" valueReference="1645" description="Moment applied at node n21 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1647 -->
    <ScalarVariable name="n21.x" valueReference="1646" description="Displacement of node n21 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1648 -->
    <ScalarVariable name="n21.y" valueReference="1647" description="Displacement of node n21 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1649 -->
    <ScalarVariable name="n21.z" valueReference="1648" description="Displacement of node n21 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1650 -->
    <ScalarVariable name="n21.rx" valueReference="1649" description="Rotation of node n21 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1651 -->
    <ScalarVariable name="n21.ry" valueReference="1650" description="Rotation of node n21 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1652 -->
    <ScalarVariable name="n21.rz" valueReference="1651" description="Rotation of node n21 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1653 -->
    <ScalarVariable name="n21.vx" valueReference="1652" description="Velocity of node n21 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1654 -->
    <ScalarVariable name="n21.vy" valueReference="1653" description="Velocity of node n21 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1655 -->
    <ScalarVariable name="n21.vz" valueReference="1654" description="Velocity of node n21 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1656 -->
    <ScalarVariable name="n21.wx" valueReference="1655" description="Angular velocity of node n21 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1657 -->
    <ScalarVariable name="n21.wy" valueReference="1656" description="Angular velocity of node n21 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1658 -->
    <ScalarVariable name="n21.wz" valueReference="1657" description="Angular velocity of node n21 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1659 -->
    <ScalarVariable name="n22.x0" valueReference="1658" description="Reference position of port n22 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1660 -->
    <ScalarVariable name="n22.y0" valueReference="1659" description="Reference position of port n22 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1661 -->
    <ScalarVariable name="n22.z0" valueReference="1660" description="Reference position of port n22 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1662 -->
    <ScalarVariable name="n22.fx" valueReference="1661" description="Force applied at node n22 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1663 -->
    <ScalarVariable name="n22.fy" valueReference="1662" description="Force applied at node n22 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1664 -->
    <ScalarVariable name="n22.fz" valueReference="1663" description="Force applied at node n22 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1665 -->
    <ScalarVariable name="n22.mx" valueReference="1664" description="Moment applied at node n22 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1666 -->
    <ScalarVariable name="n22.my" valueReference="1665" description="Moment applied at node n22 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1667 -->
    <ScalarVariable name="n22.mz" valueReference="1666" description="Moment applied at node n22 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1668 -->
    <ScalarVariable name="n22.x" valueReference="1667" description="Displacement of node n22 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1669 -->
    <ScalarVariable name="n22.y" valueReference="1668" description="Displacement of node n22 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1670 -->
    <ScalarVariable name="n22.z" valueReference="1669" description="Displacement of node n22 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1671 -->
    <ScalarVariable name="n22.rx" valueReference="1670" description="Rotation of node n22 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1672 -->
    <ScalarVariable name="n22.ry" valueReference="1671" description="Rotation of node n22 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1673 -->
    <ScalarVariable name="n22.rz" valueReference="1672" description="Rotation of node n22 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1674 -->
    <ScalarVariable name="n22.vx" valueReference="1673" description="Velocity of node n22 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1675 -->
    <ScalarVariable name="n22.vy" valueReference="1674" description="Velocity of node n22 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1676 -->
    <ScalarVariable name="n22.vz" valueReference="1675" description="Velocity of node n22 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1677 -->
    <ScalarVariable name="n22.wx" valueReference="1676" description="Angular velocity of node n22 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1678 -->
    <ScalarVariable name="n22.wy" valueReference="1677" description="Angular velocity of node n22 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1679 -->
    <ScalarVariable name="n22.wz" valueReference="1678" description="Angular velocity of node n22 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1680 -->
    <ScalarVariable name="n23.x0" valueReference="1679" description="Reference position of port n23 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1681 -->
    <ScalarVariable name="n23.y0" valueReference="1680" description="Reference position of port n23 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1682 -->
    <ScalarVariable name="n23.z0" valueReference="1681" description="Reference position of port n23 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1683 -->
    <ScalarVariable name="n23.fx" valueReference="1682" description="Force applied at node n23 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1684 -->
    <ScalarVariable name="n23.fy" valueReference="1683" description="Force applied at node n23 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1685 -->
    <ScalarVariable name="n23.fz" valueReference="1684" description="Force applied at node n23 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1686 -->
    <ScalarVariable name="n23.mx" valueReference="1685" description="Moment applied at node n23 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1687 -->
    <ScalarVariable name="n23.my" valueReference="1686" description="Moment applied at node n23 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1688 -->
    <ScalarVariable name="n23.mz" valueReference="1687" description="Moment applied at node n23 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1689 -->
    <ScalarVariable name="n23.x" valueReference="1688" description="Displacement of node n23 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1690 -->
    <ScalarVariable name="n23.y" valueReference="1689" description="Displacement of node n23 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1691 -->
    <ScalarVariable name="n23.z" valueReference="1690" description="Displacement of node n23 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1692 -->
    <ScalarVariable name="n23.rx" valueReference="1691" description="Rotation of node n23 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1693 -->
    <ScalarVariable name="n23.ry" valueReference="1692" description="Rotation of node n23 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1694 -->
    <ScalarVariable name="n23.rz" valueReference="1693" description="Rotation of node n23 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1695 -->
    <ScalarVariable name="n23.vx" valueReference="1694" description="Velocity of node n23 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1696 -->
    <ScalarVariable name="n23.vy" valueReference="1695" description="Velocity of node n23 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1697 -->
    <ScalarVariable name="n23.vz" valueReference="1696" description="Velocity of node n23 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1698 -->
    <ScalarVariable name="n23.wx" valueReference="1697" description="Angular velocity of node n23 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1699 -->
    <ScalarVariable name="n23.wy" valueReference="1698" description="Angular velocity of node n23 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1700 -->
    <ScalarVariable name="n23.wz" valueReference="1699" description="Angular velocity of node n23 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1701 -->
    <ScalarVariable name="n24.x0" valueReference="1700" description="Reference position of port n24 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1702 -->
    <ScalarVariable name="n24.y0" valueReference="1701" description="Reference position of port n24 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1703 -->
    <ScalarVariable name="n24.z0" valueReference="1702" description="Reference position of port n24 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1704 -->
    <ScalarVariable name="n24.fx" valueReference="1703" description="Force applied at node n24 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1705 -->
    <ScalarVariable name="n24.fy" valueReference="1704" description="Force applied at node n24 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1706 -->
    <ScalarVariable name="n24.fz" valueReference="1705" description="Force applied at node n24 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1707 -->
    <ScalarVariable name="n24.mx" valueReference="1706" description="Moment applied at node n24 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1708 -->
    <ScalarVariable name="n24.my" valueReference="1707" description="Moment applied at node n24 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1709 -->
    <ScalarVariable name="n24.mz" valueReference="1708" description="Moment applied at node n24 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1710 -->
    <ScalarVariable name="n24.x" valueReference="1709" description="Displacement of node n24 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1711 -->
    <ScalarVariable name="n24.y" valueReference="1710" description="Displacement of node n24 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1712 -->
    <ScalarVariable name="n24.z" valueReference="1711" description="Displacement of node n24 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1713 -->
    <ScalarVariable name="n24.rx" valueReference="1712" description="Rotation of node n24 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1714 -->
    <ScalarVariable name="n24.ry" valueReference="1713" description="Rotation of node n24 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1715 -->
    <ScalarVariable name="n24.rz" valueReference="1714" description="Rotation of node n24 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1716 -->
    <ScalarVariable name="n24.vx" valueReference="1715" description="Velocity of node n24 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1717 -->
    <ScalarVariable name="n24.vy" valueReference="1716" description="Velocity of node n24 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1718 -->
    <ScalarVariable name="n24.vz" valueReference="1717" description="Velocity of node n24 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1719 -->
    <ScalarVariable name="n24.wx" valueReference="1718" description="Angular velocity of node n24 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1720 -->
    <ScalarVariable name="n24.wy" valueReference="1719" description="Angular velocity of node n24 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1721 -->
    <ScalarVariable name="n24.wz" valueReference="1720" description="Angular velocity of node n24 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1722 -->
    <ScalarVariable name="n25.x0" valueReference="1721" description="Reference position of port n25 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1723 -->
    <ScalarVariable name="n25.y0" valueReference="1722" description="Reference position of port n25 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1724 -->
    <ScalarVariable name="n25.z0" valueReference="1723" description="Reference position of port n25 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1725 -->
    <ScalarVariable name="n25.fx" valueReference="1724" description="Force applied at node n25 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1726 -->
    <ScalarVariable name="n25.fy" valueReference="1725" description="Force applied at node n25 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1727 -->
    <ScalarVariable name="n25.fz" valueReference="1726" description="Force applied at node n25 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1728 -->
    <ScalarVariable name="n25.mx" valueReference="1727" description="Moment applied at node n25 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1729 -->
    <ScalarVariable name="n25.my" valueReference="1728" description="Moment applied at node n25 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1730 -->
    <ScalarVariable name="n25.mz" valueReference="1729" description="Moment applied at node n25 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1731 -->
    <ScalarVariable name="n25.x" valueReference="1730" description="Displacement of node n25 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1732 -->
    <ScalarVariable name="n25.y" valueReference="1731" description="Displacement of node n25 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1733 -->
    <ScalarVariable name="n25.z" valueReference="1732" description="Displacement of node n25 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1734 -->
    <ScalarVariable name="n25.rx" valueReference="1733" description="Rotation of node n25 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1735 -->
    <ScalarVariable name="n25.ry" valueReference="1734" description="Rotation of node n25 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1736 -->
    <ScalarVariable name="n25.rz" valueReference="1735" description="Rotation of node n25 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1737 -->
    <ScalarVariable name="n25.vx" valueReference="1736" description="Velocity of node n25 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1738 -->
    <ScalarVariable name="n25.vy" valueReference="1737" description="Velocity of node n25 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1739 -->
    <ScalarVariable name="n25.vz" valueReference="1738" description="Velocity of node n25 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1740 -->
    <ScalarVariable name="n25.wx" valueReference="1739" description="Angular velocity of node n25 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1741 -->
    <ScalarVariable name="n25.wy" valueReference="1740" description="Angular velocity of node n25 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1742 -->
    <ScalarVariable name="n25.wz" valueReference="1741" description="Angular velocity of node n25 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1743 -->
    <ScalarVariable name="n26.x0" valueReference="1742" description="Reference position of port n26 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1744 -->
    <ScalarVariable name="n26.y0" valueReference="1743" description="Reference position of port n26 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1745 -->
    <ScalarVariable name="n26.z0" valueReference="1744" description="Reference position of port n26 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1746 -->
    <ScalarVariable name="n26.fx" valueReference="1745" description="Force applied at node n26 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1747 -->
    <ScalarVariable name="n26.fy" valueReference="1746" description="Force applied at node n26 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1748 -->
    <ScalarVariable name="n26.fz" valueReference="1747" description="Force applied at node n26 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1749 -->
    <ScalarVariable name="n26.mx" valueReference="1748" description="Moment applied at node n26 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1750 -->
    <ScalarVariable name="n26.my" valueReference="1749" description="Moment applied at node n26 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1751 -->
    <ScalarVariable name="n26.mz" valueReference="1750" description="Moment applied at node n26 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1752 -->
    <ScalarVariable name="n26.x" valueReference="1751" description="Displacement of node n26 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1753 -->
    <ScalarVariable name="n26.y" valueReference="1752" description="Displacement of node n26 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1754 -->
    <ScalarVariable name="n26.z" valueReference="1753" description="Displacement of node n26 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1755 -->
    <ScalarVariable name="n26.rx" valueReference="1754" description="Rotation of node n26 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1756 -->
    <ScalarVariable name="n26.ry" valueReference="1755" description="Rotation of node n26 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1757 -->
    <ScalarVariable name="n26.rz" valueReference="1756" description="Rotation of node n26 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1758 -->
    <ScalarVariable name="n26.vx" valueReference="1757" description="Velocity of node n26 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1759 -->
    <ScalarVariable name="n26.vy" valueReference="1758" description="Velocity of node n26 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1760 -->
    <ScalarVariable name="n26.vz" valueReference="1759" description="Velocity of node n26 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1761 -->
    <ScalarVariable name="n26.wx" valueReference="1760" description="Angular velocity of node n26 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1762 -->
    <ScalarVariable name="n26.wy" valueReference="1761" description="Angular velocity of node n26 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1763 -->
    <ScalarVariable name="n26.wz" valueReference="1762" description="Angular velocity of node n26 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1764 -->
    <ScalarVariable name="n27.x0" valueReference="1763" description="Reference position of port n27 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1765 -->
    <ScalarVariable name="n27.y0" valueReference="1764" description="Reference position of port n27 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1766 -->
    <ScalarVariable name="n27.z0" valueReference="1765" description="Reference position of port n27 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1767 -->
    <ScalarVariable name="n27.fx" valueReference="1766" description="Force applied at node n27 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1768 -->
    <ScalarVariable name="n27.fy" valueReference="1767" description="Force applied at node n27 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1769 -->
    <ScalarVariable name="n27.fz" valueReference="1768" description="Force applied at node n27 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1770 -->
    <ScalarVariable name="n27.mx" valueReference="1769" description="Moment applied at node n27 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1771 -->
    <ScalarVariable name="n27.my" valueReference="1770" description="Moment applied at node n27 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1772 -->
    <ScalarVariable name="n27.mz" valueReference="1771" description="Moment applied at node n27 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1773 -->
    <ScalarVariable name="n27.x" valueReference="1772" description="Displacement of node n27 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1774 -->
    <ScalarVariable name="n27.y" valueReference="1773" description="Displacement of node n27 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1775 -->
    <ScalarVariable name="n27.z" valueReference="1774" description="Displacement of node n27 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1776 -->
    <ScalarVariable name="n27.rx" valueReference="1775" description="Rotation of node n27 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1777 -->
    <ScalarVariable name="n27.ry" valueReference="1776" description="Rotation of node n27 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1778 -->
    <ScalarVariable name="n27.rz" valueReference="1777" description="Rotation of node n27 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1779 -->
    <ScalarVariable name="n27.vx" valueReference="1778" description="Velocity of node n27 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1780 -->
    <ScalarVariable name="n27.vy" valueReference="1779" description="Velocity of node n27 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1781 -->
    <ScalarVariable name="n27.vz" valueReference="1780" description="Velocity of node n27 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1782 -->
    <ScalarVariable name="n27.wx" valueReference="1781" description="Angular velocity of node n27 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1783 -->
    <ScalarVariable name="n27.wy" valueReference="1782" description="Angular velocity of node n27 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1784 -->
    <ScalarVariable name="n27.wz" valueReference="1783" description="Angular velocity of node n27 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1785 -->
    <ScalarVariable name="n28.x0" valueReference="1784" description="Reference position of port n28 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1786 -->
    <ScalarVariable name="n28.y0" valueReference="1785" description="Reference position of port n28 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1787 -->
    <ScalarVariable name="n28.z0" valueReference="1786" description="Reference position of port n28 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1788 -->
    <ScalarVariable name="n28.fx" valueReference="1787" description="Force applied at node n28 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1789 -->
    <ScalarVariable name="n28.fy" valueReference="1788" description="Force applied at node n28 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1790 -->
    <ScalarVariable name="n28.fz" valueReference="1789" description="Force applied at node n28 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1791 -->
    <ScalarVariable name="n28.mx" valueReference="1790" description="Moment applied at node n28 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1792 -->
    <ScalarVariable name="n28.my" valueReference="1791" description="Moment applied at node n28 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1793 -->
    <ScalarVariable name="n28.mz" valueReference="1792" description="Moment applied at node n28 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1794 -->
    <ScalarVariable name="n28.x" valueReference="1793" description="Displacement of node n28 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1795 -->
    <ScalarVariable name="n28.y" valueReference="1794" description="Displacement of node n28 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1796 -->
    <ScalarVariable name="n28.z" valueReference="1795" description="Displacement of node n28 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1797 -->
    <ScalarVariable name="n28.rx" valueReference="1796" description="Rotation of node n28 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1798 -->
    <ScalarVariable name="n28.ry" valueReference="1797" description="Rotation of node n28 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1799 -->
    <ScalarVariable name="n28.rz" valueReference="1798" description="Rotation of node n28 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1800 -->
    <ScalarVariable name="n28.vx" valueReference="1799" description="Velocity of node n28 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1801 -->
    <ScalarVariable name="n28.vy" valueReference="1800" description="Velocity of node n28 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1802 -->
    <ScalarVariable name="n28.vz" valueReference="1801" description="Velocity of node n28 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1803 -->
    <ScalarVariable name="n28.wx" valueReference="1802" description="Angular velocity of node n28 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1804 -->
    <ScalarVariable name="n28.wy" valueReference="1803" description="Angular velocity of node n28 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1805 -->
    <ScalarVariable name="n28.wz" valueReference="1804" description="Angular velocity of node n28 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1806 -->
    <ScalarVariable name="n29.x0" valueReference="1805" description="Reference position of port n29 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1807 -->
    <ScalarVariable name="n29.y0" valueReference="1806" description="Reference position of port n29 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1808 -->
    <ScalarVariable name="n29.z0" valueReference="1807" description="Reference position of port n29 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1809 -->
    <ScalarVariable name="n29.fx" valueReference="1808" description="Force applied at node n29 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1810 -->
    <ScalarVariable name="n29.fy" valueReference="1809" description="Force applied at node n29 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1811 -->
    <ScalarVariable name="n29.fz" valueReference="1810" description="Force applied at node n29 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1812 -->
    <ScalarVariable name="n29.mx" valueReference="1811" description="Moment applied at node n29 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1813 -->
    <ScalarVariable name="n29.my" valueReference="1812" description="Moment applied at node n29 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1814 -->
    <ScalarVariable name="n29.mz" valueReference="1813" description="Moment applied at node n29 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1815 -->
    <ScalarVariable name="n29.x" valueReference="1814" description="Displacement of node n29 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1816 -->
    <ScalarVariable name="n29.y" valueReference="1815" description="Displacement of node n29 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1817 -->
    <ScalarVariable name="n29.z" valueReference="1816" description="Displacement of node n29 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1818 -->
    <ScalarVariable name="n29.rx" valueReference="1817" description="Rotation of node n29 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1819 -->
    <ScalarVariable name="n29.ry" valueReference="1818" description="Rotation of node n29 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1820 -->
    <ScalarVariable name="n29.rz" valueReference="1819" description="Rotation of node n29 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1821 -->
    <ScalarVariable name="n29.vx" valueReference="1820" description="Velocity of node n29 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1822 -->
    <ScalarVariable name="n29.vy" valueReference="1821" description="Velocity of node n29 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1823 -->
    <ScalarVariable name="n29.vz" valueReference="1822" description="Velocity of node n29 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1824 -->
    <ScalarVariable name="n29.wx" valueReference="1823" description="Angular velocity of node n29 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1825 -->
    <ScalarVariable name="n29.wy" valueReference="1824" description="Angular velocity of node n29 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1826 -->
    <ScalarVariable name="n29.wz" valueReference="1825" description="Angular velocity of node n29 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1827 -->
    <ScalarVariable name="n30.x0" valueReference="1826" description="Reference position of port n30 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1828 -->
    <ScalarVariable name="n30.y0" valueReference="1827" description="Reference position of port n30 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1829 -->
    <ScalarVariable name="n30.z0" valueReference="1828" description="Reference position of port n30 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1830 -->
    <ScalarVariable name="n30.fx" valueReference="1829" description="Force applied at node n30 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1831 -->
    <ScalarVariable name="n30.fy" valueReference="1830" description="Force applied at node n30 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1832 -->
    <ScalarVariable name="n30.fz" valueReference="1831" description="Force applied at node n30 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1833 -->
    <ScalarVariable name="n30.mx" valueReference="1832" description="Moment applied at node n30 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1834 -->
    <ScalarVariable name="n30.my" valueReference="1833" description="Moment applied at node n30 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1835 -->
    <ScalarVariable name="n30.mz" valueReference="1834" description="Moment applied at node n30 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1836 -->
    <ScalarVariable name="n30.x" valueReference="1835" description="Displacement of node n30 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1837 -->
    <ScalarVariable name="n30.y" valueReference="1836" description="Displacement of node n30 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1838 -->
    <ScalarVariable name="n30.z" valueReference="1837" description="Displacement of node n30 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1839 -->
    <ScalarVariable name="n30.rx" valueReference="1838" description="Rotation of node n30 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1840 -->
    <ScalarVariable name="n30.ry" valueReference="1839" description="Rotation of node n30 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1841 -->
    <ScalarVariable name="n30.rz" valueReference="1840" description="Rotation of node n30 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1842 -->
    <ScalarVariable name="n30.vx" valueReference="1841" description="Velocity of node n30 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1843 -->
    <ScalarVariable name="n30.vy" valueReference="1842" description="Velocity of node n30 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1844 -->
    <ScalarVariable name="n30.vz" valueReference="1843" description="Velocity of node n30 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1845 -->
    <ScalarVariable name="n30.wx" valueReference="1844" description="Angular velocity of node n30 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1846 -->
    <ScalarVariable name="n30.wy" valueReference="1845" description="Angular velocity of node n30 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1847 -->
    <ScalarVariable name="n30.wz" valueReference="1846" description="Angular velocity of node n30 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1848 -->
    <ScalarVariable name="n31.x0" valueReference="1847" description="Reference position of port n31 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1849 -->
    <ScalarVariable name="n31.y0" valueReference="1848" description="Reference position of port n31 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1850 -->
    <ScalarVariable name="n31.z0" valueReference="1849" description="Reference position of port n31 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1851 -->
    <ScalarVariable name="n31.fx" valueReference="1850" description="Force applied at node n31 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1852 -->
    <ScalarVariable name="n31.fy" valueReference="1851" description="Force applied at node n31 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1853 -->
    <ScalarVariable name="n31.fz" valueReference="1852" description="Force applied at node n31 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1854 -->
    <ScalarVariable name="n31.mx" valueReference="1853" description="Moment applied at node n31 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1855 -->
    <ScalarVariable name="n31.my" valueReference="1854" description="Moment applied at node n31 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1856 -->
    <ScalarVariable name="n31.mz" valueReference="1855" description="Moment applied at node n31 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1857 -->
    <ScalarVariable name="n31.x" valueReference="1856" description="Displacement of node n31 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1858 -->
    <ScalarVariable name="n31.y" valueReference="1857" description="Displacement of node n31 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1859 -->
    <ScalarVariable name="n31.z" valueReference="1858" description="Displacement of node n31 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1860 -->
    <ScalarVariable name="n31.rx" valueReference="1859" description="Rotation of node n31 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1861 -->
    <ScalarVariable name="n31.ry" valueReference="1860" description="Rotation of node n31 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1862 -->
    <ScalarVariable name="n31.rz" valueReference="1861" description="Rotation of node n31 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1863 -->
    <ScalarVariable name="n31.vx" valueReference="1862" description="Velocity of node n31 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1864 -->
    <ScalarVariable name="n31.vy" valueReference="1863" description="Velocity of node n31 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1865 -->
    <ScalarVariable name="n31.vz" valueReference="1864" description="Velocity of node n31 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1866 -->
    <ScalarVariable name="n31.wx" valueReference="1865" description="Angular velocity of node n31 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1867 -->
    <ScalarVariable name="n31.wy" valueReference="1866" description="Angular velocity of node n31 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1868 -->
    <ScalarVariable name="n31.wz" valueReference="1867" description="Angular velocity of node n31 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1869 -->
    <ScalarVariable name="n32.x0" valueReference="1868" description="Reference position of port n32 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1870 -->
    <ScalarVariable name="n32.y0" valueReference="1869" description="Reference position of port n32 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1871 -->
    <ScalarVariable name="n32.z0" valueReference="1870" description="Reference position of port n32 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1872 -->
    <ScalarVariable name="n32.fx" valueReference="1871" description="Force applied at node n32 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1873 -->
    <ScalarVariable name="n32.fy" valueReference="1872" description="Force applied at node n32 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1874 -->
    <ScalarVariable name="n32.fz" valueReference="1873" description="Force applied at node n32 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1875 -->
    <ScalarVariable name="n32.mx" valueReference="1874" description="Moment applied at node n32 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1876 -->
    <ScalarVariable name="n32.my" valueReference="1875" description="Moment applied at node n32 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1877 -->
    <ScalarVariable name="n32.mz" valueReference="1876" description="Moment applied at node n32 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1878 -->
    <ScalarVariable name="n32.x" valueReference="1877" description="Displacement of node n32 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1879 -->
    <ScalarVariable name="n32.y" valueReference="1878" description="Displacement of node n32 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1880 -->
    <ScalarVariable name="n32.z" valueReference="1879" description="Displacement of node n32 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1881 -->
    <ScalarVariable name="n32.rx" valueReference="1880" description="Rotation of node n32 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1882 -->
    <ScalarVariable name="n32.ry" valueReference="1881" description="Rotation of node n32 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1883 -->
    <ScalarVariable name="n32.rz" valueReference="1882" description="Rotation of node n32 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1884 -->
    <ScalarVariable name="n32.vx" valueReference="1883" description="Velocity of node n32 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1885 -->
    <ScalarVariable name="n32.vy" valueReference="1884" description="Velocity of node n32 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1886 -->
    <ScalarVariable name="n32.vz" valueReference="1885" description="Velocity of node n32 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1887 -->
    <ScalarVariable name="n32.wx" valueReference="1886" description="Angular velocity of node n32 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1888 -->
    <ScalarVariable name="n32.wy" valueReference="1887" description="Angular velocity of node n32 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1889 -->
    <ScalarVariable name="n32.wz" valueReference="1888" description="Angular velocity of node n32 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1890 -->
    <ScalarVariable name="n33.x0" valueReference="1889" description="Reference position of port n33 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1891 -->
    <ScalarVariable name="n33.y0" valueReference="1890" description="Reference position of port n33 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1892 -->
    <ScalarVariable name="n33.z0" valueReference="1891" description="Reference position of port n33 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1893 -->
    <ScalarVariable name="n33.fx" valueReference="1892" description="Force applied at node n33 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1894 -->
    <ScalarVariable name="n33.fy" valueReference="1893" description="Force applied at node n33 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1895 -->
    <ScalarVariable name="n33.fz" valueReference="1894" description="Force applied at node n33 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1896 -->
    <ScalarVariable name="n33.mx" valueReference="1895" description="Moment applied at node n33 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1897 -->
    <ScalarVariable name="n33.my" valueReference="1896" description="Moment applied at node n33 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1898 -->
    <ScalarVariable name="n33.mz" valueReference="1897" description="Moment applied at node n33 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1899 -->
    <ScalarVariable name="n33.x" valueReference="1898" description="Displacement of node n33 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1900 -->
    <ScalarVariable name="n33.y" valueReference="1899" description="Displacement of node n33 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1901 -->
    <ScalarVariable name="n33.z" valueReference="1900" description="Displacement of node n33 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1902 -->
    <ScalarVariable name="n33.rx" valueReference="1901" description="Rotation of node n33 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1903 -->
    <ScalarVariable name="n33.ry" valueReference="1902" description="Rotation of node n33 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1904 -->
    <ScalarVariable name="n33.rz" valueReference="1903" description="Rotation of node n33 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1905 -->
    <ScalarVariable name="n33.vx" valueReference="1904" description="Velocity of node n33 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1906 -->
    <ScalarVariable name="n33.vy" valueReference="1905" description="Velocity of node n33 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1907 -->
    <ScalarVariable name="n33.vz" valueReference="1906" description="Velocity of node n33 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1908 -->
    <ScalarVariable name="n33.wx" valueReference="1907" description="Angular velocity of node n33 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1909 -->
    <ScalarVariable name="n33.wy" valueReference="1908" description="Angular velocity of node n33 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1910 -->
    <ScalarVariable name="n33.wz" valueReference="1909" description="Angular velocity of node n33 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1911 -->
    <ScalarVariable name="n34.x0" valueReference="1910" description="Reference position of port n34 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1912 -->
    <ScalarVariable name="n34.y0" valueReference="1911" description="Reference position of port n34 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1913 -->
    <ScalarVariable name="n34.z0" valueReference="1912" description="Reference position of port n34 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1914 -->
    <ScalarVariable name="n34.fx" valueReference="1913" description="Force applied at node n34 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1915 -->
    <ScalarVariable name="n34.fy" valueReference="1914" description="Force applied at node n34 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1916 -->
    <ScalarVariable name="n34.fz" valueReference="1915" description="Force applied at node n34 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1917 -->
    <ScalarVariable name="n34.mx" valueReference="1916" description="Moment applied at node n34 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1918 -->
    <ScalarVariable name="n34.my" valueReference="1917" description="Moment applied at node n34 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1919 -->
    <ScalarVariable name="n34.mz" valueReference="1918" description="Moment applied at node n34 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1920 -->
    <ScalarVariable name="n34.x" valueReference="1919" description="Displacement of node n34 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1921 -->
    <ScalarVariable name="n34.y" valueReference="1920" description="Displacement of node n34 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1922 -->
    <ScalarVariable name="n34.z" valueReference="1921" description="Displacement of node n34 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1923 -->
    <ScalarVariable name="n34.rx" valueReference="1922" description="Rotation of node n34 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1924 -->
    <ScalarVariable name="n34.ry" valueReference="1923" description="Rotation of node n34 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1925 -->
    <ScalarVariable name="n34.rz" valueReference="1924" description="Rotation of node n34 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1926 -->
    <ScalarVariable name="n34.vx" valueReference="1925" description="Velocity of node n34 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1927 -->
    <ScalarVariable name="n34.vy" valueReference="1926" description="Velocity of node n34 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1928 -->
    <ScalarVariable name="n34.vz" valueReference="1927" description="Velocity of node n34 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1929 -->
    <ScalarVariable name="n34.wx" valueReference="1928" description="Angular velocity of node n34 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1930 -->
    <ScalarVariable name="n34.wy" valueReference="1929" description="Angular velocity of node n34 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1931 -->
    <ScalarVariable name="n34.wz" valueReference="1930" description="Angular velocity of node n34 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1932 -->
    <ScalarVariable name="n35.x0" valueReference="1931" description="Reference position of port n35 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1933 -->
    <ScalarVariable name="n35.y0" valueReference="1932" description="Reference position of port n35 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1934 -->
    <ScalarVariable name="n35.z0" valueReference="1933" description="Reference position of port n35 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1935 -->
    <ScalarVariable name="n35.fx" valueReference="1934" description="Force applied at node n35 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1936 -->
    <ScalarVariable name="n35.fy" valueReference="1935" description="Force applied at node n35 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1937 -->
    <ScalarVariable name="n35.fz" valueReference="1936" description="Force applied at node n35 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1938 -->
    <ScalarVariable name="n35.mx" valueReference="1937" description="Moment applied at node n35 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1939 -->
    <ScalarVariable name="n35.my" valueReference="1938" description="Moment applied at node n35 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1940 -->
    <ScalarVariable name="n35.mz" valueReference="1939" description="Moment applied at node n35 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1941 -->
    <ScalarVariable name="n35.x" valueReference="1940" description="Displacement of node n35 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1942 -->
    <ScalarVariable name="n35.y" valueReference="1941" description="Displacement of node n35 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1943 -->
    <ScalarVariable name="n35.z" valueReference="1942" description="Displacement of node n35 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1944 -->
    <ScalarVariable name="n35.rx" valueReference="1943" description="Rotation of node n35 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1945 -->
    <ScalarVariable name="n35.ry" valueReference="1944" description="Rotation of node n35 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1946 -->
    <ScalarVariable name="n35.rz" valueReference="1945" description="Rotation of node n35 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1947 -->
    <ScalarVariable name="n35.vx" valueReference="1946" description="Velocity of node n35 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1948 -->
    <ScalarVariable name="n35.vy" valueReference="1947" description="Velocity of node n35 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1949 -->
    <ScalarVariable name="n35.vz" valueReference="1948" description="Velocity of node n35 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1950 -->
    <ScalarVariable name="n35.wx" valueReference="1949" description="Angular velocity of node n35 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1951 -->
    <ScalarVariable name="n35.wy" valueReference="1950" description="Angular velocity of node n35 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1952 -->
    <ScalarVariable name="n35.wz" valueReference="1951" description="Angular velocity of node n35 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1953 -->
    <ScalarVariable name="n36.x0" valueReference="1952" description="Reference position of port n36 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1954 -->
    <ScalarVariable name="n36.y0" valueReference="1953" description="Reference position of port n36 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1955 -->
    <ScalarVariable name="n36.z0" valueReference="1954" description="Reference position of port n36 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1956 -->
    <ScalarVariable name="n36.fx" valueReference="1955" description="Force applied at node n36 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1957 -->
    <ScalarVariable name="n36.fy" valueReference="1956" description="Force applied at node n36 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1958 -->
    <ScalarVariable name="n36.fz" valueReference="1957" description="Force applied at node n36 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1959 -->
    <ScalarVariable name="n36.mx" valueReference="1958" description="Moment applied at node n36 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1960 -->
    <ScalarVariable name="n36.my" valueReference="1959" description="Moment applied at node n36 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1961 -->
    <ScalarVariable name="n36.mz" valueReference="1960" description="Moment applied at node n36 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1962 -->
    <ScalarVariable name="n36.x" valueReference="1961" description="Displacement of node n36 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1963 -->
    <ScalarVariable name="n36.y" valueReference="1962" description="Displacement of node n36 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1964 -->
    <ScalarVariable name="n36.z" valueReference="1963" description="Displacement of node n36 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1965 -->
    <ScalarVariable name="n36.rx" valueReference="1964" description="Rotation of node n36 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1966 -->
    <ScalarVariable name="n36.ry" valueReference="1965" description="Rotation of node n36 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1967 -->
    <ScalarVariable name="n36.rz" valueReference="1966" description="Rotation of node n36 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1968 -->
    <ScalarVariable name="n36.vx" valueReference="1967" description="Velocity of node n36 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1969 -->
    <ScalarVariable name="n36.vy" valueReference="1968" description="Velocity of node n36 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1970 -->
    <ScalarVariable name="n36.vz" valueReference="1969" description="Velocity of node n36 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1971 -->
    <ScalarVariable name="n36.wx" valueReference="1970" description="Angular velocity of node n36 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1972 -->
    <ScalarVariable name="n36.wy" valueReference="1971" description="Angular velocity of node n36 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1973 -->
    <ScalarVariable name="n36.wz" valueReference="1972" description="Angular velocity of node n36 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1974 -->
    <ScalarVariable name="n37.x0" valueReference="1973" description="Reference position of port n37 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1975 -->
    <ScalarVariable name="n37.y0" valueReference="1974" description="Reference position of port n37 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1976 -->
    <ScalarVariable name="n37.z0" valueReference="1975" description="Reference position of port n37 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1977 -->
    <ScalarVariable name="n37.fx" valueReference="1976" description="Force applied at node n37 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1978 -->
    <ScalarVariable name="n37.fy" valueReference="1977" description="Force applied at node n37 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1979 -->
    <ScalarVariable name="n37.fz" valueReference="1978" description="Force applied at node n37 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1980 -->
    <ScalarVariable name="n37.mx" valueReference="1979" description="Moment applied at node n37 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1981 -->
    <ScalarVariable name="n37.my" valueReference="1980" description="Moment applied at node n37 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1982 -->
    <ScalarVariable name="n37.mz" valueReference="1981" description="Moment applied at node n37 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 1983 -->
    <ScalarVariable name="n37.x" valueReference="1982" description="Displacement of node n37 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1984 -->
    <ScalarVariable name="n37.y" valueReference="1983" description="Displacement of node n37 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1985 -->
    <ScalarVariable name="n37.z" valueReference="1984" description="Displacement of node n37 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1986 -->
    <ScalarVariable name="n37.rx" valueReference="1985" description="Rotation of node n37 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1987 -->
    <ScalarVariable name="n37.ry" valueReference="1986" description="Rotation of node n37 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1988 -->
    <ScalarVariable name="n37.rz" valueReference="1987" description="Rotation of node n37 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 1989 -->
    <ScalarVariable name="n37.vx" valueReference="1988" description="Velocity of node n37 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1990 -->
    <ScalarVariable name="n37.vy" valueReference="1989" description="Velocity of node n37 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1991 -->
    <ScalarVariable name="n37.vz" valueReference="1990" description="Velocity of node n37 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1992 -->
    <ScalarVariable name="n37.wx" valueReference="1991" description="Angular velocity of node n37 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1993 -->
    <ScalarVariable name="n37.wy" valueReference="1992" description="Angular velocity of node n37 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1994 -->
    <ScalarVariable name="n37.wz" valueReference="1993" description="Angular velocity of node n37 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 1995 -->
    <ScalarVariable name="n38.x0" valueReference="1994" description="Reference position of port n38 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1996 -->
    <ScalarVariable name="n38.y0" valueReference="1995" description="Reference position of port n38 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1997 -->
    <ScalarVariable name="n38.z0" valueReference="1996" description="Reference position of port n38 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1998 -->
    <ScalarVariable name="n38.fx" valueReference="1997" description="Force applied at node n38 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 1999 -->
    <ScalarVariable name="n38.fy" valueReference="1998" description="Force applied at node n38 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2000 -->
    <ScalarVariable name="n38.fz" valueReference="1999" description="Force applied at node n38 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2001 -->
    <ScalarVariable name="n38.mx" valueReference="2000" description="Moment applied at node n38 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2002 -->
    <ScalarVariable name="n38.my" valueReference="2001" description="Moment applied at node n38 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2003 -->
    <ScalarVariable name="n38.mz" valueReference="2002" description="Moment applied at node n38 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2004 -->
    <ScalarVariable name="n38.x" valueReference="2003" description="Displacement of node n38 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2005 -->
    <ScalarVariable name="n38.y" valueReference="2004" description="Displacement of node n38 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2006 -->
    <ScalarVariable name="n38.z" valueReference="2005" description="Displacement of node n38 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2007 -->
    <ScalarVariable name="n38.rx" valueReference="2006" description="Rotation of node n38 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2008 -->
    <ScalarVariable name="n38.ry" valueReference="2007" description="Rotation of node n38 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2009 -->
    <ScalarVariable name="n38.rz" valueReference="2008" description="Rotation of node n38 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2010 -->
    <ScalarVariable name="n38.vx" valueReference="2009" description="Velocity of node n38 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2011 -->
    <ScalarVariable name="n38.vy" valueReference="2010" description="Velocity of node n38 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2012 -->
    <ScalarVariable name="n38.vz" valueReference="2011" description="Velocity of node n38 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2013 -->
    <ScalarVariable name="n38.wx" valueReference="2012" description="Angular velocity of node n38 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2014 -->
    <ScalarVariable name="n38.wy" valueReference="2013" description="Angular velocity of node n38 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2015 -->
    <ScalarVariable name="n38.wz" valueReference="2014" description="Angular velocity of node n38 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2016 -->
    <ScalarVariable name="n39.x0" valueReference="2015" description="Reference position of port n39 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2017 -->
    <ScalarVariable name="n39.y0" valueReference="2016" description="Reference position of port n39 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2018 -->
    <ScalarVariable name="n39.z0" valueReference="2017" description="Reference position of port n39 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2019 -->
    <ScalarVariable name="n39.fx" valueReference="2018" description="Force applied at node n39 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2020 -->
    <ScalarVariable name="n39.fy" valueReference="2019" description="Force applied at node n39 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2021 -->
    <ScalarVariable name="n39.fz" valueReference="2020" description="Force applied at node n39 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2022 -->
    <ScalarVariable name="n39.mx" valueReference="2021" description="Moment applied at node n39 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2023 -->
    <ScalarVariable name="n39.my" valueReference="2022" description="Moment applied at node n39 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2024 -->
    <ScalarVariable name="n39.mz" valueReference="2023" description="Moment applied at node n39 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2025 -->
    <ScalarVariable name="n39.x" valueReference="2024" description="Displacement of node n39 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2026 -->
    <ScalarVariable name="n39.y" valueReference="2025" description="Displacement of node n39 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2027 -->
    <ScalarVariable name="n39.z" valueReference="2026" description="Displacement of node n39 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2028 -->
    <ScalarVariable name="n39.rx" valueReference="2027" description="Rotation of node n39 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2029 -->
    <ScalarVariable name="n39.ry" valueReference="2028" description="Rotation of node n39 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2030 -->
    <ScalarVariable name="n39.rz" valueReference="2029" description="Rotation of node n39 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2031 -->
    <ScalarVariable name="n39.vx" valueReference="2030" description="Velocity of node n39 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2032 -->
    <ScalarVariable name="n39.vy" valueReference="2031" description="Velocity of node n39 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2033 -->
    <ScalarVariable name="n39.vz" valueReference="2032" description="Velocity of node n39 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2034 -->
    <ScalarVariable name="n39.wx" valueReference="2033" description="Angular velocity of node n39 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2035 -->
    <ScalarVariable name="n39.wy" valueReference="2034" description="Angular velocity of node n39 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2036 -->
    <ScalarVariable name="n39.wz" valueReference="2035" description="Angular velocity of node n39 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2037 -->
    <ScalarVariable name="n40.x0" valueReference="2036" description="Reference position of port n40 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2038 -->
    <ScalarVariable name="n40.y0" valueReference="2037" description="Reference position of port n40 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2039 -->
    <ScalarVariable name="n40.z0" valueReference="2038" description="Reference position of port n40 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2040 -->
    <ScalarVariable name="n40.fx" valueReference="2039" description="Force applied at node n40 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2041 -->
    <ScalarVariable name="n40.fy" valueReference="2040" description="Force applied at node n40 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2042 -->
    <ScalarVariable name="n40.fz" valueReference="2041" description="Force applied at node n40 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2043 -->
    <ScalarVariable name="n40.mx" valueReference="2042" description="Moment applied at node n40 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2044 -->
    <ScalarVariable name="n40.my" valueReference="2043" description="Moment applied at node n40 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2045 -->
    <ScalarVariable name="n40.mz" valueReference="2044" description="Moment applied at node n40 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2046 -->
    <ScalarVariable name="n40.x" valueReference="2045" description="Displacement of node n40 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2047 -->
    <ScalarVariable name="n40.y" valueReference="2046" description="Displacement of node n40 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2048 -->
    <ScalarVariable name="n40.z" valueReference="2047" description="Displacement of node n40 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2049 -->
    <ScalarVariable name="n40.rx" valueReference="2048" description="Rotation of node n40 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2050 -->
    <ScalarVariable name="n40.ry" valueReference="2049" description="Rotation of node n40 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2051 -->
    <ScalarVariable name="n40.rz" valueReference="2050" description="Rotation of node n40 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2052 -->
    <ScalarVariable name="n40.vx" valueReference="2051" description="Velocity of node n40 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2053 -->
    <ScalarVariable name="n40.vy" valueReference="2052" description="Velocity of node n40 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2054 -->
    <ScalarVariable name="n40.vz" valueReference="2053" description="Velocity of node n40 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2055 -->
    <ScalarVariable name="n40.wx" valueReference="2054" description="Angular velocity of node n40 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2056 -->
    <ScalarVariable name="n40.wy" valueReference="2055" description="Angular velocity of node n40 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2057 -->
    <ScalarVariable name="n40.wz" valueReference="2056" description="Angular velocity of node n40 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2058 -->
    <ScalarVariable name="n41.x0" valueReference="2057" description="Reference position of port n41 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2059 -->
    <ScalarVariable name="n41.y0" valueReference="2058" description="Reference position of port n41 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2060 -->
    <ScalarVariable name="n41.z0" valueReference="2059" description="Reference position of port n41 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2061 -->
    <ScalarVariable name="n41.fx" valueReference="2060" description="Force applied at node n41 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2062 -->
    <ScalarVariable name="n41.fy" valueReference="2061" description="Force applied at node n41 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2063 -->
    <ScalarVariable name="n41.fz" valueReference="2062" description="Force applied at node n41 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2064 -->
    <ScalarVariable name="n41.mx" valueReference="2063" description="Moment applied at node n41 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2065 -->
    <ScalarVariable name="n41.my" valueReference="2064" description="Moment applied at node n41 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2066 -->
    <ScalarVariable name="n41.mz" valueReference="2065" description="Moment applied at node n41 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2067 -->
    <ScalarVariable name="n41.x" valueReference="2066" description="Displacement of node n41 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2068 -->
    <ScalarVariable name="n41.y" valueReference="2067" description="Displacement of node n41 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2069 -->
    <ScalarVariable name="n41.z" valueReference="2068" description="Displacement of node n41 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2070 -->
    <ScalarVariable name="n41.rx" valueReference="2069" description="Rotation of node n41 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2071 -->
    <ScalarVariable name="n41.ry" valueReference="2070" description="Rotation of node n41 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2072 -->
    <ScalarVariable name="n41.rz" valueReference="2071" description="Rotation of node n41 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2073 -->
    <ScalarVariable name="n41.vx" valueReference="2072" description="Velocity of node n41 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2074 -->
    <ScalarVariable name="n41.vy" valueReference="2073" description="Velocity of node n41 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2075 -->
    <ScalarVariable name="n41.vz" valueReference="2074" description="Velocity of node n41 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2076 -->
    <ScalarVariable name="n41.wx" valueReference="2075" description="Angular velocity of node n41 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2077 -->
    <ScalarVariable name="n41.wy" valueReference="2076" description="Angular velocity of node n41 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2078 -->
    <ScalarVariable name="n41.wz" valueReference="2077" description="Angular velocity of node n41 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2079 -->
    <ScalarVariable name="n42.x0" valueReference="2078" description="Reference position of port n42 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2080 -->
    <ScalarVariable name="n42.y0" valueReference="2079" description="Reference position of port n42 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2081 -->
    <ScalarVariable name="n42.z0" valueReference="2080" description="Reference position of port n42 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2082 -->
    <ScalarVariable name="n42.fx" valueReference="2081" description="Force applied at node n42 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2083 -->
    <ScalarVariable name="n42.fy" valueReference="2082" description="Force applied at node n42 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2084 -->
    <ScalarVariable name="n42.fz" valueReference="2083" description="Force applied at node n42 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2085 -->
    <ScalarVariable name="n42.mx" valueReference="2084" description="Moment applied at node n42 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2086 -->
    <ScalarVariable name="n42.my" valueReference="2085" description="Moment applied at node n42 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2087 -->
    <ScalarVariable name="n42.mz" valueReference="2086" description="Moment applied at node n42 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2088 -->
    <ScalarVariable name="n42.x" valueReference="2087" description="Displacement of node n42 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2089 -->
    <ScalarVariable name="n42.y" valueReference="2088" description="Displacement of node n42 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2090 -->
    <ScalarVariable name="n42.z" valueReference="2089" description="Displacement of node n42 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2091 -->
    <ScalarVariable name="n42.rx" valueReference="2090" description="Rotation of node n42 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2092 -->
    <ScalarVariable name="n42.ry" valueReference="2091" description="Rotation of node n42 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2093 -->
    <ScalarVariable name="n42.rz" valueReference="2092" description="Rotation of node n42 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2094 -->
    <ScalarVariable name="n42.vx" valueReference="2093" description="Velocity of node n42 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2095 -->
    <ScalarVariable name="n42.vy" valueReference="2094" description="Velocity of node n42 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2096 -->
    <ScalarVariable name="n42.vz" valueReference="2095" description="Velocity of node n42 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2097 -->
    <ScalarVariable name="n42.wx" valueReference="2096" description="Angular velocity of node n42 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2098 -->
    <ScalarVariable name="n42.wy" valueReference="2097" description="Angular velocity of node n42 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2099 -->
    <ScalarVariable name="n42.wz" valueReference="2098" description="Angular velocity of node n42 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2100 -->
    <ScalarVariable name="n43.x0" valueReference="2099" description="Reference position of port n43 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2101 -->
    <ScalarVariable name="n43.y0" valueReference="2100" description="Reference position of port n43 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2102 -->
    <ScalarVariable name="n43.z0" valueReference="2101" description="Reference position of port n43 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2103 -->
    <ScalarVariable name="n43.fx" valueReference="2102" description="Force applied at node n43 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2104 -->
    <ScalarVariable name="n43.fy" valueReference="2103" description="Force applied at node n43 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2105 -->
    <ScalarVariable name="n43.fz" valueReference="2104" description="Force applied at node n43 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2106 -->
    <ScalarVariable name="n43.mx" valueReference="2105" description="Moment applied at node n43 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2107 -->
    <ScalarVariable name="n43.my" valueReference="2106" description="Moment applied at node n43 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2108 -->
    <ScalarVariable name="n43.mz" valueReference="2107" description="Moment applied at node n43 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2109 -->
    <ScalarVariable name="n43.x" valueReference="2108" description="Displacement of node n43 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2110 -->
    <ScalarVariable name="n43.y" valueReference="2109" description="Displacement of node n43 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2111 -->
    <ScalarVariable name="n43.z" valueReference="2110" description="Displacement of node n43 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2112 -->
    <ScalarVariable name="n43.rx" valueReference="2111" description="Rotation of node n43 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2113 -->
    <ScalarVariable name="n43.ry" valueReference="2112" description="Rotation of node n43 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2114 -->
    <ScalarVariable name="n43.rz" valueReference="2113" description="Rotation of node n43 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2115 -->
    <ScalarVariable name="n43.vx" valueReference="2114" description="Velocity of node n43 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2116 -->
    <ScalarVariable name="n43.vy" valueReference="2115" description="Velocity of node n43 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2117 -->
    <ScalarVariable name="n43.vz" valueReference="2116" description="Velocity of node n43 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2118 -->
    <ScalarVariable name="n43.wx" valueReference="2117" description="Angular velocity of node n43 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2119 -->
    <ScalarVariable name="n43.wy" valueReference="2118" description="Angular velocity of node n43 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2120 -->
    <ScalarVariable name="n43.wz" valueReference="2119" description="Angular velocity of node n43 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2121 -->
    <ScalarVariable name="n44.x0" valueReference="2120" description="Reference position of port n44 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2122 -->
    <ScalarVariable name="n44.y0" valueReference="2121" description="Reference position of port n44 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2123 -->
    <ScalarVariable name="n44.z0" valueReference="2122" description="Reference position of port n44 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2124 -->
    <ScalarVariable name="n44.fx" valueReference="2123" description="Force applied at node n44 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2125 -->
    <ScalarVariable name="n44.fy" valueReference="2124" description="Force applied at node n44 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2126 -->
    <ScalarVariable name="n44.fz" valueReference="2125" description="Force applied at node n44 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2127 -->
    <ScalarVariable name="n44.mx" valueReference="2126" description="Moment applied at node n44 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2128 -->
    <ScalarVariable name="n44.my" valueReference="2127" description="Moment applied at node n44 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2129 -->
    <ScalarVariable name="n44.mz" valueReference="2128" description="Moment applied at node n44 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2130 -->
    <ScalarVariable name="n44.x" valueReference="2129" description="Displacement of node n44 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2131 -->
    <ScalarVariable name="n44.y" valueReference="2130" description="Displacement of node n44 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2132 -->
    <ScalarVariable name="n44.z" valueReference="2131" description="Displacement of node n44 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2133 -->
    <ScalarVariable name="n44.rx" valueReference="2132" description="Rotation of node n44 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2134 -->
    <ScalarVariable name="n44.ry" valueReference="2133" description="Rotation of node n44 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2135 -->
    <ScalarVariable name="n44.rz" valueReference="2134" description="Rotation of node n44 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2136 -->
    <ScalarVariable name="n44.vx" valueReference="2135" description="Velocity of node n44 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2137 -->
    <ScalarVariable name="n44.vy" valueReference="2136" description="Velocity of node n44 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2138 -->
    <ScalarVariable name="n44.vz" valueReference="2137" description="Velocity of node n44 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2139 -->
    <ScalarVariable name="n44.wx" valueReference="2138" description="Angular velocity of node n44 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2140 -->
    <ScalarVariable name="n44.wy" valueReference="2139" description="Angular velocity of node n44 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2141 -->
    <ScalarVariable name="n44.wz" valueReference="2140" description="Angular velocity of node n44 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2142 -->
    <ScalarVariable name="n45.x0" valueReference="2141" description="Reference position of port n45 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2143 -->
    <ScalarVariable name="n45.y0" valueReference="2142" description="Reference position of port n45 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2144 -->
    <ScalarVariable name="n45.z0" valueReference="2143" description="Reference position of port n45 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2145 -->
    <ScalarVariable name="n45.fx" valueReference="2144" description="Force applied at node n45 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2146 -->
    <ScalarVariable name="n45.fy" valueReference="2145" description="Force applied at node n45 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2147 -->
    <ScalarVariable name="n45.fz" valueReference="2146" description="Force applied at node n45 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2148 -->
    <ScalarVariable name="n45.mx" valueReference="2147" description="Moment applied at node n45 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2149 -->
    <ScalarVariable name="n45.my" valueReference="2148" description="Moment applied at node n45 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2150 -->
    <ScalarVariable name="n45.mz" valueReference="2149" description="Moment applied at node n45 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2151 -->
    <ScalarVariable name="n45.x" valueReference="2150" description="Displacement of node n45 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2152 -->
    <ScalarVariable name="n45.y" valueReference="2151" description="Displacement of node n45 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2153 -->
    <ScalarVariable name="n45.z" valueReference="2152" description="Displacement of node n45 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2154 -->
    <ScalarVariable name="n45.rx" valueReference="2153" description="Rotation of node n45 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2155 -->
    <ScalarVariable name="n45.ry" valueReference="2154" description="Rotation of node n45 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2156 -->
    <ScalarVariable name="n45.rz" valueReference="2155" description="Rotation of node n45 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2157 -->
    <ScalarVariable name="n45.vx" valueReference="2156" description="Velocity of node n45 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2158 -->
    <ScalarVariable name="n45.vy" valueReference="2157" description="Velocity of node n45 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2159 -->
    <ScalarVariable name="n45.vz" valueReference="2158" description="Velocity of node n45 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2160 -->
    <ScalarVariable name="n45.wx" valueReference="2159" description="Angular velocity of node n45 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2161 -->
    <ScalarVariable name="n45.wy" valueReference="2160" description="Angular velocity of node n45 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2162 -->
    <ScalarVariable name="n45.wz" valueReference="2161" description="Angular velocity of node n45 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2163 -->
    <ScalarVariable name="n46.x0" valueReference="2162" description="Reference position of port n46 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2164 -->
    <ScalarVariable name="n46.y0" valueReference="2163" description="Reference position of port n46 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2165 -->
    <ScalarVariable name="n46.z0" valueReference="2164" description="Reference position of port n46 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2166 -->
    <ScalarVariable name="n46.fx" valueReference="2165" description="Force applied at node n46 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2167 -->
    <ScalarVariable name="n46.fy" valueReference="2166" description="Force applied at node n46 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2168 -->
    <ScalarVariable name="n46.fz" valueReference="2167" description="Force applied at node n46 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2169 -->
    <ScalarVariable name="n46.mx" valueReference="2168" description="Moment applied at node n46 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2170 -->
    <ScalarVariable name="n46.my" valueReference="2169" description="Moment applied at node n46 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2171 -->
    <ScalarVariable name="n46.mz" valueReference="2170" description="Moment applied at node n46 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2172 -->
    <ScalarVariable name="n46.x" valueReference="2171" description="Displacement of node n46 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2173 -->
    <ScalarVariable name="n46.y" valueReference="2172" description="Displacement of node n46 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2174 -->
    <ScalarVariable name="n46.z" valueReference="2173" description="Displacement of node n46 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2175 -->
    <ScalarVariable name="n46.rx" valueReference="2174" description="Rotation of node n46 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2176 -->
    <ScalarVariable name="n46.ry" valueReference="2175" description="Rotation of node n46 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2177 -->
    <ScalarVariable name="n46.rz" valueReference="2176" description="Rotation of node n46 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2178 -->
    <ScalarVariable name="n46.vx" valueReference="2177" description="Velocity of node n46 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2179 -->
    <ScalarVariable name="n46.vy" valueReference="2178" description="Velocity of node n46 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2180 -->
    <ScalarVariable name="n46.vz" valueReference="2179" description="Velocity of node n46 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2181 -->
    <ScalarVariable name="n46.wx" valueReference="2180" description="Angular velocity of node n46 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2182 -->
    <ScalarVariable name="n46.wy" valueReference="2181" description="Angular velocity of node n46 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2183 -->
    <ScalarVariable name="n46.wz" valueReference="2182" description="Angular velocity of node n46 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2184 -->
    <ScalarVariable name="n47.x0" valueReference="2183" description="Reference position of port n47 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2185 -->
    <ScalarVariable name="n47.y0" valueReference="2184" description="Reference position of port n47 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2186 -->
    <ScalarVariable name="n47.z0" valueReference="2185" description="Reference position of port n47 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2187 -->
    <ScalarVariable name="n47.fx" valueReference="2186" description="Force applied at node n47 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2188 -->
    <ScalarVariable name="n47.fy" valueReference="2187" description="Force applied at node n47 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2189 -->
    <ScalarVariable name="n47.fz" valueReference="2188" description="Force applied at node n47 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2190 -->
    <ScalarVariable name="n47.mx" valueReference="2189" description="Moment applied at node n47 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2191 -->
    <ScalarVariable name="n47.my" valueReference="2190" description="Moment applied at node n47 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2192 -->
    <ScalarVariable name="n47.mz" valueReference="2191" description="Moment applied at node n47 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2193 -->
    <ScalarVariable name="n47.x" valueReference="2192" description="Displacement of node n47 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2194 -->
    <ScalarVariable name="n47.y" valueReference="2193" description="Displacement of node n47 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2195 -->
    <ScalarVariable name="n47.z" valueReference="2194" description="Displacement of node n47 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2196 -->
    <ScalarVariable name="n47.rx" valueReference="2195" description="Rotation of node n47 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2197 -->
    <ScalarVariable name="n47.ry" valueReference="2196" description="Rotation of node n47 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2198 -->
    <ScalarVariable name="n47.rz" valueReference="2197" description="Rotation of node n47 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2199 -->
    <ScalarVariable name="n47.vx" valueReference="2198" description="Velocity of node n47 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2200 -->
    <ScalarVariable name="n47.vy" valueReference="2199" description="Velocity of node n47 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2201 -->
    <ScalarVariable name="n47.vz" valueReference="2200" description="Velocity of node n47 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2202 -->
    <ScalarVariable name="n47.wx" valueReference="2201" description="Angular velocity of node n47 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2203 -->
    <ScalarVariable name="n47.wy" valueReference="2202" description="Angular velocity of node n47 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2204 -->
    <ScalarVariable name="n47.wz" valueReference="2203" description="Angular velocity of node n47 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2205 -->
    <ScalarVariable name="n48.x0" valueReference="2204" description="Reference position of port n48 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2206 -->
    <ScalarVariable name="n48.y0" valueReference="2205" description="Reference position of port n48 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2207 -->
    <ScalarVariable name="n48.z0" valueReference="2206" description="Reference position of port n48 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2208 -->
    <ScalarVariable name="n48.fx" valueReference="2207" description="Force applied at node n48 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2209 -->
    <ScalarVariable name="n48.fy" valueReference="2208" description="Force applied at node n48 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2210 -->
    <ScalarVariable name="n48.fz" valueReference="2209" description="Force applied at node n48 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2211 -->
    <ScalarVariable name="n48.mx" valueReference="2210" description="Moment applied at node n48 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2212 -->
    <ScalarVariable name="n48.my" valueReference="2211" description="Moment applied at node n48 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2213 -->
    <ScalarVariable name="n48.mz" valueReference="2212" description="Moment applied at node n48 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2214 -->
    <ScalarVariable name="n48.x" valueReference="2213" description="Displacement of node n48 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2215 -->
    <ScalarVariable name="n48.y" valueReference="2214" description="Displacement of node n48 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2216 -->
    <ScalarVariable name="n48.z" valueReference="2215" description="Displacement of node n48 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2217 -->
    <ScalarVariable name="n48.rx" valueReference="2216" description="Rotation of node n48 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2218 -->
    <ScalarVariable name="n48.ry" valueReference="2217" description="Rotation of node n48 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2219 -->
    <ScalarVariable name="n48.rz" valueReference="2218" description="Rotation of node n48 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2220 -->
    <ScalarVariable name="n48.vx" valueReference="2219" description="Velocity of node n48 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2221 -->
    <ScalarVariable name="n48.vy" valueReference="2220" description="Velocity of node n48 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2222 -->
    <ScalarVariable name="n48.vz" valueReference="2221" description="Velocity of node n48 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2223 -->
    <ScalarVariable name="n48.wx" valueReference="2222" description="Angular velocity of node n48 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2224 -->
    <ScalarVariable name="n48.wy" valueReference="2223" description="Angular velocity of node n48 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2225 -->
    <ScalarVariable name="n48.wz" valueReference="2224" description="Angular velocity of node n48 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 2226 -->
    <ScalarVariable name="shear_modulus" valueReference="2225" description="Shear modulus G of the torsion and shear terms when it is given apart from E (an effective E for bending); 0: G = E / (2 (1 + nu))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="0"/>
    </ScalarVariable>
    <!-- index 2227 -->
    <ScalarVariable name="lumped_mass" valueReference="2226" description="Lumped mass with rotary inertia (this FMU declares its sparse Jacobian pattern, so it must stay true; TimoshenkoBeam has the consistent mass)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 2228 -->
    <ScalarVariable name="damping_cutoff" valueReference="2227" description="Numerical damping C = 2/w_c^3 K M^-1 K, w_c = 2 pi damping_cutoff: modal damping ratio (f/damping_cutoff)^3, over-damps the modes above it (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1206" dependencies="21"/>
      <Unknown index="1207" dependencies="23"/>
      <Unknown index="1208" dependencies="25"/>
      <Unknown index="1209" dependencies="27"/>
      <Unknown index="1210" dependencies="29"/>
      <Unknown index="1211" dependencies="31"/>
      <Unknown index="1212" dependencies="609"/>
      <Unknown index="1213" dependencies="611"/>
      <Unknown index="1214" dependencies="613"/>
      <Unknown index="1215" dependencies="615"/>
      <Unknown index="1216" dependencies="617"/>
      <Unknown index="1217" dependencies="619"/>
      <Unknown index="1227" dependencies="33"/>
      <Unknown index="1228" dependencies="35"/>
      <Unknown index="1229" dependencies="37"/>
      <Unknown index="1230" dependencies="39"/>
      <Unknown index="1231" dependencies="41"/>
      <Unknown index="1232" dependencies="43"/>
      <Unknown index="1233" dependencies="621"/>
      <Unknown index="1234" dependencies="623"/>
      <Unknown index="1235" dependencies="625"/>
      <Unknown index="1236" dependencies="627"/>
      <Unknown index="1237" dependencies="629"/>
      <Unknown index="1238" dependencies="631"/>
      <Unknown index="1248" dependencies="45"/>
      <Unknown index="1249" dependencies="47"/>
      <Unknown index="1250" dependencies="49"/>
      <Unknown index="1251" dependencies="51"/>
      <Unknown index="1252" dependencies="53"/>
      <Unknown index="1253" dependencies="55"/>
      <Unknown index="1254" dependencies="633"/>
      <Unknown index="1255" dependencies="635"/>
      <Unknown index="1256" dependencies="637"/>
      <Unknown index="1257" dependencies="639"/>
      <Unknown index="1258" dependencies="641"/>
      <Unknown index="1259" dependencies="643"/>
      <Unknown index="1269" dependencies="57"/>
      <Unknown index="1270" dependencies="59"/>
      <Unknown index="1271" dependencies="61"/>
      <Unknown index="1272" dependencies="63"/>
      <Unknown index="1273" dependencies="65"/>
      <Unknown index="1274" dependencies="67"/>
      <Unknown index="1275" dependencies="645"/>
      <Unknown index="1276" dependencies="647"/>
      <Unknown index="1277" dependencies="649"/>
      <Unknown index="1278" dependencies="651"/>
      <Unknown index="1279" dependencies="653"/>
      <Unknown index="1280" dependencies="655"/>
      <Unknown index="1290" dependencies="69"/>
      <Unknown index="1291" dependencies="71"/>
      <Unknown index="1292" dependencies="73"/>
      <Unknown index="1293" dependencies="75"/>
      <Unknown index="1294" dependencies="77"/>
      <Unknown index="1295" dependencies="79"/>
      <Unknown index="1296" dependencies="657"/>
      <Unknown index="1297" dependencies="659"/>
      <Unknown index="1298" dependencies="661"/>
      <Unknown index="1299" dependencies="663"/>
      <Unknown index="1300" dependencies="665"/>
      <Unknown index="1301" dependencies="667"/>
      <Unknown index="1311" dependencies="81"/>
      <Unknown index="1312" dependencies="83"/>
      <Unknown index="1313" dependencies="85"/>
      <Unknown index="1314" dependencies="87"/>
      <Unknown index="1315" dependencies="89"/>
      <Unknown index="1316" dependencies="91"/>
      <Unknown index="1317" dependencies="669"/>
      <Unknown index="1318" dependencies="671"/>
      <Unknown index="1319" dependencies="673"/>
      <Unknown index="1320" dependencies="675"/>
      <Unknown index="1321" dependencies="677"/>
      <Unknown index="1322" dependencies="679"/>
      <Unknown index="1332" dependencies="93"/>
      <Unknown index="1333" dependencies="95"/>
      <Unknown index="1334" dependencies="97"/>
      <Unknown index="1335" dependencies="99"/>
      <Unknown index="1336" dependencies="101"/>
      <Unknown index="1337" dependencies="103"/>
      <Unknown index="1338" dependencies="681"/>
      <Unknown index="1339" dependencies="683"/>
      <Unknown index="1340" dependencies="685"/>
      <Unknown index="1341" dependencies="687"/>
      <Unknown index="1342" dependencies="689"/>
      <Unknown index="1343" dependencies="691"/>
      <Unknown index="1353" dependencies="105"/>
      <Unknown index="1354" dependencies="107"/>
      <Unknown index="1355" dependencies="109"/>
      <Unknown index="1356" dependencies="111"/>
      <Unknown index="1357" dependencies="113"/>
      <Unknown index="1358" dependencies="115"/>
      <Unknown index="1359" dependencies="693"/>
      <Unknown index="1360" dependencies="695"/>
      <Unknown index="1361" dependencies="697"/>
      <Unknown index="1362" dependencies="699"/>
      <Unknown index="1363" dependencies="701"/>
      <Unknown index="1364" dependencies="703"/>
      <Unknown index="1374" dependencies="117"/>
      <Unknown index="1375" dependencies="119"/>
      <Unknown index="1376" dependencies="121"/>
      <Unknown index="1377" dependencies="123"/>
      <Unknown index="1378" dependencies="125"/>
      <Unknown index="1379" dependencies="127"/>
      <Unknown index="1380" dependencies="705"/>
      <Unknown index="1381" dependencies="707"/>
      <Unknown index="1382" dependencies="709"/>
      <Unknown index="1383" dependencies="711"/>
      <Unknown index="1384" dependencies="713"/>
      <Unknown index="1385" dependencies="715"/>
      <Unknown index="1395" dependencies="129"/>
      <Unknown index="1396" dependencies="131"/>
      <Unknown index="1397" dependencies="133"/>
      <Unknown index="1398" dependencies="135"/>
      <Unknown index="1399" dependencies="137"/>
      <Unknown index="1400" dependencies="139"/>
      <Unknown index="1401" dependencies="717"/>
      <Unknown index="1402" dependencies="719"/>
      <Unknown index="1403" dependencies="721"/>
      <Unknown index="1404" dependencies="723"/>
      <Unknown index="1405" dependencies="725"/>
      <Unknown index="1406" dependencies="727"/>
      <Unknown index="1416" dependencies="141"/>
      <Unknown index="1417" dependencies="143"/>
      <Unknown index="1418" dependencies="145"/>
      <Unknown index="1419" dependencies="147"/>
      <Unknown index="1420" dependencies="149"/>
      <Unknown index="1421" dependencies="151"/>
      <Unknown index="1422" dependencies="729"/>
      <Unknown index="1423" dependencies="731"/>
      <Unknown index="1424" dependencies="733"/>
      <Unknown index="1425" dependencies="735"/>
      <Unknown index="1426" dependencies="737"/>
      <Unknown index="1427" dependencies="739"/>
      <Unknown index="1437" dependencies="153"/>
      <Unknown index="1438" dependencies="155"/>
      <Unknown index="1439" dependencies="157"/>
      <Unknown index="1440" dependencies="159"/>
      <Unknown index="1441" dependencies="161"/>
      <Unknown index="1442" dependencies="163"/>
      <Unknown index="1443" dependencies="741"/>
      <Unknown index="1444" dependencies="743"/>
      <Unknown index="1445" dependencies="745"/>
      <Unknown index="1446" dependencies="747"/>
      <Unknown index="1447" dependencies="749"/>
      <Unknown index="1448" dependencies="751"/>
      <Unknown index="1458" dependencies="165"/>
      <Unknown index="1459" dependencies="167"/>
      <Unknown index="1460" dependencies="169"/>
      <Unknown index="1461" dependencies="171"/>
      <Unknown index="1462" dependencies="173"/>
      <Unknown index="1463" dependencies="175"/>
      <Unknown index="1464" dependencies="753"/>
      <Unknown index="1465" dependencies="755"/>
      <Unknown index="1466" dependencies="757"/>
      <Unknown index="1467" dependencies="759"/>
      <Unknown index="1468" dependencies="761"/>
      <Unknown index="1469" dependencies="763"/>
      <Unknown index="1479" dependencies="177"/>
      <Unknown index="1480" dependencies="179"/>
      <Unknown index="1481" dependencies="181"/>
      <Unknown index="1482" dependencies="183"/>
      <Unknown index="1483" dependencies="185"/>
      <Unknown index="1484" dependencies="187"/>
      <Unknown index="1485" dependencies="765"/>
      <Unknown index="1486" dependencies="767"/>
      <Unknown index="1487" dependencies="769"/>
      <Unknown index="1488" dependencies="771"/>
      <Unknown index="1489" dependencies="773"/>
      <Unknown index="1490" dependencies="775"/>
      <Unknown index="1500" dependencies="189"/>
      <Unknown index="1501" dependencies="191"/>
      <Unknown index="1502" dependencies="193"/>
      <Unknown index="1503" dependencies="195"/>
      <Unknown index="1504" dependencies="197"/>
      <Unknown index="1505" dependencies="199"/>
      <Unknown index="1506" dependencies="777"/>
      <Unknown index="1507" dependencies="779"/>
      <Unknown index="1508" dependencies="781"/>
      <Unknown index="1509" dependencies="783"/>
      <Unknown index="1510" dependencies="785"/>
      <Unknown index="1511" dependencies="787"/>
      <Unknown index="1521" dependencies="201"/>
      <Unknown index="1522" dependencies="203"/>
      <Unknown index="1523" dependencies="205"/>
      <Unknown index="1524" dependencies="207"/>
      <Unknown index="1525" dependencies="209"/>
      <Unknown index="1526" dependencies="211"/>
      <Unknown index="1527" dependencies="789"/>
      <Unknown index="1528" dependencies="791"/>
      <Unknown index="1529" dependencies="793"/>
      <Unknown index="1530" dependencies="795"/>
      <Unknown index="1531" dependencies="797"/>
      <Unknown index="1532" dependencies="799"/>
      <Unknown index="1542" dependencies="213"/>
      <Unknown index="1543" dependencies="215"/>
      <Unknown index="1544" dependencies="217"/>
      <Unknown index="1545" dependencies="219"/>
      <Unknown index="1546" dependencies="221"/>
      <Unknown index="1547" dependencies="223"/>
      <Unknown index="1548" dependencies="801"/>
      <Unknown index="1549" dependencies="803"/>
      <Unknown index="1550" dependencies="805"/>
      <Unknown index="1551" dependencies="807"/>
      <Unknown index="1552" dependencies="809"/>
      <Unknown index="1553" dependencies="811"/>
      <Unknown index="1563" dependencies="225"/>
      <Unknown index="1564" dependencies="227"/>
      <Unknown index="1565" dependencies="229"/>
      <Unknown index="1566" dependencies="231"/>
      <Unknown index="1567" dependencies="233"/>
      <Unknown index="1568" dependencies="235"/>
      <Unknown index="1569" dependencies="813"/>
      <Unknown index="1570" dependencies="815"/>
      <Unknown index="1571" dependencies="817"/>
      <Unknown index="1572" dependencies="819"/>
      <Unknown index="1573" dependencies="821"/>
      <Unknown index="1574" dependencies="823"/>
      <Unknown index="1584" dependencies="237"/>
      <Unknown index="1585" dependencies="239"/>
      <Unknown index="1586" dependencies="241"/>
      <Unknown index="1587" dependencies="243"/>
      <Unknown index="1588" dependencies="245"/>
      <Unknown index="1589" dependencies="247"/>
      <Unknown index="1590" dependencies="825"/>
      <Unknown index="1591" dependencies="827"/>
      <Unknown index="1592" dependencies="829"/>
      <Unknown index="1593" dependencies="831"/>
      <Unknown index="1594" dependencies="833"/>
      <Unknown index="1595" dependencies="835"/>
      <Unknown index="1605" dependencies="249"/>
      <Unknown index="1606" dependencies="251"/>
      <Unknown index="1607" dependencies="253"/>
      <Unknown index="1608" dependencies="255"/>
      <Unknown index="1609" dependencies="257"/>
      <Unknown index="1610" dependencies="259"/>
      <Unknown index="1611" dependencies="837"/>
      <Unknown index="1612" dependencies="839"/>
      <Unknown index="1613" dependencies="841"/>
      <Unknown index="1614" dependencies="843"/>
      <Unknown index="1615" dependencies="845"/>
      <Unknown index="1616" dependencies="847"/>
      <Unknown index="1626" dependencies="261"/>
      <Unknown index="1627" dependencies="263"/>
      <Unknown index="1628" dependencies="265"/>
      <Unknown index="1629" dependencies="267"/>
      <Unknown index="1630" dependencies="269"/>
      <Unknown index="1631" dependencies="271"/>
      <Unknown index="1632" dependencies="849"/>
      <Unknown index="1633" dependencies="851"/>
      <Unknown index="1634" dependencies="853"/>
      <Unknown index="1635" dependencies="855"/>
      <Unknown index="1636" dependencies="857"/>
      <Unknown index="1637" dependencies="859"/>
      <Unknown index="1647" dependencies="273"/>
      <Unknown index="1648" dependencies="275"/>
      <Unknown index="1649" dependencies="277"/>
      <Unknown index="1650" dependencies="279"/>
      <Unknown index="1651" dependencies="281"/>
      <Unknown index="1652" dependencies="283"/>
      <Unknown index="1653" dependencies="861"/>
      <Unknown index="1654" dependencies="863"/>
      <Unknown index="1655" dependencies="865"/>
      <Unknown index="1656" dependencies="867"/>
      <Unknown index="1657" dependencies="869"/>
      <Unknown index="1658" dependencies="871"/>
      <Unknown index="1668" dependencies="285"/>
      <Unknown index="1669" dependencies="287"/>
      <Unknown index="1670" dependencies="289"/>
      <Unknown index="1671" dependencies="291"/>
      <Unknown index="1672" dependencies="293"/>
      <Unknown index="1673" dependencies="295"/>
      <Unknown index="1674" dependencies="873"/>
      <Unknown index="1675" dependencies="875"/>
      <Unknown index="1676" dependencies="877"/>
      <Unknown index="1677" dependencies="879"/>
      <Unknown index="1678" dependencies="881"/>
      <Unknown index="1679" dependencies="883"/>
      <Unknown index="1689" dependencies="297"/>
      <Unknown index="1690" dependencies="299"/>
      <Unknown index="1691" dependencies="301"/>
      <Unknown index="1692" dependencies="303"/>
      <Unknown index="1693" dependencies="305"/>
      <Unknown index="1694" dependencies="307"/>
      <Unknown index="1695" dependencies="885"/>
      <Unknown index="1696" dependencies="887"/>
      <Unknown index="1697" dependencies="889"/>
      <Unknown index="1698" dependencies="891"/>
      <Unknown index="1699" dependencies="893"/>
      <Unknown index="1700" dependencies="895"/>
      <Unknown index="1710" dependencies="309"/>
      <Unknown index="1711" dependencies="311"/>
      <Unknown index="1712" dependencies="313"/>
      <Unknown index="1713" dependencies="315"/>
      <Unknown index="1714" dependencies="317"/>
      <Unknown index="1715" dependencies="319"/>
      <Unknown index="1716" dependencies="897"/>
      <Unknown index="1717" dependencies="899"/>
      <Unknown index="1718" dependencies="901"/>
      <Unknown index="1719" dependencies="903"/>
      <Unknown index="1720" dependencies="905"/>
      <Unknown index="1721" dependencies="907"/>
      <Unknown index="1731" dependencies="321"/>
      <Unknown index="1732" dependencies="323"/>
      <Unknown index="1733" dependencies="325"/>
      <Unknown index="1734" dependencies="327"/>
      <Unknown index="1735" dependencies="329"/>
      <Unknown index="1736" dependencies="331"/>
      <Unknown index="1737" dependencies="909"/>
      <Unknown index="1738" dependencies="911"/>
      <Unknown index="1739" dependencies="913"/>
      <Unknown index="1740" dependencies="915"/>
      <Unknown index="1741" dependencies="917"/>
      <Unknown index="1742" dependencies="919"/>
      <Unknown index="1752" dependencies="333"/>
      <Unknown index="1753" dependencies="335"/>
      <Unknown index="1754" dependencies="337"/>
      <Unknown index="1755" dependencies="339"/>
      <Unknown index="1756" dependencies="341"/>
      <Unknown index="1757" dependencies="343"/>
      <Unknown index="1758" dependencies="921"/>
      <Unknown index="1759" dependencies="923"/>
      <Unknown index="1760" dependencies="925"/>
      <Unknown index="1761" dependencies="927"/>
      <Unknown index="1762" dependencies="929"/>
      <Unknown index="1763" dependencies="931"/>
      <Unknown index="1773" dependencies="345"/>
      <Unknown index="1774" dependencies="347"/>
      <Unknown index="1775" dependencies="349"/>
      <Unknown index="1776" dependencies="351"/>
      <Unknown index="1777" dependencies="353"/>
      <Unknown index="1778" dependencies="355"/>
      <Unknown index="1779" dependencies="933"/>
      <Unknown index="1780" dependencies="935"/>
      <Unknown index="1781" dependencies="937"/>
      <Unknown index="1782" dependencies="939"/>
      <Unknown index="1783" dependencies="941"/>
      <Unknown index="1784" dependencies="943"/>
      <Unknown index="1794" dependencies="357"/>
      <Unknown index="1795" dependencies="359"/>
      <Unknown index="1796" dependencies="361"/>
      <Unknown index="1797" dependencies="363"/>
      <Unknown index="1798" dependencies="365"/>
      <Unknown index="1799" dependencies="367"/>
      <Unknown index="1800" dependencies="945"/>
      <Unknown index="1801" dependencies="947"/>
      <Unknown index="1802" dependencies="949"/>
      <Unknown index="1803" dependencies="951"/>
      <Unknown index="1804" dependencies="953"/>
      <Unknown index="1805" dependencies="955"/>
      <Unknown index="1815" dependencies="369"/>
      <Unknown index="1816" dependencies="371"/>
      <Unknown index="1817" dependencies="373"/>
      <Unknown index="1818" dependencies="375"/>
      <Unknown index="1819" dependencies="377"/>
      <Unknown index="1820" dependencies="379"/>
      <Unknown index="1821" dependencies="957"/>
      <Unknown index="1822" dependencies="959"/>
      <Unknown index="1823" dependencies="961"/>
      <Unknown index="1824" dependencies="963"/>
      <Unknown index="1825" dependencies="965"/>
      <Unknown index="1826" dependencies="967"/>
      <Unknown index="1836" dependencies="381"/>
      <Unknown index="1837" dependencies="383"/>
      <Unknown index="1838" dependencies="385"/>
      <Unknown index="1839" dependencies="387"/>
      <Unknown index="1840" dependencies="389"/>
      <Unknown index="1841" dependencies="391"/>
      <Unknown index="1842" dependencies="969"/>
      <Unknown index="1843" dependencies="971"/>
      <Unknown index="1844" dependencies="973"/>
      <Unknown index="1845" dependencies="975"/>
      <Unknown index="1846" dependencies="977"/>
      <Unknown index="1847" dependencies="979"/>
      <Unknown index="1857" dependencies="393"/>
      <Unknown index="1858" dependencies="395"/>
      <Unknown index="1859" dependencies="397"/>
      <Unknown index="1860" dependencies="399"/>
      <Unknown index="1861" dependencies="401"/>
      <Unknown index="1862" dependencies="403"/>
      <Unknown index="1863" dependencies="981"/>
      <Unknown index="1864" dependencies="983"/>
      <Unknown index="1865" dependencies="985"/>
      <Unknown index="1866" dependencies="987"/>
      <Unknown index="1867" dependencies="989"/>
      <Unknown index="1868" dependencies="991"/>
      <Unknown index="1878" dependencies="405"/>
      <Unknown index="1879" dependencies="407"/>
      <Unknown index="1880" dependencies="409"/>
      <Unknown index="1881" dependencies="411"/>
      <Unknown index="1882" dependencies="413"/>
      <Unknown index="1883" dependencies="415"/>
      <Unknown index="1884" dependencies="993"/>
      <Unknown index="1885" dependencies="995"/>
      <Unknown index="1886" dependencies="997"/>
      <Unknown index="1887" dependencies="999"/>
      <Unknown index="1888" dependencies="1001"/>
      <Unknown index="1889" dependencies="1003"/>
      <Unknown index="1899" dependencies="417"/>
      <Unknown index="1900" dependencies="419"/>
      <Unknown index="1901" dependencies="421"/>
      <Unknown index="1902" dependencies="423"/>
      <Unknown index="1903" dependencies="425"/>
      <Unknown index="1904" dependencies="427"/>
      <Unknown index="1905" dependencies="1005"/>
      <Unknown index="1906" dependencies="1007"/>
      <Unknown index="1907" dependencies="1009"/>
      <Unknown index="1908" dependencies="1011"/>
      <Unknown index="1909" dependencies="1013"/>
      <Unknown index="1910" dependencies="1015"/>
      <Unknown index="1920" dependencies="429"/>
      <Unknown index="1921" dependencies="431"/>
      <Unknown index="1922" dependencies="433"/>
      <Unknown index="1923" dependencies="435"/>
      <Unknown index="1924" dependencies="437"/>
      <Unknown index="1925" dependencies="439"/>
      <Unknown index="1926" dependencies="1017"/>
      <Unknown index="1927" dependencies="1019"/>
      <Unknown index="1928" dependencies="1021"/>
      <Unknown index="1929" dependencies="1023"/>
      <Unknown index="1930" dependencies="1025"/>
      <Unknown index="1931" dependencies="1027"/>
      <Unknown index="1941" dependencies="441"/>
      <Unknown index="1942" dependencies="443"/>
      <Unknown index="1943" dependencies="445"/>
      <Unknown index="1944" dependencies="447"/>
      <Unknown index="1945" dependencies="449"/>
      <Unknown index="1946" dependencies="451"/>
      <Unknown index="1947" dependencies="1029"/>
      <Unknown index="1948" dependencies="1031"/>
      <Unknown index="1949" dependencies="1033"/>
      <Unknown index="1950" dependencies="1035"/>
      <Unknown index="1951" dependencies="1037"/>
      <Unknown index="1952" dependencies="1039"/>
      <Unknown index="1962" dependencies="453"/>
      <Unknown index="1963" dependencies="455"/>
      <Unknown index="1964" dependencies="457"/>
      <Unknown index="1965" dependencies="459"/>
      <Unknown index="1966" dependencies="461"/>
      <Unknown index="1967" dependencies="463"/>
      <Unknown index="1968" dependencies="1041"/>
      <Unknown index="1969" dependencies="1043"/>
      <Unknown index="1970" dependencies="1045"/>
      <Unknown index="1971" dependencies="1047"/>
      <Unknown index="1972" dependencies="1049"/>
      <Unknown index="1973" dependencies="1051"/>
      <Unknown index="1983" dependencies="465"/>
      <Unknown index="1984" dependencies="467"/>
      <Unknown index="1985" dependencies="469"/>
      <Unknown index="1986" dependencies="471"/>
      <Unknown index="1987" dependencies="473"/>
      <Unknown index="1988" dependencies="475"/>
      <Unknown index="1989" dependencies="1053"/>
      <Unknown index="1990" dependencies="1055"/>
      <Unknown index="1991" dependencies="1057"/>
      <Unknown index="1992" dependencies="1059"/>
      <Unknown index="1993" dependencies="1061"/>
      <Unknown index="1994" dependencies="1063"/>
      <Unknown index="2004" dependencies="477"/>
      <Unknown index="2005" dependencies="479"/>
      <Unknown index="2006" dependencies="481"/>
      <Unknown index="2007" dependencies="483"/>
      <Unknown index="2008" dependencies="485"/>
      <Unknown index="2009" dependencies="487"/>
      <Unknown index="2010" dependencies="1065"/>
      <Unknown index="2011" dependencies="1067"/>
      <Unknown index="2012" dependencies="1069"/>
      <Unknown index="2013" dependencies="1071"/>
      <Unknown index="2014" dependencies="1073"/>
      <Unknown index="2015" dependencies="1075"/>
      <Unknown index="2025" dependencies="489"/>
      <Unknown index="2026" dependencies="491"/>
      <Unknown index="2027" dependencies="493"/>
      <Unknown index="2028" dependencies="495"/>
      <Unknown index="2029" dependencies="497"/>
      <Unknown index="2030" dependencies="499"/>
      <Unknown index="2031" dependencies="1077"/>
      <Unknown index="2032" dependencies="1079"/>
      <Unknown index="2033" dependencies="1081"/>
      <Unknown index="2034" dependencies="1083"/>
      <Unknown index="2035" dependencies="1085"/>
      <Unknown index="2036" dependencies="1087"/>
      <Unknown index="2046" dependencies="501"/>
      <Unknown index="2047" dependencies="503"/>
      <Unknown index="2048" dependencies="505"/>
      <Unknown index="2049" dependencies="507"/>
      <Unknown index="2050" dependencies="509"/>
      <Unknown index="2051" dependencies="511"/>
      <Unknown index="2052" dependencies="1089"/>
      <Unknown index="2053" dependencies="1091"/>
      <Unknown index="2054" dependencies="1093"/>
      <Unknown index="2055" dependencies="1095"/>
      <Unknown index="2056" dependencies="1097"/>
      <Unknown index="2057" dependencies="1099"/>
      <Unknown index="2067" dependencies="513"/>
      <Unknown index="2068" dependencies="515"/>
      <Unknown index="2069" dependencies="517"/>
      <Unknown index="2070" dependencies="519"/>
      <Unknown index="2071" dependencies="521"/>
      <Unknown index="2072" dependencies="523"/>
      <Unknown index="2073" dependencies="1101"/>
      <Unknown index="2074" dependencies="1103"/>
      <Unknown index="2075" dependencies="1105"/>
      <Unknown index="2076" dependencies="1107"/>
      <Unknown index="2077" dependencies="1109"/>
      <Unknown index="2078" dependencies="1111"/>
      <Unknown index="2088" dependencies="525"/>
      <Unknown index="2089" dependencies="527"/>
      <Unknown index="2090" dependencies="529"/>
      <Unknown index="2091" dependencies="531"/>
      <Unknown index="2092" dependencies="533"/>
      <Unknown index="2093" dependencies="535"/>
      <Unknown index="2094" dependencies="1113"/>
      <Unknown index="2095" dependencies="1115"/>
      <Unknown index="2096" dependencies="1117"/>
      <Unknown index="2097" dependencies="1119"/>
      <Unknown index="2098" dependencies="1121"/>
      <Unknown index="2099" dependencies="1123"/>
      <Unknown index="2109" dependencies="537"/>
      <Unknown index="2110" dependencies="539"/>
      <Unknown index="2111" dependencies="541"/>
      <Unknown index="2112" dependencies="543"/>
      <Unknown index="2113" dependencies="545"/>
      <Unknown index="2114" dependencies="547"/>
      <Unknown index="2115" dependencies="1125"/>
      <Unknown index="2116" dependencies="1127"/>
      <Unknown index="2117" dependencies="1129"/>
      <Unknown index="2118" dependencies="1131"/>
      <Unknown index="2119" dependencies="1133"/>
      <Unknown index="2120" dependencies="1135"/>
      <Unknown index="2130" dependencies="549"/>
      <Unknown index="2131" dependencies="551"/>
      <Unknown index="2132" dependencies="553"/>
      <Unknown index="2133" dependencies="555"/>
      <Unknown index="2134" dependencies="557"/>
      <Unknown index="2135" dependencies="559"/>
      <Unknown index="2136" dependencies="1137"/>
      <Unknown index="2137" dependencies="1139"/>
      <Unknown index="2138" dependencies="1141"/>
      <Unknown index="2139" dependencies="1143"/>
      <Unknown index="2140" dependencies="1145"/>
      <Unknown index="2141" dependencies="1147"/>
      <Unknown index="2151" dependencies="561"/>
      <Unknown index="2152" dependencies="563"/>
      <Unknown index="2153" dependencies="565"/>
      <Unknown index="2154" dependencies="567"/>
      <Unknown index="2155" dependencies="569"/>
      <Unknown index="2156" dependencies="571"/>
      <Unknown index="2157" dependencies="1149"/>
      <Unknown index="2158" dependencies="1151"/>
      <Unknown index="2159" dependencies="1153"/>
      <Unknown index="2160" dependencies="1155"/>
      <Unknown index="2161" dependencies="1157"/>
      <Unknown index="2162" dependencies="1159"/>
      <Unknown index="2172" dependencies="573"/>
      <Unknown index="2173" dependencies="575"/>
      <Unknown index="2174" dependencies="577"/>
      <Unknown index="2175" dependencies="579"/>
      <Unknown index="2176" dependencies="581"/>
      <Unknown index="2177" dependencies="583"/>
      <Unknown index="2178" dependencies="1161"/>
      <Unknown index="2179" dependencies="1163"/>
      <Unknown index="2180" dependencies="1165"/>
      <Unknown index="2181" dependencies="1167"/>
      <Unknown index="2182" dependencies="1169"/>
      <Unknown index="2183" dependencies="1171"/>
      <Unknown index="2193" dependencies="585"/>
      <Unknown index="2194" dependencies="587"/>
      <Unknown index="2195" dependencies="589"/>
      <Unknown index="2196" dependencies="591"/>
      <Unknown index="2197" dependencies="593"/>
      <Unknown index="2198" dependencies="595"/>
      <Unknown index="2199" dependencies="1173"/>
      <Unknown index="2200" dependencies="1175"/>
      <Unknown index="2201" dependencies="1177"/>
      <Unknown index="2202" dependencies="1179"/>
      <Unknown index="2203" dependencies="1181"/>
      <Unknown index="2204" dependencies="1183"/>
      <Unknown index="2214" dependencies="597"/>
      <Unknown index="2215" dependencies="599"/>
      <Unknown index="2216" dependencies="601"/>
      <Unknown index="2217" dependencies="603"/>
      <Unknown index="2218" dependencies="605"/>
      <Unknown index="2219" dependencies="607"/>
      <Unknown index="2220" dependencies="1185"/>
      <Unknown index="2221" dependencies="1187"/>
      <Unknown index="2222" dependencies="1189"/>
      <Unknown index="2223" dependencies="1191"/>
      <Unknown index="2224" dependencies="1193"/>
      <Unknown index="2225" dependencies="1195"/>
    </Outputs>
    <Derivatives>
      <Unknown index="22" dependencies="609"/>
      <Unknown index="24" dependencies="611"/>
      <Unknown index="26" dependencies="613"/>
      <Unknown index="28" dependencies="615"/>
      <Unknown index="30" dependencies="617"/>
      <Unknown index="32" dependencies="619"/>
      <Unknown index="34" dependencies="621"/>
      <Unknown index="36" dependencies="623"/>
      <Unknown index="38" dependencies="625"/>
      <Unknown index="40" dependencies="627"/>
      <Unknown index="42" dependencies="629"/>
      <Unknown index="44" dependencies="631"/>
      <Unknown index="46" dependencies="633"/>
      <Unknown index="48" dependencies="635"/>
      <Unknown index="50" dependencies="637"/>
      <Unknown index="52" dependencies="639"/>
      <Unknown index="54" dependencies="641"/>
      <Unknown index="56" dependencies="643"/>
      <Unknown index="58" dependencies="645"/>
      <Unknown index="60" dependencies="647"/>
      <Unknown index="62" dependencies="649"/>
      <Unknown index="64" dependencies="651"/>
      <Unknown index="66" dependencies="653"/>
      <Unknown index="68" dependencies="655"/>
      <Unknown index="70" dependencies="657"/>
      <Unknown index="72" dependencies="659"/>
      <Unknown index="74" dependencies="661"/>
      <Unknown index="76" dependencies="663"/>
      <Unknown index="78" dependencies="665"/>
      <Unknown index="80" dependencies="667"/>
      <Unknown index="82" dependencies="669"/>
      <Unknown index="84" dependencies="671"/>
      <Unknown index="86" dependencies="673"/>
      <Unknown index="88" dependencies="675"/>
      <Unknown index="90" dependencies="677"/>
      <Unknown index="92" dependencies="679"/>
      <Unknown index="94" dependencies="681"/>
      <Unknown index="96" dependencies="683"/>
      <Unknown index="98" dependencies="685"/>
      <Unknown index="100" dependencies="687"/>
      <Unknown index="102" dependencies="689"/>
      <Unknown index="104" dependencies="691"/>
      <Unknown index="106" dependencies="693"/>
      <Unknown index="108" dependencies="695"/>
      <Unknown index="110" dependencies="697"/>
      <Unknown index="112" dependencies="699"/>
      <Unknown index="114" dependencies="701"/>
      <Unknown index="116" dependencies="703"/>
      <Unknown index="118" dependencies="705"/>
      <Unknown index="120" dependencies="707"/>
      <Unknown index="122" dependencies="709"/>
      <Unknown index="124" dependencies="711"/>
      <Unknown index="126" dependencies="713"/>
      <Unknown index="128" dependencies="715"/>
      <Unknown index="130" dependencies="717"/>
      <Unknown index="132" dependencies="719"/>
      <Unknown index="134" dependencies="721"/>
      <Unknown index="136" dependencies="723"/>
      <Unknown index="138" dependencies="725"/>
      <Unknown index="140" dependencies="727"/>
      <Unknown index="142" dependencies="729"/>
      <Unknown index="144" dependencies="731"/>
      <Unknown index="146" dependencies="733"/>
      <Unknown index="148" dependencies="735"/>
      <Unknown index="150" dependencies="737"/>
      <Unknown index="152" dependencies="739"/>
      <Unknown index="154" dependencies="741"/>
      <Unknown index="156" dependencies="743"/>
      <Unknown index="158" dependencies="745"/>
      <Unknown index="160" dependencies="747"/>
      <Unknown index="162" dependencies="749"/>
      <Unknown index="164" dependencies="751"/>
      <Unknown index="166" dependencies="753"/>
      <Unknown index="168" dependencies="755"/>
      <Unknown index="170" dependencies="757"/>
      <Unknown index="172" dependencies="759"/>
      <Unknown index="174" dependencies="761"/>
      <Unknown index="176" dependencies="763"/>
      <Unknown index="178" dependencies="765"/>
      <Unknown index="180" dependencies="767"/>
      <Unknown index="182" dependencies="769"/>
      <Unknown index="184" dependencies="771"/>
      <Unknown index="186" dependencies="773"/>
      <Unknown index="188" dependencies="775"/>
      <Unknown index="190" dependencies="777"/>
      <Unknown index="192" dependencies="779"/>
      <Unknown index="194" dependencies="781"/>
      <Unknown index="196" dependencies="783"/>
      <Unknown index="198" dependencies="785"/>
      <Unknown index="200" dependencies="787"/>
      <Unknown index="202" dependencies="789"/>
      <Unknown index="204" dependencies="791"/>
      <Unknown index="206" dependencies="793"/>
      <Unknown index="208" dependencies="795"/>
      <Unknown index="210" dependencies="797"/>
      <Unknown index="212" dependencies="799"/>
      <Unknown index="214" dependencies="801"/>
      <Unknown index="216" dependencies="803"/>
      <Unknown index="218" dependencies="805"/>
      <Unknown index="220" dependencies="807"/>
      <Unknown index="222" dependencies="809"/>
      <Unknown index="224" dependencies="811"/>
      <Unknown index="226" dependencies="813"/>
      <Unknown index="228" dependencies="815"/>
      <Unknown index="230" dependencies="817"/>
      <Unknown index="232" dependencies="819"/>
      <Unknown index="234" dependencies="821"/>
      <Unknown index="236" dependencies="823"/>
      <Unknown index="238" dependencies="825"/>
      <Unknown index="240" dependencies="827"/>
      <Unknown index="242" dependencies="829"/>
      <Unknown index="244" dependencies="831"/>
      <Unknown index="246" dependencies="833"/>
      <Unknown index="248" dependencies="835"/>
      <Unknown index="250" dependencies="837"/>
      <Unknown index="252" dependencies="839"/>
      <Unknown index="254" dependencies="841"/>
      <Unknown index="256" dependencies="843"/>
      <Unknown index="258" dependencies="845"/>
      <Unknown index="260" dependencies="847"/>
      <Unknown index="262" dependencies="849"/>
      <Unknown index="264" dependencies="851"/>
      <Unknown index="266" dependencies="853"/>
      <Unknown index="268" dependencies="855"/>
      <Unknown index="270" dependencies="857"/>
      <Unknown index="272" dependencies="859"/>
      <Unknown index="274" dependencies="861"/>
      <Unknown index="276" dependencies="863"/>
      <Unknown index="278" dependencies="865"/>
      <Unknown index="280" dependencies="867"/>
      <Unknown index="282" dependencies="869"/>
      <Unknown index="284" dependencies="871"/>
      <Unknown index="286" dependencies="873"/>
      <Unknown index="288" dependencies="875"/>
      <Unknown index="290" dependencies="877"/>
      <Unknown index="292" dependencies="879"/>
      <Unknown index="294" dependencies="881"/>
      <Unknown index="296" dependencies="883"/>
      <Unknown index="298" dependencies="885"/>
      <Unknown index="300" dependencies="887"/>
      <Unknown index="302" dependencies="889"/>
      <Unknown index="304" dependencies="891"/>
      <Unknown index="306" dependencies="893"/>
      <Unknown index="308" dependencies="895"/>
      <Unknown index="310" dependencies="897"/>
      <Unknown index="312" dependencies="899"/>
      <Unknown index="314" dependencies="901"/>
      <Unknown index="316" dependencies="903"/>
      <Unknown index="318" dependencies="905"/>
      <Unknown index="320" dependencies="907"/>
      <Unknown index="322" dependencies="909"/>
      <Unknown index="324" dependencies="911"/>
      <Unknown index="326" dependencies="913"/>
      <Unknown index="328" dependencies="915"/>
      <Unknown index="330" dependencies="917"/>
      <Unknown index="332" dependencies="919"/>
      <Unknown index="334" dependencies="921"/>
      <Unknown index="336" dependencies="923"/>
      <Unknown index="338" dependencies="925"/>
      <Unknown index="340" dependencies="927"/>
      <Unknown index="342" dependencies="929"/>
      <Unknown index="344" dependencies="931"/>
      <Unknown index="346" dependencies="933"/>
      <Unknown index="348" dependencies="935"/>
      <Unknown index="350" dependencies="937"/>
      <Unknown index="352" dependencies="939"/>
      <Unknown index="354" dependencies="941"/>
      <Unknown index="356" dependencies="943"/>
      <Unknown index="358" dependencies="945"/>
      <Unknown index="360" dependencies="947"/>
      <Unknown index="362" dependencies="949"/>
      <Unknown index="364" dependencies="951"/>
      <Unknown index="366" dependencies="953"/>
      <Unknown index="368" dependencies="955"/>
      <Unknown index="370" dependencies="957"/>
      <Unknown index="372" dependencies="959"/>
      <Unknown index="374" dependencies="961"/>
      <Unknown index="376" dependencies="963"/>
      <Unknown index="378" dependencies="965"/>
      <Unknown index="380" dependencies="967"/>
      <Unknown index="382" dependencies="969"/>
      <Unknown index="384" dependencies="971"/>
      <Unknown index="386" dependencies="973"/>
      <Unknown index="388" dependencies="975"/>
      <Unknown index="390" dependencies="977"/>
      <Unknown index="392" dependencies="979"/>
      <Unknown index="394" dependencies="981"/>
      <Unknown index="396" dependencies="983"/>
      <Unknown index="398" dependencies="985"/>
      <Unknown index="400" dependencies="987"/>
      <Unknown index="402" dependencies="989"/>
      <Unknown index="404" dependencies="991"/>
      <Unknown index="406" dependencies="993"/>
      <Unknown index="408" dependencies="995"/>
      <Unknown index="410" dependencies="997"/>
      <Unknown index="412" dependencies="999"/>
      <Unknown index="414" dependencies="1001"/>
      <Unknown index="416" dependencies="1003"/>
      <Unknown index="418" dependencies="1005"/>
      <Unknown index="420" dependencies="1007"/>
      <Unknown index="422" dependencies="1009"/>
      <Unknown index="424" dependencies="1011"/>
      <Unknown index="426" dependencies="1013"/>
      <Unknown index="428" dependencies="1015"/>
      <Unknown index="430" dependencies="1017"/>
      <Unknown index="432" dependencies="1019"/>
      <Unknown index="434" dependencies="1021"/>
      <Unknown index="436" dependencies="1023"/>
      <Unknown index="438" dependencies="1025"/>
      <Unknown index="440" dependencies="1027"/>
      <Unknown index="442" dependencies="1029"/>
      <Unknown index="444" dependencies="1031"/>
      <Unknown index="446" dependencies="1033"/>
      <Unknown index="448" dependencies="1035"/>
      <Unknown index="450" dependencies="1037"/>
      <Unknown index="452" dependencies="1039"/>
      <Unknown index="454" dependencies="1041"/>
      <Unknown index="456" dependencies="1043"/>
      <Unknown index="458" dependencies="1045"/>
      <Unknown index="460" dependencies="1047"/>
      <Unknown index="462" dependencies="1049"/>
      <Unknown index="464" dependencies="1051"/>
      <Unknown index="466" dependencies="1053"/>
      <Unknown index="468" dependencies="1055"/>
      <Unknown index="470" dependencies="1057"/>
      <Unknown index="472" dependencies="1059"/>
      <Unknown index="474" dependencies="1061"/>
      <Unknown index="476" dependencies="1063"/>
      <Unknown index="478" dependencies="1065"/>
      <Unknown index="480" dependencies="1067"/>
      <Unknown index="482" dependencies="1069"/>
      <Unknown index="484" dependencies="1071"/>
      <Unknown index="486" dependencies="1073"/>
      <Unknown index="488" dependencies="1075"/>
      <Unknown index="490" dependencies="1077"/>
      <Unknown index="492" dependencies="1079"/>
      <Unknown index="494" dependencies="1081"/>
      <Unknown index="496" dependencies="1083"/>
      <Unknown index="498" dependencies="1085"/>
      <Unknown index="500" dependencies="1087"/>
      <Unknown index="502" dependencies="1089"/>
      <Unknown index="504" dependencies="1091"/>
      <Unknown index="506" dependencies="1093"/>
      <Unknown index="508" dependencies="1095"/>
      <Unknown index="510" dependencies="1097"/>
      <Unknown index="512" dependencies="1099"/>
      <Unknown index="514" dependencies="1101"/>
      <Unknown index="516" dependencies="1103"/>
      <Unknown index="518" dependencies="1105"/>
      <Unknown index="520" dependencies="1107"/>
      <Unknown index="522" dependencies="1109"/>
      <Unknown index="524" dependencies="1111"/>
      <Unknown index="526" dependencies="1113"/>
      <Unknown index="528" dependencies="1115"/>
      <Unknown index="530" dependencies="1117"/>
      <Unknown index="532" dependencies="1119"/>
      <Unknown index="534" dependencies="1121"/>
      <Unknown index="536" dependencies="1123"/>
      <Unknown index="538" dependencies="1125"/>
      <Unknown index="540" dependencies="1127"/>
      <Unknown index="542" dependencies="1129"/>
      <Unknown index="544" dependencies="1131"/>
      <Unknown index="546" dependencies="1133"/>
      <Unknown index="548" dependencies="1135"/>
      <Unknown index="550" dependencies="1137"/>
      <Unknown index="552" dependencies="1139"/>
      <Unknown index="554" dependencies="1141"/>
      <Unknown index="556" dependencies="1143"/>
      <Unknown index="558" dependencies="1145"/>
      <Unknown index="560" dependencies="1147"/>
      <Unknown index="562" dependencies="1149"/>
      <Unknown index="564" dependencies="1151"/>
      <Unknown index="566" dependencies="1153"/>
      <Unknown index="568" dependencies="1155"/>
      <Unknown index="570" dependencies="1157"/>
      <Unknown index="572" dependencies="1159"/>
      <Unknown index="574" dependencies="1161"/>
      <Unknown index="576" dependencies="1163"/>
      <Unknown index="578" dependencies="1165"/>
      <Unknown index="580" dependencies="1167"/>
      <Unknown index="582" dependencies="1169"/>
      <Unknown index="584" dependencies="1171"/>
      <Unknown index="586" dependencies="1173"/>
      <Unknown index="588" dependencies="1175"/>
      <Unknown index="590" dependencies="1177"/>
      <Unknown index="592" dependencies="1179"/>
      <Unknown index="594" dependencies="1181"/>
      <Unknown index="596" dependencies="1183"/>
      <Unknown index="598" dependencies="1185"/>
      <Unknown index="600" dependencies="1187"/>
      <Unknown index="602" dependencies="1189"/>
      <Unknown index="604" dependencies="1191"/>
      <Unknown index="606" dependencies="1193"/>
      <Unknown index="608" dependencies="1195"/>
      <Unknown index="610" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="612" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="614" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="616" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="618" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="620" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205"/>
      <Unknown index="622" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="624" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="626" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="628" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="630" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="632" dependencies="21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226"/>
      <Unknown index="634" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="636" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="638" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="640" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="642" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="644" dependencies="33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247"/>
      <Unknown index="646" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="648" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="650" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="652" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="654" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="656" dependencies="45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268"/>
      <Unknown index="658" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="660" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="662" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="664" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="666" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="668" dependencies="57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289"/>
      <Unknown index="670" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="672" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="674" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="676" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="678" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="680" dependencies="69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310"/>
      <Unknown index="682" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="684" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="686" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="688" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="690" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="692" dependencies="81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331"/>
      <Unknown index="694" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="696" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="698" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="700" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="702" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="704" dependencies="93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352"/>
      <Unknown index="706" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="708" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="710" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="712" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="714" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="716" dependencies="105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373"/>
      <Unknown index="718" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="720" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="722" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="724" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="726" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="728" dependencies="117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394"/>
      <Unknown index="730" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="732" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="734" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="736" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="738" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="740" dependencies="129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415"/>
      <Unknown index="742" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="744" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="746" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="748" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="750" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="752" dependencies="141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436"/>
      <Unknown index="754" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="756" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="758" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="760" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="762" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="764" dependencies="153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457"/>
      <Unknown index="766" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="768" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="770" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="772" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="774" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="776" dependencies="165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478"/>
      <Unknown index="778" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="780" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="782" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="784" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="786" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="788" dependencies="177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499"/>
      <Unknown index="790" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="792" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="794" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="796" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="798" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="800" dependencies="189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520"/>
      <Unknown index="802" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="804" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="806" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="808" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="810" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="812" dependencies="201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541"/>
      <Unknown index="814" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="816" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="818" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="820" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="822" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="824" dependencies="213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562"/>
      <Unknown index="826" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="828" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="830" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="832" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="834" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="836" dependencies="225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583"/>
      <Unknown index="838" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="840" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="842" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="844" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="846" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="848" dependencies="237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604"/>
      <Unknown index="850" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="852" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="854" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="856" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="858" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="860" dependencies="249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625"/>
      <Unknown index="862" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="864" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="866" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="868" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="870" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="872" dependencies="261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646"/>
      <Unknown index="874" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="876" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="878" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="880" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="882" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="884" dependencies="273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667"/>
      <Unknown index="886" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="888" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="890" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="892" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="894" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="896" dependencies="285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688"/>
      <Unknown index="898" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="900" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="902" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="904" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="906" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="908" dependencies="297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709"/>
      <Unknown index="910" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="912" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="914" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="916" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="918" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="920" dependencies="309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730"/>
      <Unknown index="922" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="924" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="926" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="928" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="930" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="932" dependencies="321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751"/>
      <Unknown index="934" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="936" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="938" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="940" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="942" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="944" dependencies="333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772"/>
      <Unknown index="946" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="948" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="950" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="952" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="954" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="956" dependencies="345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793"/>
      <Unknown index="958" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="960" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="962" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="964" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="966" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="968" dependencies="357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814"/>
      <Unknown index="970" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="972" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="974" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="976" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="978" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="980" dependencies="369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835"/>
      <Unknown index="982" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="984" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="986" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="988" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="990" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="992" dependencies="381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856"/>
      <Unknown index="994" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="996" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="998" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="1000" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="1002" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="1004" dependencies="393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877"/>
      <Unknown index="1006" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1008" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1010" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1012" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1014" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1016" dependencies="405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898"/>
      <Unknown index="1018" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1020" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1022" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1024" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1026" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1028" dependencies="417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919"/>
      <Unknown index="1030" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1032" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1034" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1036" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1038" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1040" dependencies="429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940"/>
      <Unknown index="1042" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1044" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1046" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1048" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1050" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1052" dependencies="441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961"/>
      <Unknown index="1054" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1056" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1058" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1060" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1062" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1064" dependencies="453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982"/>
      <Unknown index="1066" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1068" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1070" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1072" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1074" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1076" dependencies="465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003"/>
      <Unknown index="1078" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1080" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1082" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1084" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1086" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1088" dependencies="477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024"/>
      <Unknown index="1090" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1092" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1094" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1096" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1098" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1100" dependencies="489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045"/>
      <Unknown index="1102" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1104" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1106" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1108" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1110" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1112" dependencies="501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066"/>
      <Unknown index="1114" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1116" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1118" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1120" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1122" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1124" dependencies="513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087"/>
      <Unknown index="1126" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1128" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1130" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1132" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1134" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1136" dependencies="525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108"/>
      <Unknown index="1138" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1140" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1142" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1144" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1146" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1148" dependencies="537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129"/>
      <Unknown index="1150" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1152" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1154" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1156" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1158" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1160" dependencies="549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150"/>
      <Unknown index="1162" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1164" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1166" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1168" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1170" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1172" dependencies="561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171"/>
      <Unknown index="1174" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1176" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1178" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1180" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1182" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1184" dependencies="573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192"/>
      <Unknown index="1186" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
      <Unknown index="1188" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
      <Unknown index="1190" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
      <Unknown index="1192" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
      <Unknown index="1194" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
      <Unknown index="1196" dependencies="585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 609 2226 2227 2228"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 611 2226 2227 2228"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 613 2226 2227 2228"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 615 2226 2227 2228"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 617 2226 2227 2228"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 619 2226 2227 2228"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 621 2226 2227 2228"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 623 2226 2227 2228"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 625 2226 2227 2228"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 627 2226 2227 2228"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 629 2226 2227 2228"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 631 2226 2227 2228"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 633 2226 2227 2228"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 635 2226 2227 2228"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 637 2226 2227 2228"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 639 2226 2227 2228"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 641 2226 2227 2228"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 643 2226 2227 2228"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 645 2226 2227 2228"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 647 2226 2227 2228"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 649 2226 2227 2228"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 651 2226 2227 2228"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 653 2226 2227 2228"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 655 2226 2227 2228"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 657 2226 2227 2228"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 659 2226 2227 2228"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 661 2226 2227 2228"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 663 2226 2227 2228"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 665 2226 2227 2228"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 667 2226 2227 2228"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 669 2226 2227 2228"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 671 2226 2227 2228"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 673 2226 2227 2228"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 675 2226 2227 2228"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 677 2226 2227 2228"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 679 2226 2227 2228"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 681 2226 2227 2228"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 683 2226 2227 2228"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 685 2226 2227 2228"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 687 2226 2227 2228"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 689 2226 2227 2228"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 691 2226 2227 2228"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 693 2226 2227 2228"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 695 2226 2227 2228"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 697 2226 2227 2228"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 699 2226 2227 2228"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 701 2226 2227 2228"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 703 2226 2227 2228"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 705 2226 2227 2228"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 707 2226 2227 2228"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 709 2226 2227 2228"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 711 2226 2227 2228"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 713 2226 2227 2228"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 715 2226 2227 2228"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 717 2226 2227 2228"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 719 2226 2227 2228"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 721 2226 2227 2228"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 723 2226 2227 2228"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 725 2226 2227 2228"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 727 2226 2227 2228"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 729 2226 2227 2228"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 731 2226 2227 2228"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 733 2226 2227 2228"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 735 2226 2227 2228"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 737 2226 2227 2228"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 739 2226 2227 2228"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 741 2226 2227 2228"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 743 2226 2227 2228"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 745 2226 2227 2228"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 747 2226 2227 2228"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 749 2226 2227 2228"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 751 2226 2227 2228"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 753 2226 2227 2228"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 755 2226 2227 2228"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 757 2226 2227 2228"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 759 2226 2227 2228"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 761 2226 2227 2228"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 763 2226 2227 2228"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 765 2226 2227 2228"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 767 2226 2227 2228"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 769 2226 2227 2228"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 771 2226 2227 2228"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 773 2226 2227 2228"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 775 2226 2227 2228"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 777 2226 2227 2228"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 779 2226 2227 2228"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 781 2226 2227 2228"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 783 2226 2227 2228"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 785 2226 2227 2228"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 787 2226 2227 2228"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 789 2226 2227 2228"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 791 2226 2227 2228"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 793 2226 2227 2228"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 795 2226 2227 2228"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 797 2226 2227 2228"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 799 2226 2227 2228"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 801 2226 2227 2228"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 803 2226 2227 2228"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 805 2226 2227 2228"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 807 2226 2227 2228"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 809 2226 2227 2228"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 811 2226 2227 2228"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 813 2226 2227 2228"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 815 2226 2227 2228"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 817 2226 2227 2228"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 819 2226 2227 2228"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 821 2226 2227 2228"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 823 2226 2227 2228"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 825 2226 2227 2228"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 827 2226 2227 2228"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 829 2226 2227 2228"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 831 2226 2227 2228"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 833 2226 2227 2228"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 835 2226 2227 2228"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 837 2226 2227 2228"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 839 2226 2227 2228"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 841 2226 2227 2228"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 843 2226 2227 2228"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 845 2226 2227 2228"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 847 2226 2227 2228"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 849 2226 2227 2228"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 851 2226 2227 2228"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 853 2226 2227 2228"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 855 2226 2227 2228"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 857 2226 2227 2228"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 859 2226 2227 2228"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 861 2226 2227 2228"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 863 2226 2227 2228"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 865 2226 2227 2228"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 867 2226 2227 2228"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 869 2226 2227 2228"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 871 2226 2227 2228"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 873 2226 2227 2228"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 875 2226 2227 2228"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 877 2226 2227 2228"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 879 2226 2227 2228"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 881 2226 2227 2228"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 883 2226 2227 2228"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 885 2226 2227 2228"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 887 2226 2227 2228"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 889 2226 2227 2228"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 891 2226 2227 2228"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 893 2226 2227 2228"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 895 2226 2227 2228"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 897 2226 2227 2228"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 899 2226 2227 2228"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 901 2226 2227 2228"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 903 2226 2227 2228"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 905 2226 2227 2228"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 907 2226 2227 2228"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 909 2226 2227 2228"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 911 2226 2227 2228"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 913 2226 2227 2228"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 915 2226 2227 2228"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 917 2226 2227 2228"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 919 2226 2227 2228"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 921 2226 2227 2228"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 923 2226 2227 2228"/>
      <Unknown index="338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 925 2226 2227 2228"/>
      <Unknown index="340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 927 2226 2227 2228"/>
      <Unknown index="342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 929 2226 2227 2228"/>
      <Unknown index="344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 931 2226 2227 2228"/>
      <Unknown index="346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 933 2226 2227 2228"/>
      <Unknown index="348" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 935 2226 2227 2228"/>
      <Unknown index="350" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 937 2226 2227 2228"/>
      <Unknown index="352" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 939 2226 2227 2228"/>
      <Unknown index="354" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 941 2226 2227 2228"/>
      <Unknown index="356" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 943 2226 2227 2228"/>
      <Unknown index="358" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 945 2226 2227 2228"/>
      <Unknown index="360" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 947 2226 2227 2228"/>
      <Unknown index="362" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 949 2226 2227 2228"/>
      <Unknown index="364" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 951 2226 2227 2228"/>
      <Unknown index="366" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 953 2226 2227 2228"/>
      <Unknown index="368" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 955 2226 2227 2228"/>
      <Unknown index="370" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 957 2226 2227 2228"/>
      <Unknown index="372" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 959 2226 2227 2228"/>
      <Unknown index="374" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 961 2226 2227 2228"/>
      <Unknown index="376" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 963 2226 2227 2228"/>
      <Unknown index="378" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 965 2226 2227 2228"/>
      <Unknown index="380" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 967 2226 2227 2228"/>
      <Unknown index="382" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 969 2226 2227 2228"/>
      <Unknown index="384" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 971 2226 2227 2228"/>
      <Unknown index="386" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 973 2226 2227 2228"/>
      <Unknown index="388" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 975 2226 2227 2228"/>
      <Unknown index="390" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 977 2226 2227 2228"/>
      <Unknown index="392" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 979 2226 2227 2228"/>
      <Unknown index="394" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 981 2226 2227 2228"/>
      <Unknown index="396" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 983 2226 2227 2228"/>
      <Unknown index="398" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 985 2226 2227 2228"/>
      <Unknown index="400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 987 2226 2227 2228"/>
      <Unknown index="402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 989 2226 2227 2228"/>
      <Unknown index="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 991 2226 2227 2228"/>
      <Unknown index="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 993 2226 2227 2228"/>
      <Unknown index="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 995 2226 2227 2228"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 997 2226 2227 2228"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 999 2226 2227 2228"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1001 2226 2227 2228"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1003 2226 2227 2228"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1005 2226 2227 2228"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1007 2226 2227 2228"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1009 2226 2227 2228"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1011 2226 2227 2228"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1013 2226 2227 2228"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1015 2226 2227 2228"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1017 2226 2227 2228"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1019 2226 2227 2228"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1021 2226 2227 2228"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1023 2226 2227 2228"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1025 2226 2227 2228"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1027 2226 2227 2228"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1029 2226 2227 2228"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1031 2226 2227 2228"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1033 2226 2227 2228"/>
      <Unknown index="448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1035 2226 2227 2228"/>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1037 2226 2227 2228"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1039 2226 2227 2228"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1041 2226 2227 2228"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1043 2226 2227 2228"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1045 2226 2227 2228"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1047 2226 2227 2228"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1049 2226 2227 2228"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1051 2226 2227 2228"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1053 2226 2227 2228"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1055 2226 2227 2228"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1057 2226 2227 2228"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1059 2226 2227 2228"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1061 2226 2227 2228"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1063 2226 2227 2228"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1065 2226 2227 2228"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1067 2226 2227 2228"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1069 2226 2227 2228"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1071 2226 2227 2228"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1073 2226 2227 2228"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1075 2226 2227 2228"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1077 2226 2227 2228"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1079 2226 2227 2228"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1081 2226 2227 2228"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1083 2226 2227 2228"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1085 2226 2227 2228"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1087 2226 2227 2228"/>
      <Unknown index="502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1089 2226 2227 2228"/>
      <Unknown index="504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1091 2226 2227 2228"/>
      <Unknown index="506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1093 2226 2227 2228"/>
      <Unknown index="508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1095 2226 2227 2228"/>
      <Unknown index="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1097 2226 2227 2228"/>
      <Unknown index="512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1099 2226 2227 2228"/>
      <Unknown index="514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1101 2226 2227 2228"/>
      <Unknown index="516" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1103 2226 2227 2228"/>
      <Unknown index="518" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1105 2226 2227 2228"/>
      <Unknown index="520" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1107 2226 2227 2228"/>
      <Unknown index="522" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1109 2226 2227 2228"/>
      <Unknown index="524" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1111 2226 2227 2228"/>
      <Unknown index="526" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1113 2226 2227 2228"/>
      <Unknown index="528" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1115 2226 2227 2228"/>
      <Unknown index="530" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1117 2226 2227 2228"/>
      <Unknown index="532" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1119 2226 2227 2228"/>
      <Unknown index="534" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1121 2226 2227 2228"/>
      <Unknown index="536" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1123 2226 2227 2228"/>
      <Unknown index="538" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1125 2226 2227 2228"/>
      <Unknown index="540" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1127 2226 2227 2228"/>
      <Unknown index="542" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1129 2226 2227 2228"/>
      <Unknown index="544" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1131 2226 2227 2228"/>
      <Unknown index="546" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1133 2226 2227 2228"/>
      <Unknown index="548" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1135 2226 2227 2228"/>
      <Unknown index="550" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1137 2226 2227 2228"/>
      <Unknown index="552" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1139 2226 2227 2228"/>
      <Unknown index="554" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1141 2226 2227 2228"/>
      <Unknown index="556" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1143 2226 2227 2228"/>
      <Unknown index="558" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1145 2226 2227 2228"/>
      <Unknown index="560" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1147 2226 2227 2228"/>
      <Unknown index="562" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1149 2226 2227 2228"/>
      <Unknown index="564" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1151 2226 2227 2228"/>
      <Unknown index="566" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1153 2226 2227 2228"/>
      <Unknown index="568" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1155 2226 2227 2228"/>
      <Unknown index="570" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1157 2226 2227 2228"/>
      <Unknown index="572" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1159 2226 2227 2228"/>
      <Unknown index="574" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1161 2226 2227 2228"/>
      <Unknown index="576" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1163 2226 2227 2228"/>
      <Unknown index="578" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1165 2226 2227 2228"/>
      <Unknown index="580" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1167 2226 2227 2228"/>
      <Unknown index="582" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1169 2226 2227 2228"/>
      <Unknown index="584" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1171 2226 2227 2228"/>
      <Unknown index="586" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1173 2226 2227 2228"/>
      <Unknown index="588" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1175 2226 2227 2228"/>
      <Unknown index="590" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1177 2226 2227 2228"/>
      <Unknown index="592" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1179 2226 2227 2228"/>
      <Unknown index="594" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1181 2226 2227 2228"/>
      <Unknown index="596" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1183 2226 2227 2228"/>
      <Unknown index="598" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1185 2226 2227 2228"/>
      <Unknown index="600" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1187 2226 2227 2228"/>
      <Unknown index="602" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1189 2226 2227 2228"/>
      <Unknown index="604" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1191 2226 2227 2228"/>
      <Unknown index="606" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1193 2226 2227 2228"/>
      <Unknown index="608" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1195 2226 2227 2228"/>
      <Unknown index="610" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="612" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="614" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="616" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="618" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="620" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 1200 1201 1202 1203 1204 1205 2226 2227 2228"/>
      <Unknown index="622" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="624" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="626" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="628" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="630" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="632" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 23 25 27 29 31 33 35 37 39 41 43 45 47 49 51 53 55 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 1221 1222 1223 1224 1225 1226 2226 2227 2228"/>
      <Unknown index="634" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="636" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="638" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="640" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="642" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="644" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 35 37 39 41 43 45 47 49 51 53 55 57 59 61 63 65 67 609 611 613 615 617 619 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 1242 1243 1244 1245 1246 1247 2226 2227 2228"/>
      <Unknown index="646" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="648" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="650" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="652" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="654" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="656" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 47 49 51 53 55 57 59 61 63 65 67 69 71 73 75 77 79 621 623 625 627 629 631 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 1263 1264 1265 1266 1267 1268 2226 2227 2228"/>
      <Unknown index="658" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="660" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="662" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="664" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="666" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="668" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 59 61 63 65 67 69 71 73 75 77 79 81 83 85 87 89 91 633 635 637 639 641 643 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 1284 1285 1286 1287 1288 1289 2226 2227 2228"/>
      <Unknown index="670" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="672" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="674" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="676" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="678" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="680" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 71 73 75 77 79 81 83 85 87 89 91 93 95 97 99 101 103 645 647 649 651 653 655 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 1305 1306 1307 1308 1309 1310 2226 2227 2228"/>
      <Unknown index="682" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="684" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="686" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="688" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="690" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="692" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 83 85 87 89 91 93 95 97 99 101 103 105 107 109 111 113 115 657 659 661 663 665 667 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 1326 1327 1328 1329 1330 1331 2226 2227 2228"/>
      <Unknown index="694" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="696" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="698" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="700" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="702" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="704" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 95 97 99 101 103 105 107 109 111 113 115 117 119 121 123 125 127 669 671 673 675 677 679 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 1347 1348 1349 1350 1351 1352 2226 2227 2228"/>
      <Unknown index="706" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="708" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="710" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="712" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="714" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="716" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 107 109 111 113 115 117 119 121 123 125 127 129 131 133 135 137 139 681 683 685 687 689 691 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 1368 1369 1370 1371 1372 1373 2226 2227 2228"/>
      <Unknown index="718" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="720" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="722" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="724" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="726" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="728" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 119 121 123 125 127 129 131 133 135 137 139 141 143 145 147 149 151 693 695 697 699 701 703 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 1389 1390 1391 1392 1393 1394 2226 2227 2228"/>
      <Unknown index="730" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="732" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="734" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="736" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="738" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="740" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 131 133 135 137 139 141 143 145 147 149 151 153 155 157 159 161 163 705 707 709 711 713 715 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 1410 1411 1412 1413 1414 1415 2226 2227 2228"/>
      <Unknown index="742" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="744" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="746" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="748" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="750" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="752" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 143 145 147 149 151 153 155 157 159 161 163 165 167 169 171 173 175 717 719 721 723 725 727 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 1431 1432 1433 1434 1435 1436 2226 2227 2228"/>
      <Unknown index="754" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="756" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="758" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="760" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="762" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="764" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 155 157 159 161 163 165 167 169 171 173 175 177 179 181 183 185 187 729 731 733 735 737 739 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 1452 1453 1454 1455 1456 1457 2226 2227 2228"/>
      <Unknown index="766" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="768" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="770" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="772" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="774" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="776" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 167 169 171 173 175 177 179 181 183 185 187 189 191 193 195 197 199 741 743 745 747 749 751 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 1473 1474 1475 1476 1477 1478 2226 2227 2228"/>
      <Unknown index="778" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="780" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="782" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="784" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="786" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="788" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 179 181 183 185 187 189 191 193 195 197 199 201 203 205 207 209 211 753 755 757 759 761 763 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 1494 1495 1496 1497 1498 1499 2226 2227 2228"/>
      <Unknown index="790" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="792" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="794" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="796" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="798" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="800" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 191 193 195 197 199 201 203 205 207 209 211 213 215 217 219 221 223 765 767 769 771 773 775 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 1515 1516 1517 1518 1519 1520 2226 2227 2228"/>
      <Unknown index="802" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="804" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="806" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="808" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="810" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="812" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 203 205 207 209 211 213 215 217 219 221 223 225 227 229 231 233 235 777 779 781 783 785 787 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 1536 1537 1538 1539 1540 1541 2226 2227 2228"/>
      <Unknown index="814" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="816" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="818" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="820" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="822" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="824" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 215 217 219 221 223 225 227 229 231 233 235 237 239 241 243 245 247 789 791 793 795 797 799 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 1557 1558 1559 1560 1561 1562 2226 2227 2228"/>
      <Unknown index="826" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="828" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="830" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="832" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="834" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="836" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 227 229 231 233 235 237 239 241 243 245 247 249 251 253 255 257 259 801 803 805 807 809 811 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 1578 1579 1580 1581 1582 1583 2226 2227 2228"/>
      <Unknown index="838" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="840" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="842" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="844" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="846" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="848" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 239 241 243 245 247 249 251 253 255 257 259 261 263 265 267 269 271 813 815 817 819 821 823 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 1599 1600 1601 1602 1603 1604 2226 2227 2228"/>
      <Unknown index="850" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="852" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="854" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="856" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="858" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="860" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 251 253 255 257 259 261 263 265 267 269 271 273 275 277 279 281 283 825 827 829 831 833 835 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 1620 1621 1622 1623 1624 1625 2226 2227 2228"/>
      <Unknown index="862" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="864" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="866" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="868" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="870" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="872" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 263 265 267 269 271 273 275 277 279 281 283 285 287 289 291 293 295 837 839 841 843 845 847 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 1641 1642 1643 1644 1645 1646 2226 2227 2228"/>
      <Unknown index="874" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="876" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="878" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="880" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="882" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="884" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 275 277 279 281 283 285 287 289 291 293 295 297 299 301 303 305 307 849 851 853 855 857 859 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 1662 1663 1664 1665 1666 1667 2226 2227 2228"/>
      <Unknown index="886" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="888" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="890" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="892" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="894" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="896" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 287 289 291 293 295 297 299 301 303 305 307 309 311 313 315 317 319 861 863 865 867 869 871 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 1683 1684 1685 1686 1687 1688 2226 2227 2228"/>
      <Unknown index="898" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="900" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="902" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="904" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="906" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="908" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 299 301 303 305 307 309 311 313 315 317 319 321 323 325 327 329 331 873 875 877 879 881 883 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 1704 1705 1706 1707 1708 1709 2226 2227 2228"/>
      <Unknown index="910" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="912" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="914" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="916" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="918" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="920" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 311 313 315 317 319 321 323 325 327 329 331 333 335 337 339 341 343 885 887 889 891 893 895 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 1725 1726 1727 1728 1729 1730 2226 2227 2228"/>
      <Unknown index="922" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="924" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="926" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="928" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="930" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="932" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 323 325 327 329 331 333 335 337 339 341 343 345 347 349 351 353 355 897 899 901 903 905 907 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 1746 1747 1748 1749 1750 1751 2226 2227 2228"/>
      <Unknown index="934" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="936" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="938" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="940" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="942" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="944" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 335 337 339 341 343 345 347 349 351 353 355 357 359 361 363 365 367 909 911 913 915 917 919 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 1767 1768 1769 1770 1771 1772 2226 2227 2228"/>
      <Unknown index="946" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="948" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="950" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="952" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="954" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="956" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 347 349 351 353 355 357 359 361 363 365 367 369 371 373 375 377 379 921 923 925 927 929 931 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 1788 1789 1790 1791 1792 1793 2226 2227 2228"/>
      <Unknown index="958" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="960" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="962" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="964" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="966" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="968" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 359 361 363 365 367 369 371 373 375 377 379 381 383 385 387 389 391 933 935 937 939 941 943 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 1809 1810 1811 1812 1813 1814 2226 2227 2228"/>
      <Unknown index="970" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="972" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="974" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="976" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="978" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="980" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 371 373 375 377 379 381 383 385 387 389 391 393 395 397 399 401 403 945 947 949 951 953 955 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1830 1831 1832 1833 1834 1835 2226 2227 2228"/>
      <Unknown index="982" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="984" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="986" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="988" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="990" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="992" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 383 385 387 389 391 393 395 397 399 401 403 405 407 409 411 413 415 957 959 961 963 965 967 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1851 1852 1853 1854 1855 1856 2226 2227 2228"/>
      <Unknown index="994" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="996" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="998" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="1000" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="1002" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="1004" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 395 397 399 401 403 405 407 409 411 413 415 417 419 421 423 425 427 969 971 973 975 977 979 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1872 1873 1874 1875 1876 1877 2226 2227 2228"/>
      <Unknown index="1006" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1008" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1010" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1012" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1014" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1016" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 407 409 411 413 415 417 419 421 423 425 427 429 431 433 435 437 439 981 983 985 987 989 991 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1893 1894 1895 1896 1897 1898 2226 2227 2228"/>
      <Unknown index="1018" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1020" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1022" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1024" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1026" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1028" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 419 421 423 425 427 429 431 433 435 437 439 441 443 445 447 449 451 993 995 997 999 1001 1003 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1914 1915 1916 1917 1918 1919 2226 2227 2228"/>
      <Unknown index="1030" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1032" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1034" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1036" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1038" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1040" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 431 433 435 437 439 441 443 445 447 449 451 453 455 457 459 461 463 1005 1007 1009 1011 1013 1015 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1935 1936 1937 1938 1939 1940 2226 2227 2228"/>
      <Unknown index="1042" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1044" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1046" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1048" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1050" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1052" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 443 445 447 449 451 453 455 457 459 461 463 465 467 469 471 473 475 1017 1019 1021 1023 1025 1027 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1956 1957 1958 1959 1960 1961 2226 2227 2228"/>
      <Unknown index="1054" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1056" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1058" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1060" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1062" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1064" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 455 457 459 461 463 465 467 469 471 473 475 477 479 481 483 485 487 1029 1031 1033 1035 1037 1039 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1977 1978 1979 1980 1981 1982 2226 2227 2228"/>
      <Unknown index="1066" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1068" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1070" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1072" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1074" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1076" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 467 469 471 473 475 477 479 481 483 485 487 489 491 493 495 497 499 1041 1043 1045 1047 1049 1051 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1998 1999 2000 2001 2002 2003 2226 2227 2228"/>
      <Unknown index="1078" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1080" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1082" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1084" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1086" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1088" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 479 481 483 485 487 489 491 493 495 497 499 501 503 505 507 509 511 1053 1055 1057 1059 1061 1063 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 2019 2020 2021 2022 2023 2024 2226 2227 2228"/>
      <Unknown index="1090" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1092" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1094" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1096" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1098" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 491 493 495 497 499 501 503 505 507 509 511 513 515 517 519 521 523 1065 1067 1069 1071 1073 1075 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 2040 2041 2042 2043 2044 2045 2226 2227 2228"/>
      <Unknown index="1102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 503 505 507 509 511 513 515 517 519 521 523 525 527 529 531 533 535 1077 1079 1081 1083 1085 1087 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 2061 2062 2063 2064 2065 2066 2226 2227 2228"/>
      <Unknown index="1114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 515 517 519 521 523 525 527 529 531 533 535 537 539 541 543 545 547 1089 1091 1093 1095 1097 1099 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 2082 2083 2084 2085 2086 2087 2226 2227 2228"/>
      <Unknown index="1126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 527 529 531 533 535 537 539 541 543 545 547 549 551 553 555 557 559 1101 1103 1105 1107 1109 1111 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 2103 2104 2105 2106 2107 2108 2226 2227 2228"/>
      <Unknown index="1138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 539 541 543 545 547 549 551 553 555 557 559 561 563 565 567 569 571 1113 1115 1117 1119 1121 1123 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 2124 2125 2126 2127 2128 2129 2226 2227 2228"/>
      <Unknown index="1150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 551 553 555 557 559 561 563 565 567 569 571 573 575 577 579 581 583 1125 1127 1129 1131 1133 1135 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 2145 2146 2147 2148 2149 2150 2226 2227 2228"/>
      <Unknown index="1162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 563 565 567 569 571 573 575 577 579 581 583 585 587 589 591 593 595 1137 1139 1141 1143 1145 1147 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2166 2167 2168 2169 2170 2171 2226 2227 2228"/>
      <Unknown index="1174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 575 577 579 581 583 585 587 589 591 593 595 597 599 601 603 605 607 1149 1151 1153 1155 1157 1159 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2187 2188 2189 2190 2191 2192 2226 2227 2228"/>
      <Unknown index="1186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 587 589 591 593 595 597 599 601 603 605 607 1161 1163 1165 1167 1169 1171 1173 1175 1177 1179 1181 1183 1185 1187 1189 1191 1193 1195 2208 2209 2210 2211 2212 2213 2226 2227 2228"/>
      <Unknown index="1197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 2226 2227 2228"/>
      <Unknown index="1207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 23 2226 2227 2228"/>
      <Unknown index="1208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 25 2226 2227 2228"/>
      <Unknown index="1209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 27 2226 2227 2228"/>
      <Unknown index="1210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 2226 2227 2228"/>
      <Unknown index="1211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 31 2226 2227 2228"/>
      <Unknown index="1212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 609 2226 2227 2228"/>
      <Unknown index="1213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 611 2226 2227 2228"/>
      <Unknown index="1214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 613 2226 2227 2228"/>
      <Unknown index="1215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 615 2226 2227 2228"/>
      <Unknown index="1216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 617 2226 2227 2228"/>
      <Unknown index="1217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 619 2226 2227 2228"/>
      <Unknown index="1218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 33 2226 2227 2228"/>
      <Unknown index="1228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 35 2226 2227 2228"/>
      <Unknown index="1229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 37 2226 2227 2228"/>
      <Unknown index="1230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 39 2226 2227 2228"/>
      <Unknown index="1231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 41 2226 2227 2228"/>
      <Unknown index="1232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 43 2226 2227 2228"/>
      <Unknown index="1233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 621 2226 2227 2228"/>
      <Unknown index="1234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 623 2226 2227 2228"/>
      <Unknown index="1235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 625 2226 2227 2228"/>
      <Unknown index="1236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 627 2226 2227 2228"/>
      <Unknown index="1237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 629 2226 2227 2228"/>
      <Unknown index="1238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 631 2226 2227 2228"/>
      <Unknown index="1239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 45 2226 2227 2228"/>
      <Unknown index="1249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 47 2226 2227 2228"/>
      <Unknown index="1250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 49 2226 2227 2228"/>
      <Unknown index="1251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 51 2226 2227 2228"/>
      <Unknown index="1252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 53 2226 2227 2228"/>
      <Unknown index="1253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 55 2226 2227 2228"/>
      <Unknown index="1254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 633 2226 2227 2228"/>
      <Unknown index="1255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 635 2226 2227 2228"/>
      <Unknown index="1256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 637 2226 2227 2228"/>
      <Unknown index="1257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 639 2226 2227 2228"/>
      <Unknown index="1258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 641 2226 2227 2228"/>
      <Unknown index="1259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 643 2226 2227 2228"/>
      <Unknown index="1260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 57 2226 2227 2228"/>
      <Unknown index="1270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 59 2226 2227 2228"/>
      <Unknown index="1271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 61 2226 2227 2228"/>
      <Unknown index="1272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 63 2226 2227 2228"/>
      <Unknown index="1273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 65 2226 2227 2228"/>
      <Unknown index="1274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 67 2226 2227 2228"/>
      <Unknown index="1275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 645 2226 2227 2228"/>
      <Unknown index="1276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 647 2226 2227 2228"/>
      <Unknown index="1277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 649 2226 2227 2228"/>
      <Unknown index="1278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 651 2226 2227 2228"/>
      <Unknown index="1279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 653 2226 2227 2228"/>
      <Unknown index="1280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 655 2226 2227 2228"/>
      <Unknown index="1281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 69 2226 2227 2228"/>
      <Unknown index="1291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 71 2226 2227 2228"/>
      <Unknown index="1292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 73 2226 2227 2228"/>
      <Unknown index="1293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 2226 2227 2228"/>
      <Unknown index="1294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 77 2226 2227 2228"/>
      <Unknown index="1295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 79 2226 2227 2228"/>
      <Unknown index="1296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 657 2226 2227 2228"/>
      <Unknown index="1297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 659 2226 2227 2228"/>
      <Unknown index="1298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 661 2226 2227 2228"/>
      <Unknown index="1299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 663 2226 2227 2228"/>
      <Unknown index="1300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 665 2226 2227 2228"/>
      <Unknown index="1301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 667 2226 2227 2228"/>
      <Unknown index="1302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 81 2226 2227 2228"/>
      <Unknown index="1312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 83 2226 2227 2228"/>
      <Unknown index="1313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 85 2226 2227 2228"/>
      <Unknown index="1314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 87 2226 2227 2228"/>
      <Unknown index="1315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 89 2226 2227 2228"/>
      <Unknown index="1316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 91 2226 2227 2228"/>
      <Unknown index="1317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 669 2226 2227 2228"/>
      <Unknown index="1318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 671 2226 2227 2228"/>
      <Unknown index="1319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 673 2226 2227 2228"/>
      <Unknown index="1320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 675 2226 2227 2228"/>
      <Unknown index="1321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 677 2226 2227 2228"/>
      <Unknown index="1322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 679 2226 2227 2228"/>
      <Unknown index="1323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 93 2226 2227 2228"/>
      <Unknown index="1333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 95 2226 2227 2228"/>
      <Unknown index="1334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 97 2226 2227 2228"/>
      <Unknown index="1335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 99 2226 2227 2228"/>
      <Unknown index="1336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 101 2226 2227 2228"/>
      <Unknown index="1337" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 103 2226 2227 2228"/>
      <Unknown index="1338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 681 2226 2227 2228"/>
      <Unknown index="1339" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 683 2226 2227 2228"/>
      <Unknown index="1340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 685 2226 2227 2228"/>
      <Unknown index="1341" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 687 2226 2227 2228"/>
      <Unknown index="1342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 689 2226 2227 2228"/>
      <Unknown index="1343" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 691 2226 2227 2228"/>
      <Unknown index="1344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1345" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1353" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 105 2226 2227 2228"/>
      <Unknown index="1354" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 107 2226 2227 2228"/>
      <Unknown index="1355" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 109 2226 2227 2228"/>
      <Unknown index="1356" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 111 2226 2227 2228"/>
      <Unknown index="1357" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 113 2226 2227 2228"/>
      <Unknown index="1358" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 115 2226 2227 2228"/>
      <Unknown index="1359" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 693 2226 2227 2228"/>
      <Unknown index="1360" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 695 2226 2227 2228"/>
      <Unknown index="1361" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 697 2226 2227 2228"/>
      <Unknown index="1362" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 699 2226 2227 2228"/>
      <Unknown index="1363" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 701 2226 2227 2228"/>
      <Unknown index="1364" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 703 2226 2227 2228"/>
      <Unknown index="1365" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1366" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1367" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1374" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 117 2226 2227 2228"/>
      <Unknown index="1375" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 119 2226 2227 2228"/>
      <Unknown index="1376" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 121 2226 2227 2228"/>
      <Unknown index="1377" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 123 2226 2227 2228"/>
      <Unknown index="1378" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 125 2226 2227 2228"/>
      <Unknown index="1379" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 127 2226 2227 2228"/>
      <Unknown index="1380" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 705 2226 2227 2228"/>
      <Unknown index="1381" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 707 2226 2227 2228"/>
      <Unknown index="1382" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 709 2226 2227 2228"/>
      <Unknown index="1383" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 711 2226 2227 2228"/>
      <Unknown index="1384" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 713 2226 2227 2228"/>
      <Unknown index="1385" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 715 2226 2227 2228"/>
      <Unknown index="1386" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1387" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1388" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1395" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 129 2226 2227 2228"/>
      <Unknown index="1396" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 131 2226 2227 2228"/>
      <Unknown index="1397" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 133 2226 2227 2228"/>
      <Unknown index="1398" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 135 2226 2227 2228"/>
      <Unknown index="1399" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 137 2226 2227 2228"/>
      <Unknown index="1400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 139 2226 2227 2228"/>
      <Unknown index="1401" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 717 2226 2227 2228"/>
      <Unknown index="1402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 719 2226 2227 2228"/>
      <Unknown index="1403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 721 2226 2227 2228"/>
      <Unknown index="1404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 723 2226 2227 2228"/>
      <Unknown index="1405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 725 2226 2227 2228"/>
      <Unknown index="1406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 727 2226 2227 2228"/>
      <Unknown index="1407" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 141 2226 2227 2228"/>
      <Unknown index="1417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 143 2226 2227 2228"/>
      <Unknown index="1418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 145 2226 2227 2228"/>
      <Unknown index="1419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 147 2226 2227 2228"/>
      <Unknown index="1420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 149 2226 2227 2228"/>
      <Unknown index="1421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 151 2226 2227 2228"/>
      <Unknown index="1422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 729 2226 2227 2228"/>
      <Unknown index="1423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 731 2226 2227 2228"/>
      <Unknown index="1424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 733 2226 2227 2228"/>
      <Unknown index="1425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 735 2226 2227 2228"/>
      <Unknown index="1426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 737 2226 2227 2228"/>
      <Unknown index="1427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 739 2226 2227 2228"/>
      <Unknown index="1428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 153 2226 2227 2228"/>
      <Unknown index="1438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 155 2226 2227 2228"/>
      <Unknown index="1439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 157 2226 2227 2228"/>
      <Unknown index="1440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 159 2226 2227 2228"/>
      <Unknown index="1441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 161 2226 2227 2228"/>
      <Unknown index="1442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 163 2226 2227 2228"/>
      <Unknown index="1443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 741 2226 2227 2228"/>
      <Unknown index="1444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 743 2226 2227 2228"/>
      <Unknown index="1445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 745 2226 2227 2228"/>
      <Unknown index="1446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 747 2226 2227 2228"/>
      <Unknown index="1447" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 749 2226 2227 2228"/>
      <Unknown index="1448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 751 2226 2227 2228"/>
      <Unknown index="1449" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 165 2226 2227 2228"/>
      <Unknown index="1459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 167 2226 2227 2228"/>
      <Unknown index="1460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 169 2226 2227 2228"/>
      <Unknown index="1461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 171 2226 2227 2228"/>
      <Unknown index="1462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 173 2226 2227 2228"/>
      <Unknown index="1463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 175 2226 2227 2228"/>
      <Unknown index="1464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 753 2226 2227 2228"/>
      <Unknown index="1465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 755 2226 2227 2228"/>
      <Unknown index="1466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 757 2226 2227 2228"/>
      <Unknown index="1467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 759 2226 2227 2228"/>
      <Unknown index="1468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 761 2226 2227 2228"/>
      <Unknown index="1469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 763 2226 2227 2228"/>
      <Unknown index="1470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 177 2226 2227 2228"/>
      <Unknown index="1480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 179 2226 2227 2228"/>
      <Unknown index="1481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 181 2226 2227 2228"/>
      <Unknown index="1482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 183 2226 2227 2228"/>
      <Unknown index="1483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 185 2226 2227 2228"/>
      <Unknown index="1484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 187 2226 2227 2228"/>
      <Unknown index="1485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 765 2226 2227 2228"/>
      <Unknown index="1486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 767 2226 2227 2228"/>
      <Unknown index="1487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 769 2226 2227 2228"/>
      <Unknown index="1488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 771 2226 2227 2228"/>
      <Unknown index="1489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 773 2226 2227 2228"/>
      <Unknown index="1490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 775 2226 2227 2228"/>
      <Unknown index="1491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 189 2226 2227 2228"/>
      <Unknown index="1501" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 191 2226 2227 2228"/>
      <Unknown index="1502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 193 2226 2227 2228"/>
      <Unknown index="1503" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 195 2226 2227 2228"/>
      <Unknown index="1504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 197 2226 2227 2228"/>
      <Unknown index="1505" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 199 2226 2227 2228"/>
      <Unknown index="1506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 777 2226 2227 2228"/>
      <Unknown index="1507" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 779 2226 2227 2228"/>
      <Unknown index="1508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 781 2226 2227 2228"/>
      <Unknown index="1509" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 783 2226 2227 2228"/>
      <Unknown index="1510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 785 2226 2227 2228"/>
      <Unknown index="1511" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 787 2226 2227 2228"/>
      <Unknown index="1512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1513" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1521" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 201 2226 2227 2228"/>
      <Unknown index="1522" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 203 2226 2227 2228"/>
      <Unknown index="1523" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 205 2226 2227 2228"/>
      <Unknown index="1524" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 207 2226 2227 2228"/>
      <Unknown index="1525" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 209 2226 2227 2228"/>
      <Unknown index="1526" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 211 2226 2227 2228"/>
      <Unknown index="1527" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 789 2226 2227 2228"/>
      <Unknown index="1528" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 791 2226 2227 2228"/>
      <Unknown index="1529" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 793 2226 2227 2228"/>
      <Unknown index="1530" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 795 2226 2227 2228"/>
      <Unknown index="1531" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 797 2226 2227 2228"/>
      <Unknown index="1532" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 799 2226 2227 2228"/>
      <Unknown index="1533" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1534" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1535" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1542" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 213 2226 2227 2228"/>
      <Unknown index="1543" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 215 2226 2227 2228"/>
      <Unknown index="1544" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 217 2226 2227 2228"/>
      <Unknown index="1545" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 219 2226 2227 2228"/>
      <Unknown index="1546" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 221 2226 2227 2228"/>
      <Unknown index="1547" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 223 2226 2227 2228"/>
      <Unknown index="1548" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 801 2226 2227 2228"/>
      <Unknown index="1549" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 803 2226 2227 2228"/>
      <Unknown index="1550" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 805 2226 2227 2228"/>
      <Unknown index="1551" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 807 2226 2227 2228"/>
      <Unknown index="1552" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 809 2226 2227 2228"/>
      <Unknown index="1553" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 811 2226 2227 2228"/>
      <Unknown index="1554" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1555" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1556" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1563" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 225 2226 2227 2228"/>
      <Unknown index="1564" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 227 2226 2227 2228"/>
      <Unknown index="1565" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 229 2226 2227 2228"/>
      <Unknown index="1566" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 231 2226 2227 2228"/>
      <Unknown index="1567" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 233 2226 2227 2228"/>
      <Unknown index="1568" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 235 2226 2227 2228"/>
      <Unknown index="1569" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 813 2226 2227 2228"/>
      <Unknown index="1570" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 815 2226 2227 2228"/>
      <Unknown index="1571" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 817 2226 2227 2228"/>
      <Unknown index="1572" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 819 2226 2227 2228"/>
      <Unknown index="1573" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 821 2226 2227 2228"/>
      <Unknown index="1574" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 823 2226 2227 2228"/>
      <Unknown index="1575" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1576" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1577" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1584" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 237 2226 2227 2228"/>
      <Unknown index="1585" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 239 2226 2227 2228"/>
      <Unknown index="1586" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 241 2226 2227 2228"/>
      <Unknown index="1587" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 243 2226 2227 2228"/>
      <Unknown index="1588" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 245 2226 2227 2228"/>
      <Unknown index="1589" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 247 2226 2227 2228"/>
      <Unknown index="1590" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 825 2226 2227 2228"/>
      <Unknown index="1591" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 827 2226 2227 2228"/>
      <Unknown index="1592" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 829 2226 2227 2228"/>
      <Unknown index="1593" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 831 2226 2227 2228"/>
      <Unknown index="1594" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 833 2226 2227 2228"/>
      <Unknown index="1595" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 835 2226 2227 2228"/>
      <Unknown index="1596" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1597" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1598" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1605" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 249 2226 2227 2228"/>
      <Unknown index="1606" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 251 2226 2227 2228"/>
      <Unknown index="1607" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 253 2226 2227 2228"/>
      <Unknown index="1608" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 255 2226 2227 2228"/>
      <Unknown index="1609" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 257 2226 2227 2228"/>
      <Unknown index="1610" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 259 2226 2227 2228"/>
      <Unknown index="1611" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 837 2226 2227 2228"/>
      <Unknown index="1612" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 839 2226 2227 2228"/>
      <Unknown index="1613" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 841 2226 2227 2228"/>
      <Unknown index="1614" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 843 2226 2227 2228"/>
      <Unknown index="1615" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 845 2226 2227 2228"/>
      <Unknown index="1616" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 847 2226 2227 2228"/>
      <Unknown index="1617" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1618" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1619" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1626" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 261 2226 2227 2228"/>
      <Unknown index="1627" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 263 2226 2227 2228"/>
      <Unknown index="1628" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 265 2226 2227 2228"/>
      <Unknown index="1629" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 267 2226 2227 2228"/>
      <Unknown index="1630" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 269 2226 2227 2228"/>
      <Unknown index="1631" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 271 2226 2227 2228"/>
      <Unknown index="1632" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 849 2226 2227 2228"/>
      <Unknown index="1633" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 851 2226 2227 2228"/>
      <Unknown index="1634" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 853 2226 2227 2228"/>
      <Unknown index="1635" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 855 2226 2227 2228"/>
      <Unknown index="1636" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 857 2226 2227 2228"/>
      <Unknown index="1637" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 859 2226 2227 2228"/>
      <Unknown index="1638" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1639" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1640" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1647" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 273 2226 2227 2228"/>
      <Unknown index="1648" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 275 2226 2227 2228"/>
      <Unknown index="1649" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 277 2226 2227 2228"/>
      <Unknown index="1650" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 279 2226 2227 2228"/>
      <Unknown index="1651" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 281 2226 2227 2228"/>
      <Unknown index="1652" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 283 2226 2227 2228"/>
      <Unknown index="1653" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 861 2226 2227 2228"/>
      <Unknown index="1654" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 863 2226 2227 2228"/>
      <Unknown index="1655" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 865 2226 2227 2228"/>
      <Unknown index="1656" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 867 2226 2227 2228"/>
      <Unknown index="1657" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 869 2226 2227 2228"/>
      <Unknown index="1658" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 871 2226 2227 2228"/>
      <Unknown index="1659" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1660" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1661" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1668" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 285 2226 2227 2228"/>
      <Unknown index="1669" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 287 2226 2227 2228"/>
      <Unknown index="1670" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 289 2226 2227 2228"/>
      <Unknown index="1671" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 291 2226 2227 2228"/>
      <Unknown index="1672" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 293 2226 2227 2228"/>
      <Unknown index="1673" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 295 2226 2227 2228"/>
      <Unknown index="1674" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 873 2226 2227 2228"/>
      <Unknown index="1675" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 875 2226 2227 2228"/>
      <Unknown index="1676" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 877 2226 2227 2228"/>
      <Unknown index="1677" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 879 2226 2227 2228"/>
      <Unknown index="1678" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 881 2226 2227 2228"/>
      <Unknown index="1679" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 883 2226 2227 2228"/>
      <Unknown index="1680" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1681" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1682" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1689" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 297 2226 2227 2228"/>
      <Unknown index="1690" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 299 2226 2227 2228"/>
      <Unknown index="1691" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 301 2226 2227 2228"/>
      <Unknown index="1692" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 303 2226 2227 2228"/>
      <Unknown index="1693" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 305 2226 2227 2228"/>
      <Unknown index="1694" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 307 2226 2227 2228"/>
      <Unknown index="1695" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 885 2226 2227 2228"/>
      <Unknown index="1696" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 887 2226 2227 2228"/>
      <Unknown index="1697" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 889 2226 2227 2228"/>
      <Unknown index="1698" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 891 2226 2227 2228"/>
      <Unknown index="1699" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 893 2226 2227 2228"/>
      <Unknown index="1700" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 895 2226 2227 2228"/>
      <Unknown index="1701" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1702" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1703" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1710" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 309 2226 2227 2228"/>
      <Unknown index="1711" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 311 2226 2227 2228"/>
      <Unknown index="1712" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 313 2226 2227 2228"/>
      <Unknown index="1713" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 315 2226 2227 2228"/>
      <Unknown index="1714" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 317 2226 2227 2228"/>
      <Unknown index="1715" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 319 2226 2227 2228"/>
      <Unknown index="1716" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 897 2226 2227 2228"/>
      <Unknown index="1717" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 899 2226 2227 2228"/>
      <Unknown index="1718" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 901 2226 2227 2228"/>
      <Unknown index="1719" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 903 2226 2227 2228"/>
      <Unknown index="1720" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 905 2226 2227 2228"/>
      <Unknown index="1721" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 907 2226 2227 2228"/>
      <Unknown index="1722" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1723" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1724" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1731" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 321 2226 2227 2228"/>
      <Unknown index="1732" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 323 2226 2227 2228"/>
      <Unknown index="1733" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 325 2226 2227 2228"/>
      <Unknown index="1734" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 327 2226 2227 2228"/>
      <Unknown index="1735" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 329 2226 2227 2228"/>
      <Unknown index="1736" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 331 2226 2227 2228"/>
      <Unknown index="1737" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 909 2226 2227 2228"/>
      <Unknown index="1738" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 911 2226 2227 2228"/>
      <Unknown index="1739" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 913 2226 2227 2228"/>
      <Unknown index="1740" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 915 2226 2227 2228"/>
      <Unknown index="1741" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 917 2226 2227 2228"/>
      <Unknown index="1742" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 919 2226 2227 2228"/>
      <Unknown index="1743" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1744" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1745" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1752" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 333 2226 2227 2228"/>
      <Unknown index="1753" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 335 2226 2227 2228"/>
      <Unknown index="1754" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 337 2226 2227 2228"/>
      <Unknown index="1755" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 339 2226 2227 2228"/>
      <Unknown index="1756" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 341 2226 2227 2228"/>
      <Unknown index="1757" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 343 2226 2227 2228"/>
      <Unknown index="1758" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 921 2226 2227 2228"/>
      <Unknown index="1759" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 923 2226 2227 2228"/>
      <Unknown index="1760" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 925 2226 2227 2228"/>
      <Unknown index="1761" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 927 2226 2227 2228"/>
      <Unknown index="1762" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 929 2226 2227 2228"/>
      <Unknown index="1763" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 931 2226 2227 2228"/>
      <Unknown index="1764" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1765" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1766" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1773" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 345 2226 2227 2228"/>
      <Unknown index="1774" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 347 2226 2227 2228"/>
      <Unknown index="1775" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 349 2226 2227 2228"/>
      <Unknown index="1776" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 351 2226 2227 2228"/>
      <Unknown index="1777" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 353 2226 2227 2228"/>
      <Unknown index="1778" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 355 2226 2227 2228"/>
      <Unknown index="1779" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 933 2226 2227 2228"/>
      <Unknown index="1780" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 935 2226 2227 2228"/>
      <Unknown index="1781" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 937 2226 2227 2228"/>
      <Unknown index="1782" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 939 2226 2227 2228"/>
      <Unknown index="1783" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 941 2226 2227 2228"/>
      <Unknown index="1784" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 943 2226 2227 2228"/>
      <Unknown index="1785" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1786" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1787" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1794" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 357 2226 2227 2228"/>
      <Unknown index="1795" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 359 2226 2227 2228"/>
      <Unknown index="1796" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 361 2226 2227 2228"/>
      <Unknown index="1797" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 363 2226 2227 2228"/>
      <Unknown index="1798" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 365 2226 2227 2228"/>
      <Unknown index="1799" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 367 2226 2227 2228"/>
      <Unknown index="1800" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 945 2226 2227 2228"/>
      <Unknown index="1801" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 947 2226 2227 2228"/>
      <Unknown index="1802" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 949 2226 2227 2228"/>
      <Unknown index="1803" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 951 2226 2227 2228"/>
      <Unknown index="1804" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 953 2226 2227 2228"/>
      <Unknown index="1805" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 955 2226 2227 2228"/>
      <Unknown index="1806" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1807" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1808" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1815" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 369 2226 2227 2228"/>
      <Unknown index="1816" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 371 2226 2227 2228"/>
      <Unknown index="1817" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 373 2226 2227 2228"/>
      <Unknown index="1818" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 375 2226 2227 2228"/>
      <Unknown index="1819" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 377 2226 2227 2228"/>
      <Unknown index="1820" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 379 2226 2227 2228"/>
      <Unknown index="1821" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 957 2226 2227 2228"/>
      <Unknown index="1822" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 959 2226 2227 2228"/>
      <Unknown index="1823" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 961 2226 2227 2228"/>
      <Unknown index="1824" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 963 2226 2227 2228"/>
      <Unknown index="1825" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 965 2226 2227 2228"/>
      <Unknown index="1826" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 967 2226 2227 2228"/>
      <Unknown index="1827" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1828" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1829" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1836" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 381 2226 2227 2228"/>
      <Unknown index="1837" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 383 2226 2227 2228"/>
      <Unknown index="1838" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 385 2226 2227 2228"/>
      <Unknown index="1839" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 387 2226 2227 2228"/>
      <Unknown index="1840" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 389 2226 2227 2228"/>
      <Unknown index="1841" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 391 2226 2227 2228"/>
      <Unknown index="1842" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 969 2226 2227 2228"/>
      <Unknown index="1843" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 971 2226 2227 2228"/>
      <Unknown index="1844" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 973 2226 2227 2228"/>
      <Unknown index="1845" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 975 2226 2227 2228"/>
      <Unknown index="1846" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 977 2226 2227 2228"/>
      <Unknown index="1847" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 979 2226 2227 2228"/>
      <Unknown index="1848" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1849" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1850" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1857" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 393 2226 2227 2228"/>
      <Unknown index="1858" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 395 2226 2227 2228"/>
      <Unknown index="1859" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 397 2226 2227 2228"/>
      <Unknown index="1860" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 399 2226 2227 2228"/>
      <Unknown index="1861" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 401 2226 2227 2228"/>
      <Unknown index="1862" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 403 2226 2227 2228"/>
      <Unknown index="1863" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 981 2226 2227 2228"/>
      <Unknown index="1864" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 983 2226 2227 2228"/>
      <Unknown index="1865" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 985 2226 2227 2228"/>
      <Unknown index="1866" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 987 2226 2227 2228"/>
      <Unknown index="1867" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 989 2226 2227 2228"/>
      <Unknown index="1868" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 991 2226 2227 2228"/>
      <Unknown index="1869" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1870" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1871" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1878" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 405 2226 2227 2228"/>
      <Unknown index="1879" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 407 2226 2227 2228"/>
      <Unknown index="1880" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 409 2226 2227 2228"/>
      <Unknown index="1881" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 411 2226 2227 2228"/>
      <Unknown index="1882" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 413 2226 2227 2228"/>
      <Unknown index="1883" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 415 2226 2227 2228"/>
      <Unknown index="1884" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 993 2226 2227 2228"/>
      <Unknown index="1885" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 995 2226 2227 2228"/>
      <Unknown index="1886" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 997 2226 2227 2228"/>
      <Unknown index="1887" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 999 2226 2227 2228"/>
      <Unknown index="1888" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1001 2226 2227 2228"/>
      <Unknown index="1889" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1003 2226 2227 2228"/>
      <Unknown index="1890" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1891" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1892" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1899" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 417 2226 2227 2228"/>
      <Unknown index="1900" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 419 2226 2227 2228"/>
      <Unknown index="1901" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 421 2226 2227 2228"/>
      <Unknown index="1902" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 423 2226 2227 2228"/>
      <Unknown index="1903" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 425 2226 2227 2228"/>
      <Unknown index="1904" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 427 2226 2227 2228"/>
      <Unknown index="1905" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1005 2226 2227 2228"/>
      <Unknown index="1906" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1007 2226 2227 2228"/>
      <Unknown index="1907" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1009 2226 2227 2228"/>
      <Unknown index="1908" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1011 2226 2227 2228"/>
      <Unknown index="1909" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1013 2226 2227 2228"/>
      <Unknown index="1910" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1015 2226 2227 2228"/>
      <Unknown index="1911" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1912" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1913" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1920" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 429 2226 2227 2228"/>
      <Unknown index="1921" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 431 2226 2227 2228"/>
      <Unknown index="1922" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 433 2226 2227 2228"/>
      <Unknown index="1923" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 435 2226 2227 2228"/>
      <Unknown index="1924" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 437 2226 2227 2228"/>
      <Unknown index="1925" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 439 2226 2227 2228"/>
      <Unknown index="1926" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1017 2226 2227 2228"/>
      <Unknown index="1927" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1019 2226 2227 2228"/>
      <Unknown index="1928" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1021 2226 2227 2228"/>
      <Unknown index="1929" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1023 2226 2227 2228"/>
      <Unknown index="1930" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1025 2226 2227 2228"/>
      <Unknown index="1931" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1027 2226 2227 2228"/>
      <Unknown index="1932" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1933" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1934" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1941" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 441 2226 2227 2228"/>
      <Unknown index="1942" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 443 2226 2227 2228"/>
      <Unknown index="1943" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 445 2226 2227 2228"/>
      <Unknown index="1944" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 447 2226 2227 2228"/>
      <Unknown index="1945" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 449 2226 2227 2228"/>
      <Unknown index="1946" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 451 2226 2227 2228"/>
      <Unknown index="1947" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1029 2226 2227 2228"/>
      <Unknown index="1948" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1031 2226 2227 2228"/>
      <Unknown index="1949" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1033 2226 2227 2228"/>
      <Unknown index="1950" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1035 2226 2227 2228"/>
      <Unknown index="1951" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1037 2226 2227 2228"/>
      <Unknown index="1952" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1039 2226 2227 2228"/>
      <Unknown index="1953" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1954" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1955" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1962" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 453 2226 2227 2228"/>
      <Unknown index="1963" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 455 2226 2227 2228"/>
      <Unknown index="1964" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 457 2226 2227 2228"/>
      <Unknown index="1965" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 459 2226 2227 2228"/>
      <Unknown index="1966" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 461 2226 2227 2228"/>
      <Unknown index="1967" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 463 2226 2227 2228"/>
      <Unknown index="1968" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1041 2226 2227 2228"/>
      <Unknown index="1969" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1043 2226 2227 2228"/>
      <Unknown index="1970" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1045 2226 2227 2228"/>
      <Unknown index="1971" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1047 2226 2227 2228"/>
      <Unknown index="1972" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1049 2226 2227 2228"/>
      <Unknown index="1973" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1051 2226 2227 2228"/>
      <Unknown index="1974" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1975" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1976" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1983" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 465 2226 2227 2228"/>
      <Unknown index="1984" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 467 2226 2227 2228"/>
      <Unknown index="1985" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 469 2226 2227 2228"/>
      <Unknown index="1986" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 471 2226 2227 2228"/>
      <Unknown index="1987" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 473 2226 2227 2228"/>
      <Unknown index="1988" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 475 2226 2227 2228"/>
      <Unknown index="1989" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1053 2226 2227 2228"/>
      <Unknown index="1990" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1055 2226 2227 2228"/>
      <Unknown index="1991" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1057 2226 2227 2228"/>
      <Unknown index="1992" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1059 2226 2227 2228"/>
      <Unknown index="1993" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1061 2226 2227 2228"/>
      <Unknown index="1994" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1063 2226 2227 2228"/>
      <Unknown index="1995" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1996" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="1997" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2004" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 477 2226 2227 2228"/>
      <Unknown index="2005" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 479 2226 2227 2228"/>
      <Unknown index="2006" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 481 2226 2227 2228"/>
      <Unknown index="2007" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 483 2226 2227 2228"/>
      <Unknown index="2008" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 485 2226 2227 2228"/>
      <Unknown index="2009" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 487 2226 2227 2228"/>
      <Unknown index="2010" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1065 2226 2227 2228"/>
      <Unknown index="2011" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1067 2226 2227 2228"/>
      <Unknown index="2012" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1069 2226 2227 2228"/>
      <Unknown index="2013" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1071 2226 2227 2228"/>
      <Unknown index="2014" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1073 2226 2227 2228"/>
      <Unknown index="2015" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1075 2226 2227 2228"/>
      <Unknown index="2016" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2017" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2018" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2025" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 489 2226 2227 2228"/>
      <Unknown index="2026" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 491 2226 2227 2228"/>
      <Unknown index="2027" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 493 2226 2227 2228"/>
      <Unknown index="2028" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 495 2226 2227 2228"/>
      <Unknown index="2029" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 497 2226 2227 2228"/>
      <Unknown index="2030" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 499 2226 2227 2228"/>
      <Unknown index="2031" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1077 2226 2227 2228"/>
      <Unknown index="2032" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1079 2226 2227 2228"/>
      <Unknown index="2033" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1081 2226 2227 2228"/>
      <Unknown index="2034" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1083 2226 2227 2228"/>
      <Unknown index="2035" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1085 2226 2227 2228"/>
      <Unknown index="2036" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1087 2226 2227 2228"/>
      <Unknown index="2037" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2038" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2039" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2046" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 501 2226 2227 2228"/>
      <Unknown index="2047" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 503 2226 2227 2228"/>
      <Unknown index="2048" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 505 2226 2227 2228"/>
      <Unknown index="2049" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 507 2226 2227 2228"/>
      <Unknown index="2050" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 509 2226 2227 2228"/>
      <Unknown index="2051" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 511 2226 2227 2228"/>
      <Unknown index="2052" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1089 2226 2227 2228"/>
      <Unknown index="2053" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1091 2226 2227 2228"/>
      <Unknown index="2054" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1093 2226 2227 2228"/>
      <Unknown index="2055" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1095 2226 2227 2228"/>
      <Unknown index="2056" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1097 2226 2227 2228"/>
      <Unknown index="2057" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1099 2226 2227 2228"/>
      <Unknown index="2058" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2059" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2060" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2067" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 513 2226 2227 2228"/>
      <Unknown index="2068" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 515 2226 2227 2228"/>
      <Unknown index="2069" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 517 2226 2227 2228"/>
      <Unknown index="2070" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 519 2226 2227 2228"/>
      <Unknown index="2071" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 521 2226 2227 2228"/>
      <Unknown index="2072" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 523 2226 2227 2228"/>
      <Unknown index="2073" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1101 2226 2227 2228"/>
      <Unknown index="2074" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1103 2226 2227 2228"/>
      <Unknown index="2075" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1105 2226 2227 2228"/>
      <Unknown index="2076" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1107 2226 2227 2228"/>
      <Unknown index="2077" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1109 2226 2227 2228"/>
      <Unknown index="2078" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1111 2226 2227 2228"/>
      <Unknown index="2079" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2080" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2081" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2088" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 525 2226 2227 2228"/>
      <Unknown index="2089" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 527 2226 2227 2228"/>
      <Unknown index="2090" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 529 2226 2227 2228"/>
      <Unknown index="2091" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 531 2226 2227 2228"/>
      <Unknown index="2092" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 533 2226 2227 2228"/>
      <Unknown index="2093" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 535 2226 2227 2228"/>
      <Unknown index="2094" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1113 2226 2227 2228"/>
      <Unknown index="2095" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1115 2226 2227 2228"/>
      <Unknown index="2096" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1117 2226 2227 2228"/>
      <Unknown index="2097" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1119 2226 2227 2228"/>
      <Unknown index="2098" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1121 2226 2227 2228"/>
      <Unknown index="2099" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1123 2226 2227 2228"/>
      <Unknown index="2100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 537 2226 2227 2228"/>
      <Unknown index="2110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 539 2226 2227 2228"/>
      <Unknown index="2111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 541 2226 2227 2228"/>
      <Unknown index="2112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 543 2226 2227 2228"/>
      <Unknown index="2113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 545 2226 2227 2228"/>
      <Unknown index="2114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 547 2226 2227 2228"/>
      <Unknown index="2115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1125 2226 2227 2228"/>
      <Unknown index="2116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1127 2226 2227 2228"/>
      <Unknown index="2117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1129 2226 2227 2228"/>
      <Unknown index="2118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1131 2226 2227 2228"/>
      <Unknown index="2119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1133 2226 2227 2228"/>
      <Unknown index="2120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1135 2226 2227 2228"/>
      <Unknown index="2121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 549 2226 2227 2228"/>
      <Unknown index="2131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 551 2226 2227 2228"/>
      <Unknown index="2132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 553 2226 2227 2228"/>
      <Unknown index="2133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 555 2226 2227 2228"/>
      <Unknown index="2134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 557 2226 2227 2228"/>
      <Unknown index="2135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 559 2226 2227 2228"/>
      <Unknown index="2136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1137 2226 2227 2228"/>
      <Unknown index="2137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1139 2226 2227 2228"/>
      <Unknown index="2138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1141 2226 2227 2228"/>
      <Unknown index="2139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1143 2226 2227 2228"/>
      <Unknown index="2140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1145 2226 2227 2228"/>
      <Unknown index="2141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1147 2226 2227 2228"/>
      <Unknown index="2142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 561 2226 2227 2228"/>
      <Unknown index="2152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 563 2226 2227 2228"/>
      <Unknown index="2153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 565 2226 2227 2228"/>
      <Unknown index="2154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 567 2226 2227 2228"/>
      <Unknown index="2155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 569 2226 2227 2228"/>
      <Unknown index="2156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 571 2226 2227 2228"/>
      <Unknown index="2157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1149 2226 2227 2228"/>
      <Unknown index="2158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1151 2226 2227 2228"/>
      <Unknown index="2159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1153 2226 2227 2228"/>
      <Unknown index="2160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1155 2226 2227 2228"/>
      <Unknown index="2161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1157 2226 2227 2228"/>
      <Unknown index="2162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1159 2226 2227 2228"/>
      <Unknown index="2163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 573 2226 2227 2228"/>
      <Unknown index="2173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 575 2226 2227 2228"/>
      <Unknown index="2174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 577 2226 2227 2228"/>
      <Unknown index="2175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 579 2226 2227 2228"/>
      <Unknown index="2176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 581 2226 2227 2228"/>
      <Unknown index="2177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 583 2226 2227 2228"/>
      <Unknown index="2178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1161 2226 2227 2228"/>
      <Unknown index="2179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1163 2226 2227 2228"/>
      <Unknown index="2180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1165 2226 2227 2228"/>
      <Unknown index="2181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1167 2226 2227 2228"/>
      <Unknown index="2182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1169 2226 2227 2228"/>
      <Unknown index="2183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1171 2226 2227 2228"/>
      <Unknown index="2184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 585 2226 2227 2228"/>
      <Unknown index="2194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 587 2226 2227 2228"/>
      <Unknown index="2195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 589 2226 2227 2228"/>
      <Unknown index="2196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 591 2226 2227 2228"/>
      <Unknown index="2197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 593 2226 2227 2228"/>
      <Unknown index="2198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 595 2226 2227 2228"/>
      <Unknown index="2199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1173 2226 2227 2228"/>
      <Unknown index="2200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1175 2226 2227 2228"/>
      <Unknown index="2201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1177 2226 2227 2228"/>
      <Unknown index="2202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1179 2226 2227 2228"/>
      <Unknown index="2203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1181 2226 2227 2228"/>
      <Unknown index="2204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1183 2226 2227 2228"/>
      <Unknown index="2205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 2226 2227 2228"/>
      <Unknown index="2214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 597 2226 2227 2228"/>
      <Unknown index="2215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 599 2226 2227 2228"/>
      <Unknown index="2216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 601 2226 2227 2228"/>
      <Unknown index="2217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 603 2226 2227 2228"/>
      <Unknown index="2218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 605 2226 2227 2228"/>
      <Unknown index="2219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 607 2226 2227 2228"/>
      <Unknown index="2220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1185 2226 2227 2228"/>
      <Unknown index="2221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1187 2226 2227 2228"/>
      <Unknown index="2222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1189 2226 2227 2228"/>
      <Unknown index="2223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1191 2226 2227 2228"/>
      <Unknown index="2224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1193 2226 2227 2228"/>
      <Unknown index="2225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 1195 2226 2227 2228"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
