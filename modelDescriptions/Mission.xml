<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aerocosim Mission" guid="{1c3566da-10e3-5caa-787d-48e71c44cb39}" description="Segment-based point-mass flight mechanics of an A320-class aircraft (CVODES, exact segment end events), twin CFM56-5B-class engine model, reference mission of the study as default" generationTool="aerocosim" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Mission" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="min" factor="0.016666666666666666"/>
      <DisplayUnit name="h" factor="0.0002777777777777778"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kt" factor="1.9438444924406046"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="ft/min" factor="196.85039370078738"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="t/h" factor="3.6"/>
    </Unit>
    <Unit name="kg/(N.s)">
      <BaseUnit m="-1" s="1"/>
      <DisplayUnit name="lb/(lbf.h)" factor="35303.939999999995"/>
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
  <DefaultExperiment startTime="0" stopTime="21600" stepSize="60"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="drag" valueReference="0" description="trimmed aerodynamic drag, held over a step (ignored with the built-in polar)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="m_oem" valueReference="1" description="operating empty mass (from the structure side; A320.md initial design 42,100 kg)" causality="input" variability="continuous">
      <Real unit="kg" min="1" max="10000000" start="42100"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="m_fuel0" valueReference="2" description="initial fuel (design variable; read at the mission start, the first step)" causality="input" variability="continuous">
      <Real unit="kg" min="0" max="1000000" start="14900"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="seg[1].c1" valueReference="3" description="segment 1 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0.9959"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="seg[1].c2" valueReference="4" description="segment 1 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="seg[1].end_value" valueReference="5" description="segment 1 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="914.4"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="seg[2].c1" valueReference="6" description="segment 2 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="6.096"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="seg[2].c2" valueReference="7" description="segment 2 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.773"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="seg[2].end_value" valueReference="8" description="segment 2 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="128.61111111111111"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="seg[3].c1" valueReference="9" description="segment 3 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="128.61111111111111"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="seg[3].c2" valueReference="10" description="segment 3 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.587"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="seg[3].end_value" valueReference="11" description="segment 3 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="3048"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="seg[4].c1" valueReference="12" description="segment 4 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="1.524"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="seg[4].c2" valueReference="13" description="segment 4 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.556"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="seg[4].end_value" valueReference="14" description="segment 4 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="154.33333333333334"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="seg[5].c1" valueReference="15" description="segment 5 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="154.33333333333334"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="seg[5].c2" valueReference="16" description="segment 5 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.641"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="seg[5].end_value" valueReference="17" description="segment 5 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0.76"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="seg[6].c1" valueReference="18" description="segment 6 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0.76"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="seg[6].c2" valueReference="19" description="segment 6 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.672"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="seg[6].end_value" valueReference="20" description="segment 6 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="9997.44"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="seg[7].c1" valueReference="21" description="segment 7 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="seg[7].c2" valueReference="22" description="segment 7 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.678"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="seg[7].end_value" valueReference="23" description="segment 7 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="seg[8].c1" valueReference="24" description="segment 8 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="seg[8].c2" valueReference="25" description="segment 8 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="seg[8].end_value" valueReference="26" description="segment 8 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0.76"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="seg[9].c1" valueReference="27" description="segment 9 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="1.524"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="seg[9].c2" valueReference="28" description="segment 9 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="seg[9].end_value" valueReference="29" description="segment 9 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="609.6"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="seg[10].c1" valueReference="30" description="segment 10 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="seg[10].c2" valueReference="31" description="segment 10 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="seg[10].end_value" valueReference="32" description="segment 10 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="2671000"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="seg[11].c1" valueReference="33" description="segment 11 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="seg[11].c2" valueReference="34" description="segment 11 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="seg[11].end_value" valueReference="35" description="segment 11 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="154.33333333333334"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="seg[12].c1" valueReference="36" description="segment 12 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="154.33333333333334"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="seg[12].c2" valueReference="37" description="segment 12 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="seg[12].end_value" valueReference="38" description="segment 12 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="3048"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="seg[13].c1" valueReference="39" description="segment 13 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="seg[13].c2" valueReference="40" description="segment 13 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="seg[13].end_value" valueReference="41" description="segment 13 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="128.61111111111111"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="seg[14].c1" valueReference="42" description="segment 14 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="128.61111111111111"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="seg[14].c2" valueReference="43" description="segment 14 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="seg[14].end_value" valueReference="44" description="segment 14 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="914.4"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="seg[15].c1" valueReference="45" description="segment 15 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0.9919"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="seg[15].c2" valueReference="46" description="segment 15 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="seg[15].end_value" valueReference="47" description="segment 15 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="seg[16].c1" valueReference="48" description="segment 16 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="seg[16].c2" valueReference="49" description="segment 16 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="seg[16].end_value" valueReference="50" description="segment 16 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="seg[17].c1" valueReference="51" description="segment 17 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="seg[17].c2" valueReference="52" description="segment 17 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="seg[17].end_value" valueReference="53" description="segment 17 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="seg[18].c1" valueReference="54" description="segment 18 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="seg[18].c2" valueReference="55" description="segment 18 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="seg[18].end_value" valueReference="56" description="segment 18 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="seg[19].c1" valueReference="57" description="segment 19 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="seg[19].c2" valueReference="58" description="segment 19 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="seg[19].end_value" valueReference="59" description="segment 19 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="seg[20].c1" valueReference="60" description="segment 20 first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | CAS m/s (3) | Mach (4) | climb rate 0 (5)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="seg[20].c2" valueReference="61" description="segment 20 second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | unused (1)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="seg[20].end_value" valueReference="62" description="segment 20 end-event value, SI: altitude m (event 1), altitude change m (2), CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="altitude" valueReference="63" description="altitude (geopotential = pressure altitude in the ISA)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="mach" valueReference="64" description="Mach number" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="tas" valueReference="65" description="true air speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="cas" valueReference="66" description="calibrated air speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="gamma" valueReference="67" description="flight path angle, + climbing" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="acceleration" valueReference="68" description="acceleration along the flight path" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="load_factor" valueReference="69" description="load factor L/(m g) = cos(gamma)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="mass" valueReference="70" description="aircraft mass m_oem + payload + fuel" causality="output" variability="continuous">
      <Real unit="kg" displayUnit="t"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="fuel" valueReference="71" description="fuel mass on board" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="thrust" valueReference="72" description="total thrust of all engines, along the path" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="thrust_setting" valueReference="73" description="thrust / maximum thrust at the current altitude and Mach" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="fuel_flow" valueReference="74" description="fuel flow of all engines" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="distance" valueReference="75" description="ground distance flown" causality="output" variability="continuous">
      <Real unit="m" displayUnit="km"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="mission_time" valueReference="76" description="time since the mission start" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="trip_fuel" valueReference="77" description="fuel burnt since the start (m_fuel0 - fuel)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="fuel_margin" valueReference="78" description="fuel on board minus the reserve fuel (&gt;= 0 required at landing)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="segment" valueReference="79" description="current segment, 1-based (n_seg after the end)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="finished" valueReference="80" description="true once the last segment has ended" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="seg[1].duration" valueReference="81" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="seg[1].distance" valueReference="82" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="seg[1].fuel_burnt" valueReference="83" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="seg[2].duration" valueReference="84" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="seg[2].distance" valueReference="85" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="seg[2].fuel_burnt" valueReference="86" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="seg[3].duration" valueReference="87" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="seg[3].distance" valueReference="88" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="seg[3].fuel_burnt" valueReference="89" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="seg[4].duration" valueReference="90" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="seg[4].distance" valueReference="91" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="seg[4].fuel_burnt" valueReference="92" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="seg[5].duration" valueReference="93" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="seg[5].distance" valueReference="94" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="seg[5].fuel_burnt" valueReference="95" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="seg[6].duration" valueReference="96" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="seg[6].distance" valueReference="97" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="seg[6].fuel_burnt" valueReference="98" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="seg[7].duration" valueReference="99" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="seg[7].distance" valueReference="100" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="seg[7].fuel_burnt" valueReference="101" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="seg[8].duration" valueReference="102" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="seg[8].distance" valueReference="103" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="seg[8].fuel_burnt" valueReference="104" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="seg[9].duration" valueReference="105" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="seg[9].distance" valueReference="106" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="seg[9].fuel_burnt" valueReference="107" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="seg[10].duration" valueReference="108" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="seg[10].distance" valueReference="109" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="seg[10].fuel_burnt" valueReference="110" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="seg[11].duration" valueReference="111" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="seg[11].distance" valueReference="112" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="seg[11].fuel_burnt" valueReference="113" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="seg[12].duration" valueReference="114" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="seg[12].distance" valueReference="115" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="seg[12].fuel_burnt" valueReference="116" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="seg[13].duration" valueReference="117" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="seg[13].distance" valueReference="118" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="seg[13].fuel_burnt" valueReference="119" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="seg[14].duration" valueReference="120" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="seg[14].distance" valueReference="121" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="seg[14].fuel_burnt" valueReference="122" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="seg[15].duration" valueReference="123" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="seg[15].distance" valueReference="124" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="seg[15].fuel_burnt" valueReference="125" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="seg[16].duration" valueReference="126" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="seg[16].distance" valueReference="127" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="seg[16].fuel_burnt" valueReference="128" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="seg[17].duration" valueReference="129" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="seg[17].distance" valueReference="130" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="seg[17].fuel_burnt" valueReference="131" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="seg[18].duration" valueReference="132" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="seg[18].distance" valueReference="133" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="seg[18].fuel_burnt" valueReference="134" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="seg[19].duration" valueReference="135" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="seg[19].distance" valueReference="136" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="seg[19].fuel_burnt" valueReference="137" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="seg[20].duration" valueReference="138" description="time spent in the segment so far" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="seg[20].distance" valueReference="139" description="distance flown in the segment so far" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="seg[20].fuel_burnt" valueReference="140" description="fuel burnt in the segment so far" causality="output" variability="discrete">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="n_seg" valueReference="141" description="number of segments in the program (1..20)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="15"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="seg[1].id" valueReference="142" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.1"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="seg[1].kind" valueReference="143" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="seg[1].event" valueReference="144" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="seg[2].id" valueReference="145" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.4"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="seg[2].kind" valueReference="146" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="seg[2].event" valueReference="147" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="seg[3].id" valueReference="148" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.5"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="seg[3].kind" valueReference="149" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="seg[3].event" valueReference="150" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="seg[4].id" valueReference="151" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.6"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="seg[4].kind" valueReference="152" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="seg[4].event" valueReference="153" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="seg[5].id" valueReference="154" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.7"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="seg[5].kind" valueReference="155" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="seg[5].event" valueReference="156" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="seg[6].id" valueReference="157" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.8"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="seg[6].kind" valueReference="158" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="seg[6].event" valueReference="159" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="seg[7].id" valueReference="160" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.9"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="seg[7].kind" valueReference="161" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="seg[7].event" valueReference="162" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="seg[8].id" valueReference="163" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.1"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="seg[8].kind" valueReference="164" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="seg[8].event" valueReference="165" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="seg[9].id" valueReference="166" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.2"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="seg[9].kind" valueReference="167" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="6"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="seg[9].event" valueReference="168" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="seg[10].id" valueReference="169" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.3"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="seg[10].kind" valueReference="170" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="seg[10].event" valueReference="171" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="6"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="seg[11].id" valueReference="172" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.1"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="seg[11].kind" valueReference="173" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="seg[11].event" valueReference="174" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="seg[12].id" valueReference="175" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.2"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="seg[12].kind" valueReference="176" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="seg[12].event" valueReference="177" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="seg[13].id" valueReference="178" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.3"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="seg[13].kind" valueReference="179" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="seg[13].event" valueReference="180" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="seg[14].id" valueReference="181" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.4"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="seg[14].kind" valueReference="182" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="seg[14].event" valueReference="183" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="seg[15].id" valueReference="184" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.1"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="seg[15].kind" valueReference="185" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="seg[15].event" valueReference="186" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="seg[16].id" valueReference="187" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="seg[16].kind" valueReference="188" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="seg[16].event" valueReference="189" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="seg[17].id" valueReference="190" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="seg[17].kind" valueReference="191" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="seg[17].event" valueReference="192" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="seg[18].id" valueReference="193" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="seg[18].kind" valueReference="194" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="seg[18].event" valueReference="195" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="seg[19].id" valueReference="196" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="seg[19].kind" valueReference="197" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="seg[19].event" valueReference="198" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="seg[20].id" valueReference="199" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="seg[20].kind" valueReference="200" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="seg[20].event" valueReference="201" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="engine.n" valueReference="202" description="number of engines" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="engine.thrust_static" valueReference="203" description="static thrust per engine (A320.md: 120 kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="120000"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="engine.lapse_sigma_exponent" valueReference="204" description="thrust lapse: density-ratio exponent" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.75"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="engine.lapse_a1" valueReference="205" description="thrust lapse: Mach coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.55"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="engine.lapse_a2" valueReference="206" description="thrust lapse: Mach^2 coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.35"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="engine.tsfc_ref" valueReference="207" description="TSFC at the reference point (A320.md: 0.545 lb/(lbf h))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/(N.s)" start="1.5437370446471416e-05"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="engine.tsfc_mach_ref" valueReference="208" description="Mach of the TSFC reference point" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.78"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="engine.tsfc_altitude_ref" valueReference="209" description="altitude of the TSFC reference point (FL350)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10668"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="m_payload" valueReference="210" description="payload (A320.md: maximum 20,000 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20000"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="m_reserve" valueReference="211" description="reserve fuel that must remain at landing (assumed typical A320 value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2700"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="h0" valueReference="212" description="altitude at the mission start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="cas0" valueReference="213" description="CAS at the start, the speed after take-off (about V2 + 15 kt)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="82.31111111111112"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="use_builtin_polar" valueReference="214" description="0: drag input, 1: built-in parabolic polar, 2: constant L/D" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="polar.cd0" valueReference="215" description="zero-lift drag coefficient of the built-in polar" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.022"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="polar.k" valueReference="216" description="induced drag factor of the built-in polar, 1/(pi A e)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.04"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="polar.s_ref" valueReference="217" description="reference area of the built-in polar (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="122.41"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="polar.ld" valueReference="218" description="lift-to-drag ratio of use_builtin_polar = 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="17"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="solver.rtol" valueReference="219" description="CVODES relative tolerance" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="solver.max_time" valueReference="220" description="bound on the mission time (a mission that does not end stops here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="172800"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="69" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="70" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="71" dependencies="2 3"/>
      <Unknown index="72" dependencies="3"/>
      <Unknown index="73" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="74" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="75" dependencies="1 2 3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62"/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies="3"/>
      <Unknown index="79" dependencies="3"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
