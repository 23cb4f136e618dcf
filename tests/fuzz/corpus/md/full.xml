<?xml version="1.0" encoding="UTF-8"?>
<!-- Parser test: every attribute mst_md holds, with values the test compares literally. -->
<fmiModelDescription fmiVersion="2.0" modelName="Full model" guid="{1234}" description="all attributes"
    generationTool="by hand" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="FullId" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="true"
      canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="ft" factor="3.280839895013123"/><DisplayUnit name="km" factor="0.001"/></Unit>
    <Unit name="K"><DisplayUnit name="degC" offset="-273.15"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Length"><Real unit="m" displayUnit="ft"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0.5" stopTime="10" tolerance="1e-6" stepSize="0.25"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="7" description="altitude" causality="parameter" variability="fixed">
      <Real declaredType="Length" start="1000.5" min="-100" max="15000"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="input" variability="discrete">
      <Integer start="-4" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="3" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String start="hello"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="load[2].T" valueReference="8" causality="output" initial="approx">
      <Real unit="K" displayUnit="degC" start="288.15"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="2 3" dependenciesKind="dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
