<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of SemiSupineHuman.fmu.
     build.rs checks it and generates the Rust value-reference table from it.
     The guid is a hash of the variable list: build.rs prints the new one when it changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SemiSupineHuman"
  guid="{ee72ff0a-126c-59b7-8164-bdad5f1889a3}"
  description="Semi-supine human body under vertical (and fore-aft) support vibration: linear 15-DOF sagittal model of five segments on tissue springs (Govindan et al.); support forces, tissue forces under each segment, segment accelerations"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SemiSupineHuman"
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
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="LeverArmUnit" description="Unit of the Table 1 lever arms in the equations of motion (Govindan et al.)">
      <Enumeration>
        <Item name="millimetre" value="1" description="As the paper computed its results: I, kr and cr act multiplied by 1e-6 in SI"/>
        <Item name="metre" value="2" description="Table values read as SI throughout"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="GeometryReading" description="Signs of the Table 1 coordinates (Govindan et al.; the printed table lost every minus sign)">
      <Enumeration>
        <Item name="posture" value="1" description="Signs from the semi-supine posture: head and torso opposite the legs across the lumbar joint, torso and pelvis contacts below the spine"/>
        <Item name="all_positive" value="2" description="Every coordinate positive as printed: the lower legs lie over the abdomen"/>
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
    <!-- 1 --><ScalarVariable name="lever_arm_unit" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Unit in which the Table 1 lever arms meet Tables 2-4: 1 millimetre (as the paper computed its results; I, kr, cr act x 1e-6 in SI), 2 metre (tables read as SI)">
      <Enumeration declaredType="LeverArmUnit" start="1"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="mass_head" valueReference="10" causality="parameter" variability="tunable" initial="exact"
        description="Mass of the head-neck segment; Table 2 of Govindan et al. m1">
      <Real unit="kg" start="5.693" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="mass_torso" valueReference="11" causality="parameter" variability="tunable" initial="exact"
        description="Mass of the torso-arms segment; Table 2 of Govindan et al. m2">
      <Real unit="kg" start="26.858" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="mass_pelvis" valueReference="12" causality="parameter" variability="tunable" initial="exact"
        description="Mass of the pelvis segment; Table 2 of Govindan et al. m3">
      <Real unit="kg" start="11.302" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="mass_thighs" valueReference="13" causality="parameter" variability="tunable" initial="exact"
        description="Mass of the thighs segment; Table 2 of Govindan et al. m4">
      <Real unit="kg" start="18.193" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="mass_legs" valueReference="14" causality="parameter" variability="tunable" initial="exact"
        description="Mass of the legs segment; Table 2 of Govindan et al. m5">
      <Real unit="kg" start="4.352" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="inertia_head" valueReference="20" causality="parameter" variability="tunable" initial="exact"
        description="Pitch moment of inertia of the head-neck segment about its centre of gravity (Table 2 value; see lever_arm_unit); Table 2 of Govindan et al. I1">
      <Real unit="kg.m2" start="1.352" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="inertia_torso" valueReference="21" causality="parameter" variability="tunable" initial="exact"
        description="Pitch moment of inertia of the torso-arms segment about its centre of gravity (Table 2 value; see lever_arm_unit); Table 2 of Govindan et al. I2">
      <Real unit="kg.m2" start="1.03" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="inertia_pelvis" valueReference="22" causality="parameter" variability="tunable" initial="exact"
        description="Pitch moment of inertia of the pelvis segment about its centre of gravity (Table 2 value; see lever_arm_unit); Table 2 of Govindan et al. I3">
      <Real unit="kg.m2" start="0.977" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="inertia_thighs" valueReference="23" causality="parameter" variability="tunable" initial="exact"
        description="Pitch moment of inertia of the thighs segment about its centre of gravity (Table 2 value; see lever_arm_unit); Table 2 of Govindan et al. I4">
      <Real unit="kg.m2" start="0.926" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="inertia_legs" valueReference="24" causality="parameter" variability="tunable" initial="exact"
        description="Pitch moment of inertia of the legs segment about its centre of gravity (Table 2 value; see lever_arm_unit); Table 2 of Govindan et al. I5">
      <Real unit="kg.m2" start="0.98" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="contact_horizontal_stiffness_head" valueReference="30" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal stiffness of the tissue between the head-neck segment and the support; Table 3 of Govindan et al. kh1">
      <Real unit="N/m" start="6790.025" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="contact_horizontal_stiffness_torso" valueReference="31" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal stiffness of the tissue between the torso-arms segment and the support; Table 3 of Govindan et al. kh2">
      <Real unit="N/m" start="7863.712" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="contact_horizontal_stiffness_pelvis" valueReference="32" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal stiffness of the tissue between the pelvis segment and the support; Table 3 of Govindan et al. kh3">
      <Real unit="N/m" start="1864.758" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="contact_horizontal_stiffness_thighs" valueReference="33" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal stiffness of the tissue between the thighs segment and the support; Table 3 of Govindan et al. kh4">
      <Real unit="N/m" start="1619.151" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="contact_horizontal_stiffness_legs" valueReference="34" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal stiffness of the tissue between the legs segment and the support; Table 3 of Govindan et al. kh5">
      <Real unit="N/m" start="5223.895" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="contact_vertical_stiffness_head" valueReference="40" causality="parameter" variability="tunable" initial="exact"
        description="Vertical stiffness of the tissue between the head-neck segment and the support; Table 3 of Govindan et al. kv1">
      <Real unit="N/m" start="36381.671" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="contact_vertical_stiffness_torso" valueReference="41" causality="parameter" variability="tunable" initial="exact"
        description="Vertical stiffness of the tissue between the torso-arms segment and the support; Table 3 of Govindan et al. kv2">
      <Real unit="N/m" start="66774.301" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="contact_vertical_stiffness_pelvis" valueReference="42" causality="parameter" variability="tunable" initial="exact"
        description="Vertical stiffness of the tissue between the pelvis segment and the support; Table 3 of Govindan et al. kv3">
      <Real unit="N/m" start="158837.653" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="contact_vertical_stiffness_thighs" valueReference="43" causality="parameter" variability="tunable" initial="exact"
        description="Vertical stiffness of the tissue between the thighs segment and the support; Table 3 of Govindan et al. kv4">
      <Real unit="N/m" start="179134.918" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="contact_vertical_stiffness_legs" valueReference="44" causality="parameter" variability="tunable" initial="exact"
        description="Vertical stiffness of the tissue between the legs segment and the support; Table 3 of Govindan et al. kv5">
      <Real unit="N/m" start="12597.343" min="1e-9" max="1e9"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="joint_stiffness_neck" valueReference="50" causality="parameter" variability="tunable" initial="exact"
        description="Translational stiffness (x and z) of bushing joint J1 head-neck/torso; Table 3 of Govindan et al. k1">
      <Real unit="N/m" start="23859.866" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="joint_stiffness_lumbar" valueReference="51" causality="parameter" variability="tunable" initial="exact"
        description="Translational stiffness (x and z) of bushing joint J2 torso/pelvis; Table 3 of Govindan et al. k2">
      <Real unit="N/m" start="12332.309" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="joint_stiffness_hip" valueReference="52" causality="parameter" variability="tunable" initial="exact"
        description="Translational stiffness (x and z) of bushing joint J3 pelvis/thighs (hip); Table 3 of Govindan et al. k3">
      <Real unit="N/m" start="11863.965" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="joint_stiffness_knee" valueReference="53" causality="parameter" variability="tunable" initial="exact"
        description="Translational stiffness (x and z) of bushing joint J4 thighs/legs (knee); Table 3 of Govindan et al. k4">
      <Real unit="N/m" start="32093.861" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="joint_rotational_stiffness_neck" valueReference="60" causality="parameter" variability="tunable" initial="exact"
        description="Rotational stiffness of bushing joint J1 head-neck/torso (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. kr1">
      <Real unit="N.m/rad" start="101.8995" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="joint_rotational_stiffness_lumbar" valueReference="61" causality="parameter" variability="tunable" initial="exact"
        description="Rotational stiffness of bushing joint J2 torso/pelvis (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. kr2">
      <Real unit="N.m/rad" start="107.4917" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="joint_rotational_stiffness_hip" valueReference="62" causality="parameter" variability="tunable" initial="exact"
        description="Rotational stiffness of bushing joint J3 pelvis/thighs (hip) (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. kr3">
      <Real unit="N.m/rad" start="378.457" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="joint_rotational_stiffness_knee" valueReference="63" causality="parameter" variability="tunable" initial="exact"
        description="Rotational stiffness of bushing joint J4 thighs/legs (knee) (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. kr4">
      <Real unit="N.m/rad" start="130.7559" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="contact_horizontal_damping_head" valueReference="70" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal damping of the tissue between the head-neck segment and the support; Table 3 of Govindan et al. ch1">
      <Real unit="N.s/m" start="100.047" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="contact_horizontal_damping_torso" valueReference="71" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal damping of the tissue between the torso-arms segment and the support; Table 3 of Govindan et al. ch2">
      <Real unit="N.s/m" start="100.257" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="contact_horizontal_damping_pelvis" valueReference="72" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal damping of the tissue between the pelvis segment and the support; Table 3 of Govindan et al. ch3">
      <Real unit="N.s/m" start="3567.244" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="contact_horizontal_damping_thighs" valueReference="73" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal damping of the tissue between the thighs segment and the support; Table 3 of Govindan et al. ch4">
      <Real unit="N.s/m" start="688.992" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="contact_horizontal_damping_legs" valueReference="74" causality="parameter" variability="tunable" initial="exact"
        description="Horizontal damping of the tissue between the legs segment and the support; Table 3 of Govindan et al. ch5">
      <Real unit="N.s/m" start="780.596" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="contact_vertical_damping_head" valueReference="80" causality="parameter" variability="tunable" initial="exact"
        description="Vertical damping of the tissue between the head-neck segment and the support; Table 3 of Govindan et al. cv1">
      <Real unit="N.s/m" start="3996.853" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="contact_vertical_damping_torso" valueReference="81" causality="parameter" variability="tunable" initial="exact"
        description="Vertical damping of the tissue between the torso-arms segment and the support; Table 3 of Govindan et al. cv2">
      <Real unit="N.s/m" start="676.217" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="contact_vertical_damping_pelvis" valueReference="82" causality="parameter" variability="tunable" initial="exact"
        description="Vertical damping of the tissue between the pelvis segment and the support; Table 3 of Govindan et al. cv3">
      <Real unit="N.s/m" start="1515.299" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="contact_vertical_damping_thighs" valueReference="83" causality="parameter" variability="tunable" initial="exact"
        description="Vertical damping of the tissue between the thighs segment and the support; Table 3 of Govindan et al. cv4">
      <Real unit="N.s/m" start="1723.84" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="contact_vertical_damping_legs" valueReference="84" causality="parameter" variability="tunable" initial="exact"
        description="Vertical damping of the tissue between the legs segment and the support; Table 3 of Govindan et al. cv5">
      <Real unit="N.s/m" start="3998.378" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="joint_damping_neck" valueReference="90" causality="parameter" variability="tunable" initial="exact"
        description="Translational damping (x and z) of bushing joint J1 head-neck/torso; Table 3 of Govindan et al. c1">
      <Real unit="N.s/m" start="102.387" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="joint_damping_lumbar" valueReference="91" causality="parameter" variability="tunable" initial="exact"
        description="Translational damping (x and z) of bushing joint J2 torso/pelvis; Table 3 of Govindan et al. c2">
      <Real unit="N.s/m" start="215.739" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="joint_damping_hip" valueReference="92" causality="parameter" variability="tunable" initial="exact"
        description="Translational damping (x and z) of bushing joint J3 pelvis/thighs (hip); Table 3 of Govindan et al. c3">
      <Real unit="N.s/m" start="2362.078" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="joint_damping_knee" valueReference="93" causality="parameter" variability="tunable" initial="exact"
        description="Translational damping (x and z) of bushing joint J4 thighs/legs (knee); Table 3 of Govindan et al. c4">
      <Real unit="N.s/m" start="3999.625" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="joint_rotational_damping_neck" valueReference="100" causality="parameter" variability="tunable" initial="exact"
        description="Rotational damping of bushing joint J1 head-neck/torso (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. cr1">
      <Real unit="N.m.s/rad" start="431.852" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="joint_rotational_damping_lumbar" valueReference="101" causality="parameter" variability="tunable" initial="exact"
        description="Rotational damping of bushing joint J2 torso/pelvis (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. cr2">
      <Real unit="N.m.s/rad" start="305.533" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="joint_rotational_damping_hip" valueReference="102" causality="parameter" variability="tunable" initial="exact"
        description="Rotational damping of bushing joint J3 pelvis/thighs (hip) (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. cr3">
      <Real unit="N.m.s/rad" start="675.375" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="joint_rotational_damping_knee" valueReference="103" causality="parameter" variability="tunable" initial="exact"
        description="Rotational damping of bushing joint J4 thighs/legs (knee) (Table 4 value; see lever_arm_unit); Table 4 of Govindan et al. cr4">
      <Real unit="N.m.s/rad" start="369.707" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="total_mass" valueReference="200" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Total body mass, sum of the segment masses">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="apparent_mass_peak_frequency" valueReference="201" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Frequency of the peak of the vertical apparent mass support_Fz/support_az within 0.5-20 Hz (seed: 7.85 Hz)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="apparent_mass_peak_normalised" valueReference="202" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Peak modulus of the vertical apparent mass divided by the total mass">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="mode1_f" valueReference="203" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 1 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="mode2_f" valueReference="204" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 2 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="mode3_f" valueReference="205" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 3 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="mode4_f" valueReference="206" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 4 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="mode5_f" valueReference="207" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 5 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="mode6_f" valueReference="208" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 6 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="mode7_f" valueReference="209" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 7 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="mode8_f" valueReference="210" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 8 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="mode9_f" valueReference="211" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 9 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="mode10_f" valueReference="212" causality="calculatedParameter" variability="tunable" initial="calculated"
        description="Undamped natural frequency of mode 10 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="support_ax" valueReference="300" causality="input" variability="continuous"
        description="Absolute fore-aft acceleration of the support surface, x along the body towards the head">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="support_az" valueReference="301" causality="input" variability="continuous"
        description="Absolute vertical acceleration of the support surface, z up">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="support_Fx" valueReference="400" causality="output" variability="continuous" initial="calculated"
        description="Force from the support on the body, x towards the head">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="support_Fz" valueReference="401" causality="output" variability="continuous" initial="calculated"
        description="Force from the support on the body, z up (static: the weight)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="head_contact_Fz" valueReference="402" causality="output" variability="continuous" initial="calculated"
        description="Vertical force from the support on the head-neck segment through its tissue spring and damper, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="torso_contact_Fz" valueReference="403" causality="output" variability="continuous" initial="calculated"
        description="Vertical force from the support on the torso-arms segment through its tissue spring and damper, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="pelvis_contact_Fz" valueReference="404" causality="output" variability="continuous" initial="calculated"
        description="Vertical force from the support on the pelvis segment through its tissue spring and damper, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="thighs_contact_Fz" valueReference="405" causality="output" variability="continuous" initial="calculated"
        description="Vertical force from the support on the thighs segment through its tissue spring and damper, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="legs_contact_Fz" valueReference="406" causality="output" variability="continuous" initial="calculated"
        description="Vertical force from the support on the legs segment through its tissue spring and damper, z up">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="head_ax" valueReference="407" causality="output" variability="continuous" initial="calculated"
        description="Absolute fore-aft acceleration of the head-neck centre of gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="head_az" valueReference="408" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the head-neck centre of gravity (gravity not included)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="torso_ax" valueReference="409" causality="output" variability="continuous" initial="calculated"
        description="Absolute fore-aft acceleration of the torso-arms centre of gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="torso_az" valueReference="410" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the torso-arms centre of gravity (gravity not included)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="pelvis_ax" valueReference="411" causality="output" variability="continuous" initial="calculated"
        description="Absolute fore-aft acceleration of the pelvis centre of gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="pelvis_az" valueReference="412" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the pelvis centre of gravity (gravity not included)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="thighs_ax" valueReference="413" causality="output" variability="continuous" initial="calculated"
        description="Absolute fore-aft acceleration of the thighs centre of gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="thighs_az" valueReference="414" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the thighs centre of gravity (gravity not included)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="legs_ax" valueReference="415" causality="output" variability="continuous" initial="calculated"
        description="Absolute fore-aft acceleration of the legs centre of gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="legs_az" valueReference="416" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the legs centre of gravity (gravity not included)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="geometry_reading" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="Signs of the Table 1 coordinates: 1 posture (head and torso opposite the legs across the lumbar joint, as the semi-supine posture implies), 2 all positive (as printed; the lower legs over the abdomen)">
      <Enumeration declaredType="GeometryReading" start="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="63" dependencies=""/> <!-- support_Fx -->
      <Unknown index="64" dependencies=""/> <!-- support_Fz -->
      <Unknown index="65" dependencies=""/> <!-- head_contact_Fz -->
      <Unknown index="66" dependencies=""/> <!-- torso_contact_Fz -->
      <Unknown index="67" dependencies=""/> <!-- pelvis_contact_Fz -->
      <Unknown index="68" dependencies=""/> <!-- thighs_contact_Fz -->
      <Unknown index="69" dependencies=""/> <!-- legs_contact_Fz -->
      <Unknown index="70" dependencies=""/> <!-- head_ax -->
      <Unknown index="71" dependencies=""/> <!-- head_az -->
      <Unknown index="72" dependencies=""/> <!-- torso_ax -->
      <Unknown index="73" dependencies=""/> <!-- torso_az -->
      <Unknown index="74" dependencies=""/> <!-- pelvis_ax -->
      <Unknown index="75" dependencies=""/> <!-- pelvis_az -->
      <Unknown index="76" dependencies=""/> <!-- thighs_ax -->
      <Unknown index="77" dependencies=""/> <!-- thighs_az -->
      <Unknown index="78" dependencies=""/> <!-- legs_ax -->
      <Unknown index="79" dependencies=""/> <!-- legs_az -->
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48"/> <!-- total_mass -->
      <Unknown index="49"/> <!-- apparent_mass_peak_frequency -->
      <Unknown index="50"/> <!-- apparent_mass_peak_normalised -->
      <Unknown index="51"/> <!-- mode1_f -->
      <Unknown index="52"/> <!-- mode2_f -->
      <Unknown index="53"/> <!-- mode3_f -->
      <Unknown index="54"/> <!-- mode4_f -->
      <Unknown index="55"/> <!-- mode5_f -->
      <Unknown index="56"/> <!-- mode6_f -->
      <Unknown index="57"/> <!-- mode7_f -->
      <Unknown index="58"/> <!-- mode8_f -->
      <Unknown index="59"/> <!-- mode9_f -->
      <Unknown index="60"/> <!-- mode10_f -->
      <Unknown index="63"/> <!-- support_Fx -->
      <Unknown index="64"/> <!-- support_Fz -->
      <Unknown index="65"/> <!-- head_contact_Fz -->
      <Unknown index="66"/> <!-- torso_contact_Fz -->
      <Unknown index="67"/> <!-- pelvis_contact_Fz -->
      <Unknown index="68"/> <!-- thighs_contact_Fz -->
      <Unknown index="69"/> <!-- legs_contact_Fz -->
      <Unknown index="70"/> <!-- head_ax -->
      <Unknown index="71"/> <!-- head_az -->
      <Unknown index="72"/> <!-- torso_ax -->
      <Unknown index="73"/> <!-- torso_az -->
      <Unknown index="74"/> <!-- pelvis_ax -->
      <Unknown index="75"/> <!-- pelvis_az -->
      <Unknown index="76"/> <!-- thighs_ax -->
      <Unknown index="77"/> <!-- thighs_az -->
      <Unknown index="78"/> <!-- legs_ax -->
      <Unknown index="79"/> <!-- legs_az -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
