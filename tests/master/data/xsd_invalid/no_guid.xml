<?xml version="1.0" encoding="UTF-8"?>
<!-- Not valid against the FMI 2.0 XSD: the required attribute guid of fmiModelDescription is missing. -->
<fmiModelDescription fmiVersion="2.0" modelName="Check" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Check"/>
  <UnitDefinitions>
    <Unit name="m"><DisplayUnit name="ft" factor="3.280839895013123"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="0" causality="parameter" variability="fixed">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_alias" valueReference="2">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
