<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Small" guid="{0}" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Small" providesDirectionalDerivative="true" canGetAndSetFMUstate="true"/>
  <CoSimulation modelIdentifier="Small" canInterpolateInputs="true" maxOutputDerivativeOrder="1"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="0" causality="parameter" variability="fixed" initial="exact"><Real unit="N/m" start="1e3"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2"><Real unit="m/s" derivative="2"/></ScalarVariable>
    <ScalarVariable name="f" valueReference="3" causality="input"><Real unit="N" start="0"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="5" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s" valueReference="6" causality="parameter" variability="fixed"><String start="a"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="" /></Outputs>
    <Derivatives><Unknown index="3" dependencies="2 4"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
