<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Imu"
  guid="{c71e4b93-6f2a-4d15-8e0b-3a9d52f6c8e1}"
  description="Strapdown IMU (gyros and accelerometers with bias, scale factor, white noise, bias random walk; sample rate and latency) with an AHRS"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Imu" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m/s/sqrt(s)"/>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s2/sqrt(s)"/>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s/sqrt(s)"/>
    <Unit name="rad/sqrt(s)"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="sample_period" valueReference="1" causality="parameter" variability="fixed" description="IMU sample period, 0.01 s = 100 Hz (estimate, MEMS class)">
      <Real unit="s" start="0.01" min="0"/></ScalarVariable>
    <ScalarVariable name="latency" valueReference="2" causality="parameter" variability="fixed" description="Delay from sample to delivery (estimate, MEMS class)">
      <Real unit="s" start="0.005" min="0"/></ScalarVariable>
    <ScalarVariable name="gyro_bias_sigma" valueReference="3" causality="parameter" variability="fixed" description="Standard deviation of the gyro turn-on bias, 10 deg/h (estimate, MEMS class)">
      <Real unit="rad/s" displayUnit="deg/s" start="4.8481368e-05" min="0"/></ScalarVariable>
    <ScalarVariable name="gyro_bias_random_walk" valueReference="4" causality="parameter" variability="fixed" description="Gyro bias random walk K: bias changes by K sqrt(dt) n per sample (estimate, MEMS class)">
      <Real unit="rad/s/sqrt(s)" start="1e-05" min="0"/></ScalarVariable>
    <ScalarVariable name="gyro_noise_density" valueReference="5" causality="parameter" variability="fixed" description="Gyro white-noise density N (angle random walk 0.3 deg/sqrt(h)); per-sample sigma N/sqrt(dt) (estimate, MEMS class)">
      <Real unit="rad/sqrt(s)" start="8.7266463e-05" min="0"/></ScalarVariable>
    <ScalarVariable name="gyro_scale_factor_sigma" valueReference="6" causality="parameter" variability="fixed" description="Standard deviation of the gyro scale-factor error (1000 ppm) (estimate, MEMS class)">
      <Real unit="1" start="0.001" min="0"/></ScalarVariable>
    <ScalarVariable name="accel_bias_sigma" valueReference="7" causality="parameter" variability="fixed" description="Standard deviation of the accelerometer turn-on bias (1 mg) (estimate, MEMS class)">
      <Real unit="m/s2" start="0.0098" min="0"/></ScalarVariable>
    <ScalarVariable name="accel_bias_random_walk" valueReference="8" causality="parameter" variability="fixed" description="Accelerometer bias random walk K (estimate, MEMS class)">
      <Real unit="m/s2/sqrt(s)" start="0.0001" min="0"/></ScalarVariable>
    <ScalarVariable name="accel_noise_density" valueReference="9" causality="parameter" variability="fixed" description="Accelerometer white-noise density N; per-sample sigma N/sqrt(dt) (estimate, MEMS class)">
      <Real unit="m/s/sqrt(s)" start="0.001" min="0"/></ScalarVariable>
    <ScalarVariable name="accel_scale_factor_sigma" valueReference="10" causality="parameter" variability="fixed" description="Standard deviation of the accelerometer scale-factor error (1000 ppm) (estimate, MEMS class)">
      <Real unit="1" start="0.001" min="0"/></ScalarVariable>
    <ScalarVariable name="levelling_time_constant" valueReference="11" causality="parameter" variability="fixed" description="Time constant of the AHRS accelerometer levelling (estimate, MEMS class)">
      <Real unit="s" start="10.0" min="0"/></ScalarVariable>
    <ScalarVariable name="initial_heading" valueReference="12" causality="parameter" variability="fixed" description="AHRS heading at the first sample (roll and pitch come from the accelerometers)">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <ScalarVariable name="errors_on" valueReference="13" causality="parameter" variability="fixed" description="Apply bias, scale-factor error, noise and bias walk (false: sampled, delayed truth)">
      <Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="seed" valueReference="14" causality="parameter" variability="fixed" description="Seed of the error generator (same seed, same unit and run)">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="require_aligned_steps" valueReference="15" causality="parameter" variability="fixed" description="Refuse communication steps that would move a sample or delivery off its instant (false: quantise to the step)">
      <Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="body_rate_p" valueReference="20" causality="input" description="True body angular rate, roll rate p about body x (FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/></ScalarVariable>
    <ScalarVariable name="body_rate_q" valueReference="21" causality="input" description="True body angular rate, pitch rate q about body y (FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/></ScalarVariable>
    <ScalarVariable name="body_rate_r" valueReference="22" causality="input" description="True body angular rate, yaw rate r about body z (FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/></ScalarVariable>
    <ScalarVariable name="specific_force_x" valueReference="23" causality="input" description="True specific force along body x (FRD; a stationary level unit has z = -g)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <ScalarVariable name="specific_force_y" valueReference="24" causality="input" description="True specific force along body y (FRD; a stationary level unit has z = -g)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <ScalarVariable name="specific_force_z" valueReference="25" causality="input" description="True specific force along body z (FRD; a stationary level unit has z = -g)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <ScalarVariable name="gyro_x" valueReference="30" causality="output" variability="discrete" description="Measured angular rate about body x, held between samples">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="gyro_y" valueReference="31" causality="output" variability="discrete" description="Measured angular rate about body y, held between samples">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="gyro_z" valueReference="32" causality="output" variability="discrete" description="Measured angular rate about body z, held between samples">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <ScalarVariable name="accel_x" valueReference="33" causality="output" variability="discrete" description="Measured specific force along body x, held between samples">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="accel_y" valueReference="34" causality="output" variability="discrete" description="Measured specific force along body y, held between samples">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="accel_z" valueReference="35" causality="output" variability="discrete" description="Measured specific force along body z, held between samples">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="roll" valueReference="36" causality="output" variability="discrete" description="AHRS roll angle phi (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="pitch" valueReference="37" causality="output" variability="discrete" description="AHRS pitch angle theta (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="yaw" valueReference="38" causality="output" variability="discrete" description="AHRS heading psi (Euler 3-2-1; unaided, drifts with the gyro bias)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="sample_time" valueReference="39" causality="output" variability="discrete" description="Instant the delivered sample describes">
      <Real unit="s"/></ScalarVariable>
    <ScalarVariable name="sample_count" valueReference="40" causality="output" variability="discrete" description="Number of samples delivered">
      <Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
