<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aerocosim Trim" guid="{72522acf-4486-20ab-a51e-6e0548fa3142}" description="Mass and balance and longitudinal force and moment sums of an A320-class aircraft: total mass, centre of gravity, normal-force and pitching-moment residuals, thrust required" generationTool="aerocosim" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Trim" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <ScalarVariable name="lift" valueReference="0" description="aerodynamic lift, normal to the flight path" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="drag" valueReference="1" description="aerodynamic drag, along the flight path (rearward)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="m_ref" valueReference="2" description="aerodynamic pitching moment about the reference point (x_ref, z_ref), nose up" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="thrust" valueReference="3" description="total thrust of all engines, along the engine axis" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="alpha" valueReference="4" description="angle of attack of the body x axis" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="payload" valueReference="5" description="payload mass" causality="input" variability="continuous">
      <Real unit="kg" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="fuel" valueReference="6" description="total fuel mass (wing tanks filled first, centre tank burned first)" causality="input" variability="continuous">
      <Real unit="kg" min="0" max="18678" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="m_wing_half" valueReference="7" description="half-wing structural (box) mass from the structure unit" causality="input" variability="continuous">
      <Real unit="kg" min="0" max="1000000" start="2859.51"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="gamma" valueReference="8" description="flight path angle, + climbing" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="accel" valueReference="9" description="acceleration along the flight path" causality="input" variability="continuous">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="nz" valueReference="10" description="load factor demand normal to the path (steady flight: cos(gamma); pull-up e.g. 2.5)" causality="input" variability="continuous">
      <Real unit="1" min="-10" max="10" start="1"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="m_total" valueReference="11" description="total mass" causality="output" variability="continuous">
      <Real unit="kg" displayUnit="t"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="x_cg" valueReference="12" description="centre of gravity x (aft from the nose)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="z_cg" valueReference="13" description="centre of gravity z (up from the fuselage axis)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="residual_normal" valueReference="14" description="force residual normal to the path: lift + thrust sin(alpha + tilt) - nz m g (0 when trimmed)" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="residual_moment" valueReference="15" description="pitching moment about the centre of gravity, nose up (0 when trimmed)" causality="output" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="thrust_required" valueReference="16" description="thrust along the engine axis that balances the forces along the path" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="fuel_wing" valueReference="17" description="fuel in the wing tank of one side (the structure unit's fuel_wing)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="fuel_centre" valueReference="18" description="fuel in the centre tank" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="m_owe_ref" valueReference="19" description="operating empty mass of the initial design (SPEC.md Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="42100"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="x_owe" valueReference="20" description="OWE centre of gravity x (25 % MAC, A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.208533923352036"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="z_owe" valueReference="21" description="OWE centre of gravity z (assumed on the fuselage axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="x_payload" valueReference="22" description="payload centre of gravity x (27 % MAC, A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.292114269315693"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="z_payload" valueReference="23" description="payload centre of gravity z (cabin and hold, estimate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.3"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="m_centre_tank_max" valueReference="24" description="centre tank capacity (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="6718"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="x_centre_tank" valueReference="25" description="centre tank fuel centroid x (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="15.8"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="z_centre_tank" valueReference="26" description="centre tank fuel centroid z (centreline chord plane)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.2"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="m_wing_tank_max" valueReference="27" description="wing tank capacity per side (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="5980"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="x_wing_tank" valueReference="28" description="wing tank centroid x (box volume between spars, y 1.98..13.5 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.366155686553917"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="z_wing_tank" valueReference="29" description="wing tank centroid z (box volume between spars, y 1.98..13.5 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.7041381382696739"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="m_wing_half_ref" valueReference="30" description="half-wing structural mass of the initial design" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2859.51"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="x_wing_box" valueReference="31" description="wing-box centroid x, where a change of box mass sits" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.530985106397132"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="z_wing_box" valueReference="32" description="wing-box centroid z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.6712768932674319"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="x_thrust" valueReference="33" description="thrust point x (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="11.3"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="z_thrust" valueReference="34" description="thrust point z (A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-2.2"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="tilt" valueReference="35" description="engine axis inclination, + thrust line tilted up at the front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="x_ref" valueReference="36" description="aerodynamic moment reference point x (25 % MAC, A320.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.208533923352036"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="z_ref" valueReference="37" description="aerodynamic moment reference point z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="g" valueReference="38" description="gravitational acceleration (standard gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="9" max="10.5" start="9.80665"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="6 7 8"/>
      <Unknown index="13" dependencies="6 7 8"/>
      <Unknown index="14" dependencies="6 7 8"/>
      <Unknown index="15" dependencies="1 4 5 6 7 8 11"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="17" dependencies="2 5 6 7 8 9 10"/>
      <Unknown index="18" dependencies="7"/>
      <Unknown index="19" dependencies="7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
