<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aerocosim Structure" guid="{4ba0a53e-94d7-60ba-d098-856ee127ae29}" description="Starboard wing box of an A320-class aircraft as a clamped Euler-Bernoulli beam (19 elements on the 20 wing stations): 266 patch-wise design variables (114 skin thicknesses, 38 spar web thicknesses, 114 stringer areas), station loads with inertia relief (structure, fuel, engine), station motions, half-wing mass, von Mises and buckling criteria with exact derivatives" generationTool="aerocosim" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Structure" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123"/>
      <DisplayUnit name="FL" factor="0.03280839895013123"/>
      <DisplayUnit name="km" factor="0.001"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="nmi" factor="0.0005399568034557236"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (delivered even when debug logging is off)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error or fmi2Fatal (delivered even when debug logging is off)"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments"/>
    <Category name="logAll" description="All messages of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="1"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="x[0]" valueReference="0" description="upper skin, front panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0193"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="x[1]" valueReference="1" description="upper skin, middle panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006500000000000001"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="x[2]" valueReference="2" description="upper skin, rear panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0089"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="x[3]" valueReference="3" description="lower skin, front panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0195"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="x[4]" valueReference="4" description="lower skin, middle panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0078000000000000005"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="x[5]" valueReference="5" description="lower skin, rear panel thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0102"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="x[6]" valueReference="6" description="upper skin, front panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.024300000000000002"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="x[7]" valueReference="7" description="upper skin, middle panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0058000000000000005"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="x[8]" valueReference="8" description="upper skin, rear panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0061"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="x[9]" valueReference="9" description="lower skin, front panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0246"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="x[10]" valueReference="10" description="lower skin, middle panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0067"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="x[11]" valueReference="11" description="lower skin, rear panel thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.007200000000000001"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="x[12]" valueReference="12" description="upper skin, front panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.026500000000000003"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="x[13]" valueReference="13" description="upper skin, middle panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0067"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="x[14]" valueReference="14" description="upper skin, rear panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006500000000000001"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="x[15]" valueReference="15" description="lower skin, front panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0267"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="x[16]" valueReference="16" description="lower skin, middle panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0063"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="x[17]" valueReference="17" description="lower skin, rear panel thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006900000000000001"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="x[18]" valueReference="18" description="upper skin, front panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.029500000000000002"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="x[19]" valueReference="19" description="upper skin, middle panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0063"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="x[20]" valueReference="20" description="upper skin, rear panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="x[21]" valueReference="21" description="lower skin, front panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0296"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="x[22]" valueReference="22" description="lower skin, middle panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0056"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="x[23]" valueReference="23" description="lower skin, rear panel thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006200000000000001"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="x[24]" valueReference="24" description="upper skin, front panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0324"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="x[25]" valueReference="25" description="upper skin, middle panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0058000000000000005"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="x[26]" valueReference="26" description="upper skin, rear panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0055000000000000005"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="x[27]" valueReference="27" description="lower skin, front panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0323"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="x[28]" valueReference="28" description="lower skin, middle panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0048000000000000004"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="x[29]" valueReference="29" description="lower skin, rear panel thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0054"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="x[30]" valueReference="30" description="upper skin, front panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0304"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="x[31]" valueReference="31" description="upper skin, middle panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0055000000000000005"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="x[32]" valueReference="32" description="upper skin, rear panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0051"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="x[33]" valueReference="33" description="lower skin, front panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0307"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="x[34]" valueReference="34" description="lower skin, middle panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0037"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="x[35]" valueReference="35" description="lower skin, rear panel thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0049"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="x[36]" valueReference="36" description="upper skin, front panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.027600000000000003"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="x[37]" valueReference="37" description="upper skin, middle panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0067"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="x[38]" valueReference="38" description="upper skin, rear panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006200000000000001"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="x[39]" valueReference="39" description="lower skin, front panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.027700000000000002"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="x[40]" valueReference="40" description="lower skin, middle panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0045000000000000005"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="x[41]" valueReference="41" description="lower skin, rear panel thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.005200000000000001"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="x[42]" valueReference="42" description="upper skin, front panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0256"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="x[43]" valueReference="43" description="upper skin, middle panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006200000000000001"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="x[44]" valueReference="44" description="upper skin, rear panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0057"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="x[45]" valueReference="45" description="lower skin, front panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0258"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="x[46]" valueReference="46" description="lower skin, middle panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004200000000000001"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="x[47]" valueReference="47" description="lower skin, rear panel thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0048000000000000004"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="x[48]" valueReference="48" description="upper skin, front panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0233"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="x[49]" valueReference="49" description="upper skin, middle panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0056"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="x[50]" valueReference="50" description="upper skin, rear panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.005200000000000001"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="x[51]" valueReference="51" description="lower skin, front panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0236"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="x[52]" valueReference="52" description="lower skin, middle panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0038"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="x[53]" valueReference="53" description="lower skin, rear panel thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0044"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="x[54]" valueReference="54" description="upper skin, front panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0207"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="x[55]" valueReference="55" description="upper skin, middle panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0051"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="x[56]" valueReference="56" description="upper skin, rear panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0048000000000000004"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="x[57]" valueReference="57" description="lower skin, front panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0212"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="x[58]" valueReference="58" description="lower skin, middle panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0035"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="x[59]" valueReference="59" description="lower skin, rear panel thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="x[60]" valueReference="60" description="upper skin, front panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0166"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="x[61]" valueReference="61" description="upper skin, middle panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.007"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="x[62]" valueReference="62" description="upper skin, rear panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0064"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="x[63]" valueReference="63" description="lower skin, front panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.017"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="x[64]" valueReference="64" description="lower skin, middle panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0047"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="x[65]" valueReference="65" description="lower skin, rear panel thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0047"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="x[66]" valueReference="66" description="upper skin, front panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.013800000000000002"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="x[67]" valueReference="67" description="upper skin, middle panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0063"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="x[68]" valueReference="68" description="upper skin, rear panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0058000000000000005"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="x[69]" valueReference="69" description="lower skin, front panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.014400000000000001"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="x[70]" valueReference="70" description="lower skin, middle panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0043"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="x[71]" valueReference="71" description="lower skin, rear panel thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0043"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="x[72]" valueReference="72" description="upper skin, front panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0109"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="x[73]" valueReference="73" description="upper skin, middle panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0056"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="x[74]" valueReference="74" description="upper skin, rear panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.005200000000000001"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="x[75]" valueReference="75" description="lower skin, front panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0117"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="x[76]" valueReference="76" description="lower skin, middle panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0039000000000000003"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="x[77]" valueReference="77" description="lower skin, rear panel thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0038"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="x[78]" valueReference="78" description="upper skin, front panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0079"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="x[79]" valueReference="79" description="upper skin, middle panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.005"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="x[80]" valueReference="80" description="upper skin, rear panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0046"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="x[81]" valueReference="81" description="lower skin, front panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0088"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="x[82]" valueReference="82" description="lower skin, middle panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0035"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="x[83]" valueReference="83" description="lower skin, rear panel thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0034000000000000002"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="x[84]" valueReference="84" description="upper skin, front panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0055000000000000005"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="x[85]" valueReference="85" description="upper skin, middle panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0044"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="x[86]" valueReference="86" description="upper skin, rear panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="x[87]" valueReference="87" description="lower skin, front panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006500000000000001"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="x[88]" valueReference="88" description="lower skin, middle panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.003"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="x[89]" valueReference="89" description="lower skin, rear panel thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.003"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="x[90]" valueReference="90" description="upper skin, front panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0068000000000000005"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="x[91]" valueReference="91" description="upper skin, middle panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.006500000000000001"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="x[92]" valueReference="92" description="upper skin, rear panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0061"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="x[93]" valueReference="93" description="lower skin, front panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0049"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="x[94]" valueReference="94" description="lower skin, middle panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0047"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="x[95]" valueReference="95" description="lower skin, rear panel thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0046"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="x[96]" valueReference="96" description="upper skin, front panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0054"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="x[97]" valueReference="97" description="upper skin, middle panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0051"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="x[98]" valueReference="98" description="upper skin, rear panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0049"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="x[99]" valueReference="99" description="lower skin, front panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="x[100]" valueReference="100" description="lower skin, middle panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0038"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="x[101]" valueReference="101" description="lower skin, rear panel thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0037"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="x[102]" valueReference="102" description="upper skin, front panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="x[103]" valueReference="103" description="upper skin, middle panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0038"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="x[104]" valueReference="104" description="upper skin, rear panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0036000000000000003"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="x[105]" valueReference="105" description="lower skin, front panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0029000000000000002"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="x[106]" valueReference="106" description="lower skin, middle panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0028"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="x[107]" valueReference="107" description="lower skin, rear panel thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0027"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="x[108]" valueReference="108" description="upper skin, front panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0024000000000000002"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="x[109]" valueReference="109" description="upper skin, middle panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0023"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="x[110]" valueReference="110" description="upper skin, rear panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0022"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="x[111]" valueReference="111" description="lower skin, front panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0018000000000000002"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="x[112]" valueReference="112" description="lower skin, middle panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0017000000000000001"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="x[113]" valueReference="113" description="lower skin, rear panel thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0016"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="x[114]" valueReference="114" description="front spar web thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0155"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="x[115]" valueReference="115" description="rear spar web thickness, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0094"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="x[116]" valueReference="116" description="front spar web thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.016300000000000002"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="x[117]" valueReference="117" description="rear spar web thickness, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.007"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="x[118]" valueReference="118" description="front spar web thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0164"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="x[119]" valueReference="119" description="rear spar web thickness, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.007"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="x[120]" valueReference="120" description="front spar web thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0164"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="x[121]" valueReference="121" description="rear spar web thickness, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0063"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="x[122]" valueReference="122" description="front spar web thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0188"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="x[123]" valueReference="123" description="rear spar web thickness, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0054"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="x[124]" valueReference="124" description="front spar web thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0221"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="x[125]" valueReference="125" description="rear spar web thickness, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0049"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="x[126]" valueReference="126" description="front spar web thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.020800000000000003"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="x[127]" valueReference="127" description="rear spar web thickness, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0051"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="x[128]" valueReference="128" description="front spar web thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0196"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="x[129]" valueReference="129" description="rear spar web thickness, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0048000000000000004"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="x[130]" valueReference="130" description="front spar web thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0183"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="x[131]" valueReference="131" description="rear spar web thickness, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0044"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="x[132]" valueReference="132" description="front spar web thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.016900000000000002"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="x[133]" valueReference="133" description="rear spar web thickness, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0041"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="x[134]" valueReference="134" description="front spar web thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0152"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="x[135]" valueReference="135" description="rear spar web thickness, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.004200000000000001"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="x[136]" valueReference="136" description="front spar web thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0137"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="x[137]" valueReference="137" description="rear spar web thickness, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0038"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="x[138]" valueReference="138" description="front spar web thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0119"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="x[139]" valueReference="139" description="rear spar web thickness, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0034000000000000002"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="x[140]" valueReference="140" description="front spar web thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0091"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="x[141]" valueReference="141" description="rear spar web thickness, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0028"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="x[142]" valueReference="142" description="front spar web thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0066"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="x[143]" valueReference="143" description="rear spar web thickness, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0022"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="x[144]" valueReference="144" description="front spar web thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0028"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="x[145]" valueReference="145" description="rear spar web thickness, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="x[146]" valueReference="146" description="front spar web thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.0018000000000000002"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="x[147]" valueReference="147" description="rear spar web thickness, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="x[148]" valueReference="148" description="front spar web thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="x[149]" valueReference="149" description="rear spar web thickness, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="x[150]" valueReference="150" description="front spar web thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="x[151]" valueReference="151" description="rear spar web thickness, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.04" start="0.001"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="x[152]" valueReference="152" description="area of each stringer on the upper skin, front panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00025"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="x[153]" valueReference="153" description="area of each stringer on the upper skin, middle panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00024599999999999996"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="x[154]" valueReference="154" description="area of each stringer on the upper skin, rear panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000243"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="x[155]" valueReference="155" description="area of each stringer on the lower skin, front panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="x[156]" valueReference="156" description="area of each stringer on the lower skin, middle panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="x[157]" valueReference="157" description="area of each stringer on the lower skin, rear panel, element 0 (y 1.980..2.784 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.8e-05"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="x[158]" valueReference="158" description="area of each stringer on the upper skin, front panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00025"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="x[159]" valueReference="159" description="area of each stringer on the upper skin, middle panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00024099999999999998"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="x[160]" valueReference="160" description="area of each stringer on the upper skin, rear panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000232"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="x[161]" valueReference="161" description="area of each stringer on the lower skin, front panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000101"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="x[162]" valueReference="162" description="area of each stringer on the lower skin, middle panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.8e-05"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="x[163]" valueReference="163" description="area of each stringer on the lower skin, rear panel, element 1 (y 2.784..3.588 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="x[164]" valueReference="164" description="area of each stringer on the upper skin, front panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000249"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="x[165]" valueReference="165" description="area of each stringer on the upper skin, middle panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000233"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="x[166]" valueReference="166" description="area of each stringer on the upper skin, rear panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000216"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="x[167]" valueReference="167" description="area of each stringer on the lower skin, front panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="x[168]" valueReference="168" description="area of each stringer on the lower skin, middle panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.8e-05"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="x[169]" valueReference="169" description="area of each stringer on the lower skin, rear panel, element 2 (y 3.588..4.392 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="x[170]" valueReference="170" description="area of each stringer on the upper skin, front panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00025"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="x[171]" valueReference="171" description="area of each stringer on the upper skin, middle panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00022799999999999999"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="x[172]" valueReference="172" description="area of each stringer on the upper skin, rear panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000206"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="x[173]" valueReference="173" description="area of each stringer on the lower skin, front panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="x[174]" valueReference="174" description="area of each stringer on the lower skin, middle panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="x[175]" valueReference="175" description="area of each stringer on the lower skin, rear panel, element 3 (y 4.392..5.196 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.4e-05"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="x[176]" valueReference="176" description="area of each stringer on the upper skin, front panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000249"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="x[177]" valueReference="177" description="area of each stringer on the upper skin, middle panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000222"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="x[178]" valueReference="178" description="area of each stringer on the upper skin, rear panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000194"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="x[179]" valueReference="179" description="area of each stringer on the lower skin, front panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="x[180]" valueReference="180" description="area of each stringer on the lower skin, middle panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="x[181]" valueReference="181" description="area of each stringer on the lower skin, rear panel, element 4 (y 5.196..6.000 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.3e-05"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="x[182]" valueReference="182" description="area of each stringer on the upper skin, front panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000248"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="x[183]" valueReference="183" description="area of each stringer on the upper skin, middle panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000217"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="x[184]" valueReference="184" description="area of each stringer on the upper skin, rear panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000185"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="x[185]" valueReference="185" description="area of each stringer on the lower skin, front panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="x[186]" valueReference="186" description="area of each stringer on the lower skin, middle panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="x[187]" valueReference="187" description="area of each stringer on the lower skin, rear panel, element 5 (y 6.000..6.788 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.2e-05"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="x[188]" valueReference="188" description="area of each stringer on the upper skin, front panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000248"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="x[189]" valueReference="189" description="area of each stringer on the upper skin, middle panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000214"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="x[190]" valueReference="190" description="area of each stringer on the upper skin, rear panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00018099999999999998"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="x[191]" valueReference="191" description="area of each stringer on the lower skin, front panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="x[192]" valueReference="192" description="area of each stringer on the lower skin, middle panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="x[193]" valueReference="193" description="area of each stringer on the lower skin, rear panel, element 6 (y 6.788..7.576 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.4e-05"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="x[194]" valueReference="194" description="area of each stringer on the upper skin, front panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000247"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="x[195]" valueReference="195" description="area of each stringer on the upper skin, middle panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000214"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="x[196]" valueReference="196" description="area of each stringer on the upper skin, rear panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00018099999999999998"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="x[197]" valueReference="197" description="area of each stringer on the lower skin, front panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="x[198]" valueReference="198" description="area of each stringer on the lower skin, middle panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="x[199]" valueReference="199" description="area of each stringer on the lower skin, rear panel, element 7 (y 7.576..8.365 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.4e-05"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="x[200]" valueReference="200" description="area of each stringer on the upper skin, front panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000247"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="x[201]" valueReference="201" description="area of each stringer on the upper skin, middle panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000214"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="x[202]" valueReference="202" description="area of each stringer on the upper skin, rear panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00018099999999999998"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="x[203]" valueReference="203" description="area of each stringer on the lower skin, front panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="x[204]" valueReference="204" description="area of each stringer on the lower skin, middle panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="x[205]" valueReference="205" description="area of each stringer on the lower skin, rear panel, element 8 (y 8.365..9.153 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.4e-05"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="x[206]" valueReference="206" description="area of each stringer on the upper skin, front panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000247"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="x[207]" valueReference="207" description="area of each stringer on the upper skin, middle panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000214"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="x[208]" valueReference="208" description="area of each stringer on the upper skin, rear panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00018099999999999998"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="x[209]" valueReference="209" description="area of each stringer on the lower skin, front panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="x[210]" valueReference="210" description="area of each stringer on the lower skin, middle panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="x[211]" valueReference="211" description="area of each stringer on the lower skin, rear panel, element 9 (y 9.153..9.941 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.499999999999999e-05"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="x[212]" valueReference="212" description="area of each stringer on the upper skin, front panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000245"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="x[213]" valueReference="213" description="area of each stringer on the upper skin, middle panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00021099999999999998"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="x[214]" valueReference="214" description="area of each stringer on the upper skin, rear panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000177"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="x[215]" valueReference="215" description="area of each stringer on the lower skin, front panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="x[216]" valueReference="216" description="area of each stringer on the lower skin, middle panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="x[217]" valueReference="217" description="area of each stringer on the lower skin, rear panel, element 10 (y 9.941..10.729 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="x[218]" valueReference="218" description="area of each stringer on the upper skin, front panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000244"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="x[219]" valueReference="219" description="area of each stringer on the upper skin, middle panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00020999999999999998"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="x[220]" valueReference="220" description="area of each stringer on the upper skin, rear panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000176"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="x[221]" valueReference="221" description="area of each stringer on the lower skin, front panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="x[222]" valueReference="222" description="area of each stringer on the lower skin, middle panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="x[223]" valueReference="223" description="area of each stringer on the lower skin, rear panel, element 11 (y 10.729..11.518 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="x[224]" valueReference="224" description="area of each stringer on the upper skin, front panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000243"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="x[225]" valueReference="225" description="area of each stringer on the upper skin, middle panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00020999999999999998"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="x[226]" valueReference="226" description="area of each stringer on the upper skin, rear panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000176"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="x[227]" valueReference="227" description="area of each stringer on the lower skin, front panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.9e-05"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="x[228]" valueReference="228" description="area of each stringer on the lower skin, middle panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="x[229]" valueReference="229" description="area of each stringer on the lower skin, rear panel, element 12 (y 11.518..12.306 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="x[230]" valueReference="230" description="area of each stringer on the upper skin, front panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000242"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="x[231]" valueReference="231" description="area of each stringer on the upper skin, middle panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00020899999999999998"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="x[232]" valueReference="232" description="area of each stringer on the upper skin, rear panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000175"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="x[233]" valueReference="233" description="area of each stringer on the lower skin, front panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.8e-05"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="x[234]" valueReference="234" description="area of each stringer on the lower skin, middle panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.8e-05"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="x[235]" valueReference="235" description="area of each stringer on the lower skin, rear panel, element 13 (y 12.306..13.094 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="x[236]" valueReference="236" description="area of each stringer on the upper skin, front panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000235"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="x[237]" valueReference="237" description="area of each stringer on the upper skin, middle panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000203"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="x[238]" valueReference="238" description="area of each stringer on the upper skin, rear panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00017099999999999998"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="x[239]" valueReference="239" description="area of each stringer on the lower skin, front panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.7e-05"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="x[240]" valueReference="240" description="area of each stringer on the lower skin, middle panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="x[241]" valueReference="241" description="area of each stringer on the lower skin, rear panel, element 14 (y 13.094..13.882 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.6e-05"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="x[242]" valueReference="242" description="area of each stringer on the upper skin, front panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000156"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="x[243]" valueReference="243" description="area of each stringer on the upper skin, middle panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000143"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="x[244]" valueReference="244" description="area of each stringer on the upper skin, rear panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.000129"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="x[245]" valueReference="245" description="area of each stringer on the lower skin, front panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="8.099999999999999e-05"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="x[246]" valueReference="246" description="area of each stringer on the lower skin, middle panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="7.7e-05"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="x[247]" valueReference="247" description="area of each stringer on the lower skin, rear panel, element 15 (y 13.882..14.670 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="7.2e-05"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="x[248]" valueReference="248" description="area of each stringer on the upper skin, front panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00013"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="x[249]" valueReference="249" description="area of each stringer on the upper skin, middle panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00011899999999999999"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="x[250]" valueReference="250" description="area of each stringer on the upper skin, rear panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="0.00010899999999999999"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="x[251]" valueReference="251" description="area of each stringer on the lower skin, front panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="6.9e-05"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="x[252]" valueReference="252" description="area of each stringer on the lower skin, middle panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="6.5e-05"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="x[253]" valueReference="253" description="area of each stringer on the lower skin, rear panel, element 16 (y 14.670..15.459 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="6.1e-05"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="x[254]" valueReference="254" description="area of each stringer on the upper skin, front panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="9.4e-05"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="x[255]" valueReference="255" description="area of each stringer on the upper skin, middle panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="8.7e-05"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="x[256]" valueReference="256" description="area of each stringer on the upper skin, rear panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="7.999999999999999e-05"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="x[257]" valueReference="257" description="area of each stringer on the lower skin, front panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.9999999999999996e-05"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="x[258]" valueReference="258" description="area of each stringer on the lower skin, middle panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.8e-05"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="x[259]" valueReference="259" description="area of each stringer on the lower skin, rear panel, element 17 (y 15.459..16.247 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.4999999999999996e-05"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="x[260]" valueReference="260" description="area of each stringer on the upper skin, front panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.8e-05"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="x[261]" valueReference="261" description="area of each stringer on the upper skin, middle panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.4e-05"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="x[262]" valueReference="262" description="area of each stringer on the upper skin, rear panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="4.1e-05"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="x[263]" valueReference="263" description="area of each stringer on the lower skin, front panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="2.6e-05"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="x[264]" valueReference="264" description="area of each stringer on the lower skin, middle panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="2.4e-05"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="x[265]" valueReference="265" description="area of each stringer on the lower skin, rear panel, element 18 (y 16.247..17.035 m); initial: fully-stressed sizing" causality="input" variability="continuous">
      <Real unit="m2" min="2e-05" max="0.003" start="2.3e-05"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="load[0].fx" valueReference="266" description="force of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="load[0].fy" valueReference="267" description="force of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="load[0].fz" valueReference="268" description="force of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="load[0].mx" valueReference="269" description="moment of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="load[0].my" valueReference="270" description="moment of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="load[0].mz" valueReference="271" description="moment of the resultant aerodynamic load at wing station 0 (y 1.980 m), body axes, about the station point (the clamp: reacted directly, moves nothing)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="load[1].fx" valueReference="272" description="force of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="load[1].fy" valueReference="273" description="force of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="load[1].fz" valueReference="274" description="force of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="load[1].mx" valueReference="275" description="moment of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="load[1].my" valueReference="276" description="moment of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="load[1].mz" valueReference="277" description="moment of the resultant aerodynamic load at wing station 1 (y 2.784 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="load[2].fx" valueReference="278" description="force of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="load[2].fy" valueReference="279" description="force of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="load[2].fz" valueReference="280" description="force of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="load[2].mx" valueReference="281" description="moment of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="load[2].my" valueReference="282" description="moment of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="load[2].mz" valueReference="283" description="moment of the resultant aerodynamic load at wing station 2 (y 3.588 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="load[3].fx" valueReference="284" description="force of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="load[3].fy" valueReference="285" description="force of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="load[3].fz" valueReference="286" description="force of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="load[3].mx" valueReference="287" description="moment of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="load[3].my" valueReference="288" description="moment of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="load[3].mz" valueReference="289" description="moment of the resultant aerodynamic load at wing station 3 (y 4.392 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="load[4].fx" valueReference="290" description="force of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="load[4].fy" valueReference="291" description="force of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="load[4].fz" valueReference="292" description="force of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="load[4].mx" valueReference="293" description="moment of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="load[4].my" valueReference="294" description="moment of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="load[4].mz" valueReference="295" description="moment of the resultant aerodynamic load at wing station 4 (y 5.196 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="load[5].fx" valueReference="296" description="force of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="load[5].fy" valueReference="297" description="force of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="load[5].fz" valueReference="298" description="force of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="load[5].mx" valueReference="299" description="moment of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="load[5].my" valueReference="300" description="moment of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="load[5].mz" valueReference="301" description="moment of the resultant aerodynamic load at wing station 5 (y 6.000 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="load[6].fx" valueReference="302" description="force of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="load[6].fy" valueReference="303" description="force of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="load[6].fz" valueReference="304" description="force of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="load[6].mx" valueReference="305" description="moment of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="load[6].my" valueReference="306" description="moment of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="load[6].mz" valueReference="307" description="moment of the resultant aerodynamic load at wing station 6 (y 6.788 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="load[7].fx" valueReference="308" description="force of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="load[7].fy" valueReference="309" description="force of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="load[7].fz" valueReference="310" description="force of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="load[7].mx" valueReference="311" description="moment of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="load[7].my" valueReference="312" description="moment of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="load[7].mz" valueReference="313" description="moment of the resultant aerodynamic load at wing station 7 (y 7.576 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="load[8].fx" valueReference="314" description="force of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="load[8].fy" valueReference="315" description="force of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="load[8].fz" valueReference="316" description="force of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="load[8].mx" valueReference="317" description="moment of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="load[8].my" valueReference="318" description="moment of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="load[8].mz" valueReference="319" description="moment of the resultant aerodynamic load at wing station 8 (y 8.365 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="load[9].fx" valueReference="320" description="force of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="load[9].fy" valueReference="321" description="force of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="load[9].fz" valueReference="322" description="force of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="load[9].mx" valueReference="323" description="moment of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="load[9].my" valueReference="324" description="moment of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="load[9].mz" valueReference="325" description="moment of the resultant aerodynamic load at wing station 9 (y 9.153 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="load[10].fx" valueReference="326" description="force of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="load[10].fy" valueReference="327" description="force of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="load[10].fz" valueReference="328" description="force of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="load[10].mx" valueReference="329" description="moment of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="load[10].my" valueReference="330" description="moment of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="load[10].mz" valueReference="331" description="moment of the resultant aerodynamic load at wing station 10 (y 9.941 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="load[11].fx" valueReference="332" description="force of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="load[11].fy" valueReference="333" description="force of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="load[11].fz" valueReference="334" description="force of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="load[11].mx" valueReference="335" description="moment of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="load[11].my" valueReference="336" description="moment of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="load[11].mz" valueReference="337" description="moment of the resultant aerodynamic load at wing station 11 (y 10.729 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="load[12].fx" valueReference="338" description="force of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="load[12].fy" valueReference="339" description="force of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="load[12].fz" valueReference="340" description="force of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="load[12].mx" valueReference="341" description="moment of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="load[12].my" valueReference="342" description="moment of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="load[12].mz" valueReference="343" description="moment of the resultant aerodynamic load at wing station 12 (y 11.518 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="load[13].fx" valueReference="344" description="force of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="load[13].fy" valueReference="345" description="force of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="load[13].fz" valueReference="346" description="force of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="load[13].mx" valueReference="347" description="moment of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="load[13].my" valueReference="348" description="moment of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="load[13].mz" valueReference="349" description="moment of the resultant aerodynamic load at wing station 13 (y 12.306 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="load[14].fx" valueReference="350" description="force of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="load[14].fy" valueReference="351" description="force of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="load[14].fz" valueReference="352" description="force of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="load[14].mx" valueReference="353" description="moment of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="load[14].my" valueReference="354" description="moment of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="load[14].mz" valueReference="355" description="moment of the resultant aerodynamic load at wing station 14 (y 13.094 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="load[15].fx" valueReference="356" description="force of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="load[15].fy" valueReference="357" description="force of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="load[15].fz" valueReference="358" description="force of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="load[15].mx" valueReference="359" description="moment of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="load[15].my" valueReference="360" description="moment of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="load[15].mz" valueReference="361" description="moment of the resultant aerodynamic load at wing station 15 (y 13.882 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="load[16].fx" valueReference="362" description="force of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="load[16].fy" valueReference="363" description="force of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="load[16].fz" valueReference="364" description="force of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="load[16].mx" valueReference="365" description="moment of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="load[16].my" valueReference="366" description="moment of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="load[16].mz" valueReference="367" description="moment of the resultant aerodynamic load at wing station 16 (y 14.670 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="load[17].fx" valueReference="368" description="force of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="load[17].fy" valueReference="369" description="force of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="load[17].fz" valueReference="370" description="force of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="load[17].mx" valueReference="371" description="moment of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="load[17].my" valueReference="372" description="moment of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="load[17].mz" valueReference="373" description="moment of the resultant aerodynamic load at wing station 17 (y 15.459 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="load[18].fx" valueReference="374" description="force of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="load[18].fy" valueReference="375" description="force of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="load[18].fz" valueReference="376" description="force of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="load[18].mx" valueReference="377" description="moment of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="load[18].my" valueReference="378" description="moment of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="load[18].mz" valueReference="379" description="moment of the resultant aerodynamic load at wing station 18 (y 16.247 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="load[19].fx" valueReference="380" description="force of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="load[19].fy" valueReference="381" description="force of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="load[19].fz" valueReference="382" description="force of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="load[19].mx" valueReference="383" description="moment of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="load[19].my" valueReference="384" description="moment of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="load[19].mz" valueReference="385" description="moment of the resultant aerodynamic load at wing station 19 (y 17.035 m), body axes, about the station point" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="nz" valueReference="386" description="load factor along body z: inertia relief -nz g m of structure, fuel and engine" causality="input" variability="continuous">
      <Real unit="1" min="-5" max="10" start="1"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="fuel_wing" valueReference="387" description="fuel in this side's wing tank (y 1.98..13.5 m between the spars; bays fill in proportion to their volume)" causality="input" variability="continuous">
      <Real unit="kg" min="0" max="5980" start="0"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="disp[0].ux" valueReference="388" description="displacement of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="disp[0].uy" valueReference="389" description="displacement of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="disp[0].uz" valueReference="390" description="displacement of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="disp[0].rx" valueReference="391" description="rotation of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="disp[0].ry" valueReference="392" description="rotation of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="disp[0].rz" valueReference="393" description="rotation of wing station 0 (y 1.980 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="disp[1].ux" valueReference="394" description="displacement of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="disp[1].uy" valueReference="395" description="displacement of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="disp[1].uz" valueReference="396" description="displacement of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="disp[1].rx" valueReference="397" description="rotation of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="disp[1].ry" valueReference="398" description="rotation of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="disp[1].rz" valueReference="399" description="rotation of wing station 1 (y 2.784 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="disp[2].ux" valueReference="400" description="displacement of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="disp[2].uy" valueReference="401" description="displacement of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="disp[2].uz" valueReference="402" description="displacement of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="disp[2].rx" valueReference="403" description="rotation of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="disp[2].ry" valueReference="404" description="rotation of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="disp[2].rz" valueReference="405" description="rotation of wing station 2 (y 3.588 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="disp[3].ux" valueReference="406" description="displacement of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="disp[3].uy" valueReference="407" description="displacement of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="disp[3].uz" valueReference="408" description="displacement of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="disp[3].rx" valueReference="409" description="rotation of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="disp[3].ry" valueReference="410" description="rotation of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="disp[3].rz" valueReference="411" description="rotation of wing station 3 (y 4.392 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="disp[4].ux" valueReference="412" description="displacement of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="disp[4].uy" valueReference="413" description="displacement of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="disp[4].uz" valueReference="414" description="displacement of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="disp[4].rx" valueReference="415" description="rotation of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="disp[4].ry" valueReference="416" description="rotation of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="disp[4].rz" valueReference="417" description="rotation of wing station 4 (y 5.196 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="disp[5].ux" valueReference="418" description="displacement of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="disp[5].uy" valueReference="419" description="displacement of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="disp[5].uz" valueReference="420" description="displacement of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="disp[5].rx" valueReference="421" description="rotation of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="disp[5].ry" valueReference="422" description="rotation of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="disp[5].rz" valueReference="423" description="rotation of wing station 5 (y 6.000 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="disp[6].ux" valueReference="424" description="displacement of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="disp[6].uy" valueReference="425" description="displacement of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="disp[6].uz" valueReference="426" description="displacement of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="disp[6].rx" valueReference="427" description="rotation of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="disp[6].ry" valueReference="428" description="rotation of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="disp[6].rz" valueReference="429" description="rotation of wing station 6 (y 6.788 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="disp[7].ux" valueReference="430" description="displacement of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="disp[7].uy" valueReference="431" description="displacement of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="disp[7].uz" valueReference="432" description="displacement of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="disp[7].rx" valueReference="433" description="rotation of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="disp[7].ry" valueReference="434" description="rotation of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="disp[7].rz" valueReference="435" description="rotation of wing station 7 (y 7.576 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="disp[8].ux" valueReference="436" description="displacement of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="disp[8].uy" valueReference="437" description="displacement of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="disp[8].uz" valueReference="438" description="displacement of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="disp[8].rx" valueReference="439" description="rotation of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="disp[8].ry" valueReference="440" description="rotation of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="disp[8].rz" valueReference="441" description="rotation of wing station 8 (y 8.365 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="disp[9].ux" valueReference="442" description="displacement of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="disp[9].uy" valueReference="443" description="displacement of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="disp[9].uz" valueReference="444" description="displacement of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="disp[9].rx" valueReference="445" description="rotation of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="disp[9].ry" valueReference="446" description="rotation of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="disp[9].rz" valueReference="447" description="rotation of wing station 9 (y 9.153 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="disp[10].ux" valueReference="448" description="displacement of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="disp[10].uy" valueReference="449" description="displacement of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="disp[10].uz" valueReference="450" description="displacement of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="disp[10].rx" valueReference="451" description="rotation of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="disp[10].ry" valueReference="452" description="rotation of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="disp[10].rz" valueReference="453" description="rotation of wing station 10 (y 9.941 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="disp[11].ux" valueReference="454" description="displacement of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="disp[11].uy" valueReference="455" description="displacement of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="disp[11].uz" valueReference="456" description="displacement of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="disp[11].rx" valueReference="457" description="rotation of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="disp[11].ry" valueReference="458" description="rotation of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="disp[11].rz" valueReference="459" description="rotation of wing station 11 (y 10.729 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="disp[12].ux" valueReference="460" description="displacement of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="disp[12].uy" valueReference="461" description="displacement of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="disp[12].uz" valueReference="462" description="displacement of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="disp[12].rx" valueReference="463" description="rotation of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="disp[12].ry" valueReference="464" description="rotation of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="disp[12].rz" valueReference="465" description="rotation of wing station 12 (y 11.518 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="disp[13].ux" valueReference="466" description="displacement of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="disp[13].uy" valueReference="467" description="displacement of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="disp[13].uz" valueReference="468" description="displacement of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="disp[13].rx" valueReference="469" description="rotation of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="disp[13].ry" valueReference="470" description="rotation of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="disp[13].rz" valueReference="471" description="rotation of wing station 13 (y 12.306 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="disp[14].ux" valueReference="472" description="displacement of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="disp[14].uy" valueReference="473" description="displacement of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="disp[14].uz" valueReference="474" description="displacement of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="disp[14].rx" valueReference="475" description="rotation of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="disp[14].ry" valueReference="476" description="rotation of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="disp[14].rz" valueReference="477" description="rotation of wing station 14 (y 13.094 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="disp[15].ux" valueReference="478" description="displacement of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="disp[15].uy" valueReference="479" description="displacement of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="disp[15].uz" valueReference="480" description="displacement of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="disp[15].rx" valueReference="481" description="rotation of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="disp[15].ry" valueReference="482" description="rotation of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="disp[15].rz" valueReference="483" description="rotation of wing station 15 (y 13.882 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="disp[16].ux" valueReference="484" description="displacement of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="disp[16].uy" valueReference="485" description="displacement of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="disp[16].uz" valueReference="486" description="displacement of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="disp[16].rx" valueReference="487" description="rotation of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="disp[16].ry" valueReference="488" description="rotation of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="disp[16].rz" valueReference="489" description="rotation of wing station 16 (y 14.670 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="disp[17].ux" valueReference="490" description="displacement of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="disp[17].uy" valueReference="491" description="displacement of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="disp[17].uz" valueReference="492" description="displacement of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="disp[17].rx" valueReference="493" description="rotation of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="disp[17].ry" valueReference="494" description="rotation of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="disp[17].rz" valueReference="495" description="rotation of wing station 17 (y 15.459 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="disp[18].ux" valueReference="496" description="displacement of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="disp[18].uy" valueReference="497" description="displacement of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="disp[18].uz" valueReference="498" description="displacement of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="disp[18].rx" valueReference="499" description="rotation of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="disp[18].ry" valueReference="500" description="rotation of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="disp[18].rz" valueReference="501" description="rotation of wing station 18 (y 16.247 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="disp[19].ux" valueReference="502" description="displacement of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="disp[19].uy" valueReference="503" description="displacement of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="disp[19].uz" valueReference="504" description="displacement of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="disp[19].rx" valueReference="505" description="rotation of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="disp[19].ry" valueReference="506" description="rotation of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="disp[19].rz" valueReference="507" description="rotation of wing station 19 (y 17.035 m), body axes" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="mass" valueReference="508" description="half-wing structural mass outboard of the side of body: box (skins, spars, stringers) + 10 % fasteners, ribs, LE/TE secondary structure" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="g_stress[0,0]" valueReference="509" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="g_stress[0,1]" valueReference="510" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="g_stress[0,2]" valueReference="511" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="g_stress[0,3]" valueReference="512" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="g_stress[0,4]" valueReference="513" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="g_stress[0,5]" valueReference="514" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="g_stress[0,6]" valueReference="515" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="g_stress[0,7]" valueReference="516" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="g_stress[1,0]" valueReference="517" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="g_stress[1,1]" valueReference="518" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="g_stress[1,2]" valueReference="519" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="g_stress[1,3]" valueReference="520" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="g_stress[1,4]" valueReference="521" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="g_stress[1,5]" valueReference="522" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="g_stress[1,6]" valueReference="523" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="g_stress[1,7]" valueReference="524" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="g_stress[2,0]" valueReference="525" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="g_stress[2,1]" valueReference="526" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="g_stress[2,2]" valueReference="527" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="g_stress[2,3]" valueReference="528" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="g_stress[2,4]" valueReference="529" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="g_stress[2,5]" valueReference="530" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="g_stress[2,6]" valueReference="531" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="g_stress[2,7]" valueReference="532" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="g_stress[3,0]" valueReference="533" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="g_stress[3,1]" valueReference="534" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="g_stress[3,2]" valueReference="535" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="g_stress[3,3]" valueReference="536" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="g_stress[3,4]" valueReference="537" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="g_stress[3,5]" valueReference="538" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="g_stress[3,6]" valueReference="539" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="g_stress[3,7]" valueReference="540" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="g_stress[4,0]" valueReference="541" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="g_stress[4,1]" valueReference="542" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="g_stress[4,2]" valueReference="543" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="g_stress[4,3]" valueReference="544" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="g_stress[4,4]" valueReference="545" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="g_stress[4,5]" valueReference="546" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="g_stress[4,6]" valueReference="547" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="g_stress[4,7]" valueReference="548" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="g_stress[5,0]" valueReference="549" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="g_stress[5,1]" valueReference="550" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="g_stress[5,2]" valueReference="551" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="g_stress[5,3]" valueReference="552" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="g_stress[5,4]" valueReference="553" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="g_stress[5,5]" valueReference="554" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="g_stress[5,6]" valueReference="555" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="g_stress[5,7]" valueReference="556" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="g_stress[6,0]" valueReference="557" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="g_stress[6,1]" valueReference="558" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="g_stress[6,2]" valueReference="559" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="g_stress[6,3]" valueReference="560" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="g_stress[6,4]" valueReference="561" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="g_stress[6,5]" valueReference="562" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="g_stress[6,6]" valueReference="563" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="g_stress[6,7]" valueReference="564" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="g_stress[7,0]" valueReference="565" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="g_stress[7,1]" valueReference="566" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="g_stress[7,2]" valueReference="567" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="g_stress[7,3]" valueReference="568" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="g_stress[7,4]" valueReference="569" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="g_stress[7,5]" valueReference="570" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="g_stress[7,6]" valueReference="571" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="g_stress[7,7]" valueReference="572" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="g_stress[8,0]" valueReference="573" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="g_stress[8,1]" valueReference="574" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="g_stress[8,2]" valueReference="575" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="g_stress[8,3]" valueReference="576" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="g_stress[8,4]" valueReference="577" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="g_stress[8,5]" valueReference="578" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="g_stress[8,6]" valueReference="579" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="g_stress[8,7]" valueReference="580" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="g_stress[9,0]" valueReference="581" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="g_stress[9,1]" valueReference="582" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="g_stress[9,2]" valueReference="583" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="g_stress[9,3]" valueReference="584" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="g_stress[9,4]" valueReference="585" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="g_stress[9,5]" valueReference="586" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="g_stress[9,6]" valueReference="587" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="g_stress[9,7]" valueReference="588" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="g_stress[10,0]" valueReference="589" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="g_stress[10,1]" valueReference="590" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="g_stress[10,2]" valueReference="591" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="g_stress[10,3]" valueReference="592" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="g_stress[10,4]" valueReference="593" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="g_stress[10,5]" valueReference="594" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="g_stress[10,6]" valueReference="595" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="g_stress[10,7]" valueReference="596" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="g_stress[11,0]" valueReference="597" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="g_stress[11,1]" valueReference="598" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="g_stress[11,2]" valueReference="599" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="g_stress[11,3]" valueReference="600" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="g_stress[11,4]" valueReference="601" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="g_stress[11,5]" valueReference="602" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="g_stress[11,6]" valueReference="603" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="g_stress[11,7]" valueReference="604" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="g_stress[12,0]" valueReference="605" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="g_stress[12,1]" valueReference="606" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="g_stress[12,2]" valueReference="607" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="g_stress[12,3]" valueReference="608" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="g_stress[12,4]" valueReference="609" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="g_stress[12,5]" valueReference="610" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="g_stress[12,6]" valueReference="611" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="g_stress[12,7]" valueReference="612" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="g_stress[13,0]" valueReference="613" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="g_stress[13,1]" valueReference="614" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="g_stress[13,2]" valueReference="615" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="g_stress[13,3]" valueReference="616" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="g_stress[13,4]" valueReference="617" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="g_stress[13,5]" valueReference="618" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="g_stress[13,6]" valueReference="619" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="g_stress[13,7]" valueReference="620" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="g_stress[14,0]" valueReference="621" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="g_stress[14,1]" valueReference="622" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="g_stress[14,2]" valueReference="623" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="g_stress[14,3]" valueReference="624" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="g_stress[14,4]" valueReference="625" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="g_stress[14,5]" valueReference="626" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="g_stress[14,6]" valueReference="627" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="g_stress[14,7]" valueReference="628" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="g_stress[15,0]" valueReference="629" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="g_stress[15,1]" valueReference="630" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="g_stress[15,2]" valueReference="631" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="g_stress[15,3]" valueReference="632" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="g_stress[15,4]" valueReference="633" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="g_stress[15,5]" valueReference="634" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="g_stress[15,6]" valueReference="635" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="g_stress[15,7]" valueReference="636" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="g_stress[16,0]" valueReference="637" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="g_stress[16,1]" valueReference="638" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="g_stress[16,2]" valueReference="639" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="g_stress[16,3]" valueReference="640" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="g_stress[16,4]" valueReference="641" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="g_stress[16,5]" valueReference="642" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="g_stress[16,6]" valueReference="643" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="g_stress[16,7]" valueReference="644" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="g_stress[17,0]" valueReference="645" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="g_stress[17,1]" valueReference="646" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="g_stress[17,2]" valueReference="647" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="g_stress[17,3]" valueReference="648" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="g_stress[17,4]" valueReference="649" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="g_stress[17,5]" valueReference="650" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="g_stress[17,6]" valueReference="651" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="g_stress[17,7]" valueReference="652" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="g_stress[18,0]" valueReference="653" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="g_stress[18,1]" valueReference="654" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="g_stress[18,2]" valueReference="655" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="g_stress[18,3]" valueReference="656" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="g_stress[18,4]" valueReference="657" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="g_stress[18,5]" valueReference="658" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="g_stress[18,6]" valueReference="659" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): front spar web, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="g_stress[18,7]" valueReference="660" description="von Mises SF s_vm / s_y - 1, KS over the patch (&lt;= 0 feasible): rear spar web, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="g_panel[0,0]" valueReference="661" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="g_panel[0,1]" valueReference="662" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="g_panel[0,2]" valueReference="663" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="g_panel[0,3]" valueReference="664" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="g_panel[0,4]" valueReference="665" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="g_panel[0,5]" valueReference="666" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="g_panel[1,0]" valueReference="667" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="g_panel[1,1]" valueReference="668" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="g_panel[1,2]" valueReference="669" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="g_panel[1,3]" valueReference="670" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="g_panel[1,4]" valueReference="671" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="g_panel[1,5]" valueReference="672" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="g_panel[2,0]" valueReference="673" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="g_panel[2,1]" valueReference="674" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="g_panel[2,2]" valueReference="675" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="g_panel[2,3]" valueReference="676" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="g_panel[2,4]" valueReference="677" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="g_panel[2,5]" valueReference="678" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="g_panel[3,0]" valueReference="679" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="g_panel[3,1]" valueReference="680" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="g_panel[3,2]" valueReference="681" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="g_panel[3,3]" valueReference="682" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="g_panel[3,4]" valueReference="683" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="g_panel[3,5]" valueReference="684" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="g_panel[4,0]" valueReference="685" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="g_panel[4,1]" valueReference="686" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="g_panel[4,2]" valueReference="687" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="g_panel[4,3]" valueReference="688" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="g_panel[4,4]" valueReference="689" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="g_panel[4,5]" valueReference="690" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="g_panel[5,0]" valueReference="691" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="g_panel[5,1]" valueReference="692" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="g_panel[5,2]" valueReference="693" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="g_panel[5,3]" valueReference="694" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="g_panel[5,4]" valueReference="695" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="g_panel[5,5]" valueReference="696" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="g_panel[6,0]" valueReference="697" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="g_panel[6,1]" valueReference="698" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="g_panel[6,2]" valueReference="699" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="g_panel[6,3]" valueReference="700" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="g_panel[6,4]" valueReference="701" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="g_panel[6,5]" valueReference="702" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="g_panel[7,0]" valueReference="703" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="g_panel[7,1]" valueReference="704" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="g_panel[7,2]" valueReference="705" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="g_panel[7,3]" valueReference="706" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="g_panel[7,4]" valueReference="707" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="g_panel[7,5]" valueReference="708" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="g_panel[8,0]" valueReference="709" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="g_panel[8,1]" valueReference="710" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="g_panel[8,2]" valueReference="711" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="g_panel[8,3]" valueReference="712" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="g_panel[8,4]" valueReference="713" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="g_panel[8,5]" valueReference="714" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="g_panel[9,0]" valueReference="715" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="g_panel[9,1]" valueReference="716" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="g_panel[9,2]" valueReference="717" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="g_panel[9,3]" valueReference="718" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="g_panel[9,4]" valueReference="719" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="g_panel[9,5]" valueReference="720" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="g_panel[10,0]" valueReference="721" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="g_panel[10,1]" valueReference="722" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="g_panel[10,2]" valueReference="723" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="g_panel[10,3]" valueReference="724" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="g_panel[10,4]" valueReference="725" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="g_panel[10,5]" valueReference="726" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="g_panel[11,0]" valueReference="727" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="g_panel[11,1]" valueReference="728" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="g_panel[11,2]" valueReference="729" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="g_panel[11,3]" valueReference="730" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="g_panel[11,4]" valueReference="731" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="g_panel[11,5]" valueReference="732" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="g_panel[12,0]" valueReference="733" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="g_panel[12,1]" valueReference="734" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="g_panel[12,2]" valueReference="735" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="g_panel[12,3]" valueReference="736" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="g_panel[12,4]" valueReference="737" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="g_panel[12,5]" valueReference="738" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="g_panel[13,0]" valueReference="739" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="g_panel[13,1]" valueReference="740" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="g_panel[13,2]" valueReference="741" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="g_panel[13,3]" valueReference="742" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="g_panel[13,4]" valueReference="743" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="g_panel[13,5]" valueReference="744" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="g_panel[14,0]" valueReference="745" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="g_panel[14,1]" valueReference="746" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="g_panel[14,2]" valueReference="747" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="g_panel[14,3]" valueReference="748" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="g_panel[14,4]" valueReference="749" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="g_panel[14,5]" valueReference="750" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="g_panel[15,0]" valueReference="751" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="g_panel[15,1]" valueReference="752" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="g_panel[15,2]" valueReference="753" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="g_panel[15,3]" valueReference="754" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="g_panel[15,4]" valueReference="755" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="g_panel[15,5]" valueReference="756" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="g_panel[16,0]" valueReference="757" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="g_panel[16,1]" valueReference="758" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="g_panel[16,2]" valueReference="759" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="g_panel[16,3]" valueReference="760" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="g_panel[16,4]" valueReference="761" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="g_panel[16,5]" valueReference="762" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="g_panel[17,0]" valueReference="763" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="g_panel[17,1]" valueReference="764" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="g_panel[17,2]" valueReference="765" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="g_panel[17,3]" valueReference="766" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="g_panel[17,4]" valueReference="767" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="g_panel[17,5]" valueReference="768" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="g_panel[18,0]" valueReference="769" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="g_panel[18,1]" valueReference="770" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="g_panel[18,2]" valueReference="771" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="g_panel[18,3]" valueReference="772" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="g_panel[18,4]" valueReference="773" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="g_panel[18,5]" valueReference="774" description="skin panel buckling SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="g_stringer[0,0]" valueReference="775" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="g_stringer[0,1]" valueReference="776" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="g_stringer[0,2]" valueReference="777" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="g_stringer[0,3]" valueReference="778" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="g_stringer[0,4]" valueReference="779" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="g_stringer[0,5]" valueReference="780" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 0" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="g_stringer[1,0]" valueReference="781" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="g_stringer[1,1]" valueReference="782" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="g_stringer[1,2]" valueReference="783" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="g_stringer[1,3]" valueReference="784" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="g_stringer[1,4]" valueReference="785" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="g_stringer[1,5]" valueReference="786" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="g_stringer[2,0]" valueReference="787" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="g_stringer[2,1]" valueReference="788" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="g_stringer[2,2]" valueReference="789" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="g_stringer[2,3]" valueReference="790" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="g_stringer[2,4]" valueReference="791" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="g_stringer[2,5]" valueReference="792" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="g_stringer[3,0]" valueReference="793" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="g_stringer[3,1]" valueReference="794" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="g_stringer[3,2]" valueReference="795" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="g_stringer[3,3]" valueReference="796" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="g_stringer[3,4]" valueReference="797" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="g_stringer[3,5]" valueReference="798" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="g_stringer[4,0]" valueReference="799" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="g_stringer[4,1]" valueReference="800" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="g_stringer[4,2]" valueReference="801" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="g_stringer[4,3]" valueReference="802" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="g_stringer[4,4]" valueReference="803" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="g_stringer[4,5]" valueReference="804" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="g_stringer[5,0]" valueReference="805" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="g_stringer[5,1]" valueReference="806" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="g_stringer[5,2]" valueReference="807" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="g_stringer[5,3]" valueReference="808" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 810 -->
    <ScalarVariable name="g_stringer[5,4]" valueReference="809" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 811 -->
    <ScalarVariable name="g_stringer[5,5]" valueReference="810" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 812 -->
    <ScalarVariable name="g_stringer[6,0]" valueReference="811" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 813 -->
    <ScalarVariable name="g_stringer[6,1]" valueReference="812" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 814 -->
    <ScalarVariable name="g_stringer[6,2]" valueReference="813" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 815 -->
    <ScalarVariable name="g_stringer[6,3]" valueReference="814" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 816 -->
    <ScalarVariable name="g_stringer[6,4]" valueReference="815" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 817 -->
    <ScalarVariable name="g_stringer[6,5]" valueReference="816" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 818 -->
    <ScalarVariable name="g_stringer[7,0]" valueReference="817" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 819 -->
    <ScalarVariable name="g_stringer[7,1]" valueReference="818" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 820 -->
    <ScalarVariable name="g_stringer[7,2]" valueReference="819" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 821 -->
    <ScalarVariable name="g_stringer[7,3]" valueReference="820" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 822 -->
    <ScalarVariable name="g_stringer[7,4]" valueReference="821" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 823 -->
    <ScalarVariable name="g_stringer[7,5]" valueReference="822" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 824 -->
    <ScalarVariable name="g_stringer[8,0]" valueReference="823" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 825 -->
    <ScalarVariable name="g_stringer[8,1]" valueReference="824" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 826 -->
    <ScalarVariable name="g_stringer[8,2]" valueReference="825" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 827 -->
    <ScalarVariable name="g_stringer[8,3]" valueReference="826" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 828 -->
    <ScalarVariable name="g_stringer[8,4]" valueReference="827" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 829 -->
    <ScalarVariable name="g_stringer[8,5]" valueReference="828" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 830 -->
    <ScalarVariable name="g_stringer[9,0]" valueReference="829" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 831 -->
    <ScalarVariable name="g_stringer[9,1]" valueReference="830" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 832 -->
    <ScalarVariable name="g_stringer[9,2]" valueReference="831" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 833 -->
    <ScalarVariable name="g_stringer[9,3]" valueReference="832" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 834 -->
    <ScalarVariable name="g_stringer[9,4]" valueReference="833" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 835 -->
    <ScalarVariable name="g_stringer[9,5]" valueReference="834" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 9" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 836 -->
    <ScalarVariable name="g_stringer[10,0]" valueReference="835" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 837 -->
    <ScalarVariable name="g_stringer[10,1]" valueReference="836" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 838 -->
    <ScalarVariable name="g_stringer[10,2]" valueReference="837" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 839 -->
    <ScalarVariable name="g_stringer[10,3]" valueReference="838" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 840 -->
    <ScalarVariable name="g_stringer[10,4]" valueReference="839" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 841 -->
    <ScalarVariable name="g_stringer[10,5]" valueReference="840" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 10" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 842 -->
    <ScalarVariable name="g_stringer[11,0]" valueReference="841" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 843 -->
    <ScalarVariable name="g_stringer[11,1]" valueReference="842" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 844 -->
    <ScalarVariable name="g_stringer[11,2]" valueReference="843" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 845 -->
    <ScalarVariable name="g_stringer[11,3]" valueReference="844" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 846 -->
    <ScalarVariable name="g_stringer[11,4]" valueReference="845" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 847 -->
    <ScalarVariable name="g_stringer[11,5]" valueReference="846" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 11" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 848 -->
    <ScalarVariable name="g_stringer[12,0]" valueReference="847" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 849 -->
    <ScalarVariable name="g_stringer[12,1]" valueReference="848" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 850 -->
    <ScalarVariable name="g_stringer[12,2]" valueReference="849" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 851 -->
    <ScalarVariable name="g_stringer[12,3]" valueReference="850" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 852 -->
    <ScalarVariable name="g_stringer[12,4]" valueReference="851" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 853 -->
    <ScalarVariable name="g_stringer[12,5]" valueReference="852" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 12" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 854 -->
    <ScalarVariable name="g_stringer[13,0]" valueReference="853" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 855 -->
    <ScalarVariable name="g_stringer[13,1]" valueReference="854" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 856 -->
    <ScalarVariable name="g_stringer[13,2]" valueReference="855" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 857 -->
    <ScalarVariable name="g_stringer[13,3]" valueReference="856" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 858 -->
    <ScalarVariable name="g_stringer[13,4]" valueReference="857" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 859 -->
    <ScalarVariable name="g_stringer[13,5]" valueReference="858" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 13" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 860 -->
    <ScalarVariable name="g_stringer[14,0]" valueReference="859" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 861 -->
    <ScalarVariable name="g_stringer[14,1]" valueReference="860" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 862 -->
    <ScalarVariable name="g_stringer[14,2]" valueReference="861" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 863 -->
    <ScalarVariable name="g_stringer[14,3]" valueReference="862" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 864 -->
    <ScalarVariable name="g_stringer[14,4]" valueReference="863" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 865 -->
    <ScalarVariable name="g_stringer[14,5]" valueReference="864" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 14" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 866 -->
    <ScalarVariable name="g_stringer[15,0]" valueReference="865" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 867 -->
    <ScalarVariable name="g_stringer[15,1]" valueReference="866" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 868 -->
    <ScalarVariable name="g_stringer[15,2]" valueReference="867" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 869 -->
    <ScalarVariable name="g_stringer[15,3]" valueReference="868" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 870 -->
    <ScalarVariable name="g_stringer[15,4]" valueReference="869" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 871 -->
    <ScalarVariable name="g_stringer[15,5]" valueReference="870" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 15" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 872 -->
    <ScalarVariable name="g_stringer[16,0]" valueReference="871" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 873 -->
    <ScalarVariable name="g_stringer[16,1]" valueReference="872" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 874 -->
    <ScalarVariable name="g_stringer[16,2]" valueReference="873" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 875 -->
    <ScalarVariable name="g_stringer[16,3]" valueReference="874" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 876 -->
    <ScalarVariable name="g_stringer[16,4]" valueReference="875" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 877 -->
    <ScalarVariable name="g_stringer[16,5]" valueReference="876" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 16" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 878 -->
    <ScalarVariable name="g_stringer[17,0]" valueReference="877" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 879 -->
    <ScalarVariable name="g_stringer[17,1]" valueReference="878" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 880 -->
    <ScalarVariable name="g_stringer[17,2]" valueReference="879" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 881 -->
    <ScalarVariable name="g_stringer[17,3]" valueReference="880" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 882 -->
    <ScalarVariable name="g_stringer[17,4]" valueReference="881" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 883 -->
    <ScalarVariable name="g_stringer[17,5]" valueReference="882" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 17" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 884 -->
    <ScalarVariable name="g_stringer[18,0]" valueReference="883" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 885 -->
    <ScalarVariable name="g_stringer[18,1]" valueReference="884" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 886 -->
    <ScalarVariable name="g_stringer[18,2]" valueReference="885" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): upper skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 887 -->
    <ScalarVariable name="g_stringer[18,3]" valueReference="886" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, front panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 888 -->
    <ScalarVariable name="g_stringer[18,4]" valueReference="887" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, middle panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 889 -->
    <ScalarVariable name="g_stringer[18,5]" valueReference="888" description="stringer column buckling SF(-s)/s_euler - 1, KS over the patch (&lt;= 0 feasible): lower skin, rear panel, element 18" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 890 -->
    <ScalarVariable name="ks_stress" valueReference="889" description="KS aggregate (rho 80) of all patch criteria of this kind (&lt;= 0 feasible)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 891 -->
    <ScalarVariable name="ks_panel" valueReference="890" description="KS aggregate (rho 80) of all patch criteria of this kind (&lt;= 0 feasible)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 892 -->
    <ScalarVariable name="ks_stringer" valueReference="891" description="KS aggregate (rho 80) of all patch criteria of this kind (&lt;= 0 feasible)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 893 -->
    <ScalarVariable name="tip_deflection" valueReference="892" description="vertical (body z) displacement of the tip station" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 894 -->
    <ScalarVariable name="tip_twist" valueReference="893" description="rotation of the tip station about body y, + nose up (streamwise twist)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="396" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="397" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="398" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="399" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="401" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="407" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="411" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="413" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="415" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="431" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="433" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="447" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="449" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="453" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="455" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="499" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="501" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="503" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="505" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="507" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="509" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266"/>
      <Unknown index="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="511" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="513" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="515" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="516" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="517" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="518" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="519" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="520" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="521" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="522" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="523" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="524" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="525" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="526" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="527" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="528" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="529" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="530" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="531" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="532" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="533" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="534" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="535" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="536" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="537" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="538" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="539" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="540" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="541" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="542" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="543" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="544" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="545" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="546" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="547" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="548" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="549" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="550" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="551" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="552" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="553" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="554" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="555" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="556" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="557" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="558" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="559" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="560" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="561" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="562" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="563" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="564" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="565" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="566" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="567" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="568" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="569" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="570" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="571" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="572" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="573" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="574" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="575" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="576" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="577" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="578" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="579" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="580" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="581" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="582" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="583" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="584" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="585" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="586" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="587" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="588" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="589" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="590" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="591" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="592" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="593" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="594" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="595" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="596" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="597" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="598" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="599" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="600" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="601" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="602" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="603" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="604" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="605" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="606" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="607" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="608" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="609" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="610" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="611" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="612" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="613" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="614" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="615" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="616" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="617" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="618" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="619" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="620" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="621" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="622" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="623" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="624" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="625" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="626" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="627" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="628" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="629" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="630" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="631" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="632" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="633" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="634" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="635" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="636" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="637" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="638" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="639" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="640" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="641" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="642" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="643" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="644" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="645" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="646" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="647" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="648" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="649" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="650" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="651" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="652" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="653" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="654" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="655" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="656" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="657" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="658" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="659" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="660" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="661" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="662" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="663" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="664" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="665" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="666" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="667" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="668" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="669" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="670" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="671" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="672" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="673" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="674" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="675" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="676" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="677" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="678" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="679" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="680" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="681" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="682" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="683" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="684" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="685" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="686" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="687" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="688" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="689" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="690" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="691" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="692" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="693" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="694" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="695" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="696" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="697" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="698" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="699" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="700" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="701" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="702" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="703" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="704" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="705" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="706" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="707" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="708" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="709" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="710" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="711" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="712" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="713" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="714" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="715" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="716" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="717" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="718" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="719" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="720" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="721" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="722" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="723" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="724" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="725" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="726" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="727" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="728" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="729" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="730" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="731" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="732" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="733" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="734" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="735" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="736" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="737" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="738" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="739" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="740" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="741" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="742" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="743" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="744" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="745" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="746" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="747" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="748" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="749" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="750" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="751" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="752" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="753" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="754" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="755" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="756" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="757" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="758" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="759" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="760" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="761" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="762" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="763" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="764" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="765" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="766" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="767" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="768" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="769" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="770" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="771" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="772" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="773" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="774" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="775" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="776" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="777" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="778" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="779" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="780" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="781" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="782" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="783" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="784" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="785" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="786" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="787" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="788" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="789" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="790" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="791" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="792" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="793" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="794" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="795" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="796" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="797" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="798" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="799" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="800" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="801" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="802" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="803" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="804" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="805" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="806" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="807" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="808" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="809" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="810" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="811" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="812" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="813" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="814" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="815" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="816" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="817" dependencies="37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="818" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="819" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="820" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="821" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="822" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="823" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="824" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="825" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="826" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="827" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="828" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="829" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="830" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="831" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="832" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="833" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="834" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="835" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="836" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="837" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="838" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="839" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="840" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="841" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="842" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="843" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="844" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="845" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="846" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="847" dependencies="67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="848" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="849" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="850" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="851" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="852" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="853" dependencies="73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 139 140 141 142 143 144 145 146 147 148 149 150 151 152 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="854" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="855" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="856" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="857" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="858" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="859" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 141 142 143 144 145 146 147 148 149 150 151 152 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="860" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="861" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="862" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="863" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="864" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="865" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 143 144 145 146 147 148 149 150 151 152 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="866" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="867" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="868" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="869" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="870" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="871" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 145 146 147 148 149 150 151 152 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="872" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="873" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="874" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="875" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="876" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="877" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 147 148 149 150 151 152 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="878" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="879" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="880" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="881" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="882" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="883" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 149 150 151 152 255 256 257 258 259 260 261 262 263 264 265 266 375 376 377 378 379 380 381 382 383 384 385 386 387"/>
      <Unknown index="884" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="885" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="886" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="887" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="888" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="889" dependencies="109 110 111 112 113 114 151 152 261 262 263 264 265 266 381 382 383 384 385 386 387"/>
      <Unknown index="890" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="891" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="892" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="893" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
      <Unknown index="894" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
