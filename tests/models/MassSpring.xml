<?xml version="1.0" encoding="UTF-8"?>
<!-- Test model of the FMI layer (tests/common/mod.rs): a damped mass-spring driven by a
     force, with a fault switch that makes the model panic or fail on demand. -->
<fmiModelDescription fmiVersion="2.0" modelName="MassSpring" guid="{8b8ef9bd-7dd0-5442-b8db-84b12510dd6c}"
  description="Damped mass-spring oscillator for the FMI layer tests" variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MassSpring" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true"
    canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Fault">
      <Enumeration>
        <Item name="none" value="0"/>
        <Item name="panic" value="1" description="do_step panics"/>
        <Item name="discard" value="2" description="do_step reports an invalid value"/>
        <Item name="fail" value="3" description="do_step fails"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logCalls"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="mass" valueReference="1" causality="parameter" variability="fixed" description="Mass">
      <Real unit="kg" start="1" min="0.001"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="stiffness" valueReference="2" causality="parameter" variability="tunable" description="Spring stiffness (the model refuses 0)">
      <Real unit="N/m" start="100" min="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="damping" valueReference="3" causality="parameter" variability="tunable" description="Damper">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed" description="Initial position">
      <Real unit="m" start="0.1"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="fault" valueReference="5" causality="parameter" variability="tunable" description="Fault to inject in do_step">
      <Enumeration declaredType="Fault" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="label" valueReference="6" causality="parameter" variability="fixed" description="Free text">
      <String start="spring"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="use_input_derivatives" valueReference="7" causality="parameter" variability="tunable" description="Extrapolate the force with its derivatives within a step">
      <Boolean start="true"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="natural_frequency" valueReference="100" causality="calculatedParameter" variability="tunable" initial="calculated" description="Undamped natural frequency">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="force" valueReference="200" causality="input" variability="continuous" description="Force on the mass">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Position">
      <Real unit="m"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="v" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Velocity">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="a" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Acceleration">
      <Real unit="m/s2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
