<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Actuators"
  guid="{3c0b7e52-8a41-4f0e-b6d2-5e9a71c4d1a8}"
  description="Four servo actuators: first-order lag 15/(s+15) (HIL paper) or second-order, position and rate limits, dead band, backlash, transport delay"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Actuators" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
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
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="ch1_order" valueReference="101" causality="parameter" variability="fixed" description="Actuator dynamics of channel 1 (main-rotor collective theta_0 (HIL paper)): 1 = first-order lag bandwidth/(s+bandwidth), 2 = second-order">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="ch1_bandwidth" valueReference="102" causality="parameter" variability="fixed" description="First-order pole of channel 1 (main-rotor collective theta_0 (HIL paper)); 15 rad/s from the HIL paper, G = 15/(s+15)">
      <Real unit="rad/s" start="15.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_natural_frequency" valueReference="103" causality="parameter" variability="fixed" description="Second-order natural frequency of channel 1 (main-rotor collective theta_0 (HIL paper)) (estimate)">
      <Real unit="rad/s" start="30.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_damping_ratio" valueReference="104" causality="parameter" variability="fixed" description="Second-order damping ratio of channel 1 (main-rotor collective theta_0 (HIL paper)) (estimate)">
      <Real unit="1" start="0.7" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_position_limits_on" valueReference="105" causality="parameter" variability="fixed" description="Apply the position limits of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch1_position_min" valueReference="106" causality="parameter" variability="fixed" description="Lower position limit (end stop) of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="-0.5"/></ScalarVariable>
    <ScalarVariable name="ch1_position_max" valueReference="107" causality="parameter" variability="fixed" description="Upper position limit (end stop) of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.5"/></ScalarVariable>
    <ScalarVariable name="ch1_rate_limit_on" valueReference="108" causality="parameter" variability="fixed" description="Apply the rate limit of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch1_rate_limit" valueReference="109" causality="parameter" variability="fixed" description="Maximum slew rate of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad/s" displayUnit="deg/s" start="5.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_deadband" valueReference="110" causality="parameter" variability="fixed" description="Servo dead band of channel 1 (main-rotor collective theta_0 (HIL paper)): position errors smaller than this are not corrected">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_hysteresis" valueReference="111" causality="parameter" variability="fixed" description="Backlash (play) width between command and servo of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_delay" valueReference="112" causality="parameter" variability="fixed" description="Transport delay of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="s" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch1_initial_position" valueReference="113" causality="parameter" variability="fixed" description="Position and held command of channel 1 (main-rotor collective theta_0 (HIL paper)) before the start">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch2_order" valueReference="201" causality="parameter" variability="fixed" description="Actuator dynamics of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)): 1 = first-order lag bandwidth/(s+bandwidth), 2 = second-order">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="ch2_bandwidth" valueReference="202" causality="parameter" variability="fixed" description="First-order pole of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)); 15 rad/s from the HIL paper, G = 15/(s+15)">
      <Real unit="rad/s" start="15.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_natural_frequency" valueReference="203" causality="parameter" variability="fixed" description="Second-order natural frequency of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)) (estimate)">
      <Real unit="rad/s" start="30.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_damping_ratio" valueReference="204" causality="parameter" variability="fixed" description="Second-order damping ratio of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)) (estimate)">
      <Real unit="1" start="0.7" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_position_limits_on" valueReference="205" causality="parameter" variability="fixed" description="Apply the position limits of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch2_position_min" valueReference="206" causality="parameter" variability="fixed" description="Lower position limit (end stop) of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="-0.5"/></ScalarVariable>
    <ScalarVariable name="ch2_position_max" valueReference="207" causality="parameter" variability="fixed" description="Upper position limit (end stop) of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.5"/></ScalarVariable>
    <ScalarVariable name="ch2_rate_limit_on" valueReference="208" causality="parameter" variability="fixed" description="Apply the rate limit of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch2_rate_limit" valueReference="209" causality="parameter" variability="fixed" description="Maximum slew rate of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad/s" displayUnit="deg/s" start="5.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_deadband" valueReference="210" causality="parameter" variability="fixed" description="Servo dead band of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)): position errors smaller than this are not corrected">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_hysteresis" valueReference="211" causality="parameter" variability="fixed" description="Backlash (play) width between command and servo of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_delay" valueReference="212" causality="parameter" variability="fixed" description="Transport delay of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="s" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch2_initial_position" valueReference="213" causality="parameter" variability="fixed" description="Position and held command of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper)) before the start">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch3_order" valueReference="301" causality="parameter" variability="fixed" description="Actuator dynamics of channel 3 (lateral swash-plate cyclic A1 (HIL paper)): 1 = first-order lag bandwidth/(s+bandwidth), 2 = second-order">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="ch3_bandwidth" valueReference="302" causality="parameter" variability="fixed" description="First-order pole of channel 3 (lateral swash-plate cyclic A1 (HIL paper)); 15 rad/s from the HIL paper, G = 15/(s+15)">
      <Real unit="rad/s" start="15.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_natural_frequency" valueReference="303" causality="parameter" variability="fixed" description="Second-order natural frequency of channel 3 (lateral swash-plate cyclic A1 (HIL paper)) (estimate)">
      <Real unit="rad/s" start="30.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_damping_ratio" valueReference="304" causality="parameter" variability="fixed" description="Second-order damping ratio of channel 3 (lateral swash-plate cyclic A1 (HIL paper)) (estimate)">
      <Real unit="1" start="0.7" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_position_limits_on" valueReference="305" causality="parameter" variability="fixed" description="Apply the position limits of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch3_position_min" valueReference="306" causality="parameter" variability="fixed" description="Lower position limit (end stop) of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="-0.5"/></ScalarVariable>
    <ScalarVariable name="ch3_position_max" valueReference="307" causality="parameter" variability="fixed" description="Upper position limit (end stop) of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.5"/></ScalarVariable>
    <ScalarVariable name="ch3_rate_limit_on" valueReference="308" causality="parameter" variability="fixed" description="Apply the rate limit of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch3_rate_limit" valueReference="309" causality="parameter" variability="fixed" description="Maximum slew rate of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad/s" displayUnit="deg/s" start="5.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_deadband" valueReference="310" causality="parameter" variability="fixed" description="Servo dead band of channel 3 (lateral swash-plate cyclic A1 (HIL paper)): position errors smaller than this are not corrected">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_hysteresis" valueReference="311" causality="parameter" variability="fixed" description="Backlash (play) width between command and servo of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_delay" valueReference="312" causality="parameter" variability="fixed" description="Transport delay of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="s" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch3_initial_position" valueReference="313" causality="parameter" variability="fixed" description="Position and held command of channel 3 (lateral swash-plate cyclic A1 (HIL paper)) before the start">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch4_order" valueReference="401" causality="parameter" variability="fixed" description="Actuator dynamics of channel 4 (tail-rotor collective theta_0T (HIL paper)): 1 = first-order lag bandwidth/(s+bandwidth), 2 = second-order">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="ch4_bandwidth" valueReference="402" causality="parameter" variability="fixed" description="First-order pole of channel 4 (tail-rotor collective theta_0T (HIL paper)); 15 rad/s from the HIL paper, G = 15/(s+15)">
      <Real unit="rad/s" start="15.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_natural_frequency" valueReference="403" causality="parameter" variability="fixed" description="Second-order natural frequency of channel 4 (tail-rotor collective theta_0T (HIL paper)) (estimate)">
      <Real unit="rad/s" start="30.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_damping_ratio" valueReference="404" causality="parameter" variability="fixed" description="Second-order damping ratio of channel 4 (tail-rotor collective theta_0T (HIL paper)) (estimate)">
      <Real unit="1" start="0.7" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_position_limits_on" valueReference="405" causality="parameter" variability="fixed" description="Apply the position limits of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch4_position_min" valueReference="406" causality="parameter" variability="fixed" description="Lower position limit (end stop) of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="-0.5"/></ScalarVariable>
    <ScalarVariable name="ch4_position_max" valueReference="407" causality="parameter" variability="fixed" description="Upper position limit (end stop) of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.5"/></ScalarVariable>
    <ScalarVariable name="ch4_rate_limit_on" valueReference="408" causality="parameter" variability="fixed" description="Apply the rate limit of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="ch4_rate_limit" valueReference="409" causality="parameter" variability="fixed" description="Maximum slew rate of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad/s" displayUnit="deg/s" start="5.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_deadband" valueReference="410" causality="parameter" variability="fixed" description="Servo dead band of channel 4 (tail-rotor collective theta_0T (HIL paper)): position errors smaller than this are not corrected">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_hysteresis" valueReference="411" causality="parameter" variability="fixed" description="Backlash (play) width between command and servo of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_delay" valueReference="412" causality="parameter" variability="fixed" description="Transport delay of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="s" start="0.0" min="0"/></ScalarVariable>
    <ScalarVariable name="ch4_initial_position" valueReference="413" causality="parameter" variability="fixed" description="Position and held command of channel 4 (tail-rotor collective theta_0T (HIL paper)) before the start">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch1_command" valueReference="150" causality="input" description="Commanded position of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch2_command" valueReference="250" causality="input" description="Commanded position of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch3_command" valueReference="350" causality="input" description="Commanded position of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch4_command" valueReference="450" causality="input" description="Commanded position of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="ch1_position" valueReference="160" causality="output" description="Actual position of channel 1 (main-rotor collective theta_0 (HIL paper))">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="ch1_rate" valueReference="161" causality="output" description="Actual rate of channel 1 at the communication point">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="ch2_position" valueReference="260" causality="output" description="Actual position of channel 2 (longitudinal swash-plate cyclic B1 (HIL paper))">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="ch2_rate" valueReference="261" causality="output" description="Actual rate of channel 2 at the communication point">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="ch3_position" valueReference="360" causality="output" description="Actual position of channel 3 (lateral swash-plate cyclic A1 (HIL paper))">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="ch3_rate" valueReference="361" causality="output" description="Actual rate of channel 3 at the communication point">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="ch4_position" valueReference="460" causality="output" description="Actual position of channel 4 (tail-rotor collective theta_0T (HIL paper))">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="ch4_rate" valueReference="461" causality="output" description="Actual rate of channel 4 at the communication point">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
