<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="EncasedDifferentialGearbox" guid="{507f3dc9-62bf-8387-bc1c-28390b6a727c}" description="Marine encased differential gear train with journal-bearing planets: lumped-parameter dynamics (43 DOF, N = 3 differential planets, M = 5 encased planets, overall ratio i = 9.863636), generalized-alpha time integration." version="0.1.0" license="MIT OR Apache-2.0" generationTool="edgt 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="EncasedDifferentialGearbox" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings. Always on."/>
    <Category name="logStatusDiscard" description="Discarded steps and unavailable statuses: the response diverged, an output went non-finite or the free speed ran away; says when. Always on."/>
    <Category name="logStatusError" description="Errors: illegal call sequences, values outside their range, unknown value references, corrupted FMU states, unsupported functions. Always on."/>
    <Category name="logStatusFatal" description="Fatal errors (an internal panic); the instance is unusable. Always on."/>
    <Category name="logCalls" description="One line per fmi2 function call with its arguments (verbose)."/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.2" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="edgt">
      <Gearbox file="resources/gearbox.toml" sha256="fab7e44b2d074fd7369d0995bfd21502dc43e913dcba2042c3c47640dc28f63a"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="input_torque" valueReference="0" description="Driving torque on the differential sun s1 (input shaft), counter-clockwise positive. Start: rated 1 MW at 3000 r/min, T_D = P/omega_in." causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="3183.0988618379065"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="load_torque" valueReference="1" description="Load torque on the output carrier H, resisting its rotation. Start: balanced, T_L = i*T_D less the losses referred to the carrier (the overall ratio i = 9.863636)." causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="30685.007913691643"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="planet_bearing_model" valueReference="2" description="Planet supports of both stages: 0 = oil-film journal bearings (4 stiffness and 4 damping coefficients, short-bearing theory), 1 = isotropic springs (planet_spring_stiffness); the start value is the gearbox file&apos;s model.planet_support." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="differential_eccentricity" valueReference="3" description="Eccentricity ratio epsilon of the differential-stage planet journal bearings, 0 &lt; epsilon &lt; 1 (gearbox file: differential.planet_bearing.eccentricity)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="0.999" start="0.37"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="differential_clearance_ratio" valueReference="4" description="Clearance-to-radius ratio psi = c/R of the differential-stage planet journal bearings, a fraction (0.001 = 1 per mille)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-5" max="0.05" start="0.001"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="differential_viscosity" valueReference="5" description="Dynamic viscosity mu of the oil in the differential-stage planet journal bearings." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0.0001" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="encased_eccentricity" valueReference="6" description="Eccentricity ratio epsilon of the encased-stage planet journal bearings, 0 &lt; epsilon &lt; 1 (gearbox file: encased.planet_bearing.eccentricity)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="0.999" start="0.37"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="encased_clearance_ratio" valueReference="7" description="Clearance-to-radius ratio psi = c/R of the encased-stage planet journal bearings, a fraction (0.001 = 1 per mille)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-5" max="0.05" start="0.001"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="encased_viscosity" valueReference="8" description="Dynamic viscosity mu of the oil in the encased-stage planet journal bearings." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0.0001" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="planet_spring_stiffness" valueReference="9" description="Isotropic planet support stiffness of the comparison model (planet_bearing_model = 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000" max="10000000000000" start="6000000"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="mesh_damping_ratio" valueReference="10" description="Damping ratio zeta of every gear mesh, c = 2*zeta*sqrt(k0*m_a*m_b/(m_a+m_b))." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.07"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="differential_error_amplitude" valueReference="11" description="Transmission-error amplitude E of every differential-stage mesh, e = E*cos(beta_b)*sin(mesh angle + phi0)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.001" start="1e-6"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="encased_error_amplitude" valueReference="12" description="Transmission-error amplitude E of every encased-stage mesh, e = E*cos(beta_b)*sin(mesh angle + phi0)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.001" start="1e-6"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="steps_per_period" valueReference="13" description="Internal integrator steps per period of the resolved frequency (highest retained mesh harmonic, or three times the highest natural frequency below four times it)." causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="10000" start="16"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rho_inf" valueReference="14" description="High-frequency spectral radius of the generalized-alpha integrator (1 = trapezoidal rule)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="initial_speed" valueReference="15" description="Input (sun s1) speed at the start, counter-clockwise positive (ahead); 0 starts from rest, a negative value runs astern. The train starts from the static solution at this speed and the start torques." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000" max="10000" start="314.1592653589793"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="max_speed" valueReference="16" description="Overspeed limit of the free speed mode: a step in which |input speed| exceeds it ends with fmi2Discard (a runaway: the torques far from balanced). Default three times the rated 3000 r/min." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="10000" start="942.4777960769379"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="max_internal_steps" valueReference="17" description="Most internal integrator steps one fmi2DoStep may take: a longer communication step is refused with fmi2Error before it starts, a free-speed step that would need more ends with fmi2Discard. The default bounds one call to about 2 s of computing at worst (a few microseconds per step); raise it (up to 1e7, about 100 s) for long communication steps." causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000000" start="200000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="speed_mode" valueReference="18" description="0 = prescribed: the rigid-body speed is held at initial_speed; 1 = free: the torques drive the train, J*dOmega/dt = i*T_D - T_L." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="statistics_start_time" valueReference="19" description="Start of the running statistics (mesh_force_rms_*, dynamic_deviation_*): internal steps ending at or after this time are accumulated. Changing it clears the statistics." causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="input_inertia" valueReference="20" description="Shaft-line inertia on the input shaft (engine, flywheel, coupling), attached rigidly to the sun s1: it joins the rigid-body rotation (free speed mode) and the sun&apos;s torsion." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="output_inertia" valueReference="21" description="Shaft-line inertia on the output shaft (propeller with entrained water, shafting), attached rigidly to the carrier H: it joins the rigid-body rotation and the carrier&apos;s torsion." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ratio" valueReference="22" description="Overall speed ratio i = omega_in/omega_out = 1 + u1*(1 + u2) (Willis, no slip)." causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="train_inertia_input" valueReference="23" description="The gear train&apos;s own rotational inertia referred to the input shaft, J/i^2 (every member turning with the kinematic speed ratio; input_inertia not included)." causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="train_inertia_output" valueReference="24" description="The gear train&apos;s own rotational inertia referred to the output shaft, J (output_inertia not included)." causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="input_speed" valueReference="25" description="Speed of the input sun s1: i*Omega + d(theta_s1)/dt (rigid-body rotation plus elastic part)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="output_speed" valueReference="26" description="Speed of the output carrier H: Omega + d(theta_H)/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="input_speed_mean" valueReference="27" description="Mean speed of the input sun s1 over the last communication step: its angle increment divided by the step size (before the first step: input_speed). Feed this back to an engine model: it carries no aliased mesh-frequency vibration. A step whose mean leaves the range fails (fmi2Discard)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-20000" max="20000"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="output_speed_mean" valueReference="28" description="Mean speed of the output carrier H over the last communication step: its angle increment divided by the step size (before the first step: output_speed). Feed this back to a propeller model. A step whose mean leaves the range fails (fmi2Discard)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-20000" max="20000"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="input_angle" valueReference="29" description="Rotation of the input sun s1 since the start: i*Phi + theta_s1 less its value at the start (the static wind-up), so 0 at the start, and less the quasi-static shifts of the re-assemblies (documentation/model.md 16.6)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="output_angle" valueReference="30" description="Rotation of the output carrier H since the start: Phi + theta_H less its value at the start, so 0 at the start, and less the quasi-static shifts of the re-assemblies (documentation/model.md 16.6)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="output_torque" valueReference="31" description="Torque the train delivers to the output shaft through the carrier H: the differential planet pins, r_c*sum(F_eta), plus the f2-H sleeve, kappa*(theta_f2 - theta_H) + c*(omega_f2 - omega_H), plus the losses&apos; torque on H (the planets&apos; friction reacted on it less the carrier bearing&apos;s drag); pin forces K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="input_power" valueReference="32" description="Power delivered by the input torque: input_torque*input_speed." causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="output_power" valueReference="33" description="Power delivered into the carrier: output_torque*output_speed." causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="static_mesh_force_differential" valueReference="34" description="Static transverse mesh force of the differential stage at the current input torque, T/(N*r_b) with 3 planets (negative when the torque is reversed)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="static_mesh_force_encased" valueReference="35" description="Static transverse mesh force of the encased stage at the current input torque, T/(N*r_b) with 5 planets (negative when the torque is reversed)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="contact_loss" valueReference="36" description="1 if during the last communication step the teeth of some mesh separated: free inside the backlash at an internal step (rattle, a reversal), or, averaged model in its linear step, a force with the steady state&apos;s excursion across zero. Else 0. Which flank carries: contact_state_*." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="load_sharing_instantaneous_differential" valueReference="37" description="Instantaneous force ratio of the differential stage (3 planets): max |F| over the planets at this instant divided by |mean F|, for the sun and the ring meshes apart, the larger of the two (it carries the mesh dynamics, so it exceeds 1 without any error; 0 when the stage carries no load). Not the load-sharing factor K_gamma: see load_sharing_factor_differential." causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="load_sharing_instantaneous_encased" valueReference="38" description="Instantaneous force ratio of the encased stage (5 planets): max |F| over the planets at this instant divided by |mean F|, for the sun and the ring meshes apart, the larger of the two (it carries the mesh dynamics, so it exceeds 1 without any error; 0 when the stage carries no load). Not the load-sharing factor K_gamma: see load_sharing_factor_encased." causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="dynamic_deviation_differential_external" valueReference="39" description="Dynamic deviation S of the differential sun-planet meshes (rms definition of the theory manual documentation/model.md, section 10): sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage at the current input torque, time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="dynamic_deviation_differential_internal" valueReference="40" description="Dynamic deviation S of the differential ring-planet meshes (rms definition of the theory manual documentation/model.md, section 10): sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage at the current input torque, time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="dynamic_deviation_encased_external" valueReference="41" description="Dynamic deviation S of the encased sun-planet meshes (rms definition of the theory manual documentation/model.md, section 10): sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage at the current input torque, time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="dynamic_deviation_encased_internal" valueReference="42" description="Dynamic deviation S of the encased ring-planet meshes (rms definition of the theory manual documentation/model.md, section 10): sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage at the current input torque, time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="mesh_force_differential_external_1" valueReference="43" description="Transverse line-of-action force of mesh differential_external_1, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_external_1)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="mesh_force_differential_internal_1" valueReference="44" description="Transverse line-of-action force of mesh differential_internal_1, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_internal_1)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="mesh_force_differential_external_2" valueReference="45" description="Transverse line-of-action force of mesh differential_external_2, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_external_2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="mesh_force_differential_internal_2" valueReference="46" description="Transverse line-of-action force of mesh differential_internal_2, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_internal_2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="mesh_force_differential_external_3" valueReference="47" description="Transverse line-of-action force of mesh differential_external_3, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_external_3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="mesh_force_differential_internal_3" valueReference="48" description="Transverse line-of-action force of mesh differential_internal_3, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_differential_internal_3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="mesh_force_encased_external_1" valueReference="49" description="Transverse line-of-action force of mesh encased_external_1, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_external_1)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="mesh_force_encased_internal_1" valueReference="50" description="Transverse line-of-action force of mesh encased_internal_1, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_internal_1)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="mesh_force_encased_external_2" valueReference="51" description="Transverse line-of-action force of mesh encased_external_2, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_external_2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="mesh_force_encased_internal_2" valueReference="52" description="Transverse line-of-action force of mesh encased_internal_2, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_internal_2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="mesh_force_encased_external_3" valueReference="53" description="Transverse line-of-action force of mesh encased_external_3, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_external_3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="mesh_force_encased_internal_3" valueReference="54" description="Transverse line-of-action force of mesh encased_internal_3, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_internal_3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="mesh_force_encased_external_4" valueReference="55" description="Transverse line-of-action force of mesh encased_external_4, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_external_4)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="mesh_force_encased_internal_4" valueReference="56" description="Transverse line-of-action force of mesh encased_internal_4, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_internal_4)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="mesh_force_encased_external_5" valueReference="57" description="Transverse line-of-action force of mesh encased_external_5, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_external_5)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="mesh_force_encased_internal_5" valueReference="58" description="Transverse line-of-action force of mesh encased_internal_5, both helices; positive on the drive flank of forward operation, negative on the coast flank, zero while the teeth fly free inside the backlash (see contact_state_encased_internal_5)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="dte_differential_external_1" valueReference="59" description="Dynamic transmission error of mesh differential_external_1: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="dte_differential_internal_1" valueReference="60" description="Dynamic transmission error of mesh differential_internal_1: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="dte_differential_external_2" valueReference="61" description="Dynamic transmission error of mesh differential_external_2: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="dte_differential_internal_2" valueReference="62" description="Dynamic transmission error of mesh differential_internal_2: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="dte_differential_external_3" valueReference="63" description="Dynamic transmission error of mesh differential_external_3: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="dte_differential_internal_3" valueReference="64" description="Dynamic transmission error of mesh differential_internal_3: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="dte_encased_external_1" valueReference="65" description="Dynamic transmission error of mesh encased_external_1: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="dte_encased_internal_1" valueReference="66" description="Dynamic transmission error of mesh encased_internal_1: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="dte_encased_external_2" valueReference="67" description="Dynamic transmission error of mesh encased_external_2: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="dte_encased_internal_2" valueReference="68" description="Dynamic transmission error of mesh encased_internal_2: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="dte_encased_external_3" valueReference="69" description="Dynamic transmission error of mesh encased_external_3: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="dte_encased_internal_3" valueReference="70" description="Dynamic transmission error of mesh encased_internal_3: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="dte_encased_external_4" valueReference="71" description="Dynamic transmission error of mesh encased_external_4: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="dte_encased_internal_4" valueReference="72" description="Dynamic transmission error of mesh encased_internal_4: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="dte_encased_external_5" valueReference="73" description="Dynamic transmission error of mesh encased_external_5: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="dte_encased_internal_5" valueReference="74" description="Dynamic transmission error of mesh encased_internal_5: transverse line-of-action deflection including the error, (w^T q + e)/cos(beta_b)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="bearing_force_differential_1_radial" valueReference="75" description="Force of planet differential_1 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="bearing_force_differential_1_tangential" valueReference="76" description="Force of planet differential_1 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="bearing_force_differential_2_radial" valueReference="77" description="Force of planet differential_2 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="bearing_force_differential_2_tangential" valueReference="78" description="Force of planet differential_2 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="bearing_force_differential_3_radial" valueReference="79" description="Force of planet differential_3 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="bearing_force_differential_3_tangential" valueReference="80" description="Force of planet differential_3 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="bearing_force_encased_1_radial" valueReference="81" description="Force of planet encased_1 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="bearing_force_encased_1_tangential" valueReference="82" description="Force of planet encased_1 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="bearing_force_encased_2_radial" valueReference="83" description="Force of planet encased_2 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="bearing_force_encased_2_tangential" valueReference="84" description="Force of planet encased_2 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="bearing_force_encased_3_radial" valueReference="85" description="Force of planet encased_3 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="bearing_force_encased_3_tangential" valueReference="86" description="Force of planet encased_3 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="bearing_force_encased_4_radial" valueReference="87" description="Force of planet encased_4 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="bearing_force_encased_4_tangential" valueReference="88" description="Force of planet encased_4 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="bearing_force_encased_5_radial" valueReference="89" description="Force of planet encased_5 on its pin, radial (zeta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="bearing_force_encased_5_tangential" valueReference="90" description="Force of planet encased_5 on its pin, tangential (eta) component: K*Delta + D*dDelta/dt." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="mesh_force_rms_differential_external_1" valueReference="91" description="RMS of the force of mesh differential_external_1, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="mesh_force_rms_differential_internal_1" valueReference="92" description="RMS of the force of mesh differential_internal_1, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="mesh_force_rms_differential_external_2" valueReference="93" description="RMS of the force of mesh differential_external_2, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="mesh_force_rms_differential_internal_2" valueReference="94" description="RMS of the force of mesh differential_internal_2, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="mesh_force_rms_differential_external_3" valueReference="95" description="RMS of the force of mesh differential_external_3, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="mesh_force_rms_differential_internal_3" valueReference="96" description="RMS of the force of mesh differential_internal_3, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="mesh_force_rms_encased_external_1" valueReference="97" description="RMS of the force of mesh encased_external_1, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="mesh_force_rms_encased_internal_1" valueReference="98" description="RMS of the force of mesh encased_internal_1, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="mesh_force_rms_encased_external_2" valueReference="99" description="RMS of the force of mesh encased_external_2, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="mesh_force_rms_encased_internal_2" valueReference="100" description="RMS of the force of mesh encased_internal_2, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="mesh_force_rms_encased_external_3" valueReference="101" description="RMS of the force of mesh encased_external_3, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="mesh_force_rms_encased_internal_3" valueReference="102" description="RMS of the force of mesh encased_internal_3, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="mesh_force_rms_encased_external_4" valueReference="103" description="RMS of the force of mesh encased_external_4, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="mesh_force_rms_encased_internal_4" valueReference="104" description="RMS of the force of mesh encased_internal_4, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="mesh_force_rms_encased_external_5" valueReference="105" description="RMS of the force of mesh encased_external_5, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="mesh_force_rms_encased_internal_5" valueReference="106" description="RMS of the force of mesh encased_internal_5, sqrt(mean(F^2)), time-weighted over the internal steps since statistics_start_time (0 before)." causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="mesh_force_max_differential_external_1" valueReference="107" description="Largest force of mesh differential_external_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="mesh_force_min_differential_external_1" valueReference="108" description="Smallest force of mesh differential_external_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="mesh_force_max_differential_internal_1" valueReference="109" description="Largest force of mesh differential_internal_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="mesh_force_min_differential_internal_1" valueReference="110" description="Smallest force of mesh differential_internal_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="mesh_force_max_differential_external_2" valueReference="111" description="Largest force of mesh differential_external_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="mesh_force_min_differential_external_2" valueReference="112" description="Smallest force of mesh differential_external_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="mesh_force_max_differential_internal_2" valueReference="113" description="Largest force of mesh differential_internal_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="mesh_force_min_differential_internal_2" valueReference="114" description="Smallest force of mesh differential_internal_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="mesh_force_max_differential_external_3" valueReference="115" description="Largest force of mesh differential_external_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="mesh_force_min_differential_external_3" valueReference="116" description="Smallest force of mesh differential_external_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="mesh_force_max_differential_internal_3" valueReference="117" description="Largest force of mesh differential_internal_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="mesh_force_min_differential_internal_3" valueReference="118" description="Smallest force of mesh differential_internal_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="mesh_force_max_encased_external_1" valueReference="119" description="Largest force of mesh encased_external_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="mesh_force_min_encased_external_1" valueReference="120" description="Smallest force of mesh encased_external_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="mesh_force_max_encased_internal_1" valueReference="121" description="Largest force of mesh encased_internal_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="mesh_force_min_encased_internal_1" valueReference="122" description="Smallest force of mesh encased_internal_1 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="mesh_force_max_encased_external_2" valueReference="123" description="Largest force of mesh encased_external_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="mesh_force_min_encased_external_2" valueReference="124" description="Smallest force of mesh encased_external_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="mesh_force_max_encased_internal_2" valueReference="125" description="Largest force of mesh encased_internal_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="mesh_force_min_encased_internal_2" valueReference="126" description="Smallest force of mesh encased_internal_2 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="mesh_force_max_encased_external_3" valueReference="127" description="Largest force of mesh encased_external_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="mesh_force_min_encased_external_3" valueReference="128" description="Smallest force of mesh encased_external_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="mesh_force_max_encased_internal_3" valueReference="129" description="Largest force of mesh encased_internal_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="mesh_force_min_encased_internal_3" valueReference="130" description="Smallest force of mesh encased_internal_3 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="mesh_force_max_encased_external_4" valueReference="131" description="Largest force of mesh encased_external_4 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="mesh_force_min_encased_external_4" valueReference="132" description="Smallest force of mesh encased_external_4 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="mesh_force_max_encased_internal_4" valueReference="133" description="Largest force of mesh encased_internal_4 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="mesh_force_min_encased_internal_4" valueReference="134" description="Smallest force of mesh encased_internal_4 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="mesh_force_max_encased_external_5" valueReference="135" description="Largest force of mesh encased_external_5 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="mesh_force_min_encased_external_5" valueReference="136" description="Smallest force of mesh encased_external_5 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="mesh_force_max_encased_internal_5" valueReference="137" description="Largest force of mesh encased_internal_5 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="mesh_force_min_encased_internal_5" valueReference="138" description="Smallest force of mesh encased_internal_5 over the internal steps of the last communication step (before the first step: the current force; averaged mesh model in its linear stretch: the mean force plus the steady state&apos;s excursion, see mesh_model)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="mesh_model" valueReference="139" description="Mesh fidelity: 0 = resolved (time-varying mesh stiffness and transmission error, internal steps of a few microseconds), 1 = averaged (mean mesh stiffness without mesh-frequency excitation, advanced exactly in internal steps of at most 1 ms: system-level co-simulation, hundreds of times faster). In averaged mode the mesh-force envelopes and RMS values add the dynamic part of the harmonic-balance steady state at the current speed and torques (solved again after a speed change of 0.5-4 % by the envelope&apos;s own change, where the speed settles, or where the input torque leaves a +-25 % band or reverses; recombined after smaller torque changes): mesh_force_max_/min_ are the mean force plus the steady state&apos;s whole excursion (not only that of the last step), load_sharing_instantaneous_* is that of the mean forces; where there is no steady state (standstill, an unstable point) a warning says so and they carry no mesh dynamics. Where a mesh may leave its flank (a reversal, low load, rattle) the averaged model runs resolved, with tooth contact, until every mesh is back on its flank. See documentation/model.md." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="bearing_min_film_differential_1" valueReference="140" description="Minimum oil-film thickness of differential planet bearing 1 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="bearing_min_film_differential_2" valueReference="141" description="Minimum oil-film thickness of differential planet bearing 2 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="bearing_min_film_differential_3" valueReference="142" description="Minimum oil-film thickness of differential planet bearing 3 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="bearing_min_film_encased_1" valueReference="143" description="Minimum oil-film thickness of encased planet bearing 1 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="bearing_min_film_encased_2" valueReference="144" description="Minimum oil-film thickness of encased planet bearing 2 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="bearing_min_film_encased_3" valueReference="145" description="Minimum oil-film thickness of encased planet bearing 3 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="bearing_min_film_encased_4" valueReference="146" description="Minimum oil-film thickness of encased planet bearing 4 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="bearing_min_film_encased_5" valueReference="147" description="Minimum oil-film thickness of encased planet bearing 5 at its instantaneous film force: c(1 - eps) of the short-bearing film that carries that force at the journal speed (documentation/model.md 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed friction)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="bearing_friction_power_total" valueReference="148" description="Friction power of every journal bearing, the planets&apos; and the carrier bearing&apos;s, at their instantaneous film forces (short-bearing film, documentation/model.md 7.7; 0 for spring supports): the films&apos; reading of the dynamic forces. The bearing friction that acts on the power flow, at the static loads, is in power_loss_differential, power_loss_encased and power_loss_total." causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="load_sharing_factor_differential" valueReference="149" description="Load-sharing factor K_gamma of the differential stage (3 planets) in the sense of ISO 6336-1 / AGMA 6123: the largest time-mean mesh force over the planets divided by the mean of all, for the sun and the ring meshes apart (with the losses a planet&apos;s two meshes differ by its loss torque), the larger of the two; the means time-weighted over the internal steps since statistics_start_time whose input torque is at least 1e-3 of the rated (the forces signed by the loaded flank; 0 before any such step). 1 without pin-position errors. Once a mesh loses contact (contact_loss) it is no longer a load-sharing factor: its mean force then includes time off the loaded flank, and the ratio can grow far beyond any rating value (e.g. 50 with millimetre pin errors)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="load_sharing_factor_encased" valueReference="150" description="Load-sharing factor K_gamma of the encased stage (5 planets) in the sense of ISO 6336-1 / AGMA 6123: the largest time-mean mesh force over the planets divided by the mean of all, for the sun and the ring meshes apart (with the losses a planet&apos;s two meshes differ by its loss torque), the larger of the two; the means time-weighted over the internal steps since statistics_start_time whose input torque is at least 1e-3 of the rated (the forces signed by the loaded flank; 0 before any such step). 1 without pin-position errors. Once a mesh loses contact (contact_loss) it is no longer a load-sharing factor: its mean force then includes time off the loaded flank, and the ratio can grow far beyond any rating value (e.g. 50 with millimetre pin errors)." causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="pin_tangential_error_differential_1" valueReference="151" description="Tangential pin-position error of planet 1 of the differential stage (gearbox file: differential.pin_tangential_errors[0]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="pin_tangential_error_differential_2" valueReference="152" description="Tangential pin-position error of planet 2 of the differential stage (gearbox file: differential.pin_tangential_errors[1]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="pin_tangential_error_differential_3" valueReference="153" description="Tangential pin-position error of planet 3 of the differential stage (gearbox file: differential.pin_tangential_errors[2]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="pin_radial_error_differential_1" valueReference="154" description="Radial pin-position error of planet 1 of the differential stage (gearbox file: differential.pin_radial_errors[0]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="pin_radial_error_differential_2" valueReference="155" description="Radial pin-position error of planet 2 of the differential stage (gearbox file: differential.pin_radial_errors[1]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="pin_radial_error_differential_3" valueReference="156" description="Radial pin-position error of planet 3 of the differential stage (gearbox file: differential.pin_radial_errors[2]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="pin_tangential_error_encased_1" valueReference="157" description="Tangential pin-position error of planet 1 of the encased stage (gearbox file: encased.pin_tangential_errors[0]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="pin_tangential_error_encased_2" valueReference="158" description="Tangential pin-position error of planet 2 of the encased stage (gearbox file: encased.pin_tangential_errors[1]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="pin_tangential_error_encased_3" valueReference="159" description="Tangential pin-position error of planet 3 of the encased stage (gearbox file: encased.pin_tangential_errors[2]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="pin_tangential_error_encased_4" valueReference="160" description="Tangential pin-position error of planet 4 of the encased stage (gearbox file: encased.pin_tangential_errors[3]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="pin_tangential_error_encased_5" valueReference="161" description="Tangential pin-position error of planet 5 of the encased stage (gearbox file: encased.pin_tangential_errors[4]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="pin_radial_error_encased_1" valueReference="162" description="Radial pin-position error of planet 1 of the encased stage (gearbox file: encased.pin_radial_errors[0]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="pin_radial_error_encased_2" valueReference="163" description="Radial pin-position error of planet 2 of the encased stage (gearbox file: encased.pin_radial_errors[1]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="pin_radial_error_encased_3" valueReference="164" description="Radial pin-position error of planet 3 of the encased stage (gearbox file: encased.pin_radial_errors[2]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="pin_radial_error_encased_4" valueReference="165" description="Radial pin-position error of planet 4 of the encased stage (gearbox file: encased.pin_radial_errors[3]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="pin_radial_error_encased_5" valueReference="166" description="Radial pin-position error of planet 5 of the encased stage (gearbox file: encased.pin_radial_errors[4]): the pin&apos;s offset from its nominal position, entering as a static offset of the planet bearing (documentation/model.md, load sharing)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="backlash_differential" valueReference="167" description="Normal backlash j_bn of every differential-stage mesh: the free play between the coast flanks when the drive flanks touch (gearbox file: differential.backlash; left out there: ISO/TR 10064-2&apos;s recommended minimum 2/3*(0.06 + 0.0005*a + 0.03*m_n) mm for the centre distance a and the normal module m_n in mm). The teeth separate, fly through it and strike the other flank (documentation/model.md, the coast flank)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.005" start="0.00016634187259642464"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="backlash_encased" valueReference="168" description="Normal backlash j_bn of every encased-stage mesh: the free play between the coast flanks when the drive flanks touch (gearbox file: encased.backlash; left out there: ISO/TR 10064-2&apos;s recommended minimum 2/3*(0.06 + 0.0005*a + 0.03*m_n) mm for the centre distance a and the normal module m_n in mm). The teeth separate, fly through it and strike the other flank (documentation/model.md, the coast flank)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.005" start="0.00020896111993515577"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="contact_state_differential_external_1" valueReference="169" description="Flank of mesh differential_external_1 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="contact_state_differential_internal_1" valueReference="170" description="Flank of mesh differential_internal_1 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="contact_state_differential_external_2" valueReference="171" description="Flank of mesh differential_external_2 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="contact_state_differential_internal_2" valueReference="172" description="Flank of mesh differential_internal_2 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="contact_state_differential_external_3" valueReference="173" description="Flank of mesh differential_external_3 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="contact_state_differential_internal_3" valueReference="174" description="Flank of mesh differential_internal_3 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="contact_state_encased_external_1" valueReference="175" description="Flank of mesh encased_external_1 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="contact_state_encased_internal_1" valueReference="176" description="Flank of mesh encased_internal_1 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="contact_state_encased_external_2" valueReference="177" description="Flank of mesh encased_external_2 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="contact_state_encased_internal_2" valueReference="178" description="Flank of mesh encased_internal_2 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="contact_state_encased_external_3" valueReference="179" description="Flank of mesh encased_external_3 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="contact_state_encased_internal_3" valueReference="180" description="Flank of mesh encased_internal_3 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="contact_state_encased_external_4" valueReference="181" description="Flank of mesh encased_external_4 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="contact_state_encased_internal_4" valueReference="182" description="Flank of mesh encased_internal_4 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="contact_state_encased_external_5" valueReference="183" description="Flank of mesh encased_external_5 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="contact_state_encased_internal_5" valueReference="184" description="Flank of mesh encased_internal_5 at the end of the last communication step: 1 the drive flank, 0 free (inside the backlash), -1 the coast flank." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="impacts_differential" valueReference="185" description="Impacts in the differential stage since the start: entries of its meshes into contact from free flight inside the backlash (a flank striking after a separation)." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="impacts_encased" valueReference="186" description="Impacts in the encased stage since the start: entries of its meshes into contact from free flight inside the backlash (a flank striking after a separation)." causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="mesh_backlash_differential_external_1" valueReference="187" description="Normal backlash of mesh differential_external_1 alone, for a worn or tolerance case (gearbox file: differential.sun_mesh_backlash[0]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="mesh_backlash_differential_internal_1" valueReference="188" description="Normal backlash of mesh differential_internal_1 alone, for a worn or tolerance case (gearbox file: differential.ring_mesh_backlash[0]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="mesh_backlash_differential_external_2" valueReference="189" description="Normal backlash of mesh differential_external_2 alone, for a worn or tolerance case (gearbox file: differential.sun_mesh_backlash[1]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="mesh_backlash_differential_internal_2" valueReference="190" description="Normal backlash of mesh differential_internal_2 alone, for a worn or tolerance case (gearbox file: differential.ring_mesh_backlash[1]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="mesh_backlash_differential_external_3" valueReference="191" description="Normal backlash of mesh differential_external_3 alone, for a worn or tolerance case (gearbox file: differential.sun_mesh_backlash[2]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="mesh_backlash_differential_internal_3" valueReference="192" description="Normal backlash of mesh differential_internal_3 alone, for a worn or tolerance case (gearbox file: differential.ring_mesh_backlash[2]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="mesh_backlash_encased_external_1" valueReference="193" description="Normal backlash of mesh encased_external_1 alone, for a worn or tolerance case (gearbox file: encased.sun_mesh_backlash[0]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="mesh_backlash_encased_internal_1" valueReference="194" description="Normal backlash of mesh encased_internal_1 alone, for a worn or tolerance case (gearbox file: encased.ring_mesh_backlash[0]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="mesh_backlash_encased_external_2" valueReference="195" description="Normal backlash of mesh encased_external_2 alone, for a worn or tolerance case (gearbox file: encased.sun_mesh_backlash[1]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="mesh_backlash_encased_internal_2" valueReference="196" description="Normal backlash of mesh encased_internal_2 alone, for a worn or tolerance case (gearbox file: encased.ring_mesh_backlash[1]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="mesh_backlash_encased_external_3" valueReference="197" description="Normal backlash of mesh encased_external_3 alone, for a worn or tolerance case (gearbox file: encased.sun_mesh_backlash[2]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="mesh_backlash_encased_internal_3" valueReference="198" description="Normal backlash of mesh encased_internal_3 alone, for a worn or tolerance case (gearbox file: encased.ring_mesh_backlash[2]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="mesh_backlash_encased_external_4" valueReference="199" description="Normal backlash of mesh encased_external_4 alone, for a worn or tolerance case (gearbox file: encased.sun_mesh_backlash[3]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="mesh_backlash_encased_internal_4" valueReference="200" description="Normal backlash of mesh encased_internal_4 alone, for a worn or tolerance case (gearbox file: encased.ring_mesh_backlash[3]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="mesh_backlash_encased_external_5" valueReference="201" description="Normal backlash of mesh encased_external_5 alone, for a worn or tolerance case (gearbox file: encased.sun_mesh_backlash[4]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="mesh_backlash_encased_internal_5" valueReference="202" description="Normal backlash of mesh encased_internal_5 alone, for a worn or tolerance case (gearbox file: encased.ring_mesh_backlash[4]); 0 = the stage&apos;s (backlash_differential or backlash_encased). At least 1e-5 m where given." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.005" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="losses" valueReference="203" description="1 = the gearbox&apos;s losses act on the power flow (mesh friction, the planet- and carrier-bearing films, the no-load loss: documentation/model.md, losses), 0 = the lossless model of the paper; the start value is the gearbox file&apos;s losses.enabled." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="power_loss_differential" valueReference="204" description="Power loss of the differential stage, mean over the last communication step: the friction of its meshes (ISO/TR 14179-2: Ohlendorf&apos;s tooth loss factor, Schlenk&apos;s coefficient of friction) and of its planet bearings&apos; films. The losses act as torques on the members that carry them (gearbox file: [losses]; documentation/model.md, losses)." causality="output" variability="continuous" initial="calculated">
      <Real unit="W" min="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="power_loss_encased" valueReference="205" description="Power loss of the encased stage, mean over the last communication step: the friction of its meshes (ISO/TR 14179-2: Ohlendorf&apos;s tooth loss factor, Schlenk&apos;s coefficient of friction) and of its planet bearings&apos; films. The losses act as torques on the members that carry them (gearbox file: [losses]; documentation/model.md, losses)." causality="output" variability="continuous" initial="calculated">
      <Real unit="W" min="0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="power_loss_total" valueReference="206" description="Every power loss, mean over the last communication step: both stages, the carrier bearing&apos;s film and the no-load loss. In steady running the input power less the output power (input torque x input speed, load torque x output speed)." causality="output" variability="continuous" initial="calculated">
      <Real unit="W" min="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="efficiency" valueReference="207" description="Efficiency over the last communication step: 1 - power_loss_total / the larger of the mean input and output powers (output over input power when the power flows in, input over output when it flows back); 0 with no power through." causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 16" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 16 21 22 140 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
