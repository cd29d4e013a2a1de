<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, the single source of truth for the variables of StandingHuman.fmu (build.rs checks it and generates the value-reference table). The six-segment vertical chain of Barbu (src/models/standing/mod.rs); start values are the literature subject of StandingHumanParameters::default() (75 kg). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StandingHuman"
  guid="{24fc6483-d6ba-5b26-9b70-51ad029b73ec}"
  description="Standing human body as the vertical six-mass chain of Barbu (2007): head, viscera, thorax, scapular girdle, superior member, pelvis; floor acceleration in, floor force and segment motions out"
  generationTool="hand-written"
  version="0.1.0"
  author="SeatedHuman developers"
  copyright="Copyright 2026 SeatedHuman developers"
  license="Apache-2.0: Apache License, Version 2.0 (documentation/licenses/LICENSE.txt)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="StandingHuman"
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
    <!-- 1 --><ScalarVariable name="head_mass" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the head (and neck), Barbu m1">
      <Real unit="kg" start="6.075" min="0.01"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="viscera_mass" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the internal viscera (abdomen), m2">
      <Real unit="kg" start="10.425" min="0.01"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="thorax_mass" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the thorax, m3">
      <Real unit="kg" start="16.2" min="0.01"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="scapular_girdle_mass" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the scapular girdle (upper arms), m4">
      <Real unit="kg" start="4.2" min="0.01"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="hand_mass" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the superior member (forearms and hands), m5">
      <Real unit="kg" start="3.3" min="0.01"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="pelvis_mass" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="Mass of the pelvis with the legs, m6">
      <Real unit="kg" start="34.800000000000004" min="0.01"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="head_thorax_stiffness" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k1, head to thorax">
      <Real unit="N/m" start="149894.61684154463" min="0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="viscera_thorax_stiffness" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k2, viscera to thorax (each of the two springs k2; one damper c2)">
      <Real unit="N/m" start="7408.125063457673" min="0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="thorax_girdle_stiffness" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k3, thorax to scapular girdle">
      <Real unit="N/m" start="5995.784673661785" min="0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="girdle_hand_stiffness" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k4, scapular girdle to superior member">
      <Real unit="N/m" start="68917.47361192676" min="0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="pelvis_thorax_stiffness" valueReference="14" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k5, pelvis to thorax (spinal column)">
      <Real unit="N/m" start="192030.9189111154" min="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="ground_pelvis_stiffness" valueReference="15" causality="parameter" variability="fixed" initial="exact"
        description="Stiffness k6, ground (floor) to pelvis (legs)">
      <Real unit="N/m" start="89566.65993988591" min="0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="head_thorax_damping" valueReference="20" causality="parameter" variability="fixed" initial="exact"
        description="Damping c1, head to thorax">
      <Real unit="N.s/m" start="572.5552611167399" min="0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="viscera_thorax_damping" valueReference="21" causality="parameter" variability="fixed" initial="exact"
        description="Damping c2, viscera to thorax (each of the two springs k2; one damper c2)">
      <Real unit="N.s/m" start="235.80794457844988" min="0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="thorax_girdle_damping" valueReference="22" causality="parameter" variability="fixed" initial="exact"
        description="Damping c3, thorax to scapular girdle">
      <Real unit="N.s/m" start="127.23450247038663" min="0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="girdle_hand_damping" valueReference="23" causality="parameter" variability="fixed" initial="exact"
        description="Damping c4, scapular girdle to superior member">
      <Real unit="N.s/m" start="286.1362588889583" min="0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="pelvis_thorax_damping" valueReference="24" causality="parameter" variability="fixed" initial="exact"
        description="Damping c5, pelvis to thorax (spinal column)">
      <Real unit="N.s/m" start="1667.0547257008877" min="0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="ground_pelvis_damping" valueReference="25" causality="parameter" variability="fixed" initial="exact"
        description="Damping c6, ground (floor) to pelvis (legs)">
      <Real unit="N.s/m" start="2462.223242251" min="0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="total_mass" valueReference="30" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Sum of the six masses (the low-frequency apparent mass)">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="natural_frequency_1" valueReference="31" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 1 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="natural_frequency_2" valueReference="32" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 2 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="natural_frequency_3" valueReference="33" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 3 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="natural_frequency_4" valueReference="34" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 4 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="natural_frequency_5" valueReference="35" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 5 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="natural_frequency_6" valueReference="36" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Undamped natural frequency 6 of [M]{y''} + [K]{y} = 0 (ascending)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="floor_az" valueReference="40" causality="input" variability="continuous"
        description="Absolute vertical acceleration of the floor the subject stands on, z up, without gravity">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="floor_Fz" valueReference="50" causality="output" variability="continuous" initial="calculated"
        description="Force from the floor on the subject through k6 and c6, z up, static part (the weight) included">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="head_az" valueReference="51" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the head (and neck), without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="viscera_az" valueReference="52" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the internal viscera (abdomen), without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="thorax_az" valueReference="53" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the thorax, without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="scapular_girdle_az" valueReference="54" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the scapular girdle (upper arms), without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="hand_az" valueReference="55" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the superior member (forearms and hands), without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="pelvis_az" valueReference="56" causality="output" variability="continuous" initial="calculated"
        description="Absolute vertical acceleration of the pelvis with the legs, without gravity">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="head_dz" valueReference="60" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y1 of the head (and neck) relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="viscera_dz" valueReference="61" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y2 of the internal viscera (abdomen) relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="thorax_dz" valueReference="62" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y3 of the thorax relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="scapular_girdle_dz" valueReference="63" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y4 of the scapular girdle (upper arms) relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="hand_dz" valueReference="64" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y5 of the superior member (forearms and hands) relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="pelvis_dz" valueReference="65" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement y6 of the pelvis with the legs relative to the floor, about its static position">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies=""/> <!-- floor_Fz -->
      <Unknown index="28" dependencies=""/> <!-- head_az -->
      <Unknown index="29" dependencies=""/> <!-- viscera_az -->
      <Unknown index="30" dependencies=""/> <!-- thorax_az -->
      <Unknown index="31" dependencies=""/> <!-- scapular_girdle_az -->
      <Unknown index="32" dependencies=""/> <!-- hand_az -->
      <Unknown index="33" dependencies=""/> <!-- pelvis_az -->
      <Unknown index="34" dependencies=""/> <!-- head_dz -->
      <Unknown index="35" dependencies=""/> <!-- viscera_dz -->
      <Unknown index="36" dependencies=""/> <!-- thorax_dz -->
      <Unknown index="37" dependencies=""/> <!-- scapular_girdle_dz -->
      <Unknown index="38" dependencies=""/> <!-- hand_dz -->
      <Unknown index="39" dependencies=""/> <!-- pelvis_dz -->
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/> <!-- total_mass -->
      <Unknown index="20"/> <!-- natural_frequency_1 -->
      <Unknown index="21"/> <!-- natural_frequency_2 -->
      <Unknown index="22"/> <!-- natural_frequency_3 -->
      <Unknown index="23"/> <!-- natural_frequency_4 -->
      <Unknown index="24"/> <!-- natural_frequency_5 -->
      <Unknown index="25"/> <!-- natural_frequency_6 -->
      <Unknown index="27"/> <!-- floor_Fz -->
      <Unknown index="28"/> <!-- head_az -->
      <Unknown index="29"/> <!-- viscera_az -->
      <Unknown index="30"/> <!-- thorax_az -->
      <Unknown index="31"/> <!-- scapular_girdle_az -->
      <Unknown index="32"/> <!-- hand_az -->
      <Unknown index="33"/> <!-- pelvis_az -->
      <Unknown index="34"/> <!-- head_dz -->
      <Unknown index="35"/> <!-- viscera_dz -->
      <Unknown index="36"/> <!-- thorax_dz -->
      <Unknown index="37"/> <!-- scapular_girdle_dz -->
      <Unknown index="38"/> <!-- hand_dz -->
      <Unknown index="39"/> <!-- pelvis_dz -->
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
