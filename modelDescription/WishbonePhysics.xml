<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WishbonePhysics"
  guid="{7a42edfa-8cb8-5b0a-af0b-a02c1f7e5026}"
  description="Rigid multibody model of a front-left double-wishbone suspension on a moving chassis: LCA angle as the generalized coordinate, closed-form loop closure, Kane&apos;s equation with the mass and inertia of carrier, UCA, LCA, tie rod and rack in the chassis frame&apos;s motion (inputs f_ch, w_ch, dw_ch; at their start values a chassis at rest under gravity), linear spring/damper with bump and rebound stops, 30 Hz rack actuator, RK4 at 1 ms. Hub loads in the wheel-carrier frame; outputs in the chassis frame (ISO 8855), relative to the chassis: the wheel&apos;s pose and motion, and the corner&apos;s wrench on the chassis with every chassis-side joint&apos;s reaction from the bodies&apos; Newton-Euler equations. Starts at static equilibrium for the initial inputs. Geometry from resources/suspension.json. Model Exchange under a fixed-step explicit Euler solver: stable up to a 0.01 s step, accurate at 0.001 s (the DefaultExperiment stepSize)."
  generationTool="Wishbone 0.1.0"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="WishbonePhysics"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="WishbonePhysics"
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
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
    <ScalarVariable name="a_wc_x" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Acceleration of the wheel centre, chassis frame x">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="a_wc_y" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Acceleration of the wheel centre, chassis frame y">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="a_wc_z" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Acceleration of the wheel centre, chassis frame z">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="F_lcas_x" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Force of spring, damper and stops on the lower control arm, chassis frame x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="F_lcas_y" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Force of spring, damper and stops on the lower control arm, chassis frame y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="F_lcas_z" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Force of spring, damper and stops on the lower control arm, chassis frame z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="v_wc_x" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Velocity of the wheel centre, chassis frame x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="v_wc_y" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Velocity of the wheel centre, chassis frame y">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="v_wc_z" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Velocity of the wheel centre, chassis frame z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="r_wc_x" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Wheel-centre position, chassis frame x (design 0)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="r_wc_y" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Wheel-centre position, chassis frame y (design 0.6061)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="r_wc_z" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Wheel-centre position, chassis frame z (design 0.1999)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="q_lca" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Lower-control-arm rotation from design, positive in bump">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="l_sd" valueReference="20" causality="output" variability="continuous" initial="calculated" description="Spring/damper length">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="toe" valueReference="21" causality="output" variability="continuous" initial="calculated" description="Toe-in, positive when the front of the wheel points inboard">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="camber" valueReference="22" causality="output" variability="continuous" initial="calculated" description="Camber, negative when the top of the wheel leans inboard">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="k_S" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Spring stiffness">
      <Real unit="N/m" start="87600"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="c_D" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="Damping coefficient">
      <Real unit="N.s/m" start="3300"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="l_0" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Spring free length">
      <Real unit="m" start="0.400177"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="phi" valueReference="26" causality="local" variability="continuous" initial="calculated" description="State: LCA angle from design; calculated at initialization as the static equilibrium for the initial inputs">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="phi_dot" valueReference="27" causality="local" variability="continuous" initial="calculated" description="State: LCA angular rate; 0 at initialization">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="s" valueReference="28" causality="local" variability="continuous" initial="calculated" description="State: rack travel; equal to s_rack at initialization">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="s_dot" valueReference="29" causality="local" variability="continuous" initial="calculated" description="State: rack velocity; 0 at initialization">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="der(phi)" valueReference="30" causality="local" variability="continuous" initial="calculated" description="Derivative of phi">
      <Real unit="rad/s" derivative="27"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="der(phi_dot)" valueReference="31" causality="local" variability="continuous" initial="calculated" description="Derivative of phi_dot (Kane&apos;s equation)">
      <Real unit="rad/s2" derivative="28"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="der(s)" valueReference="32" causality="local" variability="continuous" initial="calculated" description="Derivative of s">
      <Real unit="m/s" derivative="29"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="der(s_dot)" valueReference="33" causality="local" variability="continuous" initial="calculated" description="Derivative of s_dot (30 Hz critically damped rack actuator)">
      <Real unit="m/s2" derivative="30"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="f_ch_x" valueReference="34" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis x">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="f_ch_y" valueReference="35" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis y">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="f_ch_z" valueReference="36" causality="input" variability="continuous" description="Specific force (acceleration minus gravity) of the chassis origin, chassis z (+g at rest)">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="w_ch_x" valueReference="37" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis x (roll rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="w_ch_y" valueReference="38" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis y (pitch rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="w_ch_z" valueReference="39" causality="input" variability="continuous" description="Angular velocity of the chassis, chassis z (yaw rate)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="dw_ch_x" valueReference="40" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis x">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="dw_ch_y" valueReference="41" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis y">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="dw_ch_z" valueReference="42" causality="input" variability="continuous" description="Angular acceleration of the chassis, chassis z">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="F_ch_x" valueReference="43" causality="output" variability="continuous" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="F_ch_y" valueReference="44" causality="output" variability="continuous" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="F_ch_z" valueReference="45" causality="output" variability="continuous" initial="calculated" description="Total force of the corner on the chassis through every chassis-side joint, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="M_ch_x" valueReference="46" causality="output" variability="continuous" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis x">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="M_ch_y" valueReference="47" causality="output" variability="continuous" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis y">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="M_ch_z" valueReference="48" causality="output" variability="continuous" initial="calculated" description="Moment of the corner&apos;s forces on the chassis about the chassis origin, chassis z">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="F_uca_f_x" valueReference="49" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="F_uca_f_y" valueReference="50" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="F_uca_f_z" valueReference="51" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its front pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="F_uca_r_x" valueReference="52" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="F_uca_r_y" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="F_uca_r_z" valueReference="54" causality="output" variability="continuous" initial="calculated" description="Force of the upper control arm on the chassis at its rear pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="F_lca_f_x" valueReference="55" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="F_lca_f_y" valueReference="56" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="F_lca_f_z" valueReference="57" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its front pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="F_lca_r_x" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis x (axial force split half and half)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="F_lca_r_y" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="F_lca_r_z" valueReference="60" causality="output" variability="continuous" initial="calculated" description="Force of the lower control arm on the chassis at its rear pivot, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="F_sd_top_x" valueReference="61" causality="output" variability="continuous" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="F_sd_top_y" valueReference="62" causality="output" variability="continuous" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="F_sd_top_z" valueReference="63" causality="output" variability="continuous" initial="calculated" description="Force of the spring/damper on the chassis at its top mount, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="F_tr_in_x" valueReference="64" causality="output" variability="continuous" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint (through the rack with its inertia and actuator, or the toe link&apos;s chassis joint), chassis x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="F_tr_in_y" valueReference="65" causality="output" variability="continuous" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint, chassis y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="F_tr_in_z" valueReference="66" causality="output" variability="continuous" initial="calculated" description="Force on the chassis at the tie rod&apos;s inner joint, chassis z">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="13" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="14" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="27 29" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="27 29" dependenciesKind="dependent dependent"/>
      <Unknown index="19" dependencies="27 29" dependenciesKind="dependent dependent"/>
      <Unknown index="20" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="27 29" dependenciesKind="dependent dependent"/>
      <Unknown index="23" dependencies="27 29" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="63" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="64" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="31" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 27 28 29 30 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="7 29 30" dependenciesKind="dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 24 26 35 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
