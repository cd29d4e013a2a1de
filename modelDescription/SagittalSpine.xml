<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of SagittalSpine.fmu.
     build.rs checks it and generates the Rust value-reference table from it.
     Inputs are the seat point's velocities (the paper's U, W, p). Outputs are evaluated from
     the state and the inputs the last step ended with (extrapolated with their derivatives),
     so no output depends directly on an input. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SagittalSpine"
  guid="{eee9a1b5-40e6-54af-b1d8-9dc0d7ae27db}"
  description="Nonlinear 22-DOF curvilinear sagittal spine of the seated passenger (pelvis, L5-L1, thorax, head; axial, shear and rotary disc compliance, soft tissue, gravity, large rotations); vehicle U, W, p velocities in, lumbar joint loads and displacements, head and thorax motion out"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SagittalSpine"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    canNotUseMemoryManagementFunctions="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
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

  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="body_mass" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Body mass; segment masses are de Leva (1996) male fractions of it (section 2.7 of the bond-graph sagittal-spine paper)">
      <Real unit="kg" start="73" min="30" max="150"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="lumbar_axial_stiffness" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Axial stiffness k_a of each lumbar motion segment L5/S1 ... T12/L1 (eq. 18 of the bond-graph spine paper; Markolf 1970, Stokes et al. 2002: 0.7-2.5 MN/m)">
      <Real unit="N/m" start="1500000" min="1"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="lumbar_shear_stiffness" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Antero-posterior shear stiffness k_s of each lumbar motion segment (eq. 19 of the bond-graph spine paper; Stokes et al. 2002: 100-200 N/mm)">
      <Real unit="N/m" start="150000" min="1"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="lumbar_rotary_stiffness" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="Flexion/extension stiffness k_r of each lumbar motion segment (eq. 20 of the bond-graph spine paper; Stokes et al. 2002: 1.5-3 N.m/deg)">
      <Real unit="N.m/rad" start="114.59155902616465" min="0.001"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="disc_damping_time_constant" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="b/k of the lumbar motion segments, all three DOF (Kasra et al. 1992: axial damping about 1.2 kN.s/m)">
      <Real unit="s" start="0.0008" min="0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="neck_axial_stiffness" valueReference="20" causality="parameter" variability="fixed" initial="exact"
        description="Axial stiffness of the lumped cervical spine between thorax and head">
      <Real unit="N/m" start="310000" min="1"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="neck_shear_stiffness" valueReference="21" causality="parameter" variability="fixed" initial="exact"
        description="Shear stiffness of the lumped cervical spine">
      <Real unit="N/m" start="100000" min="1"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="neck_rotary_stiffness" valueReference="22" causality="parameter" variability="fixed" initial="exact"
        description="Flexion/extension stiffness of the lumped cervical spine">
      <Real unit="N.m/rad" start="30" min="0.001"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="neck_damping_time_constant" valueReference="23" causality="parameter" variability="fixed" initial="exact"
        description="b/k of the lumped cervical spine, all three DOF">
      <Real unit="s" start="0.0013" min="0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="lumbar_soft_tissue_stiffness" valueReference="30" causality="parameter" variability="fixed" initial="exact"
        description="Passive soft-tissue restoring stiffness k_p on each lumbar vertebra (eq. 24 of the bond-graph spine paper)">
      <Real unit="N.m/rad" start="10" min="0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="thorax_soft_tissue_stiffness" valueReference="31" causality="parameter" variability="fixed" initial="exact"
        description="Passive soft-tissue restoring stiffness k_p on the thorax (eq. 24 of the bond-graph spine paper); below about 30 N.m/rad the passive column buckles">
      <Real unit="N.m/rad" start="500" min="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="soft_tissue_damping_time_constant" valueReference="32" causality="parameter" variability="fixed" initial="exact"
        description="b_p/k_p of the soft tissue (eq. 24 of the bond-graph spine paper)">
      <Real unit="s" start="0.008" min="0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="cushion_stiffness" valueReference="40" causality="parameter" variability="fixed" initial="exact"
        description="Vertical stiffness of seat cushion and buttocks under the pelvis (Wan and Schimmels 1995)">
      <Real unit="N/m" start="49340" min="1"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="cushion_damping" valueReference="41" causality="parameter" variability="fixed" initial="exact"
        description="Vertical damping of seat cushion and buttocks (Wan and Schimmels 1995)">
      <Real unit="N.s/m" start="2475" min="0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="l3_initial_anterior_velocity" valueReference="50" causality="parameter" variability="fixed" initial="exact"
        description="Velocity given to L3 at t = 0 along its normal, forward (section 3 of the bond-graph spine paper: 1.8414 m/s, the posteroanterior impulse of Keller et al. 2002); 0: start at rest">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="relative_tolerance" valueReference="60" causality="parameter" variability="fixed" initial="exact"
        description="Relative local error tolerance of the adaptive Dormand-Prince 5(4) integration inside a communication step">
      <Real unit="1" start="1e-08" min="1e-14" max="0.01"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="absolute_tolerance" valueReference="61" causality="parameter" variability="fixed" initial="exact"
        description="Absolute local error tolerance per state component (m, m/s, rad, rad/s)">
      <Real unit="1" start="1e-10" min="1e-16" max="0.01"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="max_integration_step" valueReference="62" causality="parameter" variability="fixed" initial="exact"
        description="Largest integration step inside a communication step">
      <Real unit="s" start="0.001" min="1e-07" max="0.1"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="total_mass" valueReference="70" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Mass carried by the cushion: pelvis, L5-L1, thorax with arms, head">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="seat_Fz_static" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Static cushion force on the pelvis (the weight of the model)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="L3L4_axial_force_static" valueReference="72" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Static axial (compressive) force of the L3/L4 compliance">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="L5S1_axial_force_static" valueReference="73" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Static axial (compressive) force of the L5/S1 compliance">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="vehicle_forward_velocity" valueReference="100" causality="input" variability="continuous"
        description="The paper's U: forward velocity of the seat reference point, inertial frame">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="vehicle_upward_velocity" valueReference="101" causality="input" variability="continuous"
        description="The paper's W: upward (heave) velocity of the seat reference point, inertial frame">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="vehicle_pitch_rate" valueReference="102" causality="input" variability="continuous"
        description="The paper's p: pitch rate of the vehicle, nose up (x towards z) positive">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="L3L4_axial_displacement" valueReference="200" causality="output" variability="continuous" initial="calculated"
        description="Axial compression q_a of the L3/L4 compliance from its static value (fig. 10 of the bond-graph spine paper)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="L3L4_shear_displacement" valueReference="201" causality="output" variability="continuous" initial="calculated"
        description="Shear displacement q_s of the L3/L4 compliance from its static value (fig. 11 of the bond-graph spine paper)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="L3L4_rotation" valueReference="202" causality="output" variability="continuous" initial="calculated"
        description="Rotary displacement q_r of the L3/L4 compliance from its static value (fig. 12 of the bond-graph spine paper)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="L3L4_axial_force" valueReference="203" causality="output" variability="continuous" initial="calculated"
        description="Axial force of the L3/L4 compliance, compression positive, static part included (eq. 18 of the bond-graph spine paper)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="L3L4_shear_force" valueReference="204" causality="output" variability="continuous" initial="calculated"
        description="Shear force of the L3/L4 compliance, static part included (eq. 19 of the bond-graph spine paper)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="L3L4_moment" valueReference="205" causality="output" variability="continuous" initial="calculated"
        description="Rotary moment of the L3/L4 compliance, static part included (eq. 20 of the bond-graph spine paper)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="L4L5_axial_force" valueReference="206" causality="output" variability="continuous" initial="calculated"
        description="Axial force of the L4/L5 compliance, compression positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="L4L5_shear_force" valueReference="207" causality="output" variability="continuous" initial="calculated"
        description="Shear force of the L4/L5 compliance">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="L5S1_axial_force" valueReference="208" causality="output" variability="continuous" initial="calculated"
        description="Axial force of the L5/S1 compliance, compression positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="L5S1_shear_force" valueReference="209" causality="output" variability="continuous" initial="calculated"
        description="Shear force of the L5/S1 compliance">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="seat_Fz" valueReference="210" causality="output" variability="continuous" initial="calculated"
        description="Cushion force on the pelvis, up, static part included">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="head_x" valueReference="211" causality="output" variability="continuous" initial="calculated"
        description="Head centre-of-mass displacement forward, relative to the seat reference point, from rest">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="head_z" valueReference="212" causality="output" variability="continuous" initial="calculated"
        description="Head centre-of-mass displacement up, relative to the seat reference point, from rest">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="head_pitch" valueReference="213" causality="output" variability="continuous" initial="calculated"
        description="Head rotation from rest, counter-clockwise (extension) positive">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="head_ax" valueReference="214" causality="output" variability="continuous" initial="calculated"
        description="Absolute head acceleration, x forward, without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="head_az" valueReference="215" causality="output" variability="continuous" initial="calculated"
        description="Absolute head acceleration, z up, without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="thorax_pitch" valueReference="216" causality="output" variability="continuous" initial="calculated"
        description="Thorax rotation from rest, counter-clockwise (extension) positive">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="pelvis_z" valueReference="217" causality="output" variability="continuous" initial="calculated"
        description="Pelvis displacement up, relative to the seat reference point, from rest (cushion compression change, negative)">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies=""/> <!-- L3L4_axial_displacement -->
      <Unknown index="27" dependencies=""/> <!-- L3L4_shear_displacement -->
      <Unknown index="28" dependencies=""/> <!-- L3L4_rotation -->
      <Unknown index="29" dependencies=""/> <!-- L3L4_axial_force -->
      <Unknown index="30" dependencies=""/> <!-- L3L4_shear_force -->
      <Unknown index="31" dependencies=""/> <!-- L3L4_moment -->
      <Unknown index="32" dependencies=""/> <!-- L4L5_axial_force -->
      <Unknown index="33" dependencies=""/> <!-- L4L5_shear_force -->
      <Unknown index="34" dependencies=""/> <!-- L5S1_axial_force -->
      <Unknown index="35" dependencies=""/> <!-- L5S1_shear_force -->
      <Unknown index="36" dependencies=""/> <!-- seat_Fz -->
      <Unknown index="37" dependencies=""/> <!-- head_x -->
      <Unknown index="38" dependencies=""/> <!-- head_z -->
      <Unknown index="39" dependencies=""/> <!-- head_pitch -->
      <Unknown index="40" dependencies=""/> <!-- head_ax -->
      <Unknown index="41" dependencies=""/> <!-- head_az -->
      <Unknown index="42" dependencies=""/> <!-- thorax_pitch -->
      <Unknown index="43" dependencies=""/> <!-- pelvis_z -->
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/> <!-- total_mass -->
      <Unknown index="20"/> <!-- seat_Fz_static -->
      <Unknown index="21"/> <!-- L3L4_axial_force_static -->
      <Unknown index="22"/> <!-- L5S1_axial_force_static -->
      <Unknown index="26"/> <!-- L3L4_axial_displacement -->
      <Unknown index="27"/> <!-- L3L4_shear_displacement -->
      <Unknown index="28"/> <!-- L3L4_rotation -->
      <Unknown index="29"/> <!-- L3L4_axial_force -->
      <Unknown index="30"/> <!-- L3L4_shear_force -->
      <Unknown index="31"/> <!-- L3L4_moment -->
      <Unknown index="32"/> <!-- L4L5_axial_force -->
      <Unknown index="33"/> <!-- L4L5_shear_force -->
      <Unknown index="34"/> <!-- L5S1_axial_force -->
      <Unknown index="35"/> <!-- L5S1_shear_force -->
      <Unknown index="36"/> <!-- seat_Fz -->
      <Unknown index="37"/> <!-- head_x -->
      <Unknown index="38"/> <!-- head_z -->
      <Unknown index="39"/> <!-- head_pitch -->
      <Unknown index="40"/> <!-- head_ax -->
      <Unknown index="41"/> <!-- head_az -->
      <Unknown index="42"/> <!-- thorax_pitch -->
      <Unknown index="43"/> <!-- pelvis_z -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
