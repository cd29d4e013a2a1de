<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of SuspendedDriver.fmu (build.rs checks it and generates the value-reference table). The 14-mass driver of Tables 1-8 of Gągorowski on a suspension seat, vertical (src/models/suspended_driver/mod.rs); start values are SuspendedDriverParameters::default(). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SuspendedDriver"
  guid="{97374706-916f-543f-b216-d4fd8f1472c9}"
  description="Vehicle driver as the 14-mass model of Gagorowski (Gągorowski, Tables 1-8) on a suspension seat (spring k, damper c, cushion) on the cab floor, vertical; cab floor acceleration in, floor force and head, L3, L4, L5, pelvis and seat accelerations out"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SuspendedDriver"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    canNotUseMemoryManagementFunctions="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages returned with fmi2Discard"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error"/>
    <Category name="logStatusFatal" description="Messages returned with fmi2Fatal"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="seat_stiffness" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Seat suspension spring k between cab floor and seat frame (Gągorowski sweeps 7000 ... 24000 N/m)">
      <Real unit="N/m" start="15000" min="1"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="seat_damping" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Seat suspension damper c (Gągorowski: 980 N.s/m)">
      <Real unit="N.s/m" start="980" min="0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="seat_mass" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="Suspended seat frame mass (the SeatVehicle default)">
      <Real unit="kg" start="20" min="0.1"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="cushion_stiffness" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="Cushion spring between seat frame and pelvis (Gągorowski's M1; not printed there, assumed)">
      <Real unit="N/m" start="60000" min="1"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="cushion_damping" valueReference="14" causality="parameter" variability="fixed" initial="exact"
        description="Cushion damper between seat frame and pelvis (not printed in Gągorowski, assumed)">
      <Real unit="N.s/m" start="850" min="0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="total_mass" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Mass of the driver, Table 1 of Gągorowski (85 kg)">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="seat_static_load" valueReference="21" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Static force of the driver on the seat: weight of all masses but shins and feet">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="natural_frequency_1" valueReference="22" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 1 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="natural_frequency_2" valueReference="23" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 2 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="natural_frequency_3" valueReference="24" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 3 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="natural_frequency_4" valueReference="25" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 4 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="natural_frequency_5" valueReference="26" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 5 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="natural_frequency_6" valueReference="27" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 6 of driver and seat on a fixed floor (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="floor_az" valueReference="30" causality="input" variability="continuous"
        description="Absolute vertical acceleration of the cab floor, z up, without gravity (SeatVehicle output floor_az)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="floor_Fz" valueReference="40" causality="output" variability="continuous" initial="calculated"
        description="Force from the cab floor on seat and driver (suspension, shins and feet), z up, weight included">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="cushion_Fz" valueReference="41" causality="output" variability="continuous" initial="calculated"
        description="Force from the cushion on the pelvis, z up, static part included">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="seat_deflection" valueReference="42" causality="output" variability="continuous" initial="calculated"
        description="Suspension deflection: seat frame relative to the cab floor about its static position, up positive">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="seat_az" valueReference="43" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the seat frame, without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="pelvis_az" valueReference="44" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of pelvis and thighs (m13, with the sacrum m12)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="L5_az" valueReference="45" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of lumbar vertebra L5 (m11, with abdominal segment 5)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="L4_az" valueReference="46" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of lumbar vertebra L4 (m10, with abdominal segment 4)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="L3_az" valueReference="47" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of lumbar vertebra L3 (m9, with abdominal segment 3)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="head_az" valueReference="48" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the head (m1, with the upper torso and arms)">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="14"/> <!-- floor_Fz -->
      <Unknown index="16" dependencies=""/> <!-- cushion_Fz -->
      <Unknown index="17" dependencies=""/> <!-- seat_deflection -->
      <Unknown index="18" dependencies=""/> <!-- seat_az -->
      <Unknown index="19" dependencies=""/> <!-- pelvis_az -->
      <Unknown index="20" dependencies=""/> <!-- L5_az -->
      <Unknown index="21" dependencies=""/> <!-- L4_az -->
      <Unknown index="22" dependencies=""/> <!-- L3_az -->
      <Unknown index="23" dependencies=""/> <!-- head_az -->
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/> <!-- total_mass -->
      <Unknown index="7"/> <!-- seat_static_load -->
      <Unknown index="8"/> <!-- natural_frequency_1 -->
      <Unknown index="9"/> <!-- natural_frequency_2 -->
      <Unknown index="10"/> <!-- natural_frequency_3 -->
      <Unknown index="11"/> <!-- natural_frequency_4 -->
      <Unknown index="12"/> <!-- natural_frequency_5 -->
      <Unknown index="13"/> <!-- natural_frequency_6 -->
      <Unknown index="15"/> <!-- floor_Fz -->
      <Unknown index="16"/> <!-- cushion_Fz -->
      <Unknown index="17"/> <!-- seat_deflection -->
      <Unknown index="18"/> <!-- seat_az -->
      <Unknown index="19"/> <!-- pelvis_az -->
      <Unknown index="20"/> <!-- L5_az -->
      <Unknown index="21"/> <!-- L4_az -->
      <Unknown index="22"/> <!-- L3_az -->
      <Unknown index="23"/> <!-- head_az -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
