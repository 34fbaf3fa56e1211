<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WishboneNarx"
  guid="{77be1a90-45d4-5fcd-ad79-81381cb5ddd3}"
  description="Closed-loop NARX surrogate of the front-left double-wishbone suspension (chassis fixed), with the outputs of WishbonePhysics: one network for the wheel-centre acceleration a_wc and one for the LCA angle q_lca, trained with Bayesian-regularised Levenberg-Marquardt on the physics model (WishbonePhysics); r_wc, l_sd, toe and camber from q_lca and the rack travel through the exact kinematics, v_wc from its rate, the strut force on the lower control arm F_lcas from the spring/damper/stop law. Sampled at 1 ms; delay states start at the network equilibrium for the initial inputs. Weights from resources/a_wc.json and resources/q_lca.json, geometry from resources/suspension.json."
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
    <ScalarVariable name="in_envelope" valueReference="0" causality="output" variability="discrete" initial="calculated" description="False while any input lies outside the range seen in training, or the combination of inputs is unlike the training data (a 7-D grid of visited cells): the outputs are extrapolated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
