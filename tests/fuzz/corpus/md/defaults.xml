<?xml version="1.0" encoding="UTF-8"?>
<!-- Parser test: attributes omitted, so the FMI 2.0 defaults must apply (causality local, variability
     continuous, initial from the standard's table). Variable i (1-based) starts at line 4 + 3 i. -->
<fmiModelDescription fmiVersion="2.0" modelName="Defaults" guid="{0}">
  <CoSimulation modelIdentifier="Defaults"/>
  <ModelVariables>
    <ScalarVariable name="plain" valueReference="0">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="par" valueReference="1" causality="parameter" variability="tunable">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="cpar" valueReference="2" causality="calculatedParameter" variability="fixed">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="in" valueReference="3" causality="input">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="out" valueReference="4" causality="output">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="cout" valueReference="5" causality="output" variability="constant">
      <Real start="3"/>
    </ScalarVariable>
    <ScalarVariable name="clocal" valueReference="6" variability="constant">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="flocal" valueReference="7" variability="fixed">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="time" valueReference="8" causality="independent">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="given" valueReference="9" causality="output" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
