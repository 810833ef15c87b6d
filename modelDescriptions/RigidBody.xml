<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RigidBody"
  guid="{1210ec24-8e0f-ad47-8636-5a5d7a36fd16}"
  description="Rigid body, 6 DOF in small motion about its reference pose, with 8 ports"
  generationTool="mowersim"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RigidBody" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="RigidBody" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="State events such as tire lift-off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad calls and parameters"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-08" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mass" valueReference="0" description="Mass of the body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cog_x" valueReference="1" description="Centre of gravity, x (forward)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cog_y" valueReference="2" description="Centre of gravity, y (left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cog_z" valueReference="3" description="Centre of gravity, z (up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="ixx" valueReference="4" description="Moment of inertia about x through the COG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="iyy" valueReference="5" description="Moment of inertia about y through the COG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="izz" valueReference="6" description="Moment of inertia about z through the COG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="ixy" valueReference="7" description="Inertia tensor entry xy (= -integral x y dm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="ixz" valueReference="8" description="Inertia tensor entry xz (= -integral x z dm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="iyz" valueReference="9" description="Inertia tensor entry yz (= -integral y z dm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="gravity" valueReference="10" description="Apply gravity (9.80665 m/s2 along -z) to the body" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="p1_x" valueReference="11" description="Position of port p1 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="p1_y" valueReference="12" description="Position of port p1 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="p1_z" valueReference="13" description="Position of port p1 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="p2_x" valueReference="14" description="Position of port p2 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="p2_y" valueReference="15" description="Position of port p2 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="p2_z" valueReference="16" description="Position of port p2 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="p3_x" valueReference="17" description="Position of port p3 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="p3_y" valueReference="18" description="Position of port p3 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="p3_z" valueReference="19" description="Position of port p3 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="p4_x" valueReference="20" description="Position of port p4 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="p4_y" valueReference="21" description="Position of port p4 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="p4_z" valueReference="22" description="Position of port p4 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="p5_x" valueReference="23" description="Position of port p5 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="p5_y" valueReference="24" description="Position of port p5 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="p5_z" valueReference="25" description="Position of port p5 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="p6_x" valueReference="26" description="Position of port p6 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="p6_y" valueReference="27" description="Position of port p6 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="p6_z" valueReference="28" description="Position of port p6 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="p7_x" valueReference="29" description="Position of port p7 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="p7_y" valueReference="30" description="Position of port p7 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="p7_z" valueReference="31" description="Position of port p7 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="p8_x" valueReference="32" description="Position of port p8 along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p8_y" valueReference="33" description="Position of port p8 along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p8_z" valueReference="34" description="Position of port p8 along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="q.cog.ux" valueReference="35" description="Displacement of DOF cog.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="der(q.cog.ux)" valueReference="36" description="Time derivative of q.cog.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="36"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="q.cog.uy" valueReference="37" description="Displacement of DOF cog.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(q.cog.uy)" valueReference="38" description="Time derivative of q.cog.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="38"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="q.cog.uz" valueReference="39" description="Displacement of DOF cog.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="der(q.cog.uz)" valueReference="40" description="Time derivative of q.cog.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="40"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="q.cog.rx" valueReference="41" description="Displacement of DOF cog.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="der(q.cog.rx)" valueReference="42" description="Time derivative of q.cog.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="42"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="q.cog.ry" valueReference="43" description="Displacement of DOF cog.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="der(q.cog.ry)" valueReference="44" description="Time derivative of q.cog.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="44"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="q.cog.rz" valueReference="45" description="Displacement of DOF cog.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="der(q.cog.rz)" valueReference="46" description="Time derivative of q.cog.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="v.cog.ux" valueReference="47" description="Velocity of DOF cog.ux" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="der(v.cog.ux)" valueReference="48" description="Time derivative of v.cog.ux" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="48"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="v.cog.uy" valueReference="49" description="Velocity of DOF cog.uy" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="der(v.cog.uy)" valueReference="50" description="Time derivative of v.cog.uy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="50"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="v.cog.uz" valueReference="51" description="Velocity of DOF cog.uz" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="der(v.cog.uz)" valueReference="52" description="Time derivative of v.cog.uz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="52"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="v.cog.rx" valueReference="53" description="Velocity of DOF cog.rx" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="der(v.cog.rx)" valueReference="54" description="Time derivative of v.cog.rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="54"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="v.cog.ry" valueReference="55" description="Velocity of DOF cog.ry" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="der(v.cog.ry)" valueReference="56" description="Time derivative of v.cog.ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="56"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="v.cog.rz" valueReference="57" description="Velocity of DOF cog.rz" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="der(v.cog.rz)" valueReference="58" description="Time derivative of v.cog.rz" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="58"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="p1.x0" valueReference="59" description="Reference position of port p1 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="p1.y0" valueReference="60" description="Reference position of port p1 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="p1.z0" valueReference="61" description="Reference position of port p1 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="p1.fx" valueReference="62" description="Force applied at port p1 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="p1.fy" valueReference="63" description="Force applied at port p1 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="p1.fz" valueReference="64" description="Force applied at port p1 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="p1.mx" valueReference="65" description="Moment applied at port p1 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="p1.my" valueReference="66" description="Moment applied at port p1 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="p1.mz" valueReference="67" description="Moment applied at port p1 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="p1.x" valueReference="68" description="Displacement of port p1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="p1.y" valueReference="69" description="Displacement of port p1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="p1.z" valueReference="70" description="Displacement of port p1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="p1.rx" valueReference="71" description="Rotation of port p1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="p1.ry" valueReference="72" description="Rotation of port p1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="p1.rz" valueReference="73" description="Rotation of port p1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="p1.vx" valueReference="74" description="Velocity of port p1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="p1.vy" valueReference="75" description="Velocity of port p1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="p1.vz" valueReference="76" description="Velocity of port p1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="p1.wx" valueReference="77" description="Angular velocity of port p1 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="p1.wy" valueReference="78" description="Angular velocity of port p1 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="p1.wz" valueReference="79" description="Angular velocity of port p1 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="p2.x0" valueReference="80" description="Reference position of port p2 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="p2.y0" valueReference="81" description="Reference position of port p2 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="p2.z0" valueReference="82" description="Reference position of port p2 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="p2.fx" valueReference="83" description="Force applied at port p2 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="p2.fy" valueReference="84" description="Force applied at port p2 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="p2.fz" valueReference="85" description="Force applied at port p2 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="p2.mx" valueReference="86" description="Moment applied at port p2 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="p2.my" valueReference="87" description="Moment applied at port p2 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="p2.mz" valueReference="88" description="Moment applied at port p2 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="p2.x" valueReference="89" description="Displacement of port p2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="p2.y" valueReference="90" description="Displacement of port p2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="p2.z" valueReference="91" description="Displacement of port p2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="p2.rx" valueReference="92" description="Rotation of port p2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="p2.ry" valueReference="93" description="Rotation of port p2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="p2.rz" valueReference="94" description="Rotation of port p2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="p2.vx" valueReference="95" description="Velocity of port p2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="p2.vy" valueReference="96" description="Velocity of port p2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="p2.vz" valueReference="97" description="Velocity of port p2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="p2.wx" valueReference="98" description="Angular velocity of port p2 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="p2.wy" valueReference="99" description="Angular velocity of port p2 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="p2.wz" valueReference="100" description="Angular velocity of port p2 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="p3.x0" valueReference="101" description="Reference position of port p3 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="p3.y0" valueReference="102" description="Reference position of port p3 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="p3.z0" valueReference="103" description="Reference position of port p3 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="p3.fx" valueReference="104" description="Force applied at port p3 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="p3.fy" valueReference="105" description="Force applied at port p3 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="p3.fz" valueReference="106" description="Force applied at port p3 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="p3.mx" valueReference="107" description="Moment applied at port p3 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="p3.my" valueReference="108" description="Moment applied at port p3 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="p3.mz" valueReference="109" description="Moment applied at port p3 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="p3.x" valueReference="110" description="Displacement of port p3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="p3.y" valueReference="111" description="Displacement of port p3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="p3.z" valueReference="112" description="Displacement of port p3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="p3.rx" valueReference="113" description="Rotation of port p3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="p3.ry" valueReference="114" description="Rotation of port p3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="p3.rz" valueReference="115" description="Rotation of port p3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="p3.vx" valueReference="116" description="Velocity of port p3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="p3.vy" valueReference="117" description="Velocity of port p3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="p3.vz" valueReference="118" description="Velocity of port p3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="p3.wx" valueReference="119" description="Angular velocity of port p3 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="p3.wy" valueReference="120" description="Angular velocity of port p3 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="p3.wz" valueReference="121" description="Angular velocity of port p3 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="p4.x0" valueReference="122" description="Reference position of port p4 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="p4.y0" valueReference="123" description="Reference position of port p4 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="p4.z0" valueReference="124" description="Reference position of port p4 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="p4.fx" valueReference="125" description="Force applied at port p4 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="p4.fy" valueReference="126" description="Force applied at port p4 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="p4.fz" valueReference="127" description="Force applied at port p4 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="p4.mx" valueReference="128" description="Moment applied at port p4 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="p4.my" valueReference="129" description="Moment applied at port p4 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="p4.mz" valueReference="130" description="Moment applied at port p4 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="p4.x" valueReference="131" description="Displacement of port p4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="p4.y" valueReference="132" description="Displacement of port p4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="p4.z" valueReference="133" description="Displacement of port p4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="p4.rx" valueReference="134" description="Rotation of port p4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="p4.ry" valueReference="135" description="Rotation of port p4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="p4.rz" valueReference="136" description="Rotation of port p4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="p4.vx" valueReference="137" description="Velocity of port p4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="p4.vy" valueReference="138" description="Velocity of port p4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="p4.vz" valueReference="139" description="Velocity of port p4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="p4.wx" valueReference="140" description="Angular velocity of port p4 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="p4.wy" valueReference="141" description="Angular velocity of port p4 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="p4.wz" valueReference="142" description="Angular velocity of port p4 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="p5.x0" valueReference="143" description="Reference position of port p5 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="p5.y0" valueReference="144" description="Reference position of port p5 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="p5.z0" valueReference="145" description="Reference position of port p5 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="p5.fx" valueReference="146" description="Force applied at port p5 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="p5.fy" valueReference="147" description="Force applied at port p5 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="p5.fz" valueReference="148" description="Force applied at port p5 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="p5.mx" valueReference="149" description="Moment applied at port p5 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="p5.my" valueReference="150" description="Moment applied at port p5 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="p5.mz" valueReference="151" description="Moment applied at port p5 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="p5.x" valueReference="152" description="Displacement of port p5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="p5.y" valueReference="153" description="Displacement of port p5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="p5.z" valueReference="154" description="Displacement of port p5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="p5.rx" valueReference="155" description="Rotation of port p5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="p5.ry" valueReference="156" description="Rotation of port p5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="p5.rz" valueReference="157" description="Rotation of port p5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="p5.vx" valueReference="158" description="Velocity of port p5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="p5.vy" valueReference="159" description="Velocity of port p5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="p5.vz" valueReference="160" description="Velocity of port p5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="p5.wx" valueReference="161" description="Angular velocity of port p5 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="p5.wy" valueReference="162" description="Angular velocity of port p5 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="p5.wz" valueReference="163" description="Angular velocity of port p5 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="p6.x0" valueReference="164" description="Reference position of port p6 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="p6.y0" valueReference="165" description="Reference position of port p6 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="p6.z0" valueReference="166" description="Reference position of port p6 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="p6.fx" valueReference="167" description="Force applied at port p6 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="p6.fy" valueReference="168" description="Force applied at port p6 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="p6.fz" valueReference="169" description="Force applied at port p6 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="p6.mx" valueReference="170" description="Moment applied at port p6 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="p6.my" valueReference="171" description="Moment applied at port p6 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="p6.mz" valueReference="172" description="Moment applied at port p6 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="p6.x" valueReference="173" description="Displacement of port p6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="p6.y" valueReference="174" description="Displacement of port p6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="p6.z" valueReference="175" description="Displacement of port p6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="p6.rx" valueReference="176" description="Rotation of port p6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="p6.ry" valueReference="177" description="Rotation of port p6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="p6.rz" valueReference="178" description="Rotation of port p6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="p6.vx" valueReference="179" description="Velocity of port p6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="p6.vy" valueReference="180" description="Velocity of port p6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="p6.vz" valueReference="181" description="Velocity of port p6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="p6.wx" valueReference="182" description="Angular velocity of port p6 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="p6.wy" valueReference="183" description="Angular velocity of port p6 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="p6.wz" valueReference="184" description="Angular velocity of port p6 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="p7.x0" valueReference="185" description="Reference position of port p7 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="p7.y0" valueReference="186" description="Reference position of port p7 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="p7.z0" valueReference="187" description="Reference position of port p7 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="p7.fx" valueReference="188" description="Force applied at port p7 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="p7.fy" valueReference="189" description="Force applied at port p7 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="p7.fz" valueReference="190" description="Force applied at port p7 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="p7.mx" valueReference="191" description="Moment applied at port p7 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="p7.my" valueReference="192" description="Moment applied at port p7 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="p7.mz" valueReference="193" description="Moment applied at port p7 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="p7.x" valueReference="194" description="Displacement of port p7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="p7.y" valueReference="195" description="Displacement of port p7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="p7.z" valueReference="196" description="Displacement of port p7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="p7.rx" valueReference="197" description="Rotation of port p7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="p7.ry" valueReference="198" description="Rotation of port p7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="p7.rz" valueReference="199" description="Rotation of port p7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="p7.vx" valueReference="200" description="Velocity of port p7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="p7.vy" valueReference="201" description="Velocity of port p7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="p7.vz" valueReference="202" description="Velocity of port p7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="p7.wx" valueReference="203" description="Angular velocity of port p7 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="p7.wy" valueReference="204" description="Angular velocity of port p7 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="p7.wz" valueReference="205" description="Angular velocity of port p7 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="p8.x0" valueReference="206" description="Reference position of port p8 along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="p8.y0" valueReference="207" description="Reference position of port p8 along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="p8.z0" valueReference="208" description="Reference position of port p8 along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="p8.fx" valueReference="209" description="Force applied at port p8 about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="p8.fy" valueReference="210" description="Force applied at port p8 about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="p8.fz" valueReference="211" description="Force applied at port p8 about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="p8.mx" valueReference="212" description="Moment applied at port p8 about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="p8.my" valueReference="213" description="Moment applied at port p8 about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="p8.mz" valueReference="214" description="Moment applied at port p8 about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="p8.x" valueReference="215" description="Displacement of port p8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="p8.y" valueReference="216" description="Displacement of port p8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="p8.z" valueReference="217" description="Displacement of port p8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="p8.rx" valueReference="218" description="Rotation of port p8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="p8.ry" valueReference="219" description="Rotation of port p8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="p8.rz" valueReference="220" description="Rotation of port p8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="p8.vx" valueReference="221" description="Velocity of port p8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="p8.vy" valueReference="222" description="Velocity of port p8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="p8.vz" valueReference="223" description="Velocity of port p8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="p8.wx" valueReference="224" description="Angular velocity of port p8 along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="p8.wy" valueReference="225" description="Angular velocity of port p8 along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="p8.wz" valueReference="226" description="Angular velocity of port p8 along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="69" dependencies="36 44 46"/>
      <Unknown index="70" dependencies="38 42 46"/>
      <Unknown index="71" dependencies="40 42 44"/>
      <Unknown index="72" dependencies="42"/>
      <Unknown index="73" dependencies="44"/>
      <Unknown index="74" dependencies="46"/>
      <Unknown index="75" dependencies="48 56 58"/>
      <Unknown index="76" dependencies="50 54 58"/>
      <Unknown index="77" dependencies="52 54 56"/>
      <Unknown index="78" dependencies="54"/>
      <Unknown index="79" dependencies="56"/>
      <Unknown index="80" dependencies="58"/>
      <Unknown index="90" dependencies="36 44 46"/>
      <Unknown index="91" dependencies="38 42 46"/>
      <Unknown index="92" dependencies="40 42 44"/>
      <Unknown index="93" dependencies="42"/>
      <Unknown index="94" dependencies="44"/>
      <Unknown index="95" dependencies="46"/>
      <Unknown index="96" dependencies="48 56 58"/>
      <Unknown index="97" dependencies="50 54 58"/>
      <Unknown index="98" dependencies="52 54 56"/>
      <Unknown index="99" dependencies="54"/>
      <Unknown index="100" dependencies="56"/>
      <Unknown index="101" dependencies="58"/>
      <Unknown index="111" dependencies="36 44 46"/>
      <Unknown index="112" dependencies="38 42 46"/>
      <Unknown index="113" dependencies="40 42 44"/>
      <Unknown index="114" dependencies="42"/>
      <Unknown index="115" dependencies="44"/>
      <Unknown index="116" dependencies="46"/>
      <Unknown index="117" dependencies="48 56 58"/>
      <Unknown index="118" dependencies="50 54 58"/>
      <Unknown index="119" dependencies="52 54 56"/>
      <Unknown index="120" dependencies="54"/>
      <Unknown index="121" dependencies="56"/>
      <Unknown index="122" dependencies="58"/>
      <Unknown index="132" dependencies="36 44 46"/>
      <Unknown index="133" dependencies="38 42 46"/>
      <Unknown index="134" dependencies="40 42 44"/>
      <Unknown index="135" dependencies="42"/>
      <Unknown index="136" dependencies="44"/>
      <Unknown index="137" dependencies="46"/>
      <Unknown index="138" dependencies="48 56 58"/>
      <Unknown index="139" dependencies="50 54 58"/>
      <Unknown index="140" dependencies="52 54 56"/>
      <Unknown index="141" dependencies="54"/>
      <Unknown index="142" dependencies="56"/>
      <Unknown index="143" dependencies="58"/>
      <Unknown index="153" dependencies="36 44 46"/>
      <Unknown index="154" dependencies="38 42 46"/>
      <Unknown index="155" dependencies="40 42 44"/>
      <Unknown index="156" dependencies="42"/>
      <Unknown index="157" dependencies="44"/>
      <Unknown index="158" dependencies="46"/>
      <Unknown index="159" dependencies="48 56 58"/>
      <Unknown index="160" dependencies="50 54 58"/>
      <Unknown index="161" dependencies="52 54 56"/>
      <Unknown index="162" dependencies="54"/>
      <Unknown index="163" dependencies="56"/>
      <Unknown index="164" dependencies="58"/>
      <Unknown index="174" dependencies="36 44 46"/>
      <Unknown index="175" dependencies="38 42 46"/>
      <Unknown index="176" dependencies="40 42 44"/>
      <Unknown index="177" dependencies="42"/>
      <Unknown index="178" dependencies="44"/>
      <Unknown index="179" dependencies="46"/>
      <Unknown index="180" dependencies="48 56 58"/>
      <Unknown index="181" dependencies="50 54 58"/>
      <Unknown index="182" dependencies="52 54 56"/>
      <Unknown index="183" dependencies="54"/>
      <Unknown index="184" dependencies="56"/>
      <Unknown index="185" dependencies="58"/>
      <Unknown index="195" dependencies="36 44 46"/>
      <Unknown index="196" dependencies="38 42 46"/>
      <Unknown index="197" dependencies="40 42 44"/>
      <Unknown index="198" dependencies="42"/>
      <Unknown index="199" dependencies="44"/>
      <Unknown index="200" dependencies="46"/>
      <Unknown index="201" dependencies="48 56 58"/>
      <Unknown index="202" dependencies="50 54 58"/>
      <Unknown index="203" dependencies="52 54 56"/>
      <Unknown index="204" dependencies="54"/>
      <Unknown index="205" dependencies="56"/>
      <Unknown index="206" dependencies="58"/>
      <Unknown index="216" dependencies="36 44 46"/>
      <Unknown index="217" dependencies="38 42 46"/>
      <Unknown index="218" dependencies="40 42 44"/>
      <Unknown index="219" dependencies="42"/>
      <Unknown index="220" dependencies="44"/>
      <Unknown index="221" dependencies="46"/>
      <Unknown index="222" dependencies="48 56 58"/>
      <Unknown index="223" dependencies="50 54 58"/>
      <Unknown index="224" dependencies="52 54 56"/>
      <Unknown index="225" dependencies="54"/>
      <Unknown index="226" dependencies="56"/>
      <Unknown index="227" dependencies="58"/>
    </Outputs>
    <Derivatives>
      <Unknown index="37" dependencies="48"/>
      <Unknown index="39" dependencies="50"/>
      <Unknown index="41" dependencies="52"/>
      <Unknown index="43" dependencies="54"/>
      <Unknown index="45" dependencies="56"/>
      <Unknown index="47" dependencies="58"/>
      <Unknown index="49" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="51" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="53" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="55" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="57" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="59" dependencies="63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 63 64 65 66 67 68 84 85 86 87 88 89 105 106 107 108 109 110 126 127 128 129 130 131 147 148 149 150 151 152 168 169 170 171 172 173 189 190 191 192 193 194 210 211 212 213 214 215"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 44 46"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 38 42 46"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 42 44"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 42"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 44"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 48 56 58"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 50 54 58"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 52 54 56"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 54"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 56"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
