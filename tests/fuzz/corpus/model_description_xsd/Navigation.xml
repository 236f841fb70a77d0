<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Navigation"
  guid="{5a1d8c07-2e93-4f6b-9c40-b8e35d17a2f4}"
  description="GPS navigation Kalman filter of the HIL paper (Brown and Hwang form), Gauss-Markov GPS errors as states, propagated between fixes"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Navigation" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="ft" factor="3.280839895013123"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="kt" factor="1.9438444924406046"/><DisplayUnit name="ft/s" factor="3.280839895013123"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m2/s"><BaseUnit m="2" s="-1"/></Unit>
    <Unit name="m2/s2"><BaseUnit m="2" s="-2"/></Unit>
    <Unit name="m2/s3"><BaseUnit m="2" s="-3"/></Unit>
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
    <ScalarVariable name="position_cep50" valueReference="1" causality="parameter" variability="fixed" description="GPS position accuracy (CEP50) assumed by the filter; 0.65 ft (HIL paper GPS table)">
      <Real unit="m" displayUnit="ft" start="0.19812000000000002" min="0"/></ScalarVariable>
    <ScalarVariable name="velocity_cep50" valueReference="2" causality="parameter" variability="fixed" description="GPS velocity accuracy (CEP50) assumed by the filter; 0.1 ft/s (HIL paper GPS table)">
      <Real unit="m/s" displayUnit="ft/s" start="0.030480000000000004" min="0"/></ScalarVariable>
    <ScalarVariable name="position_correlation_time" valueReference="3" causality="parameter" variability="fixed" description="Correlation time of the GPS position error assumed by the filter; 0.5 s (HIL paper)">
      <Real unit="s" start="0.5" min="0"/></ScalarVariable>
    <ScalarVariable name="velocity_correlation_time" valueReference="4" causality="parameter" variability="fixed" description="Correlation time of the GPS velocity error assumed by the filter; 2.5 s (HIL paper)">
      <Real unit="s" start="2.5" min="0"/></ScalarVariable>
    <ScalarVariable name="acceleration_psd" valueReference="5" causality="parameter" variability="fixed" description="Spectral density of the white-noise acceleration of the vehicle model (estimate)">
      <Real unit="m2/s3" start="0.1" min="0"/></ScalarVariable>
    <ScalarVariable name="position_white_sigma" valueReference="6" causality="parameter" variability="fixed" description="Standard deviation of a white position measurement noise (estimate; keeps the update regular)">
      <Real unit="m" start="0.01" min="0"/></ScalarVariable>
    <ScalarVariable name="velocity_white_sigma" valueReference="7" causality="parameter" variability="fixed" description="Standard deviation of a white velocity measurement noise (estimate)">
      <Real unit="m/s" start="0.001" min="0"/></ScalarVariable>
    <ScalarVariable name="gps_position_n" valueReference="10" causality="input" description="GPS position, north (Gps.fmu position_n)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_position_e" valueReference="11" causality="input" description="GPS position, east (Gps.fmu position_e)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_position_d" valueReference="12" causality="input" description="GPS position, down (Gps.fmu position_d)">
      <Real unit="m" displayUnit="ft" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_velocity_n" valueReference="13" causality="input" description="GPS velocity, north (Gps.fmu velocity_n)">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_velocity_e" valueReference="14" causality="input" description="GPS velocity, east (Gps.fmu velocity_e)">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_velocity_d" valueReference="15" causality="input" description="GPS velocity, down (Gps.fmu velocity_d)">
      <Real unit="m/s" displayUnit="kt" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_fix_time" valueReference="16" causality="input" description="Instant the current GPS fix describes (Gps.fmu fix_time)">
      <Real unit="s" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gps_fix_count" valueReference="17" causality="input" variability="discrete" description="GPS fix counter (Gps.fmu fix_count); a change means a new fix">
      <Integer start="0"/></ScalarVariable>
    <ScalarVariable name="position_n" valueReference="20" causality="output" description="Estimated position, north, at the communication point">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="position_e" valueReference="21" causality="output" description="Estimated position, east, at the communication point">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="position_d" valueReference="22" causality="output" description="Estimated position, down, at the communication point">
      <Real unit="m" displayUnit="ft"/></ScalarVariable>
    <ScalarVariable name="velocity_n" valueReference="23" causality="output" description="Estimated velocity, north">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="velocity_e" valueReference="24" causality="output" description="Estimated velocity, east">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="velocity_d" valueReference="25" causality="output" description="Estimated velocity, down">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <ScalarVariable name="position_variance_n" valueReference="26" causality="output" description="Variance of the position estimate, north">
      <Real unit="m2"/></ScalarVariable>
    <ScalarVariable name="position_variance_e" valueReference="27" causality="output" description="Variance of the position estimate, east">
      <Real unit="m2"/></ScalarVariable>
    <ScalarVariable name="position_variance_d" valueReference="28" causality="output" description="Variance of the position estimate, down">
      <Real unit="m2"/></ScalarVariable>
    <ScalarVariable name="velocity_variance_n" valueReference="29" causality="output" description="Variance of the velocity estimate, north">
      <Real unit="m2/s2"/></ScalarVariable>
    <ScalarVariable name="velocity_variance_e" valueReference="30" causality="output" description="Variance of the velocity estimate, east">
      <Real unit="m2/s2"/></ScalarVariable>
    <ScalarVariable name="velocity_variance_d" valueReference="31" causality="output" description="Variance of the velocity estimate, down">
      <Real unit="m2/s2"/></ScalarVariable>
    <ScalarVariable name="position_velocity_covariance_n" valueReference="32" causality="output" description="Covariance of the position and velocity estimates, north">
      <Real unit="m2/s"/></ScalarVariable>
    <ScalarVariable name="position_velocity_covariance_e" valueReference="33" causality="output" description="Covariance of the position and velocity estimates, east">
      <Real unit="m2/s"/></ScalarVariable>
    <ScalarVariable name="position_velocity_covariance_d" valueReference="34" causality="output" description="Covariance of the position and velocity estimates, down">
      <Real unit="m2/s"/></ScalarVariable>
    <ScalarVariable name="fixes_used" valueReference="35" causality="output" variability="discrete" description="GPS fixes processed">
      <Integer/></ScalarVariable>
    <ScalarVariable name="estimate_valid" valueReference="36" causality="output" variability="discrete" description="The filter has started (first fix received); before it, estimates and covariances are zero">
      <Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
