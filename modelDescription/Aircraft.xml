<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Aircraft" guid="{c0a95a86-44c4-88c7-9abe-f644c7e36de5}" description="6-DOF Aerosonde fixed-wing UAV (Beard &amp; McLain) with TECS on ground speed, lateral autopilot, steady wind, Dryden turbulence and 1-cosine gust" author="The uav-ugv-landing developers" version="0.1.0" copyright="Copyright (c) 2026 The uav-ugv-landing developers" license="MIT OR Apache-2.0 (texts in documentation/LICENSE-MIT.txt, documentation/LICENSE-APACHE.txt)" generationTool="fmi2-export (uav-ugv-landing)" generationDateAndTime="2026-12-18T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Aircraft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="V_k_des" valueReference="1" description="Desired ground speed (horizontal)" causality="input" variability="continuous">
      <Real unit="m/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="chi_des" valueReference="2" description="Desired course, from the runway axis towards y" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_des" valueReference="3" description="Desired height above the runway" causality="input" variability="continuous">
      <Real unit="m" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot_des" valueReference="4" description="Rate of the commanded height trajectory, fed forward by TECS (0: PX4&apos;s law unchanged)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="flare" valueReference="5" description="Flare mode: the pitch loop tracks the height rate with the flare gains FL_PTCH_DAMP, FL_SPDWEIGHT" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="h_platform_g" valueReference="6" description="Ground vehicle: platform surface height above the runway (ground effect, capture)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_edge_g" valueReference="7" description="Ground vehicle: signed horizontal distance of the aircraft to the platform footprint&apos;s edge, &gt; 0 over the platform (ground effect; the default means far from it)" causality="input" variability="continuous">
      <Real unit="m" start="-1000"/>
    </ScalarVariable>
    <ScalarVariable name="x_g" valueReference="8" description="Ground vehicle: platform centre along the runway (capture)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_g" valueReference="9" description="Ground vehicle: platform centre to the right (capture)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vx_g" valueReference="10" description="Ground vehicle: velocity along the runway (capture)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vy_g" valueReference="11" description="Ground vehicle: velocity to the right (capture)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_g" valueReference="12" description="Ground vehicle: heading of the platform (capture)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_g" valueReference="13" description="Ground vehicle: time at which x_g and y_g hold (its t_state); when not written in a communication step, or more than one step from the model time (ignored, with a warning), the time of the write" causality="input" variability="continuous">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_x" valueReference="14" description="The ground vehicle&apos;s flow field at the aircraft, along the runway (added to the wind)" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_y" valueReference="15" description="The ground vehicle&apos;s flow field at the aircraft, to the right" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_z" valueReference="16" description="The ground vehicle&apos;s flow field at the aircraft, upwards" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="captured" valueReference="17" description="The aircraft has touched down on the platform (the ground vehicle&apos;s latched touchdown): from then on it is carried by the platform" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="18" description="Position along the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="19" description="Position to the right of the runway axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="20" description="Height above the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="21" description="Ground velocity along the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="22" description="Ground velocity towards y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot" valueReference="23" description="Rate of climb" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_k" valueReference="24" description="Ground speed (horizontal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="25" description="Course, from the runway axis towards y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="V_a" valueReference="26" description="Airspeed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="27" description="Angle of attack" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="28" description="Sideslip angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="29" description="Roll angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="30" description="Pitch angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="31" description="Heading, from the runway axis towards y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="32" description="Roll rate (body)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="33" description="Pitch rate (body)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="34" description="Yaw rate (body)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_e" valueReference="35" description="Elevator (positive trailing edge down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_a" valueReference="36" description="Aileron" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r" valueReference="37" description="Rudder (yaw damper only; 0 by default)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_t" valueReference="38" description="Throttle 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="39" description="Thrust at the present throttle and airspeed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="T_cmd" valueReference="40" description="Thrust commanded by TECS at the present state for the speed command in effect (V_k_des_applied; effort of the energy port)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="T_trim" valueReference="41" description="Thrust for level trim at the present airspeed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_dV" valueReference="42" description="Exact slope of T_cmd with respect to V_k_des at the present state (0 while a limit acts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_dh" valueReference="43" description="Exact slope of T_cmd with respect to h_des at the present state (0 while a limit acts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="T_line" valueReference="44" description="Thrust command of the speed command in effect (V_k_des_applied) with the speed-path limits removed: the next tick&apos;s T_cmd(V&apos;) = clamp(T_line + dT_line_dV (V&apos; - V_k_des_applied), T_cmd_lo, T_cmd_hi) exactly" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dT_line_dV" valueReference="45" description="Slope of T_line with respect to V_k_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="T_cmd_lo" valueReference="46" description="Thrust command of the lowest speed command at the present state (lower bound of T_cmd over V_k_des)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="T_cmd_hi" valueReference="47" description="Thrust command of the highest speed command at the present state (upper bound of T_cmd over V_k_des)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dT_line_dh" valueReference="48" description="Slope of T_line with respect to h_des (0 while a height-rate limit acts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_lo_dh" valueReference="49" description="Slope of T_cmd_lo with respect to h_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_hi_dh" valueReference="50" description="Slope of T_cmd_hi with respect to h_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_line_dhdot" valueReference="51" description="Slope of T_line with respect to h_dot_des (0 while a height-rate limit acts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_lo_dhdot" valueReference="52" description="Slope of T_cmd_lo with respect to h_dot_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="dT_cmd_hi_dhdot" valueReference="53" description="Slope of T_cmd_hi with respect to h_dot_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="carried" valueReference="54" description="Carried by the platform since the touchdown (the input captured became true)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="t_state" valueReference="55" description="Time at which the outputs hold (this FMU&apos;s current time): the ground vehicle extrapolates the aircraft&apos;s position from it (its input t_a), whichever vehicle an importer steps first" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="ge_k_lift" valueReference="56" description="Ground-effect factor on the linear lift in the last step (1 in free air)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ge_k_induced" valueReference="57" description="Ground-effect factor on the induced drag in the last step (McCormick&apos;s phi; 1 in free air)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="T_cmd_applied" valueReference="58" description="Thrust command used in the first internal step of the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_lat_cmd" valueReference="59" description="Commanded lateral force m*a_lat (positive turns towards increasing course)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dF_lat_dchi" valueReference="60" description="Exact slope of F_lat_cmd with respect to chi_des (0 while the roll limit acts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <ScalarVariable name="F_lat_cmd_applied" valueReference="61" description="Lateral force command used in the first internal step of the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Omega" valueReference="62" description="Propeller speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="STE_dot_sp" valueReference="63" description="TECS specific total energy rate setpoint" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="STE_dot_est" valueReference="64" description="TECS specific total energy rate estimate (filtered)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="SEB_dot_sp" valueReference="65" description="TECS specific energy balance rate setpoint" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="SEB_dot_est" valueReference="66" description="TECS specific energy balance rate estimate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot_sp" valueReference="67" description="TECS height-rate setpoint" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_dot_sp" valueReference="68" description="TECS ground-speed-rate setpoint" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_sp" valueReference="69" description="TECS pitch setpoint" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_c" valueReference="70" description="Commanded roll angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="underspeed" valueReference="71" description="TECS under-speed ratio 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_spec" valueReference="72" description="Specific total energy g*h + |v|^2/2 (ground velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/kg"/>
    </ScalarVariable>
    <ScalarVariable name="W_thrust" valueReference="73" description="Specific work of the thrust since t0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/kg"/>
    </ScalarVariable>
    <ScalarVariable name="W_aero" valueReference="74" description="Specific work of the aerodynamic force (drag) since t0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/kg"/>
    </ScalarVariable>
    <ScalarVariable name="u_g" valueReference="75" description="Turbulence velocity, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_g" valueReference="76" description="Turbulence velocity, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_g" valueReference="77" description="Turbulence velocity, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_g" valueReference="78" description="Dryden roll-rate gust (turb_p_gust), body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_g" valueReference="79" description="Dryden pitch-rate gust (turb_qr_gust), body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_g" valueReference="80" description="Dryden yaw-rate gust (turb_qr_gust), body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_u" valueReference="81" description="Dryden sigma_u = sigma_v at the present height (at turb_h_ref when that is &gt; 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_w" valueReference="82" description="Dryden sigma_w at the present height (at turb_h_ref when that is &gt; 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="L_u" valueReference="83" description="Dryden scale L_u = L_v at the present height (at turb_h_ref when that is &gt; 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="L_w" valueReference="84" description="Dryden scale L_w at the present height (at turb_h_ref when that is &gt; 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wind_total_x" valueReference="85" description="Steady wind plus gust along the runway (air velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_total_y" valueReference="86" description="Steady wind plus gust towards y (air velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dt_internal" valueReference="87" description="Internal RK4 step; each communication step is split into equal sub-steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.00001" max="0.02" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="88" description="Initial position along the runway" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="89" description="Initial position towards y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h0" valueReference="90" description="Initial height above the runway" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10000" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="V_k0" valueReference="91" description="Initial ground speed (trimmed level flight; the airspeed must lie in FW_AIRSPD_MIN..FW_AIRSPD_MAX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="100" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="chi0" valueReference="92" description="Initial course" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_crash" valueReference="93" description="Height below which the aircraft has hit the ground (the step ends with fmi2Discard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="94" description="Aircraft mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" max="1000" start="11"/>
    </ScalarVariable>
    <ScalarVariable name="Jx" valueReference="95" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" max="10000" start="0.8244"/>
    </ScalarVariable>
    <ScalarVariable name="Jy" valueReference="96" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" max="10000" start="1.135"/>
    </ScalarVariable>
    <ScalarVariable name="Jz" valueReference="97" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" max="10000" start="1.759"/>
    </ScalarVariable>
    <ScalarVariable name="Jxz" valueReference="98" description="Product of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000" max="10000" start="0.1204"/>
    </ScalarVariable>
    <ScalarVariable name="S_wing" valueReference="99" description="Wing area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" max="100" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="100" description="Wing span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" max="100" start="2.8956"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="101" description="Mean aerodynamic chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" max="10" start="0.18994"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="102" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" max="2" start="1.2682"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="103" description="Gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" max="20" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="C_D_p" valueReference="104" description="Parasitic drag coefficient of the drag polar" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.043"/>
    </ScalarVariable>
    <ScalarVariable name="C_n_p" valueReference="105" description="Yaw moment due to roll rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="1" start="-0.069"/>
    </ScalarVariable>
    <ScalarVariable name="wind_x" valueReference="106" description="Steady wind (air velocity) along the runway" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_y" valueReference="107" description="Steady wind (air velocity) towards y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h" valueReference="108" description="Steady wind (air velocity) upwards" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="turbulence" valueReference="109" description="Dryden turbulence (MIL-F-8785C low altitude): 0 none, 1 light, 2 moderate, 3 severe (W20 = 15, 30, 45 kt), 4 from the mean wind (W20 = wind_w20)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_w20" valueReference="110" description="Mean wind speed at 20 ft (6.1 m), blowing from wind_from (MIL-F-8785C W20; 0 = none); added to wind_x/y/h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="30" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from" valueReference="111" description="Direction the mean wind blows from, from the runway axis towards y (0: headwind, pi/2: crosswind from the right)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="wind_shear" valueReference="112" description="Mean wind with MIL-F-8785C&apos;s logarithmic shear profile W20 ln(h/z0)/ln(20 ft/z0), z0 = 0.15 ft (Category C); false: W20 at every height" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="turb_p_gust" valueReference="113" description="Dryden p-gust (roll-rate gust across the span, MIL-F-8785C)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="turb_qr_gust" valueReference="114" description="Dryden q- and r-gusts through the span-wise filters 1/(1 + 4bs/(pi V)) and 1/(1 + 3bs/(pi V)) (MIL-F-8785C)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="turb_seed" valueReference="115" description="Seed of the turbulence random sequence" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ground_effect" valueReference="116" description="Ground effect on lift and induced drag within about one span of the surface below (McCormick 1995; platform or road, blended over the span at the platform edge)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="turb_h_ref" valueReference="117" description="Height at which the Dryden scales and intensities are evaluated; 0: the aircraft&apos;s current height (MIL-F-8785C low altitude, L_w = h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_t0" valueReference="118" description="Start time of the 1-cosine gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="gust_amp" valueReference="119" description="Amplitude of the 1-cosine gust (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_dir" valueReference="120" description="Direction of the gust air motion, from the runway axis towards y (pi/2: crosswind to the right)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="gust_t_up" valueReference="121" description="Ramp-up duration of the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="gust_t_hold" valueReference="122" description="Hold duration of the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="gust_t_down" valueReference="123" description="Ramp-down duration of the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_CLMB_MAX" valueReference="124" description="TECS maximum climb rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="50" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SINK_MIN" valueReference="125" description="TECS sink rate at least thrust (windmilling propeller, about 4 m/s at 20 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="50" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SINK_MAX" valueReference="126" description="TECS maximum sink rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="50" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_ALT_TC" valueReference="127" description="TECS altitude time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="100" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_TAS_TC" valueReference="128" description="TECS speed time constant (applied to ground speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_HRATE_FF" valueReference="129" description="TECS height-rate feed-forward" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_STE_R_TC" valueReference="130" description="TECS total energy rate estimate filter time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="10" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SPD_R_TC" valueReference="131" description="Speed-rate estimate filter time constant (stands in for PX4&apos;s airspeed filter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="10" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_THR_DAMP" valueReference="132" description="TECS thrust damping gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_I_GAIN_THR" valueReference="133" description="TECS thrust integrator gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="10" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_I_GAIN_PIT" valueReference="134" description="TECS pitch integrator gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="10" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_PTCH_DAMP" valueReference="135" description="TECS pitch damping gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SPDWEIGHT" valueReference="136" description="TECS speed weight (0 height only, 1 balanced, 2 speed only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="FL_PTCH_DAMP" valueReference="137" description="Flare: pitch damping gain on the height-rate error (replaces FW_T_PTCH_DAMP while flare is true)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="20" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="FL_ACC_K" valueReference="138" description="Flare: pitch setpoint per unit (g) of vertical-acceleration error (acceleration feedback against gust-induced heave)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="FL_VERT_ACC" valueReference="139" description="Flare: pitch-setpoint rate limit as a vertical acceleration (replaces FW_T_VERT_ACC while flare is true)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="1000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="FL_SPDWEIGHT" valueReference="140" description="Flare: TECS speed weight (replaces FW_T_SPDWEIGHT while flare is true; 0 = pitch on height rate only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SEB_R_FF" valueReference="141" description="TECS energy balance rate feed-forward gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_VERT_ACC" valueReference="142" description="TECS vertical acceleration limit (pitch setpoint rate limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" max="50" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_CLMB_R_SP" valueReference="143" description="Climb rate of the altitude reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="50" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_SINK_R_SP" valueReference="144" description="Sink rate of the altitude reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="50" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="FW_P_LIM_MIN" valueReference="145" description="Minimum pitch setpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="0" start="-0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="FW_P_LIM_MAX" valueReference="146" description="Maximum pitch setpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="FW_AIRSPD_MIN" valueReference="147" description="Minimum airspeed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="100" start="17"/>
    </ScalarVariable>
    <ScalarVariable name="FW_AIRSPD_MAX" valueReference="148" description="Maximum airspeed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="100" start="26"/>
    </ScalarVariable>
    <ScalarVariable name="FW_AIRSPD_TRIM" valueReference="149" description="Trim airspeed (sets the under-speed band, 15 %)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="100" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="FW_T_I_THR_MAX" valueReference="150" description="Bound of the TECS thrust integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="kp_theta" valueReference="151" description="Pitch loop proportional gain (negative: positive elevator pitches down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-100" max="0" start="-3"/>
    </ScalarVariable>
    <ScalarVariable name="kd_theta" valueReference="152" description="Pitch loop rate gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-100" max="0" start="-0.52"/>
    </ScalarVariable>
    <ScalarVariable name="delta_e_max" valueReference="153" description="Elevator limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" max="1" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_hold" valueReference="154" description="Hold the thrust command at the initial trim thrust (energy test mode); TECS pitch stays active" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="kp_chi" valueReference="155" description="Course loop proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="ki_chi" valueReference="156" description="Course loop integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="phi_max" valueReference="157" description="Roll limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" max="1.3962634015954636" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="kp_phi" valueReference="158" description="Roll loop proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="ki_phi" valueReference="159" description="Roll loop integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_phi" valueReference="160" description="Roll loop rate gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="delta_a_max" valueReference="161" description="Aileron limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" max="1" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="k_bank_prot" valueReference="162" description="Bank-angle protection: extra roll-loop stiffness beyond phi_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate_max" valueReference="163" description="Rate limit of the bank command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" max="10" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="k_yaw_damper" valueReference="164" description="Yaw damper gain (washed-out yaw rate to rudder; 0 = no rudder, as in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_yaw_washout" valueReference="165" description="Yaw damper washout time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="166" description="Rudder limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" max="1" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="dt_autopilot" valueReference="167" description="Period of the autopilot (TECS, lateral loops, flare): the law is sampled every whole number of internal sub-steps that covers it and its actuators are held in between; at or below the sub-step: every sub-step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.00001" max="0.1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="servo_tc" valueReference="168" description="Elevator servo: first-order lag time constant (0: none, the elevator follows the command at each tick)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo_rate" valueReference="169" description="Elevator servo: rate limit after the lag (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_e_applied" valueReference="170" description="Elevator deflection the airframe sees, after the servo model (delta_e at the last tick when servo_tc = servo_rate = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="V_k_des_applied" valueReference="171" description="Speed command that T_cmd_applied and F_lat_cmd_applied belong to (the V_k_des of the autopilot tick whose commands the last communication step used): a TDPA pairs the applied effort with it in any master; -1 while carried on the platform (no command in effect)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chi_des_applied" valueReference="172" description="Course command that T_cmd_applied and F_lat_cmd_applied belong to" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="t_cmd_hold" valueReference="173" description="Autopilot period in use (dt_autopilot rounded up to whole internal steps): the autopilot reads V_k_des and chi_des only at its ticks and keeps them in effect until the next, so a TDPA reserves a command&apos;s energy over this time" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="15 16 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="15 16 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="29" dependencies="15 16 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="2 4 5 6 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="2 4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="2 4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="2 4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="15 16 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="43" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="2 4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="4 5" dependenciesKind="dependent dependent"/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="4 5" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="2 4 5 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="2 4 5" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="2 4 5 6" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="4 5" dependenciesKind="dependent dependent"/>
      <Unknown index="69" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="2 4 5 6 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="3" dependenciesKind="dependent"/>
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
      <Unknown index="86" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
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
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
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
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
