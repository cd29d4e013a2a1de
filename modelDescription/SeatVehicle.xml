<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of SeatVehicle.fmu.
     build.rs checks it and generates the Rust value-reference table from it.
     Outputs carry the names of SeatedHuman's inputs and inputs the names of its outputs,
     so a master connects the two FMUs by name. No output depends directly on an input:
     accelerations at the end of a step use the occupant forces the step was taken with
     (see src/models/seat_vehicle/mod.rs), which keeps the coupled loop free of algebraic loops. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SeatVehicle"
  guid="{370705ad-ff3a-5f4d-9516-b62fbf2ee6b5}"
  description="Half-car on an ISO 8608 random road with a cab on mounts and a suspension seat with end stops; seat and floor accelerations out, occupant seat and feet forces in"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SeatVehicle"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    canNotUseMemoryManagementFunctions="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="RoadClass" description="ISO 8608 road roughness class">
      <Enumeration>
        <Item name="smooth" value="0" description="No random roughness (bump only)"/>
        <Item name="A" value="1" description="Gd(n0) = 16e-6 m^3"/>
        <Item name="B" value="2" description="Gd(n0) = 64e-6 m^3"/>
        <Item name="C" value="3" description="Gd(n0) = 256e-6 m^3"/>
        <Item name="D" value="4" description="Gd(n0) = 1024e-6 m^3"/>
        <Item name="E" value="5" description="Gd(n0) = 4096e-6 m^3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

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
    <!-- 1 --><ScalarVariable name="speed" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Constant forward speed of the vehicle over the road">
      <Real unit="m/s" start="15" min="0.1" max="60"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="road_class" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="ISO 8608 road class (0 smooth, 1 A ... 5 E): Gd(n0) = 16e-6 * 4^(class-1) m^3, n0 = 0.1 cycles/m">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="road_seed" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="Seed of the random phases of the road profile (same seed, same road)">
      <Integer start="1" min="0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="bump_height" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="Height of a single cosine bump on the road (negative: pothole); 0: none">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="bump_length" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="Length of the bump along the road">
      <Real unit="m" start="0.5" min="0.01"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="bump_position" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="Road position where the bump starts (the rear axle is at 0 at time 0)">
      <Real unit="m" start="30" min="0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="seat_stiffness" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Seat suspension spring k (Gągorowski sweeps 7000 ... 24000 N/m)">
      <Real unit="N/m" start="15000" min="1"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="seat_damping" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Seat suspension damper c (Gągorowski: 980 N.s/m)">
      <Real unit="N.s/m" start="980" min="0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="seat_mass" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="Suspended mass of the seat (cushion frame and upper linkage)">
      <Real unit="kg" start="20" min="0.1"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="seat_travel" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="Free suspension travel either side of mid-ride; beyond it the end stops act">
      <Real unit="m" start="0.05" min="0.001"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="seat_stop_stiffness" valueReference="14" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness of the rubber end stops, acting beyond +/- seat_travel">
      <Real unit="N/m" start="500000" min="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="seat_static_load" valueReference="15" causality="parameter" variability="fixed" initial="exact"
        description="Static occupant force on the seat (the occupant's static seat_Fz); the suspension is levelled to mid-ride for it">
      <Real unit="N" start="567.5"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="feet_static_load" valueReference="16" causality="parameter" variability="fixed" initial="exact"
        description="Static occupant force on the floor (the occupant's static feet_Fz)">
      <Real unit="N" start="167.7"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="feet_on_seat" valueReference="17" causality="parameter" variability="fixed" initial="exact"
        description="true: the footrest is on the suspended seat (feet forces act on the seat); false: on the cab floor">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="cab_mass" valueReference="20" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the cab on its mounts">
      <Real unit="kg" start="300" min="1"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="cab_stiffness" valueReference="21" causality="parameter" variability="fixed" initial="exact"
        description="Vertical stiffness of the cab mounts">
      <Real unit="N/m" start="75000" min="1"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="cab_damping" valueReference="22" causality="parameter" variability="fixed" initial="exact"
        description="Vertical damping of the cab mounts">
      <Real unit="N.s/m" start="3000" min="0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="cab_position" valueReference="23" causality="parameter" variability="fixed" initial="exact"
        description="Position of the cab mounts ahead of the chassis centre of gravity">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="cab_floor_height" valueReference="24" causality="parameter" variability="fixed" initial="exact"
        description="Height of the cab floor and seat above the chassis pitch axis (fore-aft motion from pitch)">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="chassis_mass" valueReference="30" causality="parameter" variability="fixed" initial="exact"
        description="Sprung mass of the chassis (half-car)">
      <Real unit="kg" start="8000" min="1"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="chassis_pitch_inertia" valueReference="31" causality="parameter" variability="fixed" initial="exact"
        description="Pitch moment of inertia of the chassis about its centre of gravity">
      <Real unit="kg.m2" start="40000" min="1"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="front_axle_distance" valueReference="32" causality="parameter" variability="fixed" initial="exact"
        description="Distance of the front axle ahead of the centre of gravity">
      <Real unit="m" start="2" min="0.1"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="rear_axle_distance" valueReference="33" causality="parameter" variability="fixed" initial="exact"
        description="Distance of the rear axle behind the centre of gravity">
      <Real unit="m" start="2.5" min="0.1"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="suspension_stiffness" valueReference="34" causality="parameter" variability="fixed" initial="exact"
        description="Axle suspension stiffness, per axle">
      <Real unit="N/m" start="300000" min="1"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="suspension_damping" valueReference="35" causality="parameter" variability="fixed" initial="exact"
        description="Axle suspension damping, per axle">
      <Real unit="N.s/m" start="20000" min="0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="wheel_mass" valueReference="36" causality="parameter" variability="fixed" initial="exact"
        description="Unsprung mass per axle">
      <Real unit="kg" start="600" min="1"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="tyre_stiffness" valueReference="37" causality="parameter" variability="fixed" initial="exact"
        description="Tyre vertical stiffness per axle (point contact, always in contact)">
      <Real unit="N/m" start="2000000" min="1"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="tyre_damping" valueReference="38" causality="parameter" variability="fixed" initial="exact"
        description="Tyre vertical damping per axle">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="integration_step" valueReference="39" causality="parameter" variability="fixed" initial="exact"
        description="Largest RK4 sub-step inside a communication step (the end stops make the model nonlinear)">
      <Real unit="s" start="0.00025" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="road_gd_n0" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Gd(n0) of the road class, displacement PSD at n0 = 0.1 cycles/m">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="seat_natural_frequency" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="sqrt(k / (seat_mass + seat_static_load / 9.81)) / 2 pi, the seat on a rigid occupant">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="seat_Fx" valueReference="50" causality="input" variability="continuous"
        description="Force from the seat on the occupant, x forward (SeatedHuman output seat_Fx); the occupant acts on the seat with the opposite sign">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="seat_Fz" valueReference="51" causality="input" variability="continuous"
        description="Force from the seat on the occupant, z up, static part included (SeatedHuman output seat_Fz)">
      <Real unit="N" start="567.5"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="feet_Fx" valueReference="52" causality="input" variability="continuous"
        description="Force from the footrest on the occupant, x forward (SeatedHuman output feet_Fx)">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="feet_Fz" valueReference="53" causality="input" variability="continuous"
        description="Force from the footrest on the occupant, z up, static part included (SeatedHuman output feet_Fz)">
      <Real unit="N" start="167.7"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="seat_ax" valueReference="60" causality="output" variability="continuous" initial="calculated"
        description="Absolute seat-pan acceleration, x forward, without gravity (SeatedHuman input seat_ax)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="seat_az" valueReference="61" causality="output" variability="continuous" initial="calculated"
        description="Absolute seat-pan acceleration, z up, without gravity (SeatedHuman input seat_az)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="floor_ax" valueReference="62" causality="output" variability="continuous" initial="calculated"
        description="Absolute cab-floor acceleration, x forward (SeatedHuman input floor_ax)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="floor_az" valueReference="63" causality="output" variability="continuous" initial="calculated"
        description="Absolute cab-floor acceleration, z up (SeatedHuman input floor_az)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="seat_deflection" valueReference="64" causality="output" variability="continuous" initial="calculated"
        description="Seat suspension deflection from mid-ride, extension positive">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="road_front_z" valueReference="65" causality="output" variability="continuous" initial="calculated"
        description="Road height under the front axle">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies=""/> <!-- seat_ax -->
      <Unknown index="37" dependencies=""/> <!-- seat_az -->
      <Unknown index="38" dependencies=""/> <!-- floor_ax -->
      <Unknown index="39" dependencies=""/> <!-- floor_az -->
      <Unknown index="40" dependencies=""/> <!-- seat_deflection -->
      <Unknown index="41" dependencies=""/> <!-- road_front_z -->
    </Outputs>
    <InitialUnknowns>
      <!-- In initialization mode the outputs are those of the static equilibrium under
           seat_static_load/feet_static_load: they depend on the parameters (1-29) and on no
           input, so a master that solves the initial exchange (OMSimulator) finds no
           algebraic loop with the occupant's feet forces, which depend on floor_az. -->
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- road_gd_n0 -->
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- seat_natural_frequency -->
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- seat_ax -->
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- seat_az -->
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- floor_ax -->
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- floor_az -->
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- seat_deflection -->
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/> <!-- road_front_z -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
