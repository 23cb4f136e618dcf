<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aerocosim Mission" guid="{24835852-02ef-f480-87ba-5a34e4a23ac9}" description="Segment-based point-mass flight mechanics of an A320-class aircraft (CVODES, exact segment end events), twin CFM56-5B-class engine model, reference mission of the study as default" generationTool="aerocosim" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="J.x.x" valueReference="141" description="step sensitivity d x(end) / d x (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="J.x.h" valueReference="142" description="step sensitivity d x(end) / d h (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="J.x.v" valueReference="143" description="step sensitivity d x(end) / d v (m per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="J.x.m_f" valueReference="144" description="step sensitivity d x(end) / d m_f (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="J.x.seg_t0" valueReference="145" description="step sensitivity d x(end) / d seg_t0 (m per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="J.x.seg_x0" valueReference="146" description="step sensitivity d x(end) / d seg_x0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="J.x.seg_h0" valueReference="147" description="step sensitivity d x(end) / d seg_h0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="J.x.seg_m_f0" valueReference="148" description="step sensitivity d x(end) / d seg_m_f0 (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="J.x.drag" valueReference="149" description="step sensitivity d x(end) / d drag (m per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="J.x.m_oem" valueReference="150" description="step sensitivity d x(end) / d m_oem (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="J.x.seg[1].c1" valueReference="151" description="step sensitivity d x(end) / d seg[1].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="J.x.seg[2].c1" valueReference="152" description="step sensitivity d x(end) / d seg[2].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="J.x.seg[3].c1" valueReference="153" description="step sensitivity d x(end) / d seg[3].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="J.x.seg[4].c1" valueReference="154" description="step sensitivity d x(end) / d seg[4].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="J.x.seg[5].c1" valueReference="155" description="step sensitivity d x(end) / d seg[5].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="J.x.seg[6].c1" valueReference="156" description="step sensitivity d x(end) / d seg[6].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="J.x.seg[7].c1" valueReference="157" description="step sensitivity d x(end) / d seg[7].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="J.x.seg[8].c1" valueReference="158" description="step sensitivity d x(end) / d seg[8].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="J.x.seg[9].c1" valueReference="159" description="step sensitivity d x(end) / d seg[9].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="J.x.seg[10].c1" valueReference="160" description="step sensitivity d x(end) / d seg[10].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="J.x.seg[11].c1" valueReference="161" description="step sensitivity d x(end) / d seg[11].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="J.x.seg[12].c1" valueReference="162" description="step sensitivity d x(end) / d seg[12].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="J.x.seg[13].c1" valueReference="163" description="step sensitivity d x(end) / d seg[13].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="J.x.seg[14].c1" valueReference="164" description="step sensitivity d x(end) / d seg[14].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="J.x.seg[15].c1" valueReference="165" description="step sensitivity d x(end) / d seg[15].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="J.x.seg[16].c1" valueReference="166" description="step sensitivity d x(end) / d seg[16].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="J.x.seg[17].c1" valueReference="167" description="step sensitivity d x(end) / d seg[17].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="J.x.seg[18].c1" valueReference="168" description="step sensitivity d x(end) / d seg[18].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="J.x.seg[19].c1" valueReference="169" description="step sensitivity d x(end) / d seg[19].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="J.x.seg[20].c1" valueReference="170" description="step sensitivity d x(end) / d seg[20].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="J.x.seg[1].c2" valueReference="171" description="step sensitivity d x(end) / d seg[1].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="J.x.seg[2].c2" valueReference="172" description="step sensitivity d x(end) / d seg[2].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="J.x.seg[3].c2" valueReference="173" description="step sensitivity d x(end) / d seg[3].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="J.x.seg[4].c2" valueReference="174" description="step sensitivity d x(end) / d seg[4].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="J.x.seg[5].c2" valueReference="175" description="step sensitivity d x(end) / d seg[5].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="J.x.seg[6].c2" valueReference="176" description="step sensitivity d x(end) / d seg[6].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="J.x.seg[7].c2" valueReference="177" description="step sensitivity d x(end) / d seg[7].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="J.x.seg[8].c2" valueReference="178" description="step sensitivity d x(end) / d seg[8].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="J.x.seg[9].c2" valueReference="179" description="step sensitivity d x(end) / d seg[9].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="J.x.seg[10].c2" valueReference="180" description="step sensitivity d x(end) / d seg[10].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="J.x.seg[11].c2" valueReference="181" description="step sensitivity d x(end) / d seg[11].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="J.x.seg[12].c2" valueReference="182" description="step sensitivity d x(end) / d seg[12].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="J.x.seg[13].c2" valueReference="183" description="step sensitivity d x(end) / d seg[13].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="J.x.seg[14].c2" valueReference="184" description="step sensitivity d x(end) / d seg[14].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="J.x.seg[15].c2" valueReference="185" description="step sensitivity d x(end) / d seg[15].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="J.x.seg[16].c2" valueReference="186" description="step sensitivity d x(end) / d seg[16].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="J.x.seg[17].c2" valueReference="187" description="step sensitivity d x(end) / d seg[17].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="J.x.seg[18].c2" valueReference="188" description="step sensitivity d x(end) / d seg[18].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="J.x.seg[19].c2" valueReference="189" description="step sensitivity d x(end) / d seg[19].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="J.x.seg[20].c2" valueReference="190" description="step sensitivity d x(end) / d seg[20].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="J.x.seg[1].end_value" valueReference="191" description="step sensitivity d x(end) / d seg[1].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="J.x.seg[2].end_value" valueReference="192" description="step sensitivity d x(end) / d seg[2].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="J.x.seg[3].end_value" valueReference="193" description="step sensitivity d x(end) / d seg[3].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="J.x.seg[4].end_value" valueReference="194" description="step sensitivity d x(end) / d seg[4].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="J.x.seg[5].end_value" valueReference="195" description="step sensitivity d x(end) / d seg[5].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="J.x.seg[6].end_value" valueReference="196" description="step sensitivity d x(end) / d seg[6].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="J.x.seg[7].end_value" valueReference="197" description="step sensitivity d x(end) / d seg[7].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="J.x.seg[8].end_value" valueReference="198" description="step sensitivity d x(end) / d seg[8].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="J.x.seg[9].end_value" valueReference="199" description="step sensitivity d x(end) / d seg[9].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="J.x.seg[10].end_value" valueReference="200" description="step sensitivity d x(end) / d seg[10].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="J.x.seg[11].end_value" valueReference="201" description="step sensitivity d x(end) / d seg[11].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="J.x.seg[12].end_value" valueReference="202" description="step sensitivity d x(end) / d seg[12].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="J.x.seg[13].end_value" valueReference="203" description="step sensitivity d x(end) / d seg[13].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="J.x.seg[14].end_value" valueReference="204" description="step sensitivity d x(end) / d seg[14].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="J.x.seg[15].end_value" valueReference="205" description="step sensitivity d x(end) / d seg[15].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="J.x.seg[16].end_value" valueReference="206" description="step sensitivity d x(end) / d seg[16].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="J.x.seg[17].end_value" valueReference="207" description="step sensitivity d x(end) / d seg[17].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="J.x.seg[18].end_value" valueReference="208" description="step sensitivity d x(end) / d seg[18].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="J.x.seg[19].end_value" valueReference="209" description="step sensitivity d x(end) / d seg[19].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="J.x.seg[20].end_value" valueReference="210" description="step sensitivity d x(end) / d seg[20].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="J.h.x" valueReference="211" description="step sensitivity d h(end) / d x (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="J.h.h" valueReference="212" description="step sensitivity d h(end) / d h (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="J.h.v" valueReference="213" description="step sensitivity d h(end) / d v (m per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="J.h.m_f" valueReference="214" description="step sensitivity d h(end) / d m_f (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="J.h.seg_t0" valueReference="215" description="step sensitivity d h(end) / d seg_t0 (m per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="J.h.seg_x0" valueReference="216" description="step sensitivity d h(end) / d seg_x0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="J.h.seg_h0" valueReference="217" description="step sensitivity d h(end) / d seg_h0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="J.h.seg_m_f0" valueReference="218" description="step sensitivity d h(end) / d seg_m_f0 (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="J.h.drag" valueReference="219" description="step sensitivity d h(end) / d drag (m per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="J.h.m_oem" valueReference="220" description="step sensitivity d h(end) / d m_oem (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="J.h.seg[1].c1" valueReference="221" description="step sensitivity d h(end) / d seg[1].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="J.h.seg[2].c1" valueReference="222" description="step sensitivity d h(end) / d seg[2].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="J.h.seg[3].c1" valueReference="223" description="step sensitivity d h(end) / d seg[3].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="J.h.seg[4].c1" valueReference="224" description="step sensitivity d h(end) / d seg[4].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="J.h.seg[5].c1" valueReference="225" description="step sensitivity d h(end) / d seg[5].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="J.h.seg[6].c1" valueReference="226" description="step sensitivity d h(end) / d seg[6].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="J.h.seg[7].c1" valueReference="227" description="step sensitivity d h(end) / d seg[7].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="J.h.seg[8].c1" valueReference="228" description="step sensitivity d h(end) / d seg[8].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="J.h.seg[9].c1" valueReference="229" description="step sensitivity d h(end) / d seg[9].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="J.h.seg[10].c1" valueReference="230" description="step sensitivity d h(end) / d seg[10].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="J.h.seg[11].c1" valueReference="231" description="step sensitivity d h(end) / d seg[11].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="J.h.seg[12].c1" valueReference="232" description="step sensitivity d h(end) / d seg[12].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="J.h.seg[13].c1" valueReference="233" description="step sensitivity d h(end) / d seg[13].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="J.h.seg[14].c1" valueReference="234" description="step sensitivity d h(end) / d seg[14].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="J.h.seg[15].c1" valueReference="235" description="step sensitivity d h(end) / d seg[15].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="J.h.seg[16].c1" valueReference="236" description="step sensitivity d h(end) / d seg[16].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="J.h.seg[17].c1" valueReference="237" description="step sensitivity d h(end) / d seg[17].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="J.h.seg[18].c1" valueReference="238" description="step sensitivity d h(end) / d seg[18].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="J.h.seg[19].c1" valueReference="239" description="step sensitivity d h(end) / d seg[19].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="J.h.seg[20].c1" valueReference="240" description="step sensitivity d h(end) / d seg[20].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="J.h.seg[1].c2" valueReference="241" description="step sensitivity d h(end) / d seg[1].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="J.h.seg[2].c2" valueReference="242" description="step sensitivity d h(end) / d seg[2].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="J.h.seg[3].c2" valueReference="243" description="step sensitivity d h(end) / d seg[3].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="J.h.seg[4].c2" valueReference="244" description="step sensitivity d h(end) / d seg[4].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="J.h.seg[5].c2" valueReference="245" description="step sensitivity d h(end) / d seg[5].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="J.h.seg[6].c2" valueReference="246" description="step sensitivity d h(end) / d seg[6].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="J.h.seg[7].c2" valueReference="247" description="step sensitivity d h(end) / d seg[7].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="J.h.seg[8].c2" valueReference="248" description="step sensitivity d h(end) / d seg[8].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="J.h.seg[9].c2" valueReference="249" description="step sensitivity d h(end) / d seg[9].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="J.h.seg[10].c2" valueReference="250" description="step sensitivity d h(end) / d seg[10].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="J.h.seg[11].c2" valueReference="251" description="step sensitivity d h(end) / d seg[11].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="J.h.seg[12].c2" valueReference="252" description="step sensitivity d h(end) / d seg[12].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="J.h.seg[13].c2" valueReference="253" description="step sensitivity d h(end) / d seg[13].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="J.h.seg[14].c2" valueReference="254" description="step sensitivity d h(end) / d seg[14].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="J.h.seg[15].c2" valueReference="255" description="step sensitivity d h(end) / d seg[15].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="J.h.seg[16].c2" valueReference="256" description="step sensitivity d h(end) / d seg[16].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="J.h.seg[17].c2" valueReference="257" description="step sensitivity d h(end) / d seg[17].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="J.h.seg[18].c2" valueReference="258" description="step sensitivity d h(end) / d seg[18].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="J.h.seg[19].c2" valueReference="259" description="step sensitivity d h(end) / d seg[19].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="J.h.seg[20].c2" valueReference="260" description="step sensitivity d h(end) / d seg[20].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="J.h.seg[1].end_value" valueReference="261" description="step sensitivity d h(end) / d seg[1].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="J.h.seg[2].end_value" valueReference="262" description="step sensitivity d h(end) / d seg[2].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="J.h.seg[3].end_value" valueReference="263" description="step sensitivity d h(end) / d seg[3].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="J.h.seg[4].end_value" valueReference="264" description="step sensitivity d h(end) / d seg[4].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="J.h.seg[5].end_value" valueReference="265" description="step sensitivity d h(end) / d seg[5].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="J.h.seg[6].end_value" valueReference="266" description="step sensitivity d h(end) / d seg[6].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="J.h.seg[7].end_value" valueReference="267" description="step sensitivity d h(end) / d seg[7].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="J.h.seg[8].end_value" valueReference="268" description="step sensitivity d h(end) / d seg[8].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="J.h.seg[9].end_value" valueReference="269" description="step sensitivity d h(end) / d seg[9].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="J.h.seg[10].end_value" valueReference="270" description="step sensitivity d h(end) / d seg[10].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="J.h.seg[11].end_value" valueReference="271" description="step sensitivity d h(end) / d seg[11].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="J.h.seg[12].end_value" valueReference="272" description="step sensitivity d h(end) / d seg[12].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="J.h.seg[13].end_value" valueReference="273" description="step sensitivity d h(end) / d seg[13].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="J.h.seg[14].end_value" valueReference="274" description="step sensitivity d h(end) / d seg[14].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="J.h.seg[15].end_value" valueReference="275" description="step sensitivity d h(end) / d seg[15].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="J.h.seg[16].end_value" valueReference="276" description="step sensitivity d h(end) / d seg[16].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="J.h.seg[17].end_value" valueReference="277" description="step sensitivity d h(end) / d seg[17].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="J.h.seg[18].end_value" valueReference="278" description="step sensitivity d h(end) / d seg[18].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="J.h.seg[19].end_value" valueReference="279" description="step sensitivity d h(end) / d seg[19].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="J.h.seg[20].end_value" valueReference="280" description="step sensitivity d h(end) / d seg[20].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="J.v.x" valueReference="281" description="step sensitivity d v(end) / d x (m/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="J.v.h" valueReference="282" description="step sensitivity d v(end) / d h (m/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="J.v.v" valueReference="283" description="step sensitivity d v(end) / d v (m/s per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="J.v.m_f" valueReference="284" description="step sensitivity d v(end) / d m_f (m/s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="J.v.seg_t0" valueReference="285" description="step sensitivity d v(end) / d seg_t0 (m/s per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="J.v.seg_x0" valueReference="286" description="step sensitivity d v(end) / d seg_x0 (m/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="J.v.seg_h0" valueReference="287" description="step sensitivity d v(end) / d seg_h0 (m/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="J.v.seg_m_f0" valueReference="288" description="step sensitivity d v(end) / d seg_m_f0 (m/s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="J.v.drag" valueReference="289" description="step sensitivity d v(end) / d drag (m/s per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="J.v.m_oem" valueReference="290" description="step sensitivity d v(end) / d m_oem (m/s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="J.v.seg[1].c1" valueReference="291" description="step sensitivity d v(end) / d seg[1].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="J.v.seg[2].c1" valueReference="292" description="step sensitivity d v(end) / d seg[2].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="J.v.seg[3].c1" valueReference="293" description="step sensitivity d v(end) / d seg[3].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="J.v.seg[4].c1" valueReference="294" description="step sensitivity d v(end) / d seg[4].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="J.v.seg[5].c1" valueReference="295" description="step sensitivity d v(end) / d seg[5].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="J.v.seg[6].c1" valueReference="296" description="step sensitivity d v(end) / d seg[6].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="J.v.seg[7].c1" valueReference="297" description="step sensitivity d v(end) / d seg[7].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="J.v.seg[8].c1" valueReference="298" description="step sensitivity d v(end) / d seg[8].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="J.v.seg[9].c1" valueReference="299" description="step sensitivity d v(end) / d seg[9].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="J.v.seg[10].c1" valueReference="300" description="step sensitivity d v(end) / d seg[10].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="J.v.seg[11].c1" valueReference="301" description="step sensitivity d v(end) / d seg[11].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="J.v.seg[12].c1" valueReference="302" description="step sensitivity d v(end) / d seg[12].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="J.v.seg[13].c1" valueReference="303" description="step sensitivity d v(end) / d seg[13].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="J.v.seg[14].c1" valueReference="304" description="step sensitivity d v(end) / d seg[14].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="J.v.seg[15].c1" valueReference="305" description="step sensitivity d v(end) / d seg[15].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="J.v.seg[16].c1" valueReference="306" description="step sensitivity d v(end) / d seg[16].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="J.v.seg[17].c1" valueReference="307" description="step sensitivity d v(end) / d seg[17].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="J.v.seg[18].c1" valueReference="308" description="step sensitivity d v(end) / d seg[18].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="J.v.seg[19].c1" valueReference="309" description="step sensitivity d v(end) / d seg[19].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="J.v.seg[20].c1" valueReference="310" description="step sensitivity d v(end) / d seg[20].c1 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="J.v.seg[1].c2" valueReference="311" description="step sensitivity d v(end) / d seg[1].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="J.v.seg[2].c2" valueReference="312" description="step sensitivity d v(end) / d seg[2].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="J.v.seg[3].c2" valueReference="313" description="step sensitivity d v(end) / d seg[3].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="J.v.seg[4].c2" valueReference="314" description="step sensitivity d v(end) / d seg[4].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="J.v.seg[5].c2" valueReference="315" description="step sensitivity d v(end) / d seg[5].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="J.v.seg[6].c2" valueReference="316" description="step sensitivity d v(end) / d seg[6].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="J.v.seg[7].c2" valueReference="317" description="step sensitivity d v(end) / d seg[7].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="J.v.seg[8].c2" valueReference="318" description="step sensitivity d v(end) / d seg[8].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="J.v.seg[9].c2" valueReference="319" description="step sensitivity d v(end) / d seg[9].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="J.v.seg[10].c2" valueReference="320" description="step sensitivity d v(end) / d seg[10].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="J.v.seg[11].c2" valueReference="321" description="step sensitivity d v(end) / d seg[11].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="J.v.seg[12].c2" valueReference="322" description="step sensitivity d v(end) / d seg[12].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="J.v.seg[13].c2" valueReference="323" description="step sensitivity d v(end) / d seg[13].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="J.v.seg[14].c2" valueReference="324" description="step sensitivity d v(end) / d seg[14].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="J.v.seg[15].c2" valueReference="325" description="step sensitivity d v(end) / d seg[15].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="J.v.seg[16].c2" valueReference="326" description="step sensitivity d v(end) / d seg[16].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="J.v.seg[17].c2" valueReference="327" description="step sensitivity d v(end) / d seg[17].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="J.v.seg[18].c2" valueReference="328" description="step sensitivity d v(end) / d seg[18].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="J.v.seg[19].c2" valueReference="329" description="step sensitivity d v(end) / d seg[19].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="J.v.seg[20].c2" valueReference="330" description="step sensitivity d v(end) / d seg[20].c2 (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="J.v.seg[1].end_value" valueReference="331" description="step sensitivity d v(end) / d seg[1].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="J.v.seg[2].end_value" valueReference="332" description="step sensitivity d v(end) / d seg[2].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="J.v.seg[3].end_value" valueReference="333" description="step sensitivity d v(end) / d seg[3].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="J.v.seg[4].end_value" valueReference="334" description="step sensitivity d v(end) / d seg[4].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="J.v.seg[5].end_value" valueReference="335" description="step sensitivity d v(end) / d seg[5].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="J.v.seg[6].end_value" valueReference="336" description="step sensitivity d v(end) / d seg[6].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="J.v.seg[7].end_value" valueReference="337" description="step sensitivity d v(end) / d seg[7].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="J.v.seg[8].end_value" valueReference="338" description="step sensitivity d v(end) / d seg[8].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="J.v.seg[9].end_value" valueReference="339" description="step sensitivity d v(end) / d seg[9].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="J.v.seg[10].end_value" valueReference="340" description="step sensitivity d v(end) / d seg[10].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="J.v.seg[11].end_value" valueReference="341" description="step sensitivity d v(end) / d seg[11].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="J.v.seg[12].end_value" valueReference="342" description="step sensitivity d v(end) / d seg[12].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="J.v.seg[13].end_value" valueReference="343" description="step sensitivity d v(end) / d seg[13].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="J.v.seg[14].end_value" valueReference="344" description="step sensitivity d v(end) / d seg[14].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="J.v.seg[15].end_value" valueReference="345" description="step sensitivity d v(end) / d seg[15].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="J.v.seg[16].end_value" valueReference="346" description="step sensitivity d v(end) / d seg[16].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="J.v.seg[17].end_value" valueReference="347" description="step sensitivity d v(end) / d seg[17].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="J.v.seg[18].end_value" valueReference="348" description="step sensitivity d v(end) / d seg[18].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="J.v.seg[19].end_value" valueReference="349" description="step sensitivity d v(end) / d seg[19].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="J.v.seg[20].end_value" valueReference="350" description="step sensitivity d v(end) / d seg[20].end_value (m/s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="J.m_f.x" valueReference="351" description="step sensitivity d m_f(end) / d x (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="J.m_f.h" valueReference="352" description="step sensitivity d m_f(end) / d h (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="J.m_f.v" valueReference="353" description="step sensitivity d m_f(end) / d v (kg per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="J.m_f.m_f" valueReference="354" description="step sensitivity d m_f(end) / d m_f (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="J.m_f.seg_t0" valueReference="355" description="step sensitivity d m_f(end) / d seg_t0 (kg per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="J.m_f.seg_x0" valueReference="356" description="step sensitivity d m_f(end) / d seg_x0 (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="J.m_f.seg_h0" valueReference="357" description="step sensitivity d m_f(end) / d seg_h0 (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="J.m_f.seg_m_f0" valueReference="358" description="step sensitivity d m_f(end) / d seg_m_f0 (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="J.m_f.drag" valueReference="359" description="step sensitivity d m_f(end) / d drag (kg per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="J.m_f.m_oem" valueReference="360" description="step sensitivity d m_f(end) / d m_oem (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="J.m_f.seg[1].c1" valueReference="361" description="step sensitivity d m_f(end) / d seg[1].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="J.m_f.seg[2].c1" valueReference="362" description="step sensitivity d m_f(end) / d seg[2].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="J.m_f.seg[3].c1" valueReference="363" description="step sensitivity d m_f(end) / d seg[3].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="J.m_f.seg[4].c1" valueReference="364" description="step sensitivity d m_f(end) / d seg[4].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="J.m_f.seg[5].c1" valueReference="365" description="step sensitivity d m_f(end) / d seg[5].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="J.m_f.seg[6].c1" valueReference="366" description="step sensitivity d m_f(end) / d seg[6].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="J.m_f.seg[7].c1" valueReference="367" description="step sensitivity d m_f(end) / d seg[7].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="J.m_f.seg[8].c1" valueReference="368" description="step sensitivity d m_f(end) / d seg[8].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="J.m_f.seg[9].c1" valueReference="369" description="step sensitivity d m_f(end) / d seg[9].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="J.m_f.seg[10].c1" valueReference="370" description="step sensitivity d m_f(end) / d seg[10].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="J.m_f.seg[11].c1" valueReference="371" description="step sensitivity d m_f(end) / d seg[11].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="J.m_f.seg[12].c1" valueReference="372" description="step sensitivity d m_f(end) / d seg[12].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="J.m_f.seg[13].c1" valueReference="373" description="step sensitivity d m_f(end) / d seg[13].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="J.m_f.seg[14].c1" valueReference="374" description="step sensitivity d m_f(end) / d seg[14].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="J.m_f.seg[15].c1" valueReference="375" description="step sensitivity d m_f(end) / d seg[15].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="J.m_f.seg[16].c1" valueReference="376" description="step sensitivity d m_f(end) / d seg[16].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="J.m_f.seg[17].c1" valueReference="377" description="step sensitivity d m_f(end) / d seg[17].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="J.m_f.seg[18].c1" valueReference="378" description="step sensitivity d m_f(end) / d seg[18].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="J.m_f.seg[19].c1" valueReference="379" description="step sensitivity d m_f(end) / d seg[19].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="J.m_f.seg[20].c1" valueReference="380" description="step sensitivity d m_f(end) / d seg[20].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="J.m_f.seg[1].c2" valueReference="381" description="step sensitivity d m_f(end) / d seg[1].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="J.m_f.seg[2].c2" valueReference="382" description="step sensitivity d m_f(end) / d seg[2].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="J.m_f.seg[3].c2" valueReference="383" description="step sensitivity d m_f(end) / d seg[3].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="J.m_f.seg[4].c2" valueReference="384" description="step sensitivity d m_f(end) / d seg[4].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="J.m_f.seg[5].c2" valueReference="385" description="step sensitivity d m_f(end) / d seg[5].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="J.m_f.seg[6].c2" valueReference="386" description="step sensitivity d m_f(end) / d seg[6].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="J.m_f.seg[7].c2" valueReference="387" description="step sensitivity d m_f(end) / d seg[7].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="J.m_f.seg[8].c2" valueReference="388" description="step sensitivity d m_f(end) / d seg[8].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="J.m_f.seg[9].c2" valueReference="389" description="step sensitivity d m_f(end) / d seg[9].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="J.m_f.seg[10].c2" valueReference="390" description="step sensitivity d m_f(end) / d seg[10].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="J.m_f.seg[11].c2" valueReference="391" description="step sensitivity d m_f(end) / d seg[11].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="J.m_f.seg[12].c2" valueReference="392" description="step sensitivity d m_f(end) / d seg[12].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="J.m_f.seg[13].c2" valueReference="393" description="step sensitivity d m_f(end) / d seg[13].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="J.m_f.seg[14].c2" valueReference="394" description="step sensitivity d m_f(end) / d seg[14].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="J.m_f.seg[15].c2" valueReference="395" description="step sensitivity d m_f(end) / d seg[15].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="J.m_f.seg[16].c2" valueReference="396" description="step sensitivity d m_f(end) / d seg[16].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="J.m_f.seg[17].c2" valueReference="397" description="step sensitivity d m_f(end) / d seg[17].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="J.m_f.seg[18].c2" valueReference="398" description="step sensitivity d m_f(end) / d seg[18].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="J.m_f.seg[19].c2" valueReference="399" description="step sensitivity d m_f(end) / d seg[19].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="J.m_f.seg[20].c2" valueReference="400" description="step sensitivity d m_f(end) / d seg[20].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="J.m_f.seg[1].end_value" valueReference="401" description="step sensitivity d m_f(end) / d seg[1].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="J.m_f.seg[2].end_value" valueReference="402" description="step sensitivity d m_f(end) / d seg[2].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="J.m_f.seg[3].end_value" valueReference="403" description="step sensitivity d m_f(end) / d seg[3].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="J.m_f.seg[4].end_value" valueReference="404" description="step sensitivity d m_f(end) / d seg[4].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="J.m_f.seg[5].end_value" valueReference="405" description="step sensitivity d m_f(end) / d seg[5].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="J.m_f.seg[6].end_value" valueReference="406" description="step sensitivity d m_f(end) / d seg[6].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="J.m_f.seg[7].end_value" valueReference="407" description="step sensitivity d m_f(end) / d seg[7].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="J.m_f.seg[8].end_value" valueReference="408" description="step sensitivity d m_f(end) / d seg[8].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="J.m_f.seg[9].end_value" valueReference="409" description="step sensitivity d m_f(end) / d seg[9].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="J.m_f.seg[10].end_value" valueReference="410" description="step sensitivity d m_f(end) / d seg[10].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="J.m_f.seg[11].end_value" valueReference="411" description="step sensitivity d m_f(end) / d seg[11].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="J.m_f.seg[12].end_value" valueReference="412" description="step sensitivity d m_f(end) / d seg[12].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="J.m_f.seg[13].end_value" valueReference="413" description="step sensitivity d m_f(end) / d seg[13].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="J.m_f.seg[14].end_value" valueReference="414" description="step sensitivity d m_f(end) / d seg[14].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="J.m_f.seg[15].end_value" valueReference="415" description="step sensitivity d m_f(end) / d seg[15].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="J.m_f.seg[16].end_value" valueReference="416" description="step sensitivity d m_f(end) / d seg[16].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="J.m_f.seg[17].end_value" valueReference="417" description="step sensitivity d m_f(end) / d seg[17].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="J.m_f.seg[18].end_value" valueReference="418" description="step sensitivity d m_f(end) / d seg[18].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="J.m_f.seg[19].end_value" valueReference="419" description="step sensitivity d m_f(end) / d seg[19].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="J.m_f.seg[20].end_value" valueReference="420" description="step sensitivity d m_f(end) / d seg[20].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="J.seg_t0.x" valueReference="421" description="step sensitivity d seg_t0(end) / d x (s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="J.seg_t0.h" valueReference="422" description="step sensitivity d seg_t0(end) / d h (s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="J.seg_t0.v" valueReference="423" description="step sensitivity d seg_t0(end) / d v (s per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="J.seg_t0.m_f" valueReference="424" description="step sensitivity d seg_t0(end) / d m_f (s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="J.seg_t0.seg_t0" valueReference="425" description="step sensitivity d seg_t0(end) / d seg_t0 (s per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="J.seg_t0.seg_x0" valueReference="426" description="step sensitivity d seg_t0(end) / d seg_x0 (s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="J.seg_t0.seg_h0" valueReference="427" description="step sensitivity d seg_t0(end) / d seg_h0 (s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="J.seg_t0.seg_m_f0" valueReference="428" description="step sensitivity d seg_t0(end) / d seg_m_f0 (s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="J.seg_t0.drag" valueReference="429" description="step sensitivity d seg_t0(end) / d drag (s per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="J.seg_t0.m_oem" valueReference="430" description="step sensitivity d seg_t0(end) / d m_oem (s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="J.seg_t0.seg[1].c1" valueReference="431" description="step sensitivity d seg_t0(end) / d seg[1].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="J.seg_t0.seg[2].c1" valueReference="432" description="step sensitivity d seg_t0(end) / d seg[2].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="J.seg_t0.seg[3].c1" valueReference="433" description="step sensitivity d seg_t0(end) / d seg[3].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="J.seg_t0.seg[4].c1" valueReference="434" description="step sensitivity d seg_t0(end) / d seg[4].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="J.seg_t0.seg[5].c1" valueReference="435" description="step sensitivity d seg_t0(end) / d seg[5].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="J.seg_t0.seg[6].c1" valueReference="436" description="step sensitivity d seg_t0(end) / d seg[6].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="J.seg_t0.seg[7].c1" valueReference="437" description="step sensitivity d seg_t0(end) / d seg[7].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="J.seg_t0.seg[8].c1" valueReference="438" description="step sensitivity d seg_t0(end) / d seg[8].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="J.seg_t0.seg[9].c1" valueReference="439" description="step sensitivity d seg_t0(end) / d seg[9].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="J.seg_t0.seg[10].c1" valueReference="440" description="step sensitivity d seg_t0(end) / d seg[10].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="J.seg_t0.seg[11].c1" valueReference="441" description="step sensitivity d seg_t0(end) / d seg[11].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="J.seg_t0.seg[12].c1" valueReference="442" description="step sensitivity d seg_t0(end) / d seg[12].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="J.seg_t0.seg[13].c1" valueReference="443" description="step sensitivity d seg_t0(end) / d seg[13].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="J.seg_t0.seg[14].c1" valueReference="444" description="step sensitivity d seg_t0(end) / d seg[14].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="J.seg_t0.seg[15].c1" valueReference="445" description="step sensitivity d seg_t0(end) / d seg[15].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="J.seg_t0.seg[16].c1" valueReference="446" description="step sensitivity d seg_t0(end) / d seg[16].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="J.seg_t0.seg[17].c1" valueReference="447" description="step sensitivity d seg_t0(end) / d seg[17].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="J.seg_t0.seg[18].c1" valueReference="448" description="step sensitivity d seg_t0(end) / d seg[18].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="J.seg_t0.seg[19].c1" valueReference="449" description="step sensitivity d seg_t0(end) / d seg[19].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="J.seg_t0.seg[20].c1" valueReference="450" description="step sensitivity d seg_t0(end) / d seg[20].c1 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="J.seg_t0.seg[1].c2" valueReference="451" description="step sensitivity d seg_t0(end) / d seg[1].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="J.seg_t0.seg[2].c2" valueReference="452" description="step sensitivity d seg_t0(end) / d seg[2].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="J.seg_t0.seg[3].c2" valueReference="453" description="step sensitivity d seg_t0(end) / d seg[3].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="J.seg_t0.seg[4].c2" valueReference="454" description="step sensitivity d seg_t0(end) / d seg[4].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="J.seg_t0.seg[5].c2" valueReference="455" description="step sensitivity d seg_t0(end) / d seg[5].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="J.seg_t0.seg[6].c2" valueReference="456" description="step sensitivity d seg_t0(end) / d seg[6].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="J.seg_t0.seg[7].c2" valueReference="457" description="step sensitivity d seg_t0(end) / d seg[7].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="J.seg_t0.seg[8].c2" valueReference="458" description="step sensitivity d seg_t0(end) / d seg[8].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="J.seg_t0.seg[9].c2" valueReference="459" description="step sensitivity d seg_t0(end) / d seg[9].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="J.seg_t0.seg[10].c2" valueReference="460" description="step sensitivity d seg_t0(end) / d seg[10].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="J.seg_t0.seg[11].c2" valueReference="461" description="step sensitivity d seg_t0(end) / d seg[11].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="J.seg_t0.seg[12].c2" valueReference="462" description="step sensitivity d seg_t0(end) / d seg[12].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="J.seg_t0.seg[13].c2" valueReference="463" description="step sensitivity d seg_t0(end) / d seg[13].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="J.seg_t0.seg[14].c2" valueReference="464" description="step sensitivity d seg_t0(end) / d seg[14].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="J.seg_t0.seg[15].c2" valueReference="465" description="step sensitivity d seg_t0(end) / d seg[15].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="J.seg_t0.seg[16].c2" valueReference="466" description="step sensitivity d seg_t0(end) / d seg[16].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="J.seg_t0.seg[17].c2" valueReference="467" description="step sensitivity d seg_t0(end) / d seg[17].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="J.seg_t0.seg[18].c2" valueReference="468" description="step sensitivity d seg_t0(end) / d seg[18].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="J.seg_t0.seg[19].c2" valueReference="469" description="step sensitivity d seg_t0(end) / d seg[19].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="J.seg_t0.seg[20].c2" valueReference="470" description="step sensitivity d seg_t0(end) / d seg[20].c2 (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="J.seg_t0.seg[1].end_value" valueReference="471" description="step sensitivity d seg_t0(end) / d seg[1].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="J.seg_t0.seg[2].end_value" valueReference="472" description="step sensitivity d seg_t0(end) / d seg[2].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="J.seg_t0.seg[3].end_value" valueReference="473" description="step sensitivity d seg_t0(end) / d seg[3].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="J.seg_t0.seg[4].end_value" valueReference="474" description="step sensitivity d seg_t0(end) / d seg[4].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="J.seg_t0.seg[5].end_value" valueReference="475" description="step sensitivity d seg_t0(end) / d seg[5].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="J.seg_t0.seg[6].end_value" valueReference="476" description="step sensitivity d seg_t0(end) / d seg[6].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="J.seg_t0.seg[7].end_value" valueReference="477" description="step sensitivity d seg_t0(end) / d seg[7].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="J.seg_t0.seg[8].end_value" valueReference="478" description="step sensitivity d seg_t0(end) / d seg[8].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="J.seg_t0.seg[9].end_value" valueReference="479" description="step sensitivity d seg_t0(end) / d seg[9].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="J.seg_t0.seg[10].end_value" valueReference="480" description="step sensitivity d seg_t0(end) / d seg[10].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="J.seg_t0.seg[11].end_value" valueReference="481" description="step sensitivity d seg_t0(end) / d seg[11].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="J.seg_t0.seg[12].end_value" valueReference="482" description="step sensitivity d seg_t0(end) / d seg[12].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="J.seg_t0.seg[13].end_value" valueReference="483" description="step sensitivity d seg_t0(end) / d seg[13].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="J.seg_t0.seg[14].end_value" valueReference="484" description="step sensitivity d seg_t0(end) / d seg[14].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="J.seg_t0.seg[15].end_value" valueReference="485" description="step sensitivity d seg_t0(end) / d seg[15].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="J.seg_t0.seg[16].end_value" valueReference="486" description="step sensitivity d seg_t0(end) / d seg[16].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="J.seg_t0.seg[17].end_value" valueReference="487" description="step sensitivity d seg_t0(end) / d seg[17].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="J.seg_t0.seg[18].end_value" valueReference="488" description="step sensitivity d seg_t0(end) / d seg[18].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="J.seg_t0.seg[19].end_value" valueReference="489" description="step sensitivity d seg_t0(end) / d seg[19].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="J.seg_t0.seg[20].end_value" valueReference="490" description="step sensitivity d seg_t0(end) / d seg[20].end_value (s per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="J.seg_x0.x" valueReference="491" description="step sensitivity d seg_x0(end) / d x (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="J.seg_x0.h" valueReference="492" description="step sensitivity d seg_x0(end) / d h (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="J.seg_x0.v" valueReference="493" description="step sensitivity d seg_x0(end) / d v (m per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="J.seg_x0.m_f" valueReference="494" description="step sensitivity d seg_x0(end) / d m_f (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="J.seg_x0.seg_t0" valueReference="495" description="step sensitivity d seg_x0(end) / d seg_t0 (m per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="J.seg_x0.seg_x0" valueReference="496" description="step sensitivity d seg_x0(end) / d seg_x0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="J.seg_x0.seg_h0" valueReference="497" description="step sensitivity d seg_x0(end) / d seg_h0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="J.seg_x0.seg_m_f0" valueReference="498" description="step sensitivity d seg_x0(end) / d seg_m_f0 (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="J.seg_x0.drag" valueReference="499" description="step sensitivity d seg_x0(end) / d drag (m per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="J.seg_x0.m_oem" valueReference="500" description="step sensitivity d seg_x0(end) / d m_oem (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="J.seg_x0.seg[1].c1" valueReference="501" description="step sensitivity d seg_x0(end) / d seg[1].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="J.seg_x0.seg[2].c1" valueReference="502" description="step sensitivity d seg_x0(end) / d seg[2].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="J.seg_x0.seg[3].c1" valueReference="503" description="step sensitivity d seg_x0(end) / d seg[3].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="J.seg_x0.seg[4].c1" valueReference="504" description="step sensitivity d seg_x0(end) / d seg[4].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="J.seg_x0.seg[5].c1" valueReference="505" description="step sensitivity d seg_x0(end) / d seg[5].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="J.seg_x0.seg[6].c1" valueReference="506" description="step sensitivity d seg_x0(end) / d seg[6].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="J.seg_x0.seg[7].c1" valueReference="507" description="step sensitivity d seg_x0(end) / d seg[7].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="J.seg_x0.seg[8].c1" valueReference="508" description="step sensitivity d seg_x0(end) / d seg[8].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="J.seg_x0.seg[9].c1" valueReference="509" description="step sensitivity d seg_x0(end) / d seg[9].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="J.seg_x0.seg[10].c1" valueReference="510" description="step sensitivity d seg_x0(end) / d seg[10].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="J.seg_x0.seg[11].c1" valueReference="511" description="step sensitivity d seg_x0(end) / d seg[11].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="J.seg_x0.seg[12].c1" valueReference="512" description="step sensitivity d seg_x0(end) / d seg[12].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="J.seg_x0.seg[13].c1" valueReference="513" description="step sensitivity d seg_x0(end) / d seg[13].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="J.seg_x0.seg[14].c1" valueReference="514" description="step sensitivity d seg_x0(end) / d seg[14].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="J.seg_x0.seg[15].c1" valueReference="515" description="step sensitivity d seg_x0(end) / d seg[15].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="J.seg_x0.seg[16].c1" valueReference="516" description="step sensitivity d seg_x0(end) / d seg[16].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="J.seg_x0.seg[17].c1" valueReference="517" description="step sensitivity d seg_x0(end) / d seg[17].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="J.seg_x0.seg[18].c1" valueReference="518" description="step sensitivity d seg_x0(end) / d seg[18].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="J.seg_x0.seg[19].c1" valueReference="519" description="step sensitivity d seg_x0(end) / d seg[19].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="J.seg_x0.seg[20].c1" valueReference="520" description="step sensitivity d seg_x0(end) / d seg[20].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="J.seg_x0.seg[1].c2" valueReference="521" description="step sensitivity d seg_x0(end) / d seg[1].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="J.seg_x0.seg[2].c2" valueReference="522" description="step sensitivity d seg_x0(end) / d seg[2].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="J.seg_x0.seg[3].c2" valueReference="523" description="step sensitivity d seg_x0(end) / d seg[3].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="J.seg_x0.seg[4].c2" valueReference="524" description="step sensitivity d seg_x0(end) / d seg[4].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="J.seg_x0.seg[5].c2" valueReference="525" description="step sensitivity d seg_x0(end) / d seg[5].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="J.seg_x0.seg[6].c2" valueReference="526" description="step sensitivity d seg_x0(end) / d seg[6].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="J.seg_x0.seg[7].c2" valueReference="527" description="step sensitivity d seg_x0(end) / d seg[7].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="J.seg_x0.seg[8].c2" valueReference="528" description="step sensitivity d seg_x0(end) / d seg[8].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="J.seg_x0.seg[9].c2" valueReference="529" description="step sensitivity d seg_x0(end) / d seg[9].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="J.seg_x0.seg[10].c2" valueReference="530" description="step sensitivity d seg_x0(end) / d seg[10].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="J.seg_x0.seg[11].c2" valueReference="531" description="step sensitivity d seg_x0(end) / d seg[11].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="J.seg_x0.seg[12].c2" valueReference="532" description="step sensitivity d seg_x0(end) / d seg[12].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="J.seg_x0.seg[13].c2" valueReference="533" description="step sensitivity d seg_x0(end) / d seg[13].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="J.seg_x0.seg[14].c2" valueReference="534" description="step sensitivity d seg_x0(end) / d seg[14].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="J.seg_x0.seg[15].c2" valueReference="535" description="step sensitivity d seg_x0(end) / d seg[15].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="J.seg_x0.seg[16].c2" valueReference="536" description="step sensitivity d seg_x0(end) / d seg[16].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="J.seg_x0.seg[17].c2" valueReference="537" description="step sensitivity d seg_x0(end) / d seg[17].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="J.seg_x0.seg[18].c2" valueReference="538" description="step sensitivity d seg_x0(end) / d seg[18].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="J.seg_x0.seg[19].c2" valueReference="539" description="step sensitivity d seg_x0(end) / d seg[19].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="J.seg_x0.seg[20].c2" valueReference="540" description="step sensitivity d seg_x0(end) / d seg[20].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="J.seg_x0.seg[1].end_value" valueReference="541" description="step sensitivity d seg_x0(end) / d seg[1].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="J.seg_x0.seg[2].end_value" valueReference="542" description="step sensitivity d seg_x0(end) / d seg[2].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="J.seg_x0.seg[3].end_value" valueReference="543" description="step sensitivity d seg_x0(end) / d seg[3].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="J.seg_x0.seg[4].end_value" valueReference="544" description="step sensitivity d seg_x0(end) / d seg[4].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="J.seg_x0.seg[5].end_value" valueReference="545" description="step sensitivity d seg_x0(end) / d seg[5].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="J.seg_x0.seg[6].end_value" valueReference="546" description="step sensitivity d seg_x0(end) / d seg[6].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="J.seg_x0.seg[7].end_value" valueReference="547" description="step sensitivity d seg_x0(end) / d seg[7].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="J.seg_x0.seg[8].end_value" valueReference="548" description="step sensitivity d seg_x0(end) / d seg[8].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="J.seg_x0.seg[9].end_value" valueReference="549" description="step sensitivity d seg_x0(end) / d seg[9].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="J.seg_x0.seg[10].end_value" valueReference="550" description="step sensitivity d seg_x0(end) / d seg[10].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="J.seg_x0.seg[11].end_value" valueReference="551" description="step sensitivity d seg_x0(end) / d seg[11].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="J.seg_x0.seg[12].end_value" valueReference="552" description="step sensitivity d seg_x0(end) / d seg[12].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="J.seg_x0.seg[13].end_value" valueReference="553" description="step sensitivity d seg_x0(end) / d seg[13].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="J.seg_x0.seg[14].end_value" valueReference="554" description="step sensitivity d seg_x0(end) / d seg[14].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="J.seg_x0.seg[15].end_value" valueReference="555" description="step sensitivity d seg_x0(end) / d seg[15].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="J.seg_x0.seg[16].end_value" valueReference="556" description="step sensitivity d seg_x0(end) / d seg[16].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="J.seg_x0.seg[17].end_value" valueReference="557" description="step sensitivity d seg_x0(end) / d seg[17].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="J.seg_x0.seg[18].end_value" valueReference="558" description="step sensitivity d seg_x0(end) / d seg[18].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="J.seg_x0.seg[19].end_value" valueReference="559" description="step sensitivity d seg_x0(end) / d seg[19].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="J.seg_x0.seg[20].end_value" valueReference="560" description="step sensitivity d seg_x0(end) / d seg[20].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="J.seg_h0.x" valueReference="561" description="step sensitivity d seg_h0(end) / d x (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="J.seg_h0.h" valueReference="562" description="step sensitivity d seg_h0(end) / d h (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="J.seg_h0.v" valueReference="563" description="step sensitivity d seg_h0(end) / d v (m per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="J.seg_h0.m_f" valueReference="564" description="step sensitivity d seg_h0(end) / d m_f (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="J.seg_h0.seg_t0" valueReference="565" description="step sensitivity d seg_h0(end) / d seg_t0 (m per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="J.seg_h0.seg_x0" valueReference="566" description="step sensitivity d seg_h0(end) / d seg_x0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="J.seg_h0.seg_h0" valueReference="567" description="step sensitivity d seg_h0(end) / d seg_h0 (m per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="J.seg_h0.seg_m_f0" valueReference="568" description="step sensitivity d seg_h0(end) / d seg_m_f0 (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="J.seg_h0.drag" valueReference="569" description="step sensitivity d seg_h0(end) / d drag (m per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="J.seg_h0.m_oem" valueReference="570" description="step sensitivity d seg_h0(end) / d m_oem (m per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="J.seg_h0.seg[1].c1" valueReference="571" description="step sensitivity d seg_h0(end) / d seg[1].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="J.seg_h0.seg[2].c1" valueReference="572" description="step sensitivity d seg_h0(end) / d seg[2].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="J.seg_h0.seg[3].c1" valueReference="573" description="step sensitivity d seg_h0(end) / d seg[3].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="J.seg_h0.seg[4].c1" valueReference="574" description="step sensitivity d seg_h0(end) / d seg[4].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="J.seg_h0.seg[5].c1" valueReference="575" description="step sensitivity d seg_h0(end) / d seg[5].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="J.seg_h0.seg[6].c1" valueReference="576" description="step sensitivity d seg_h0(end) / d seg[6].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="J.seg_h0.seg[7].c1" valueReference="577" description="step sensitivity d seg_h0(end) / d seg[7].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="J.seg_h0.seg[8].c1" valueReference="578" description="step sensitivity d seg_h0(end) / d seg[8].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="J.seg_h0.seg[9].c1" valueReference="579" description="step sensitivity d seg_h0(end) / d seg[9].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="J.seg_h0.seg[10].c1" valueReference="580" description="step sensitivity d seg_h0(end) / d seg[10].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="J.seg_h0.seg[11].c1" valueReference="581" description="step sensitivity d seg_h0(end) / d seg[11].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="J.seg_h0.seg[12].c1" valueReference="582" description="step sensitivity d seg_h0(end) / d seg[12].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="J.seg_h0.seg[13].c1" valueReference="583" description="step sensitivity d seg_h0(end) / d seg[13].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="J.seg_h0.seg[14].c1" valueReference="584" description="step sensitivity d seg_h0(end) / d seg[14].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="J.seg_h0.seg[15].c1" valueReference="585" description="step sensitivity d seg_h0(end) / d seg[15].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="J.seg_h0.seg[16].c1" valueReference="586" description="step sensitivity d seg_h0(end) / d seg[16].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="J.seg_h0.seg[17].c1" valueReference="587" description="step sensitivity d seg_h0(end) / d seg[17].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="J.seg_h0.seg[18].c1" valueReference="588" description="step sensitivity d seg_h0(end) / d seg[18].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="J.seg_h0.seg[19].c1" valueReference="589" description="step sensitivity d seg_h0(end) / d seg[19].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="J.seg_h0.seg[20].c1" valueReference="590" description="step sensitivity d seg_h0(end) / d seg[20].c1 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="J.seg_h0.seg[1].c2" valueReference="591" description="step sensitivity d seg_h0(end) / d seg[1].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="J.seg_h0.seg[2].c2" valueReference="592" description="step sensitivity d seg_h0(end) / d seg[2].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="J.seg_h0.seg[3].c2" valueReference="593" description="step sensitivity d seg_h0(end) / d seg[3].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="J.seg_h0.seg[4].c2" valueReference="594" description="step sensitivity d seg_h0(end) / d seg[4].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="J.seg_h0.seg[5].c2" valueReference="595" description="step sensitivity d seg_h0(end) / d seg[5].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="J.seg_h0.seg[6].c2" valueReference="596" description="step sensitivity d seg_h0(end) / d seg[6].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="J.seg_h0.seg[7].c2" valueReference="597" description="step sensitivity d seg_h0(end) / d seg[7].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="J.seg_h0.seg[8].c2" valueReference="598" description="step sensitivity d seg_h0(end) / d seg[8].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="J.seg_h0.seg[9].c2" valueReference="599" description="step sensitivity d seg_h0(end) / d seg[9].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="J.seg_h0.seg[10].c2" valueReference="600" description="step sensitivity d seg_h0(end) / d seg[10].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="J.seg_h0.seg[11].c2" valueReference="601" description="step sensitivity d seg_h0(end) / d seg[11].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="J.seg_h0.seg[12].c2" valueReference="602" description="step sensitivity d seg_h0(end) / d seg[12].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="J.seg_h0.seg[13].c2" valueReference="603" description="step sensitivity d seg_h0(end) / d seg[13].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="J.seg_h0.seg[14].c2" valueReference="604" description="step sensitivity d seg_h0(end) / d seg[14].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="J.seg_h0.seg[15].c2" valueReference="605" description="step sensitivity d seg_h0(end) / d seg[15].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="J.seg_h0.seg[16].c2" valueReference="606" description="step sensitivity d seg_h0(end) / d seg[16].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="J.seg_h0.seg[17].c2" valueReference="607" description="step sensitivity d seg_h0(end) / d seg[17].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="J.seg_h0.seg[18].c2" valueReference="608" description="step sensitivity d seg_h0(end) / d seg[18].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="J.seg_h0.seg[19].c2" valueReference="609" description="step sensitivity d seg_h0(end) / d seg[19].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="J.seg_h0.seg[20].c2" valueReference="610" description="step sensitivity d seg_h0(end) / d seg[20].c2 (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="J.seg_h0.seg[1].end_value" valueReference="611" description="step sensitivity d seg_h0(end) / d seg[1].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="J.seg_h0.seg[2].end_value" valueReference="612" description="step sensitivity d seg_h0(end) / d seg[2].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="J.seg_h0.seg[3].end_value" valueReference="613" description="step sensitivity d seg_h0(end) / d seg[3].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="J.seg_h0.seg[4].end_value" valueReference="614" description="step sensitivity d seg_h0(end) / d seg[4].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="J.seg_h0.seg[5].end_value" valueReference="615" description="step sensitivity d seg_h0(end) / d seg[5].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="J.seg_h0.seg[6].end_value" valueReference="616" description="step sensitivity d seg_h0(end) / d seg[6].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="J.seg_h0.seg[7].end_value" valueReference="617" description="step sensitivity d seg_h0(end) / d seg[7].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="J.seg_h0.seg[8].end_value" valueReference="618" description="step sensitivity d seg_h0(end) / d seg[8].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="J.seg_h0.seg[9].end_value" valueReference="619" description="step sensitivity d seg_h0(end) / d seg[9].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="J.seg_h0.seg[10].end_value" valueReference="620" description="step sensitivity d seg_h0(end) / d seg[10].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="J.seg_h0.seg[11].end_value" valueReference="621" description="step sensitivity d seg_h0(end) / d seg[11].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="J.seg_h0.seg[12].end_value" valueReference="622" description="step sensitivity d seg_h0(end) / d seg[12].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="J.seg_h0.seg[13].end_value" valueReference="623" description="step sensitivity d seg_h0(end) / d seg[13].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="J.seg_h0.seg[14].end_value" valueReference="624" description="step sensitivity d seg_h0(end) / d seg[14].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="J.seg_h0.seg[15].end_value" valueReference="625" description="step sensitivity d seg_h0(end) / d seg[15].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="J.seg_h0.seg[16].end_value" valueReference="626" description="step sensitivity d seg_h0(end) / d seg[16].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="J.seg_h0.seg[17].end_value" valueReference="627" description="step sensitivity d seg_h0(end) / d seg[17].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="J.seg_h0.seg[18].end_value" valueReference="628" description="step sensitivity d seg_h0(end) / d seg[18].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="J.seg_h0.seg[19].end_value" valueReference="629" description="step sensitivity d seg_h0(end) / d seg[19].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="J.seg_h0.seg[20].end_value" valueReference="630" description="step sensitivity d seg_h0(end) / d seg[20].end_value (m per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="J.seg_m_f0.x" valueReference="631" description="step sensitivity d seg_m_f0(end) / d x (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="J.seg_m_f0.h" valueReference="632" description="step sensitivity d seg_m_f0(end) / d h (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="J.seg_m_f0.v" valueReference="633" description="step sensitivity d seg_m_f0(end) / d v (kg per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="J.seg_m_f0.m_f" valueReference="634" description="step sensitivity d seg_m_f0(end) / d m_f (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="J.seg_m_f0.seg_t0" valueReference="635" description="step sensitivity d seg_m_f0(end) / d seg_t0 (kg per s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="J.seg_m_f0.seg_x0" valueReference="636" description="step sensitivity d seg_m_f0(end) / d seg_x0 (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="J.seg_m_f0.seg_h0" valueReference="637" description="step sensitivity d seg_m_f0(end) / d seg_h0 (kg per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="J.seg_m_f0.seg_m_f0" valueReference="638" description="step sensitivity d seg_m_f0(end) / d seg_m_f0 (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="J.seg_m_f0.drag" valueReference="639" description="step sensitivity d seg_m_f0(end) / d drag (kg per N)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="J.seg_m_f0.m_oem" valueReference="640" description="step sensitivity d seg_m_f0(end) / d m_oem (kg per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="J.seg_m_f0.seg[1].c1" valueReference="641" description="step sensitivity d seg_m_f0(end) / d seg[1].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="J.seg_m_f0.seg[2].c1" valueReference="642" description="step sensitivity d seg_m_f0(end) / d seg[2].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="J.seg_m_f0.seg[3].c1" valueReference="643" description="step sensitivity d seg_m_f0(end) / d seg[3].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="J.seg_m_f0.seg[4].c1" valueReference="644" description="step sensitivity d seg_m_f0(end) / d seg[4].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="J.seg_m_f0.seg[5].c1" valueReference="645" description="step sensitivity d seg_m_f0(end) / d seg[5].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="J.seg_m_f0.seg[6].c1" valueReference="646" description="step sensitivity d seg_m_f0(end) / d seg[6].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="J.seg_m_f0.seg[7].c1" valueReference="647" description="step sensitivity d seg_m_f0(end) / d seg[7].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="J.seg_m_f0.seg[8].c1" valueReference="648" description="step sensitivity d seg_m_f0(end) / d seg[8].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="J.seg_m_f0.seg[9].c1" valueReference="649" description="step sensitivity d seg_m_f0(end) / d seg[9].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="J.seg_m_f0.seg[10].c1" valueReference="650" description="step sensitivity d seg_m_f0(end) / d seg[10].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="J.seg_m_f0.seg[11].c1" valueReference="651" description="step sensitivity d seg_m_f0(end) / d seg[11].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="J.seg_m_f0.seg[12].c1" valueReference="652" description="step sensitivity d seg_m_f0(end) / d seg[12].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="J.seg_m_f0.seg[13].c1" valueReference="653" description="step sensitivity d seg_m_f0(end) / d seg[13].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="J.seg_m_f0.seg[14].c1" valueReference="654" description="step sensitivity d seg_m_f0(end) / d seg[14].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="J.seg_m_f0.seg[15].c1" valueReference="655" description="step sensitivity d seg_m_f0(end) / d seg[15].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="J.seg_m_f0.seg[16].c1" valueReference="656" description="step sensitivity d seg_m_f0(end) / d seg[16].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="J.seg_m_f0.seg[17].c1" valueReference="657" description="step sensitivity d seg_m_f0(end) / d seg[17].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="J.seg_m_f0.seg[18].c1" valueReference="658" description="step sensitivity d seg_m_f0(end) / d seg[18].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="J.seg_m_f0.seg[19].c1" valueReference="659" description="step sensitivity d seg_m_f0(end) / d seg[19].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="J.seg_m_f0.seg[20].c1" valueReference="660" description="step sensitivity d seg_m_f0(end) / d seg[20].c1 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="J.seg_m_f0.seg[1].c2" valueReference="661" description="step sensitivity d seg_m_f0(end) / d seg[1].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="J.seg_m_f0.seg[2].c2" valueReference="662" description="step sensitivity d seg_m_f0(end) / d seg[2].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="J.seg_m_f0.seg[3].c2" valueReference="663" description="step sensitivity d seg_m_f0(end) / d seg[3].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="J.seg_m_f0.seg[4].c2" valueReference="664" description="step sensitivity d seg_m_f0(end) / d seg[4].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="J.seg_m_f0.seg[5].c2" valueReference="665" description="step sensitivity d seg_m_f0(end) / d seg[5].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="J.seg_m_f0.seg[6].c2" valueReference="666" description="step sensitivity d seg_m_f0(end) / d seg[6].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="J.seg_m_f0.seg[7].c2" valueReference="667" description="step sensitivity d seg_m_f0(end) / d seg[7].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="J.seg_m_f0.seg[8].c2" valueReference="668" description="step sensitivity d seg_m_f0(end) / d seg[8].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="J.seg_m_f0.seg[9].c2" valueReference="669" description="step sensitivity d seg_m_f0(end) / d seg[9].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="J.seg_m_f0.seg[10].c2" valueReference="670" description="step sensitivity d seg_m_f0(end) / d seg[10].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="J.seg_m_f0.seg[11].c2" valueReference="671" description="step sensitivity d seg_m_f0(end) / d seg[11].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="J.seg_m_f0.seg[12].c2" valueReference="672" description="step sensitivity d seg_m_f0(end) / d seg[12].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="J.seg_m_f0.seg[13].c2" valueReference="673" description="step sensitivity d seg_m_f0(end) / d seg[13].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="J.seg_m_f0.seg[14].c2" valueReference="674" description="step sensitivity d seg_m_f0(end) / d seg[14].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="J.seg_m_f0.seg[15].c2" valueReference="675" description="step sensitivity d seg_m_f0(end) / d seg[15].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="J.seg_m_f0.seg[16].c2" valueReference="676" description="step sensitivity d seg_m_f0(end) / d seg[16].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="J.seg_m_f0.seg[17].c2" valueReference="677" description="step sensitivity d seg_m_f0(end) / d seg[17].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="J.seg_m_f0.seg[18].c2" valueReference="678" description="step sensitivity d seg_m_f0(end) / d seg[18].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="J.seg_m_f0.seg[19].c2" valueReference="679" description="step sensitivity d seg_m_f0(end) / d seg[19].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="J.seg_m_f0.seg[20].c2" valueReference="680" description="step sensitivity d seg_m_f0(end) / d seg[20].c2 (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="J.seg_m_f0.seg[1].end_value" valueReference="681" description="step sensitivity d seg_m_f0(end) / d seg[1].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="J.seg_m_f0.seg[2].end_value" valueReference="682" description="step sensitivity d seg_m_f0(end) / d seg[2].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="J.seg_m_f0.seg[3].end_value" valueReference="683" description="step sensitivity d seg_m_f0(end) / d seg[3].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="J.seg_m_f0.seg[4].end_value" valueReference="684" description="step sensitivity d seg_m_f0(end) / d seg[4].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="J.seg_m_f0.seg[5].end_value" valueReference="685" description="step sensitivity d seg_m_f0(end) / d seg[5].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="J.seg_m_f0.seg[6].end_value" valueReference="686" description="step sensitivity d seg_m_f0(end) / d seg[6].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="J.seg_m_f0.seg[7].end_value" valueReference="687" description="step sensitivity d seg_m_f0(end) / d seg[7].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="J.seg_m_f0.seg[8].end_value" valueReference="688" description="step sensitivity d seg_m_f0(end) / d seg[8].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="J.seg_m_f0.seg[9].end_value" valueReference="689" description="step sensitivity d seg_m_f0(end) / d seg[9].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="J.seg_m_f0.seg[10].end_value" valueReference="690" description="step sensitivity d seg_m_f0(end) / d seg[10].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="J.seg_m_f0.seg[11].end_value" valueReference="691" description="step sensitivity d seg_m_f0(end) / d seg[11].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="J.seg_m_f0.seg[12].end_value" valueReference="692" description="step sensitivity d seg_m_f0(end) / d seg[12].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="J.seg_m_f0.seg[13].end_value" valueReference="693" description="step sensitivity d seg_m_f0(end) / d seg[13].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="J.seg_m_f0.seg[14].end_value" valueReference="694" description="step sensitivity d seg_m_f0(end) / d seg[14].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="J.seg_m_f0.seg[15].end_value" valueReference="695" description="step sensitivity d seg_m_f0(end) / d seg[15].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="J.seg_m_f0.seg[16].end_value" valueReference="696" description="step sensitivity d seg_m_f0(end) / d seg[16].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="J.seg_m_f0.seg[17].end_value" valueReference="697" description="step sensitivity d seg_m_f0(end) / d seg[17].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="J.seg_m_f0.seg[18].end_value" valueReference="698" description="step sensitivity d seg_m_f0(end) / d seg[18].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="J.seg_m_f0.seg[19].end_value" valueReference="699" description="step sensitivity d seg_m_f0(end) / d seg[19].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="J.seg_m_f0.seg[20].end_value" valueReference="700" description="step sensitivity d seg_m_f0(end) / d seg[20].end_value (kg per unit)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="G.mach.x" valueReference="701" description="point Jacobian d mach / d x at the current state (1 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="G.mach.h" valueReference="702" description="point Jacobian d mach / d h at the current state (1 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="G.mach.v" valueReference="703" description="point Jacobian d mach / d v at the current state (1 per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="G.mach.m_f" valueReference="704" description="point Jacobian d mach / d m_f at the current state (1 per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="G.gamma.x" valueReference="705" description="point Jacobian d gamma / d x at the current state (rad per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="G.gamma.h" valueReference="706" description="point Jacobian d gamma / d h at the current state (rad per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="G.gamma.v" valueReference="707" description="point Jacobian d gamma / d v at the current state (rad per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="G.gamma.m_f" valueReference="708" description="point Jacobian d gamma / d m_f at the current state (rad per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="G.acceleration.x" valueReference="709" description="point Jacobian d acceleration / d x at the current state (m/s2 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="G.acceleration.h" valueReference="710" description="point Jacobian d acceleration / d h at the current state (m/s2 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="G.acceleration.v" valueReference="711" description="point Jacobian d acceleration / d v at the current state (m/s2 per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="G.acceleration.m_f" valueReference="712" description="point Jacobian d acceleration / d m_f at the current state (m/s2 per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="G.load_factor.x" valueReference="713" description="point Jacobian d load_factor / d x at the current state (1 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="G.load_factor.h" valueReference="714" description="point Jacobian d load_factor / d h at the current state (1 per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="G.load_factor.v" valueReference="715" description="point Jacobian d load_factor / d v at the current state (1 per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="G.load_factor.m_f" valueReference="716" description="point Jacobian d load_factor / d m_f at the current state (1 per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="G.thrust.x" valueReference="717" description="point Jacobian d thrust / d x at the current state (N per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="G.thrust.h" valueReference="718" description="point Jacobian d thrust / d h at the current state (N per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="G.thrust.v" valueReference="719" description="point Jacobian d thrust / d v at the current state (N per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="G.thrust.m_f" valueReference="720" description="point Jacobian d thrust / d m_f at the current state (N per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="G.fuel_flow.x" valueReference="721" description="point Jacobian d fuel_flow / d x at the current state (kg/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="G.fuel_flow.h" valueReference="722" description="point Jacobian d fuel_flow / d h at the current state (kg/s per m)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="G.fuel_flow.v" valueReference="723" description="point Jacobian d fuel_flow / d v at the current state (kg/s per m/s)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="G.fuel_flow.m_f" valueReference="724" description="point Jacobian d fuel_flow / d m_f at the current state (kg/s per kg)" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="n_seg" valueReference="725" description="number of segments in the program (1..20)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="15"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="seg[1].id" valueReference="726" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.1"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="seg[1].kind" valueReference="727" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="seg[1].event" valueReference="728" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="seg[2].id" valueReference="729" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.4"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="seg[2].kind" valueReference="730" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="seg[2].event" valueReference="731" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="seg[3].id" valueReference="732" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.5"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="seg[3].kind" valueReference="733" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="seg[3].event" valueReference="734" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="seg[4].id" valueReference="735" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.6"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="seg[4].kind" valueReference="736" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="seg[4].event" valueReference="737" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="seg[5].id" valueReference="738" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.7"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="seg[5].kind" valueReference="739" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="seg[5].event" valueReference="740" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="seg[6].id" valueReference="741" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.8"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="seg[6].kind" valueReference="742" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="seg[6].event" valueReference="743" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="seg[7].id" valueReference="744" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.9"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="seg[7].kind" valueReference="745" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="seg[7].event" valueReference="746" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="seg[8].id" valueReference="747" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.1"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="seg[8].kind" valueReference="748" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="seg[8].event" valueReference="749" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="seg[9].id" valueReference="750" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.2"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="seg[9].kind" valueReference="751" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="6"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="seg[9].event" valueReference="752" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="seg[10].id" valueReference="753" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.3"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="seg[10].kind" valueReference="754" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="seg[10].event" valueReference="755" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="6"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="seg[11].id" valueReference="756" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.1"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="seg[11].kind" valueReference="757" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="seg[11].event" valueReference="758" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="seg[12].id" valueReference="759" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.2"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="seg[12].kind" valueReference="760" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="seg[12].event" valueReference="761" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="seg[13].id" valueReference="762" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.3"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="seg[13].kind" valueReference="763" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="seg[13].event" valueReference="764" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="seg[14].id" valueReference="765" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.4"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="seg[14].kind" valueReference="766" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="seg[14].event" valueReference="767" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="seg[15].id" valueReference="768" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.1"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="seg[15].kind" valueReference="769" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="seg[15].event" valueReference="770" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="seg[16].id" valueReference="771" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="seg[16].kind" valueReference="772" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="seg[16].event" valueReference="773" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="seg[17].id" valueReference="774" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="seg[17].kind" valueReference="775" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="seg[17].event" valueReference="776" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="seg[18].id" valueReference="777" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="seg[18].kind" valueReference="778" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="seg[18].event" valueReference="779" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="seg[19].id" valueReference="780" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="seg[19].kind" valueReference="781" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="seg[19].event" valueReference="782" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="seg[20].id" valueReference="783" description="segment id of the study (e.g. 2.4), for messages" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="seg[20].kind" valueReference="784" description="1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, 4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="seg[20].event" valueReference="785" description="end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, 7 segment time" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="engine.n" valueReference="786" description="number of engines" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="engine.thrust_static" valueReference="787" description="static thrust per engine (A320.md: 120 kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="120000"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="engine.lapse_sigma_exponent" valueReference="788" description="thrust lapse: density-ratio exponent" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.75"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="engine.lapse_a1" valueReference="789" description="thrust lapse: Mach coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.55"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="engine.lapse_a2" valueReference="790" description="thrust lapse: Mach^2 coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.35"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="engine.tsfc_ref" valueReference="791" description="installed TSFC at the reference point (A320.md: bare 0.545 lb/(lbf h) x 1.05 bleed and off-take)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/(N.s)" start="1.620923896879499e-05"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="engine.tsfc_mach_ref" valueReference="792" description="Mach of the TSFC reference point" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="engine.tsfc_altitude_ref" valueReference="793" description="altitude of the TSFC reference point (FL350)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10668"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="engine.idle_thrust_fraction" valueReference="794" description="idle thrust / maximum thrust (ICAO idle: 7 % of rated thrust)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.07"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="engine.idle_fuel_flow" valueReference="795" description="idle fuel flow per engine at sea level (ICAO: 0.104 kg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/s" start="0.104"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="engine.idle_fuel_flow_zero_altitude" valueReference="796" description="altitude where the linear idle fuel-flow law reaches zero (BADA-style, 52,300 ft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="15941.04"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="m_payload" valueReference="797" description="payload (A320.md: maximum 20,000 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20000"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="m_reserve" valueReference="798" description="reserve fuel that must remain at landing (assumed typical A320 value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2700"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="h0" valueReference="799" description="altitude at the mission start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="cas0" valueReference="800" description="CAS at the start, the speed after take-off (about V2 + 15 kt)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="102.8888888888889"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="use_builtin_polar" valueReference="801" description="0: drag input, 1: built-in parabolic polar, 2: constant L/D" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="polar.cd0" valueReference="802" description="zero-lift drag coefficient of the built-in polar" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.022"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="polar.k" valueReference="803" description="induced drag factor of the built-in polar, 1/(pi A e)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.04"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="polar.s_ref" valueReference="804" description="reference area of the built-in polar (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="122.41"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="polar.ld" valueReference="805" description="lift-to-drag ratio of use_builtin_polar = 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="17"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="solver.rtol" valueReference="806" description="CVODES relative tolerance" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="step_sensitivities" valueReference="807" description="compute the step sensitivities J.* at every step (CVODES forward sensitivities; tunable: off, J.* keep their last values)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="solver.max_time" valueReference="808" description="bound on the mission time (a mission that does not end stops here)" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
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
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
