<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Shaker"
  guid="{6cb68a5d-df69-46e1-257b-5c4a30991c10}"
  description="Electrodynamic shaker: swept or stepped sine force along a direction at port armature, with armature mass and suspension"
  generationTool="mowersim"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Shaker" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="Shaker" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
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
    <ScalarVariable name="direction_x" valueReference="0" description="Direction of the force on the structure (normalized), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="direction_y" valueReference="1" description="Direction of the force on the structure (normalized), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="direction_z" valueReference="2" description="Direction of the force on the structure (normalized), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="armature_x" valueReference="3" description="Reference position of the armature port, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="armature_y" valueReference="4" description="Reference position of the armature port, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="armature_z" valueReference="5" description="Reference position of the armature port, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="signal" valueReference="6" description="Excitation: linear_sweep, log_sweep or stepped_sine" causality="parameter" variability="fixed" initial="exact">
      <String start="linear_sweep"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="start_frequency" valueReference="7" description="Frequency at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="stop_frequency" valueReference="8" description="Frequency at the end (stepped sine: the last line if on the step grid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="50"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="duration" valueReference="9" description="Length of a sweep (not used by stepped_sine)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="20"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="amplitude" valueReference="10" description="Amplitude of the coil force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="10"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="fade_in" valueReference="11" description="Length of the sin^2 fade-in at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="fade_out" valueReference="12" description="Length of the sin^2 fade-out at the end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="start_time" valueReference="13" description="Time at which the signal starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dwell" valueReference="14" description="Stepped sine: time spent on each line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="frequency_step" valueReference="15" description="Stepped sine: spacing of the lines" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="armature_mass" valueReference="16" description="Moving mass of the armature (0: pure force source, see docs/fmus.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="suspension_stiffness" valueReference="17" description="Stiffness of the armature suspension to the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="suspension_damping" valueReference="18" description="Damping of the armature suspension to the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="signal_length" valueReference="19" description="Length of the signal window (duration, or lines x dwell)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="s" valueReference="20" description="Armature displacement along the direction" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="der(s)" valueReference="21" description="Time derivative of s" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="v" valueReference="22" description="Armature velocity along the direction" causality="local" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(v)" valueReference="23" description="Time derivative of v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="23"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="armature.x0" valueReference="24" description="Reference position of port armature along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="armature.y0" valueReference="25" description="Reference position of port armature along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="armature.z0" valueReference="26" description="Reference position of port armature along z" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="armature.fx" valueReference="27" description="Force applied at the armature (moves along the direction only) about/along x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="armature.fy" valueReference="28" description="Force applied at the armature (moves along the direction only) about/along y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="armature.fz" valueReference="29" description="Force applied at the armature (moves along the direction only) about/along z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="armature.mx" valueReference="30" description="Moment applied at the armature (moves along the direction only) about/along x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="armature.my" valueReference="31" description="Moment applied at the armature (moves along the direction only) about/along y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="armature.mz" valueReference="32" description="Moment applied at the armature (moves along the direction only) about/along z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="armature.x" valueReference="33" description="Displacement of the armature (moves along the direction only) along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="armature.y" valueReference="34" description="Displacement of the armature (moves along the direction only) along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="armature.z" valueReference="35" description="Displacement of the armature (moves along the direction only) along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="armature.rx" valueReference="36" description="Rotation of the armature (moves along the direction only) along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="armature.ry" valueReference="37" description="Rotation of the armature (moves along the direction only) along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="armature.rz" valueReference="38" description="Rotation of the armature (moves along the direction only) along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="armature.vx" valueReference="39" description="Velocity of the armature (moves along the direction only) along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="armature.vy" valueReference="40" description="Velocity of the armature (moves along the direction only) along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="armature.vz" valueReference="41" description="Velocity of the armature (moves along the direction only) along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="armature.wx" valueReference="42" description="Angular velocity of the armature (moves along the direction only) along/about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="armature.wy" valueReference="43" description="Angular velocity of the armature (moves along the direction only) along/about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="armature.wz" valueReference="44" description="Angular velocity of the armature (moves along the direction only) along/about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="force" valueReference="45" description="Force cell between armature and structure, positive pushing along +direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="force_x" valueReference="46" description="Force cell reading times direction, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="force_y" valueReference="47" description="Force cell reading times direction, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="force_z" valueReference="48" description="Force cell reading times direction, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="drive_force" valueReference="49" description="Coil force F(t) of the signal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="frequency" valueReference="50" description="Instantaneous frequency of the signal" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="21"/>
      <Unknown index="35" dependencies="21"/>
      <Unknown index="36" dependencies="21"/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="23"/>
      <Unknown index="41" dependencies="23"/>
      <Unknown index="42" dependencies="23"/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="28 29 30"/>
      <Unknown index="47" dependencies="28 29 30"/>
      <Unknown index="48" dependencies="28 29 30"/>
      <Unknown index="49" dependencies="28 29 30"/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="22" dependencies="23"/>
      <Unknown index="24" dependencies="21 23 28 29 30"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 23 28 29 30"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
