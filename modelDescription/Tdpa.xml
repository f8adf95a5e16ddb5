<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tdpa" guid="{a2b8b6d0-475c-8d46-a09c-9e4783491d1b}" description="Cooperative position synchronisation with TDPA passivity observer/controller and landing state machine (one instance per vehicle)" author="The uav-ugv-landing developers" version="0.1.0" copyright="Copyright (c) 2026 The uav-ugv-landing developers" license="MIT OR Apache-2.0 (texts in documentation/LICENSE-MIT.txt, documentation/LICENSE-APACHE.txt)" generationTool="fmi2-export (uav-ugv-landing)" generationDateAndTime="2026-12-18T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tdpa" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="(m/s)/N">
      <BaseUnit kg="-1" s="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, termination, reset, model events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard (the model asked to stop)"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (a caught panic)"/>
    <Category name="logAll" description="Every message, including debug detail"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="120" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="side" valueReference="1" description="Role: 0 = aircraft (eqs. 18, 20), 1 = ground vehicle (eqs. 19, 21)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="port" valueReference="2" description="Energy port: 0 = paper&apos;s scalar &lt;V_k - v_land, f&gt;, 1 = 2-D &lt;v - v_land e_x, f_vec&gt; (docs/tdpa-reduced-study.md, finding 5)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="effort_mode" valueReference="3" description="Effort: 0 = total thrust/force (paper), 1 = deviation from trim f - f_trim (freezes, docs/tdpa-reduced-study.md, finding 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_land" valueReference="4" description="Landing ground speed, the constant current source added after the PC" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1" max="100" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="kp_x" valueReference="5" description="Proportional gain of C_X (along-track)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="ki_x" valueReference="6" description="Integral gain of C_X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_x" valueReference="7" description="Derivative gain of C_X (on the filtered derivative of the estimate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="kp_y" valueReference="8" description="Proportional gain of C_Y (lateral; tuned in the full system for a 0.85 s no-TDPA lateral delay margin, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ki_y" valueReference="9" description="Integral gain of C_Y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_y" valueReference="10" description="Derivative gain of C_Y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="T_f" valueReference="11" description="Time constant of the derivative filter of C_X and C_Y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="dv_x_max" valueReference="12" description="Along-track synchronisation authority |C_X| &lt;= dv_x_max (PID output limit, anti-windup)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="50" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="dv_y_max" valueReference="13" description="Lateral synchronisation authority |C_Y| &lt;= dv_y_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="50" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="Z_sat_min_a" valueReference="14" description="Z_sat lower ground-speed bound, aircraft side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="200" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="Z_sat_max_a" valueReference="15" description="Z_sat upper ground-speed bound, aircraft side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="200" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="Z_sat_min_g" valueReference="16" description="Z_sat lower ground-speed bound, ground side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="200" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="Z_sat_max_g" valueReference="17" description="Z_sat upper ground-speed bound, ground side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="200" start="28"/>
    </ScalarVariable>
    <ScalarVariable name="chi_max" valueReference="18" description="Course command limit |chi_des| &lt;= chi_max (30 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="eps" valueReference="19" description="The PC acts when W &lt; -eps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0" max="1000000000" start="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="f_eps" valueReference="20" description="Vanishing-effort guard: beta is not reported when |f| &lt;= f_eps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="1000000000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pc_safety" valueReference="21" description="Relative effort uncertainty sigma of the PC: a modified command u is sized with the power P + sigma (|P| + |f(u) - f(u_held)| |v|) + e |v|, e the larger of the effort error measured on the recent commands and the gap between the model&apos;s effort at the held command and the one applied with it (0 = trust the model exactly)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="pc_path" valueReference="22" description="Path of a command the PC modifies: 0 = admittance (towards the centre of the feasible set, midway between the command of zero effort and v_land; the admittance PC of eqs. 14-16), 1 = flow scaling (towards v_land, zero flow; eq. 16&apos;s end on the scalar port with a constant effort)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="budget" valueReference="23" description="Energy accounting: 0 = paper-literal (no initial storage), 1 = initial storage E0 = d0 max(0, f(0).e) from the initial offset (energy tank)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="E0_scale" valueReference="24" description="Scale of the initial storage E0 (1 = the rule as stated; for studies)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="model_err_slope" valueReference="25" description="Study of model error: the effort model&apos;s slopes as the PC sees them are scaled by 1 + model_err_slope (0 = exact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.9" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model_err_offset" valueReference="26" description="Study of model error: the effort line as the PC sees it is shifted by model_err_offset |f| (0 = exact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model_err_lag" valueReference="27" description="Study of model error: the published effort reaches the PC through a first-order lag of this time constant (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model_err_noise" valueReference="28" description="Study of model error: seeded white noise of standard deviation model_err_noise |f| on the effort the PC sees (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model_err_seed" valueReference="29" description="Study of model error: seed of the noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="30" description="Relative-navigation sensor error on the relative position and velocity the controller and the landing state machine receive (GNSS-like Gauss-Markov model; off = exact)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_pos_sigma" valueReference="31" description="Sensor: standard deviation of the fast relative-position noise per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_pos_tau" valueReference="32" description="Sensor: correlation time of the fast relative-position noise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_bias_sigma" valueReference="33" description="Sensor: standard deviation of the relative-position bias per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_bias_tau" valueReference="34" description="Sensor: correlation time of the relative-position bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_vel_sigma" valueReference="35" description="Sensor: standard deviation of the relative-velocity noise per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="1000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_vel_tau" valueReference="36" description="Sensor: correlation time of the relative-velocity noise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_seed" valueReference="37" description="Sensor: seed of the error processes" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="inputs_at_step_end" valueReference="38" description="Inputs are values at t + h (a Gauss-Seidel master stepped the vehicle and channel first): the packet age is t + h - t_sent_r instead of t - t_sent_r" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="landing_enabled" valueReference="39" description="Landing state machine active (false: hold h_des = h_platform + h_sync, the paper&apos;s Fig. 11)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="h_platform" valueReference="40" description="Height of the platform surface above the runway (must match the ground vehicle&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="1.75"/>
    </ScalarVariable>
    <ScalarVariable name="h_app" valueReference="41" description="APPROACH height above the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="500" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="h_sync" valueReference="42" description="SYNC (formation) height above the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="h_flare" valueReference="43" description="Height above the platform at which the flare gate is evaluated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="r_sync" valueReference="44" description="APPROACH -&gt; SYNC when the horizontal distance is below r_sync" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="r_descent" valueReference="45" description="SYNC -&gt; DESCENT needs the distance below r_descent ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="v_descent" valueReference="46" description="... and the relative speed below v_descent ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_descent" valueReference="47" description="... for t_descent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="descent_rate" valueReference="48" description="Ramp rate of h_des in DESCENT" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="20" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="r_abort" valueReference="49" description="DESCENT -&gt; RETRY when the distance exceeds r_abort" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="gate_x" valueReference="50" description="Flare gate bound on |x_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="gate_y" valueReference="51" description="Flare gate bound on |y_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gate_v" valueReference="52" description="Flare gate bound on the relative horizontal speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gate_phi" valueReference="53" description="Flare gate bound on |roll|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="gate_h_tol" valueReference="54" description="The gate is evaluated once h_rel &lt;= h_flare + gate_h_tol" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="final_sink_rate" valueReference="55" description="Largest rate of h_des in FINAL (the flare, down to the hold height)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="20" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="h_final_below" valueReference="56" description="TOUCHDOWN ramps h_des to h_platform - h_final_below (aim below the surface)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="touch_x" valueReference="57" description="Touchdown bound on |x_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="touch_y" valueReference="58" description="Touchdown bound on |y_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="h_hold" valueReference="59" description="Hold height above the platform before the touchdown commit (FINAL ramps to it, HOLD holds it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="t_hold_max" valueReference="60" description="Longest HOLD before a go-around" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="600" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="commit_x" valueReference="61" description="Touchdown commit bound on |x_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="commit_y" valueReference="62" description="Touchdown commit bound on |y_rel|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="commit_v" valueReference="63" description="Touchdown commit bound on the relative horizontal speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="commit_sink" valueReference="64" description="Touchdown commit bound on the sink rate -h_dot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="10" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="level_sink_rate" valueReference="65" description="Rate of h_des down to a level (APPROACH, SYNC): inside TECS&apos;s 2 m/s height-reference limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="20" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="a_v_max" valueReference="66" description="Largest vertical acceleration of the commanded height trajectory (every phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="1000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="td_sink_rate" valueReference="67" description="Ramp rate of h_des in TOUCHDOWN (the touchdown sink rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="h_commit" valueReference="68" description="Below h_commit a violated bound no longer triggers a go-around" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="h_touch" valueReference="69" description="Touchdown when h_rel &lt;= h_touch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="climb_rate" valueReference="70" description="Rate of h_des in APPROACH, SYNC and RETRY" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="retry_h_tol" valueReference="71" description="RETRY -&gt; SYNC when h_rel &gt;= h_sync - retry_h_tol" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="72" description="Own position along the runway (north)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="73" description="Own position across the runway (east)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="74" description="Own height above the runway" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot" valueReference="75" description="Own climb rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="76" description="Own ground velocity x" causality="input" variability="continuous">
      <Real unit="m/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="77" description="Own ground velocity y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_k" valueReference="78" description="Own ground speed (the measured flow of the own input port)" causality="input" variability="continuous">
      <Real unit="m/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="79" description="Own course (direction of the effort vector)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="80" description="Own roll angle (flare gate)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="81" description="Effort line at the held command: f(V&apos;) = clamp(f + df_dV (V&apos; - V_k_des), f_min, f_max); aircraft: T_line (the thrust command T_cmd with the speed-path limits removed), ground: f_est" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_min" valueReference="82" description="Lower bound of the effort over all speed commands (aircraft: T_cmd_lo; the default means none)" causality="input" variability="continuous">
      <Real unit="N" start="-1000000000000"/>
    </ScalarVariable>
    <ScalarVariable name="f_max" valueReference="83" description="Upper bound of the effort over all speed commands (aircraft: T_cmd_hi; the default means none)" causality="input" variability="continuous">
      <Real unit="N" start="1000000000000"/>
    </ScalarVariable>
    <ScalarVariable name="df_min_dh" valueReference="84" description="Slope of f_min with respect to h_des (aircraft: dT_cmd_lo_dh)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_max_dh" valueReference="85" description="Slope of f_max with respect to h_des (aircraft: dT_cmd_hi_dh)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_dhdot" valueReference="86" description="Slope of the effort line with respect to the height-rate command h_dot_des (aircraft: dT_line_dhdot)" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_min_dhdot" valueReference="87" description="Slope of f_min with respect to h_dot_des (aircraft: dT_cmd_lo_dhdot)" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_max_dhdot" valueReference="88" description="Slope of f_max with respect to h_dot_des (aircraft: dT_cmd_hi_dhdot)" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_dV" valueReference="89" description="Slope of the effort line with respect to V_k_des (aircraft: dT_line_dV)" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_dh" valueReference="90" description="Slope of the effort line with respect to h_des (aircraft: dT_line_dh; the landing state machine moves h_des in the same step as the speed command)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat" valueReference="91" description="Lateral effort at the held course command" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="df_lat_dchi" valueReference="92" description="Slope of the lateral effort with respect to chi_des" causality="input" variability="continuous">
      <Real unit="N/rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_trim" valueReference="93" description="Trim effort at the present state (deviation mode only)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_applied" valueReference="94" description="Effort the vehicle actually applied for the previous command (T_cmd_applied / f_est_applied)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_applied" valueReference="95" description="Lateral effort actually applied for the previous command (2-D margin)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x_r" valueReference="96" description="Partner&apos;s delayed position x (packet)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_r" valueReference="97" description="Partner&apos;s delayed position y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vx_r" valueReference="98" description="Partner&apos;s delayed velocity x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vy_r" valueReference="99" description="Partner&apos;s delayed velocity y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_r" valueReference="100" description="Partner&apos;s delayed ground speed (cancels in eqs. 18, 19; informational)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_r" valueReference="101" description="Partner&apos;s delayed effort of its command (scalar port)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_r" valueReference="102" description="Partner&apos;s delayed lateral effort" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fx_r" valueReference="103" description="Partner&apos;s delayed effort vector x (2-D port)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fy_r" valueReference="104" description="Partner&apos;s delayed effort vector y (2-D port)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="e_in_r" valueReference="105" description="Partner&apos;s cumulative input energy of the TDPN this vehicle consumes" causality="input" variability="continuous">
      <Real unit="J" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="epoch_r" valueReference="106" description="Partner&apos;s energy-account epoch" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_sent_r" valueReference="107" description="Send time of the partner&apos;s held packet" causality="input" variability="continuous">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="valid_r" valueReference="108" description="The channel holds a packet (channel output valid)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tdpa_on" valueReference="109" description="PO/PC acts (a rising edge starts a new energy epoch on both sides)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="V_k_des" valueReference="110" description="Ground-speed command after the PC (v_land + v)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chi_des" valueReference="111" description="Course command" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="h_des" valueReference="112" description="Height command (landing state machine, aircraft side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot_des" valueReference="113" description="Rate of the commanded height trajectory, fed forward by the aircraft&apos;s TECS (landing state machine, aircraft side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="flare" valueReference="114" description="Flare mode command to the aircraft (phases FINAL and HOLD)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="115" description="Landing phase: 0 APPROACH, 1 SYNC, 2 DESCENT, 3 FINAL, 4 RETRY, 5 LANDED, 6 HOLD, 7 TOUCHDOWN" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_retry" valueReference="116" description="Number of go-arounds" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="landed" valueReference="117" description="Landing phase LANDED" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="e_in" valueReference="118" description="Packet: own cumulative input energy (eq. 6) of the TDPN this vehicle produces" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="epoch" valueReference="119" description="Packet: own energy-account epoch" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="f_pred" valueReference="120" description="Effort of the command sent, predicted from the vehicle&apos;s effort model (the packet carries the applied f_sent)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_pred" valueReference="121" description="Lateral effort of the command sent, predicted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="fx_pred" valueReference="122" description="Effort vector x of the command sent, predicted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="fy_pred" valueReference="123" description="Effort vector y of the command sent, predicted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_rel_hat" valueReference="124" description="Extrapolated relative position x_g - x_a (eqs. 20, 21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_rel_hat" valueReference="125" description="Extrapolated relative position y_g - y_a" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="age" valueReference="126" description="Measured age of the held packet used in the extrapolation" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="v_hat" valueReference="127" description="Ground-speed command before the PC (after Z_sat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat" valueReference="128" description="Course command before the PC" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="129" description="Passivity observer, eq. 12/13" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="130" description="Adaptive damping of the PC: v = v_hat - beta f" causality="output" variability="continuous" initial="calculated">
      <Real unit="(m/s)/N"/>
    </ScalarVariable>
    <ScalarVariable name="lambda" valueReference="131" description="Effort ratio of the exact PC (1 = unmodified)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_in" valueReference="132" description="Received input energy of the consumed TDPN (held, this epoch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_out" valueReference="133" description="Output energy on the unmodified command, eq. 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_out_sent" valueReference="134" description="Output energy of the commands sent, with their predicted effort" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_pc" valueReference="135" description="Energy dissipated by the PC, E_out - E_out_sent (eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E0" valueReference="136" description="Initial storage of the consumed TDPN in this epoch (0 when budget = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pc_active" valueReference="137" description="The PC modified the command at this step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="margin" valueReference="138" description="Passivity margin from applied quantities: E_in - output energy of (applied effort, command sent)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="margin_pred" valueReference="139" description="Passivity margin from the predicted effort: E_in - E_out_sent" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="n_pc" valueReference="140" description="Steps with the PC active" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_incomplete" valueReference="141" description="Steps where the PC could not meet its energy target (rounding level)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_guard" valueReference="142" description="Steps where the PC acted with a vanishing effort |f| &lt;= f_eps" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_resets" valueReference="143" description="Resets of the energy accounts (epoch changes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="td_settle_rate" valueReference="144" description="Rate at which h_des goes on down once it has reached h_platform - h_final_below (TOUCHDOWN, LANDED); 0 holds it at that aim point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_sent" valueReference="145" description="Packet: effort the vehicle applied over the previous step (its f_applied, less f_trim in deviation mode; 0 before the first of each epoch), for the partner&apos;s input energy (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_sent" valueReference="146" description="Packet: lateral effort the vehicle applied over the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="fx_sent" valueReference="147" description="Packet: applied effort vector x of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="fy_sent" valueReference="148" description="Packet: applied effort vector y of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="e_err" valueReference="149" description="Effort error e the PC allowed for at this step (pessimistic power + e |v|): the larger of the error measured on the recent commands and the gap between the model&apos;s effort at the held command and the effort applied with it (0 when pc_safety = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="v_applied" valueReference="150" description="Speed command the applied effort belongs to, echoed by the vehicle (V_k_des_applied): pairs f_applied with its command in any master (in a Jacobi master the command of two steps ago); negative: not connected, the command sent at the previous step" causality="input" variability="continuous">
      <Real unit="m/s" min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="chi_applied" valueReference="151" description="Course command the applied effort belongs to, echoed by the vehicle (chi_des_applied)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_cmd_hold" valueReference="152" description="Longest time the vehicle keeps a command it read in effect (the aircraft&apos;s autopilot period, t_cmd_hold): the PC reserves the command&apos;s energy over it, rounded up to whole communication steps; 0: the vehicle reads every command (one step)" causality="input" variability="continuous">
      <Real unit="s" min="0" max="60" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="e_drift" valueReference="153" description="Effort drift d the PC allowed for at this step at the unmodified command (pessimistic power + d |v|): the effort model&apos;s change over the last step, counted while the vehicle holds its commands longer than a step (t_cmd_hold), since in a Jacobi master a command acts one step after its model; 0 otherwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="td_from_height" valueReference="154" description="At most once per approach, at the first touchdown commit that finds the aircraft below h_des (where the flare left it), the ramp starts at the aircraft&apos;s height (false: from h_des, the hold height)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="w_floor" valueReference="155" description="Floor of the observer W that the PC keeps, out of the initial storage E0: it acts when the predicted W would fall below min(w_floor, E0), so that a one-step misprediction of the applied effort&apos;s energy smaller than that is paid from the floor, not from passivity (a lower tank threshold; no effect with budget = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0" max="1000000" start="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="154"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
