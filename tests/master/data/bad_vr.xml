<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="x" guid="g">
  <ModelVariables>
    <ScalarVariable name="a" valueReference="zero"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
