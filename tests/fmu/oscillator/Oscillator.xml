<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator"
  guid="{6f1d2f2e-3b8a-4d43-9a57-0c7e2a1f5b10}"
  description="Test FMU of the rotorsim export layer: mass-spring-damper m x'' + c x' + k x = F"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Oscillator" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization and other events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="1" causality="parameter" variability="fixed" description="Mass m">
      <Real unit="kg" start="2.0" min="0"/></ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="2" causality="parameter" variability="fixed" description="Spring stiffness k">
      <Real unit="N/m" start="50.0"/></ScalarVariable>
    <ScalarVariable name="damping" valueReference="3" causality="parameter" variability="tunable" description="Damping coefficient c">
      <Real unit="N.s/m" start="0.8"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed" description="Initial position">
      <Real unit="m" start="0.1"/></ScalarVariable>
    <ScalarVariable name="v0" valueReference="5" causality="parameter" variability="fixed" description="Initial velocity">
      <Real unit="m/s" start="0.0"/></ScalarVariable>
    <ScalarVariable name="use_rk4" valueReference="6" causality="parameter" variability="fixed" description="Integrate with fixed-step RK4 instead of CVODE">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="rk4_step" valueReference="7" causality="parameter" variability="fixed" description="RK4 internal step">
      <Real unit="s" start="0.001"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="8" causality="parameter" variability="fixed" description="A free-text label (exercises String variables)">
      <String start="oscillator"/></ScalarVariable>
    <ScalarVariable name="force" valueReference="10" causality="input" description="External force F">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <ScalarVariable name="position" valueReference="20" causality="output" description="Position x">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="velocity" valueReference="21" causality="output" description="Velocity x'">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="22" causality="output" description="Acceleration x''">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="energy" valueReference="23" causality="output" description="Kinetic plus spring energy">
      <Real unit="J"/></ScalarVariable>
    <ScalarVariable name="steps_taken" valueReference="24" causality="output" variability="discrete" description="Communication steps completed">
      <Integer/></ScalarVariable>
    <ScalarVariable name="moving_up" valueReference="25" causality="output" variability="discrete" description="Velocity is positive">
      <Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="9"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
