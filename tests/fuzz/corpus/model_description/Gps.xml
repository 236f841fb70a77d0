<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gps"
  guid="{9e4f2a61-0d7c-4b38-a5e1-27c6f80b3d95}"
  description="GPS receiver of the HIL paper: 5 Hz, 0.075 s latency, Gauss-Markov position and velocity errors, WGS-84 output"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Gps" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="ft" factor="3.280839895013123"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="kt" factor="1.9438444924406046"/><DisplayUnit name="ft/s" factor="3.280839895013123"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization and other events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.025"/>
  <ModelVariables>
    <ScalarVariable name="sample_period" valueReference="1" causality="parameter" variability="fixed" description="GPS update period; 0.2 s = 5 Hz (HIL paper GPS table)">
      <Real unit="s" start="0.2" min="0"/></ScalarVariable>
    <ScalarVariable name="latency" valueReference="2" causality="parameter" variability="fixed" description="Delay from sample to delivery; 0.075 s (HIL paper GPS table)">
      <Real unit="s" start="0.075" min="0"/></ScalarVariable>
    <ScalarVariable name="position_cep50" valueReference="3" causality="parameter" variability="fixed" description="Position accuracy as CEP50 (radius holding half the horizontal fixes); 0.65 ft (HIL paper)">
      <Real unit="m" displayUnit="ft" start="0.19812000000000002" min="0"/></ScalarVariable>
    <ScalarVariable name="velocity_cep50" valueReference="4" causality="parameter" variability="fixed" description="Velocity accuracy as CEP50; 0.1 ft/s (HIL paper)">
      <Real unit="m/s" displayUnit="ft/s" start="0.030480000000000004" min="0"/></ScalarVariable>
    <ScalarVariable name="position_correlation_time" valueReference="5" causality="parameter" variability="fixed" description="Correlation time of the Gauss-Markov position error; 0.5 s (HIL paper)">
      <Real unit="s" start="0.5" min="0"/></ScalarVariable>
    <ScalarVariable name="velocity_correlation_time" valueReference="6" causality="parameter" variability="fixed" description="Correlation time of the Gauss-Markov velocity error; 2.5 s (HIL paper)">
      <Real unit="s" start="2.5" min="0"/></ScalarVariable>
    <ScalarVariable name="errors_on" valueReference="7" causality="parameter" variability="fixed" description="Add the Gauss-Markov errors (false: sampled, delayed truth)">
      <Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="seed" valueReference="8" causality="parameter" variability="fixed" description="Seed of the error generator (same seed, same run)">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="require_aligned_steps" valueReference="9" causality="parameter" variability="fixed" description="Refuse communication steps that would move a sample or delivery off its instant (false: quantise to the step)">
      <Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="reference_latitude" valueReference="10" causality="parameter" variability="fixed" description="WGS-84 geodetic latitude of the NED origin">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="reference_longitude" valueReference="11" causality="parameter" variability="fixed" description="WGS-84 longitude of the NED origin">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="reference_altitude" valueReference="12" causality="parameter" variability="fixed" description="Height of the NED origin above the WGS-84 ellipsoid">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="position_sigma" valueReference="20" causality="calculatedParameter" variability="fixed" description="Per-axis position error standard deviation, CEP50 / sqrt(2 ln 2)">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="velocity_sigma" valueReference="21" causality="calculatedParameter" variability="fixed" description="Per-axis velocity error standard deviation, CEP50 / sqrt(2 ln 2)">
      <Real unit="m/s" displayUnit="ft/s"/></ScalarVariable>
    <ScalarVariable name="true_position_n" valueReference="30" causality="input" description="True position, north (local NED frame at the reference point)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="true_position_e" valueReference="31" causality="input" description="True position, east (local NED frame at the reference point)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="true_position_d" valueReference="32" causality="input" description="True position, down (local NED frame at the reference point)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="true_velocity_n" valueReference="33" causality="input" description="True earth velocity, north">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="true_velocity_e" valueReference="34" causality="input" description="True earth velocity, east">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="true_velocity_d" valueReference="35" causality="input" description="True earth velocity, down">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="position_n" valueReference="40" causality="output" variability="discrete" description="GPS position, north, held between fixes">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="position_e" valueReference="41" causality="output" variability="discrete" description="GPS position, east, held between fixes">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="position_d" valueReference="42" causality="output" variability="discrete" description="GPS position, down, held between fixes">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="velocity_n" valueReference="43" causality="output" variability="discrete" description="GPS velocity, north, held between fixes">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="velocity_e" valueReference="44" causality="output" variability="discrete" description="GPS velocity, east, held between fixes">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="velocity_d" valueReference="45" causality="output" variability="discrete" description="GPS velocity, down, held between fixes">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="latitude" valueReference="46" causality="output" variability="discrete" description="WGS-84 geodetic latitude of the GPS position">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="longitude" valueReference="47" causality="output" variability="discrete" description="WGS-84 longitude of the GPS position">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="altitude" valueReference="48" causality="output" variability="discrete" description="Height of the GPS position above the WGS-84 ellipsoid">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="fix_time" valueReference="49" causality="output" variability="discrete" description="Instant the delivered fix describes (sample time)">
      <Real unit="s"/></ScalarVariable>
    <ScalarVariable name="fix_count" valueReference="50" causality="output" variability="discrete" description="Number of fixes delivered">
      <Integer/></ScalarVariable>
    <ScalarVariable name="new_fix" valueReference="51" causality="output" variability="discrete" description="A fix was delivered at this communication point">
      <Boolean/></ScalarVariable>
    <ScalarVariable name="fix_valid" valueReference="52" causality="output" variability="discrete" description="At least one fix has been delivered">
      <Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
