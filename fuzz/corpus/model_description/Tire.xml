<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Tire"
  guid="{f8df3284-fb11-34f4-7e80-0b123d71c021}"
  description="Rigid wheel on a radial linear spring and damper to the ground, with lift-off"
  generationTool="mowersim"
  variableNamingConvention="structured"
  numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Tire" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="Tire" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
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
    <ScalarVariable name="wheel_mass" valueReference="0" description="Mass of wheel and tire" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="6"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="spin_inertia" valueReference="1" description="Moment of inertia about the spin axis (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tilt_inertia" valueReference="2" description="Moment of inertia about the longitudinal axis (x) through the hub" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.05"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="radial_stiffness" valueReference="3" description="Radial (vertical) tire stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="120000"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="damping_ratio" valueReference="4" description="Radial damping as a fraction of the critical damping 2 sqrt(k m_wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gravity" valueReference="5" description="Apply gravity (9.80665 m/s2 along -z) to the wheel" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="hub_x" valueReference="6" description="Reference position of the wheel centre, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="hub_y" valueReference="7" description="Reference position of the wheel centre, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="hub_z" valueReference="8" description="Reference position of the wheel centre, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="static_deflection" valueReference="9" description="Tire compression under the wheel's own weight, m g / k (0 without gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="damping_constant" valueReference="10" description="Radial damping constant c" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="x" valueReference="11" description="Longitudinal displacement of the wheel centre" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="der(x)" valueReference="12" description="Time derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="12"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="z" valueReference="13" description="Vertical displacement of the wheel centre from the undeformed tire" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="der(z)" valueReference="14" description="Time derivative of z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="14"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rx" valueReference="15" description="Tilt rotation of the wheel about x" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="der(rx)" valueReference="16" description="Time derivative of rx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="16"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ry" valueReference="17" description="Spin rotation of the wheel about y" causality="local" variability="continuous" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="der(ry)" valueReference="18" description="Time derivative of ry" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="18"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vx" valueReference="19" description="Longitudinal velocity of the wheel centre" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="der(vx)" valueReference="20" description="Time derivative of vx" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="20"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vz" valueReference="21" description="Vertical velocity of the wheel centre" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="der(vz)" valueReference="22" description="Time derivative of vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="22"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wx" valueReference="23" description="Tilt angular velocity" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="der(wx)" valueReference="24" description="Time derivative of wx" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="24"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="wy" valueReference="25" description="Spin angular velocity" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="der(wy)" valueReference="26" description="Time derivative of wy" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="26"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="hub.x0" valueReference="27" description="Reference position of port hub along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="hub.y0" valueReference="28" description="Reference position of port hub along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="hub.z0" valueReference="29" description="Reference position of port hub along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="hub.fx" valueReference="30" description="Force applied at the wheel centre about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="hub.fy" valueReference="31" description="Force applied at the wheel centre about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="hub.fz" valueReference="32" description="Force applied at the wheel centre about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="hub.mx" valueReference="33" description="Moment applied at the wheel centre about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="hub.my" valueReference="34" description="Moment applied at the wheel centre about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="hub.mz" valueReference="35" description="Moment applied at the wheel centre about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="hub.x" valueReference="36" description="Displacement of the wheel centre along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="hub.y" valueReference="37" description="Displacement of the wheel centre along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hub.z" valueReference="38" description="Displacement of the wheel centre along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hub.rx" valueReference="39" description="Rotation of the wheel centre along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="hub.ry" valueReference="40" description="Rotation of the wheel centre along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="hub.rz" valueReference="41" description="Rotation of the wheel centre along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="hub.vx" valueReference="42" description="Velocity of the wheel centre along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="hub.vy" valueReference="43" description="Velocity of the wheel centre along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="hub.vz" valueReference="44" description="Velocity of the wheel centre along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="hub.wx" valueReference="45" description="Angular velocity of the wheel centre along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="hub.wy" valueReference="46" description="Angular velocity of the wheel centre along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="hub.wz" valueReference="47" description="Angular velocity of the wheel centre along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="contact_force" valueReference="48" description="Vertical ground contact force, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="37" dependencies="12"/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies="14"/>
      <Unknown index="40" dependencies="16"/>
      <Unknown index="41" dependencies="18"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies="20"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="22"/>
      <Unknown index="46" dependencies="24"/>
      <Unknown index="47" dependencies="26"/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies="14 22"/>
    </Outputs>
    <Derivatives>
      <Unknown index="13" dependencies="20"/>
      <Unknown index="15" dependencies="22"/>
      <Unknown index="17" dependencies="24"/>
      <Unknown index="19" dependencies="26"/>
      <Unknown index="21" dependencies="31"/>
      <Unknown index="23" dependencies="14 22 33"/>
      <Unknown index="25" dependencies="34"/>
      <Unknown index="27" dependencies="35"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 20"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 22"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 24"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 26"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 31"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 14 22 33"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 34"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 35"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 12"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 14"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 16"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 18"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 20"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 22"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 24"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 26"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 14 22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
