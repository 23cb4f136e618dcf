<?xml version="1.0" encoding="UTF-8"?>
<!-- Test fixture for the importer: a counter that ends the simulation at t_end (like the Reference FMU Stair). -->
<fmiModelDescription fmiVersion="2.0" modelName="MstStair" guid="{5f0c3a52-8e51-4d1e-9a0b-57a1f0000009}"
    description="stair fixture" generationTool="hand" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MstStair" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="1"/>
  <ModelVariables>
    <ScalarVariable name="counter" valueReference="0" causality="output" variability="discrete" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_end" valueReference="1" causality="parameter" variability="fixed">
      <Real start="9"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String start="stair"/>
    </ScalarVariable>
    <ScalarVariable name="text" valueReference="1" causality="output" variability="discrete">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
