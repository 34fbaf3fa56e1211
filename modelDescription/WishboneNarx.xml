<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WishboneNarx"
  guid="{ec4f40a8-edab-5fb2-a4fd-72b56d95d909}"
  description="Closed-loop NARX surrogate of the front-left double-wishbone suspension on a moving chassis, with the inputs and outputs of WishbonePhysics: one network for the wheel-centre acceleration a_wc and one for the LCA angle q_lca, trained with Bayesian-regularised Levenberg-Marquardt on the physics model (WishbonePhysics); r_wc, l_sd, toe and camber from q_lca and the rack travel through the exact kinematics, v_wc from its rate, the strut force on the lower control arm F_lcas from the spring/damper/stop law, the wrench on the chassis and the joint reactions from the bodies&apos; Newton-Euler equations at that state; the chassis motion reaches the networks as the hub load with its generalized force. Sampled at 1 ms; delay states start at the network equilibrium for the initial inputs. Weights from resources/a_wc.json and resources/q_lca.json, geometry from resources/suspension.json."
  generationTool="Wishbone 0.1.0"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="WishboneNarx"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="WishboneNarx"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model Exchange time events (sample instants)"/>
    <Category name="logStatusWarning" description="Warnings, e.g. an input outside the model&apos;s validated envelope"/>
    <Category name="logStatusDiscard" description="Discarded calls, e.g. a status inquiry with no step pending (always logged)"/>
    <Category name="logStatusError" description="Errors: illegal calls, refused inputs, failed steps (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="F_wc_x" valueReference="0" causality="input" variability="continuous" description="Force of the tyre on the wheel carrier at the wheel centre, x of wheel-carrier frame C">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="F_wc_y" valueReference="1" causality="input" variability="continuous" description="Force of the tyre on the wheel carrier at the wheel centre, y of frame C">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="F_wc_z" valueReference="2" causality="input" variability="continuous" description="Force of the tyre on the wheel carrier at the wheel centre, z of frame C">
      <Real unit="N" start="691.6"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="M_wc_x" valueReference="3" causality="input" variability="continuous" description="Torque of the tyre on the wheel carrier about the wheel centre, x of frame C">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="M_wc_y" valueReference="4" causality="input" variability="continuous" description="Torque of the tyre on the wheel carrier about the wheel centre, y of frame C">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="M_wc_z" valueReference="5" causality="input" variability="continuous" description="Torque of the tyre on the wheel carrier about the wheel centre, z of frame C">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="s_rack" valueReference="6" causality="input" variability="continuous" description="Commanded steering-rack displacement, + = rack moves to +y (toe-out of this wheel)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="a_wc_x" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Acceleration of the wheel centre, chassis frame x (a_wc network projected onto the mechanism&apos;s motion)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="a_wc_y" valueReference="8" causality="output" variability="discrete" initial="calculated" description="Acceleration of the wheel centre, chassis frame y (a_wc network projected onto the mechanism&apos;s motion)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="a_wc_z" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Acceleration of the wheel centre, chassis frame z (a_wc network projected onto the mechanism&apos;s motion)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="F_lcas_x" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the lower control arm, chassis frame x (strut law on the q_lca network&apos;s strut motion)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="F_lcas_y" valueReference="11" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the lower control arm, chassis frame y (strut law on the q_lca network&apos;s strut motion)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="F_lcas_z" valueReference="12" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the lower control arm, chassis frame z (strut law on the q_lca network&apos;s strut motion)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="v_wc_x" valueReference="13" causality="output" variability="discrete" initial="calculated" description="Velocity of the wheel centre, chassis frame x (q_lca network&apos;s rate through the exact kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="v_wc_y" valueReference="14" causality="output" variability="discrete" initial="calculated" description="Velocity of the wheel centre, chassis frame y (q_lca network&apos;s rate through the exact kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="v_wc_z" valueReference="15" causality="output" variability="discrete" initial="calculated" description="Velocity of the wheel centre, chassis frame z (q_lca network&apos;s rate through the exact kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="r_wc_x" valueReference="16" causality="output" variability="discrete" initial="calculated" description="Wheel-centre position, chassis frame x (design 0; q_lca network through the exact kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="r_wc_y" valueReference="17" causality="output" variability="discrete" initial="calculated" description="Wheel-centre position, chassis frame y (design 0.6061; q_lca network through the exact kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="r_wc_z" valueReference="18" causality="output" variability="discrete" initial="calculated" description="Wheel-centre position, chassis frame z (design 0.1999; q_lca network through the exact kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="q_lca" valueReference="19" causality="output" variability="discrete" initial="calculated" description="Lower-control-arm rotation from design, positive in bump (NARX q_lca network)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="l_sd" valueReference="20" causality="output" variability="discrete" initial="calculated" description="Spring/damper length (q_lca network through the exact kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="toe" valueReference="21" causality="output" variability="discrete" initial="calculated" description="Toe-in, positive when the front of the wheel points inboard (q_lca network through the exact kinematics)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="camber" valueReference="22" causality="output" variability="discrete" initial="calculated" description="Camber, negative when the top of the wheel leans inboard (q_lca network through the exact kinematics)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="f_ch_x" valueReference="34" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis x">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="f_ch_y" valueReference="35" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis y">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="f_ch_z" valueReference="36" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis z (+g at rest)">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="w_ch_x" valueReference="37" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis x (roll rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="w_ch_y" valueReference="38" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis y (pitch rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="w_ch_z" valueReference="39" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis z (yaw rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="dw_ch_x" valueReference="40" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis x">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="dw_ch_y" valueReference="41" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis y">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="dw_ch_z" valueReference="42" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis z">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="F_ch_x" valueReference="43" causality="output" variability="discrete" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="F_ch_y" valueReference="44" causality="output" variability="discrete" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="F_ch_z" valueReference="45" causality="output" variability="discrete" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="M_ch_x" valueReference="46" causality="output" variability="discrete" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis x">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="M_ch_y" valueReference="47" causality="output" variability="discrete" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis y">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="M_ch_z" valueReference="48" causality="output" variability="discrete" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis z">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="F_uca_f_x" valueReference="49" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="F_uca_f_y" valueReference="50" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="F_uca_f_z" valueReference="51" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="F_uca_r_x" valueReference="52" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="F_uca_r_y" valueReference="53" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="F_uca_r_z" valueReference="54" causality="output" variability="discrete" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="F_lca_f_x" valueReference="55" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="F_lca_f_y" valueReference="56" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="F_lca_f_z" valueReference="57" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="F_lca_r_x" valueReference="58" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="F_lca_r_y" valueReference="59" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="F_lca_r_z" valueReference="60" causality="output" variability="discrete" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="F_sd_top_x" valueReference="61" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="F_sd_top_y" valueReference="62" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="F_sd_top_z" valueReference="63" causality="output" variability="discrete" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="F_tr_in_x" valueReference="64" causality="output" variability="discrete" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint (through the rack with its inertia and actuator, or the toe link&apos;s chassis joint), chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="F_tr_in_y" valueReference="65" causality="output" variability="discrete" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="F_tr_in_z" valueReference="66" causality="output" variability="discrete" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="in_envelope" valueReference="0" causality="output" variability="discrete" initial="calculated" description="False while any input the networks see (the hub inputs, the chassis motion&apos;s load included) lies outside the range seen in training, or their combination is unlike the training data (a 7-D grid of visited cells): the outputs are extrapolated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
