<?xml version="1.0" encoding="UTF-8"?>
<!-- Provisional model description of the packaging branch, for developing the FMU packaging
     and tests against; the authoritative file comes with the FMI layer. -->
<fmiModelDescription fmiVersion="2.0" modelName="SeatedHuman" guid="{00000000-5ea7-4ed0-8000-000000000000}"
  description="Seated human body under whole-body vibration: lumbar disc forces, seat and feet forces, head and trunk accelerations"
  generationTool="hand-written" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SeatedHuman" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true"
    maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"><BaseUnit /></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Posture">
      <Enumeration>
        <Item name="standard" value="1"/>
        <Item name="bent_forward" value="2"/>
        <Item name="relaxed" value="3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning"/>
    <Category name="logStatusError"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="body_height" valueReference="1" description="Body height BH (equations 1-4 of the seed)" causality="parameter" variability="fixed"><Real unit="m" min="1.4" max="2.1" start="1.742"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="body_mass" valueReference="2" description="Body mass BM (equations 1-4 of the seed)" causality="parameter" variability="fixed"><Real unit="kg" min="30" max="250" start="74.97"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="posture" valueReference="3" description="Posture: standard=1, bent_forward=2, relaxed=3" causality="parameter" variability="fixed"><Enumeration declaredType="Posture" start="1"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="feet_on_seat" valueReference="4" description="true: footrest moves with the seat (floor inputs unused); false: feet follow the floor inputs" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="head_neck_axial_stiffness" valueReference="10" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="120000"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="head_neck_torsional_stiffness" valueReference="11" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N.m/rad" start="1200"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="neck_torso_axial_stiffness" valueReference="12" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="120000"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="neck_torso_torsional_stiffness" valueReference="13" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N.m/rad" start="1200"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="torso_upper_arm_axial_stiffness" valueReference="14" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="66650"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="torso_upper_arm_perpendicular_stiffness" valueReference="15" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="75740"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="torso_forearm_contact_stiffness" valueReference="16" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="100000"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="torso_L3_disc_axial_stiffness" valueReference="17" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="266000"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="torso_L3_disc_perpendicular_stiffness" valueReference="18" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="66000"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="torso_L3_posterior_stiffness" valueReference="19" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="12800"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="lumbar_disc_axial_stiffness" valueReference="20" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="800000"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="lumbar_disc_perpendicular_stiffness" valueReference="21" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="200000"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="lumbar_posterior_stiffness" valueReference="22" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="38000"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="back_muscle_stiffness" valueReference="23" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="10000"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="viscera_torso_axial_stiffness" valueReference="24" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="32000"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="viscera_torso_perpendicular_stiffness" valueReference="25" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="22000"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="viscera_internal_axial_stiffness" valueReference="26" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="32000"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="viscera_internal_perpendicular_stiffness" valueReference="27" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="22000"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="viscera_spine_axial_stiffness" valueReference="28" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="22000"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="viscera_spine_perpendicular_stiffness" valueReference="29" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="1000"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="viscera_pelvis_axial_stiffness" valueReference="30" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="32000"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="viscera_pelvis_perpendicular_stiffness" valueReference="31" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="22000"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="pelvis_seat_axial_stiffness" valueReference="32" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="64000"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="pelvis_seat_perpendicular_stiffness" valueReference="33" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N/m" start="132000"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="pelvis_seat_torsional_stiffness" valueReference="34" description="Stiffness, seed Table 2" causality="parameter" variability="tunable"><Real unit="N.m/rad" start="147.4"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="damping_ratio_mode1" valueReference="40" description="Modal damping ratio of mode 1, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.1"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="damping_ratio_mode2" valueReference="41" description="Modal damping ratio of mode 2, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.35"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="damping_ratio_mode3" valueReference="42" description="Modal damping ratio of mode 3, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.26"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="damping_ratio_mode4" valueReference="43" description="Modal damping ratio of mode 4, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.2"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="damping_ratio_mode5" valueReference="44" description="Modal damping ratio of mode 5, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.05"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="damping_ratio_mode6" valueReference="45" description="Modal damping ratio of mode 6, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.1"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="damping_ratio_mode7" valueReference="46" description="Modal damping ratio of mode 7, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.1"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="damping_ratio_mode8" valueReference="47" description="Modal damping ratio of mode 8, seed Table 3" causality="parameter" variability="tunable"><Real unit="1" start="0.15"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="damping_ratio_higher_modes" valueReference="48" description="Modal damping ratio of the modes above mode 8" causality="parameter" variability="tunable"><Real unit="1" start="0.15"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="static_force_standard" valueReference="50" description="Static muscle force F0, standard posture (Table 4)" causality="parameter" variability="tunable"><Real unit="N" start="218"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="static_moment_standard" valueReference="51" description="Static pelvis moment M0, standard posture (Table 4)" causality="parameter" variability="tunable"><Real unit="N.m" start="9"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="static_force_bent_forward" valueReference="52" description="F0, bent forward" causality="parameter" variability="tunable"><Real unit="N" start="605"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="static_moment_bent_forward" valueReference="53" description="M0, bent forward" causality="parameter" variability="tunable"><Real unit="N.m" start="45"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="static_force_relaxed" valueReference="54" description="F0, relaxed" causality="parameter" variability="tunable"><Real unit="N" start="317"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="static_moment_relaxed" valueReference="55" description="M0, relaxed" causality="parameter" variability="tunable"><Real unit="N.m" start="10"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="total_mass" valueReference="100" description="kg" causality="calculatedParameter" variability="fixed" initial="calculated"><Real /></ScalarVariable>
    <!-- 46 --><ScalarVariable name="L3L4_Fc_static" valueReference="101" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 47 --><ScalarVariable name="L3L4_Fs_static" valueReference="102" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 48 --><ScalarVariable name="L4L5_Fc_static" valueReference="103" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 49 --><ScalarVariable name="L4L5_Fs_static" valueReference="104" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 50 --><ScalarVariable name="L5S1_Fc_static" valueReference="105" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 51 --><ScalarVariable name="L5S1_Fs_static" valueReference="106" description="N" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 52 --><ScalarVariable name="mode1_f" valueReference="111" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 53 --><ScalarVariable name="mode2_f" valueReference="112" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 54 --><ScalarVariable name="mode3_f" valueReference="113" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 55 --><ScalarVariable name="mode4_f" valueReference="114" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 56 --><ScalarVariable name="mode5_f" valueReference="115" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 57 --><ScalarVariable name="mode6_f" valueReference="116" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 58 --><ScalarVariable name="mode7_f" valueReference="117" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 59 --><ScalarVariable name="mode8_f" valueReference="118" description="Hz" causality="calculatedParameter" variability="tunable" initial="calculated"><Real /></ScalarVariable>
    <!-- 60 --><ScalarVariable name="seat_ax" valueReference="200" description="Seat pan acceleration, absolute, x forward" causality="input" variability="continuous"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="seat_az" valueReference="201" description="Seat pan acceleration, absolute, z up, without gravity" causality="input" variability="continuous"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="floor_ax" valueReference="202" description="Floor (footrest) acceleration, absolute, x forward" causality="input" variability="continuous"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="floor_az" valueReference="203" description="Floor (footrest) acceleration, absolute, z up, without gravity" causality="input" variability="continuous"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="L3L4_Fc" valueReference="300" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 65 --><ScalarVariable name="L3L4_Fs" valueReference="301" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 66 --><ScalarVariable name="L4L5_Fc" valueReference="302" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 67 --><ScalarVariable name="L4L5_Fs" valueReference="303" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 68 --><ScalarVariable name="L5S1_Fc" valueReference="304" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 69 --><ScalarVariable name="L5S1_Fs" valueReference="305" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 70 --><ScalarVariable name="seat_Fx" valueReference="306" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 71 --><ScalarVariable name="seat_Fz" valueReference="307" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 72 --><ScalarVariable name="feet_Fx" valueReference="308" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 73 --><ScalarVariable name="feet_Fz" valueReference="309" description="N" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 74 --><ScalarVariable name="head_ax" valueReference="310" description="m/s2" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 75 --><ScalarVariable name="head_az" valueReference="311" description="m/s2" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 76 --><ScalarVariable name="pelvis_az" valueReference="312" description="m/s2" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
    <!-- 77 --><ScalarVariable name="torso_az" valueReference="313" description="m/s2" causality="output" variability="continuous" initial="calculated"><Real /></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies="60 61 62 63" dependenciesKind="constant constant constant constant"/>
      <Unknown index="73" dependencies="60 61 62 63" dependenciesKind="constant constant constant constant"/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies="60 61 62 63" dependenciesKind="constant constant constant constant"/>
      <Unknown index="77" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
