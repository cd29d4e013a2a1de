<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of SeatedHuman.fmu.
     build.rs checks it and generates the Rust value-reference table from it.
     The guid is a hash of the variable list: build.rs prints the new one when it changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SeatedHuman"
  guid="{68d30ddd-8181-53a8-b560-66b20c6aefad}"
  description="Seated human body under whole-body vibration: 2-D sagittal multibody model with lumbar spine L3-L5 and viscera; lumbar disc forces, seat and feet forces, head and trunk accelerations"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SeatedHuman"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    canNotUseMemoryManagementFunctions="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Posture" description="Sitting posture of Table 1 of Pankoke et al.">
      <Enumeration>
        <Item name="standard" value="1" description="Erect torso, arms folded in front of the chest"/>
        <Item name="bent_forward" value="2" description="Bent forward, typical for crane operators"/>
        <Item name="relaxed" value="3" description="Relaxed, hands on a steering wheel, typical for truck drivers"/>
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
    <!-- 1 --><ScalarVariable name="body_height" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Body height BH of the subject; scales segment lengths (equations 1-4 of Pankoke et al.)">
      <Real unit="m" start="1.742" min="1.4" max="2.1"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="body_mass" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="Body mass BM of the subject; scales segment masses and inertias (equations 1-4 of Pankoke et al.)">
      <Real unit="kg" start="74.97" min="30" max="250"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="posture" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="Sitting posture (Table 1 of Pankoke et al.): 1 standard, 2 bent forward, 3 relaxed">
      <Enumeration declaredType="Posture" start="1"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="feet_on_seat" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="true: the footrest moves with the seat (seed rig), floor inputs unused; false: the feet follow floor_ax/floor_az">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="head_neck_axial_stiffness" valueReference="10" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness head-neck (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="120000" min="0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="head_neck_torsional_stiffness" valueReference="11" causality="parameter" variability="tunable" initial="exact"
        description="Torsional stiffness head-neck (Table 2 of Pankoke et al.)">
      <Real unit="N.m/rad" start="1200" min="0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="neck_torso_axial_stiffness" valueReference="12" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness neck-upper torso (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="120000" min="0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="neck_torso_torsional_stiffness" valueReference="13" causality="parameter" variability="tunable" initial="exact"
        description="Torsional stiffness neck-upper torso (Table 2 of Pankoke et al.)">
      <Real unit="N.m/rad" start="1200" min="0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="torso_upper_arm_axial_stiffness" valueReference="14" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness upper torso-upper arm (shoulder) (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="66650" min="0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="torso_upper_arm_perpendicular_stiffness" valueReference="15" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness upper torso-upper arm (shoulder) (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="75740" min="0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="torso_forearm_contact_stiffness" valueReference="16" causality="parameter" variability="tunable" initial="exact"
        description="Contact stiffness forearm-torso contact of the folded arms (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="100000" min="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="torso_L3_disc_axial_stiffness" valueReference="17" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness upper torso-L3 disc (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="266000" min="0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="torso_L3_disc_perpendicular_stiffness" valueReference="18" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness upper torso-L3 disc (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="66000" min="0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="torso_L3_posterior_stiffness" valueReference="19" causality="parameter" variability="tunable" initial="exact"
        description="Linear stiffness upper torso-L3 posterior elements (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="12800" min="0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="lumbar_disc_axial_stiffness" valueReference="20" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness lumbar discs L3/L4, L4/L5, L5/S1 (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="800000" min="0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="lumbar_disc_perpendicular_stiffness" valueReference="21" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness lumbar discs L3/L4, L4/L5, L5/S1 (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="lumbar_posterior_stiffness" valueReference="22" causality="parameter" variability="tunable" initial="exact"
        description="Linear stiffness lumbar posterior elements (between spinous-process tips) (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="38000" min="0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="back_muscle_stiffness" valueReference="23" causality="parameter" variability="tunable" initial="exact"
        description="Linear stiffness back muscles (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="viscera_torso_axial_stiffness" valueReference="24" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness viscera-upper torso (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="32000" min="0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="viscera_torso_perpendicular_stiffness" valueReference="25" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness viscera-upper torso (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="22000" min="0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="viscera_internal_axial_stiffness" valueReference="26" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness between the viscera masses (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="32000" min="0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="viscera_internal_perpendicular_stiffness" valueReference="27" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness between the viscera masses (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="22000" min="0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="viscera_spine_axial_stiffness" valueReference="28" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness viscera-lumbar spine (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="22000" min="0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="viscera_spine_perpendicular_stiffness" valueReference="29" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness viscera-lumbar spine (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="1000" min="0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="viscera_pelvis_axial_stiffness" valueReference="30" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness viscera-pelvis (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="32000" min="0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="viscera_pelvis_perpendicular_stiffness" valueReference="31" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness viscera-pelvis (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="22000" min="0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="pelvis_seat_axial_stiffness" valueReference="32" causality="parameter" variability="tunable" initial="exact"
        description="Axial stiffness pelvis-seat (buttocks) (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="64000" min="0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="pelvis_seat_perpendicular_stiffness" valueReference="33" causality="parameter" variability="tunable" initial="exact"
        description="Perpendicular (shear) stiffness pelvis-seat (buttocks) (Table 2 of Pankoke et al.)">
      <Real unit="N/m" start="132000" min="0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="pelvis_seat_torsional_stiffness" valueReference="34" causality="parameter" variability="tunable" initial="exact"
        description="Torsional stiffness pelvis-seat (buttocks) (Table 2 of Pankoke et al.)">
      <Real unit="N.m/rad" start="147.4" min="0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="damping_ratio_mode1" valueReference="40" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 1 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.1" min="0" max="2"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="damping_ratio_mode2" valueReference="41" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 2 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.35" min="0" max="2"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="damping_ratio_mode3" valueReference="42" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 3 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.26" min="0" max="2"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="damping_ratio_mode4" valueReference="43" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 4 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.2" min="0" max="2"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="damping_ratio_mode5" valueReference="44" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 5 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.05" min="0" max="2"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="damping_ratio_mode6" valueReference="45" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 6 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.1" min="0" max="2"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="damping_ratio_mode7" valueReference="46" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 7 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.1" min="0" max="2"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="damping_ratio_mode8" valueReference="47" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio of natural mode 8 (Table 3 of Pankoke et al.)">
      <Real unit="1" start="0.15" min="0" max="2"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="damping_ratio_higher_modes" valueReference="48" causality="parameter" variability="tunable" initial="exact"
        description="Modal damping ratio assigned to every mode above mode 8">
      <Real unit="1" start="0.15" min="0" max="2"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="static_force_standard" valueReference="50" causality="parameter" variability="tunable" initial="exact"
        description="Static back-muscle force F0, standard posture (Table 4 of Pankoke et al.)">
      <Real unit="N" start="218" min="0"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="static_moment_standard" valueReference="51" causality="parameter" variability="tunable" initial="exact"
        description="Static pelvis moment M0, standard posture (Table 4 of Pankoke et al.)">
      <Real unit="N.m" start="9"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="static_force_bent_forward" valueReference="52" causality="parameter" variability="tunable" initial="exact"
        description="Static back-muscle force F0, bent-forward posture (Table 4 of Pankoke et al.)">
      <Real unit="N" start="605" min="0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="static_moment_bent_forward" valueReference="53" causality="parameter" variability="tunable" initial="exact"
        description="Static pelvis moment M0, bent-forward posture (Table 4 of Pankoke et al.)">
      <Real unit="N.m" start="45"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="static_force_relaxed" valueReference="54" causality="parameter" variability="tunable" initial="exact"
        description="Static back-muscle force F0, relaxed posture (Table 4 of Pankoke et al.)">
      <Real unit="N" start="317" min="0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="static_moment_relaxed" valueReference="55" causality="parameter" variability="tunable" initial="exact"
        description="Static pelvis moment M0, relaxed posture (Table 4 of Pankoke et al.)">
      <Real unit="N.m" start="10"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="total_mass" valueReference="100" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Total body mass of the model after scaling">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="L3L4_Fc_static" valueReference="101" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) compression force in disc L3/L4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="L3L4_Fs_static" valueReference="102" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) anterior shear force in disc L3/L4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="L4L5_Fc_static" valueReference="103" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) compression force in disc L4/L5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="L4L5_Fs_static" valueReference="104" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) anterior shear force in disc L4/L5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="L5S1_Fc_static" valueReference="105" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) compression force in disc L5/S1">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="L5S1_Fs_static" valueReference="106" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Static (gravity and muscle preload) anterior shear force in disc L5/S1">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="mode1_f" valueReference="111" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 1">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="mode2_f" valueReference="112" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 2">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="mode3_f" valueReference="113" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 3">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="mode4_f" valueReference="114" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 4">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="mode5_f" valueReference="115" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 5">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="mode6_f" valueReference="116" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 6">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="mode7_f" valueReference="117" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 7">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="mode8_f" valueReference="118" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 8">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="seat_ax" valueReference="200" causality="input" variability="continuous"
        description="Absolute seat-pan acceleration, x forward">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="seat_az" valueReference="201" causality="input" variability="continuous"
        description="Absolute seat-pan acceleration, z up">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="floor_ax" valueReference="202" causality="input" variability="continuous"
        description="Absolute floor (footrest) acceleration, x forward; used when feet_on_seat = false">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="floor_az" valueReference="203" causality="input" variability="continuous"
        description="Absolute floor (footrest) acceleration, z up; used when feet_on_seat = false">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="L3L4_Fc" valueReference="300" causality="output" variability="continuous" initial="calculated"
        description="Total (static + dynamic) compression force in disc L3/L4, compression positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="L3L4_Fs" valueReference="301" causality="output" variability="continuous" initial="calculated"
        description="Total shear force in disc L3/L4, anterior shear of the upper vertebra positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="L4L5_Fc" valueReference="302" causality="output" variability="continuous" initial="calculated"
        description="Total compression force in disc L4/L5, compression positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="L4L5_Fs" valueReference="303" causality="output" variability="continuous" initial="calculated"
        description="Total shear force in disc L4/L5, anterior shear of the upper vertebra positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="L5S1_Fc" valueReference="304" causality="output" variability="continuous" initial="calculated"
        description="Total compression force in disc L5/S1, compression positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="L5S1_Fs" valueReference="305" causality="output" variability="continuous" initial="calculated"
        description="Total shear force in disc L5/S1, anterior shear of the upper vertebra positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="seat_Fx" valueReference="306" causality="output" variability="continuous" initial="calculated"
        description="Force from the seat on the body, x forward">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="seat_Fz" valueReference="307" causality="output" variability="continuous" initial="calculated"
        description="Force from the seat on the body, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="feet_Fx" valueReference="308" causality="output" variability="continuous" initial="calculated"
        description="Force from the footrest on the feet, x forward">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="feet_Fz" valueReference="309" causality="output" variability="continuous" initial="calculated"
        description="Force from the footrest on the feet, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="head_ax" valueReference="310" causality="output" variability="continuous" initial="calculated"
        description="Absolute head acceleration, x forward">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="head_az" valueReference="311" causality="output" variability="continuous" initial="calculated"
        description="Absolute head acceleration, z up">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="pelvis_az" valueReference="312" causality="output" variability="continuous" initial="calculated"
        description="Absolute pelvis acceleration, z up">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="torso_az" valueReference="313" causality="output" variability="continuous" initial="calculated"
        description="Absolute upper-torso acceleration, z up">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="parameter_file" valueReference="60" causality="parameter" variability="fixed" initial="exact"
        description="JSON parameter file (e.g. calibrated.json of seated-human calibrate); relative names are resolved against the FMU's resources folder. When given, it sets every parameter and the parameters read back its values; a parameter set to neither the file's value nor its start value is refused (both named)">
      <String start=""/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="disc_damping" valueReference="61" causality="parameter" variability="fixed" initial="exact"
        description="Viscous dashpot in parallel with each lumbar disc (discrete, non-proportional damping; 0 = absent, as in Pankoke et al.)">
      <Real unit="N.s/m" start="0" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="support_contact_stiffness" valueReference="62" causality="parameter" variability="fixed" initial="exact"
        description="Backrest or hand contact: isotropic spring from the torso to the seat frame (0 = absent, as in Pankoke et al.); its force closes through feet_*">
      <Real unit="N/m" start="0" min="0" max="1e8"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="cushion_stiffness" valueReference="63" causality="parameter" variability="fixed" initial="exact"
        description="Seat cushion under the pelvis: spring in series with the pelvis-seat tissue, parallel to cushion_damping (0 = absent: rigid seat, as in Pankoke et al.); static forces unchanged">
      <Real unit="N/m" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="cushion_damping" valueReference="64" causality="parameter" variability="fixed" initial="exact"
        description="Damper of the seat cushion, parallel to cushion_stiffness (must be positive when the cushion is present)">
      <Real unit="N.s/m" start="0" min="0" max="1e7"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="cushion_mass" valueReference="66" causality="parameter" variability="fixed" initial="exact"
        description="Moving mass of the seat cushion top (plate/foam layer between cushion_stiffness/cushion_damping and the pelvis-seat tissue; 0 = massless top); needs cushion_stiffness &gt; 0. It is above the force plate: seat_Fz includes its inertia and, statically, its weight; the body's static forces are unchanged">
      <Real unit="kg" start="0" min="0" max="5"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="pelvis_tissue_softening" valueReference="65" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude-dependent pelvis-seat tissue: axial force k*e*s(e) in the dynamic deflection e, s = 1/(1+b|e|) for b &gt; 0 (softening with vibration magnitude), 1+|b||e| for b &lt; 0 (hardening); 0 = linear, as in Pankoke et al.">
      <Real unit="1/m" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="64" dependencies=""/> <!-- L3L4_Fc -->
      <Unknown index="65" dependencies=""/> <!-- L3L4_Fs -->
      <Unknown index="66" dependencies=""/> <!-- L4L5_Fc -->
      <Unknown index="67" dependencies=""/> <!-- L4L5_Fs -->
      <Unknown index="68" dependencies=""/> <!-- L5S1_Fc -->
      <Unknown index="69" dependencies=""/> <!-- L5S1_Fs -->
      <Unknown index="70" dependencies=""/> <!-- seat_Fx -->
      <Unknown index="71" dependencies=""/> <!-- seat_Fz -->
      <Unknown index="72" dependencies="60 61 62 63"/> <!-- feet_Fx -->
      <Unknown index="73" dependencies="60 61 62 63"/> <!-- feet_Fz -->
      <Unknown index="74" dependencies=""/> <!-- head_ax -->
      <Unknown index="75" dependencies=""/> <!-- head_az -->
      <Unknown index="76" dependencies="60 61 62 63"/> <!-- pelvis_az -->
      <Unknown index="77" dependencies=""/> <!-- torso_az -->
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45"/> <!-- total_mass -->
      <Unknown index="46"/> <!-- L3L4_Fc_static -->
      <Unknown index="47"/> <!-- L3L4_Fs_static -->
      <Unknown index="48"/> <!-- L4L5_Fc_static -->
      <Unknown index="49"/> <!-- L4L5_Fs_static -->
      <Unknown index="50"/> <!-- L5S1_Fc_static -->
      <Unknown index="51"/> <!-- L5S1_Fs_static -->
      <Unknown index="52"/> <!-- mode1_f -->
      <Unknown index="53"/> <!-- mode2_f -->
      <Unknown index="54"/> <!-- mode3_f -->
      <Unknown index="55"/> <!-- mode4_f -->
      <Unknown index="56"/> <!-- mode5_f -->
      <Unknown index="57"/> <!-- mode6_f -->
      <Unknown index="58"/> <!-- mode7_f -->
      <Unknown index="59"/> <!-- mode8_f -->
      <Unknown index="64"/> <!-- L3L4_Fc -->
      <Unknown index="65"/> <!-- L3L4_Fs -->
      <Unknown index="66"/> <!-- L4L5_Fc -->
      <Unknown index="67"/> <!-- L4L5_Fs -->
      <Unknown index="68"/> <!-- L5S1_Fc -->
      <Unknown index="69"/> <!-- L5S1_Fs -->
      <Unknown index="70"/> <!-- seat_Fx -->
      <Unknown index="71"/> <!-- seat_Fz -->
      <Unknown index="72"/> <!-- feet_Fx -->
      <Unknown index="73"/> <!-- feet_Fz -->
      <Unknown index="74"/> <!-- head_ax -->
      <Unknown index="75"/> <!-- head_az -->
      <Unknown index="76"/> <!-- pelvis_az -->
      <Unknown index="77"/> <!-- torso_az -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
