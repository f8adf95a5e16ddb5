<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Ugv" guid="{9ee73b27-8bb1-8d3f-9e9a-137eff47c87c}" description="Car with roof landing platform: road-load longitudinal and kinematic single-track lateral model, PI speed and P course control, model-based force estimate, touchdown verdict" author="The uav-ugv-landing developers" version="0.1.0" copyright="Copyright (c) 2026 The uav-ugv-landing developers" license="MIT OR Apache-2.0 (texts in documentation/LICENSE-MIT.txt, documentation/LICENSE-APACHE.txt)" generationTool="fmi2-export (uav-ugv-landing)" generationDateAndTime="2026-12-18T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Ugv" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <ScalarVariable name="V_k_des" valueReference="1" description="Desired ground speed (after the TDPA passivity controller)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="chi_des" valueReference="2" description="Desired course, from the runway axis towards +y" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x_a" valueReference="3" description="Aircraft true position along the runway (physical contact, not the radio); propagated with vx_a between samples" causality="input" variability="continuous">
      <Real unit="m" start="-200"/>
    </ScalarVariable>
    <ScalarVariable name="y_a" valueReference="4" description="Aircraft true lateral position (right of the runway axis); propagated with vy_a between samples" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_a" valueReference="5" description="Aircraft true height above the runway (reference point); propagated with h_dot_a between samples" causality="input" variability="continuous">
      <Real unit="m" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="h_dot_a" valueReference="6" description="Aircraft true vertical speed, up positive" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vx_a" valueReference="7" description="Aircraft true velocity along the runway" causality="input" variability="continuous">
      <Real unit="m/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="vy_a" valueReference="8" description="Aircraft true lateral velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_a" valueReference="9" description="Aircraft: time at which x_a, y_a and h_a hold (its t_state); when not written in a communication step, or more than one step from the model time (ignored, with a warning), the time of the write" causality="input" variability="continuous">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="Platform centre (car centre of gravity) along the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="Platform centre, right of the runway axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="h_platform" valueReference="12" description="Height of the platform surface above the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="13" description="Ground velocity along the runway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="14" description="Ground velocity to the right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_k" valueReference="15" description="Ground speed V_k,g (the port&apos;s flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="16" description="Course (psi + slip angle), in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="17" description="Heading of the car and platform, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="18" description="Front-wheel steering angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" valueReference="19" description="Applied drive force (after drive lag and limits; negative = braking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_est" valueReference="20" description="Model-based force estimate: total force the speed controller asks of the drive (feed-forward included, before limits) at the present state for the present V_k_des; the ground side&apos;s TDPA effort" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="df_est_dV" valueReference="21" description="Exact slope of f_est with respect to V_k_des (m_g/tau_v): f_est(V&apos;) = f_est + df_est_dV (V&apos; - V_k_des)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_est_applied" valueReference="22" description="Force request used at the first sub-step of the last doStep (after the inputs were written)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_est" valueReference="23" description="Lateral force the course controller asks for, m_g a_y_cmd (before the a_y limit), at the present state for the present chi_des" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="df_lat_dchi" valueReference="24" description="Exact slope of f_lat_est with respect to chi_des (m_g V_k K_chi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat_est_applied" valueReference="25" description="Lateral force request used at the first sub-step of the last doStep" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_trim" valueReference="26" description="Trim force: the road load at the present speed (the speed controller&apos;s feed-forward); the TDPA&apos;s deviation-effort option subtracts it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="a_x" valueReference="27" description="Longitudinal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_y" valueReference="28" description="Lateral (centripetal) acceleration V_k^2 kappa(delta)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="h_rel" valueReference="29" description="Aircraft height above the platform surface (h_a - h_platform)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dx" valueReference="30" description="Platform minus aircraft position along the platform (live)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dy" valueReference="31" description="Platform minus aircraft position across the platform, to its right (live)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_x" valueReference="32" description="The car&apos;s flow field at the aircraft (potential-flow displacement of car and platform), along the runway (0 with flow_field off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_y" valueReference="33" description="The car&apos;s flow field at the aircraft, to the right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_car_z" valueReference="34" description="The car&apos;s flow field at the aircraft, upwards" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="d_edge" valueReference="35" description="Signed horizontal distance of the aircraft to the platform footprint&apos;s edge, &gt; 0 over the platform (live; the aircraft&apos;s ground effect blends platform and road over its span with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="touchdown" valueReference="36" description="The aircraft reached the platform surface from above inside the footprint (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="landed" valueReference="37" description="Touchdown within |dx| &lt;= dx_td_max, |dy| &lt;= dy_td_max, dvz &lt;= dvz_td_max, dvxy &lt;= dvxy_td_max (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="crashed" valueReference="38" description="Touchdown with sink speed above dvz_crash, or a strike of the platform side or of the runway (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="td_outcome" valueReference="39" description="0 pending, 1 landed, 2 touchdown outside the landing limits, 3 hard impact, 4 side strike, 5 ground strike" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="dx_td" valueReference="40" description="dx at touchdown (latched; 0 while pending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dy_td" valueReference="41" description="dy at touchdown (latched; 0 while pending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dvz_td" valueReference="42" description="Relative sink speed at touchdown, -h_dot_a (latched; 0 while pending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dvxy_td" valueReference="43" description="Relative horizontal speed at touchdown (latched; 0 while pending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_td" valueReference="44" description="Time of the touchdown or crash event (-1 while pending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_state" valueReference="45" description="Time at which the outputs hold (this FMU&apos;s current time): an importer stepping the vehicles in sequence hands the car&apos;s state of the step&apos;s end to the aircraft, which extrapolates from this time rather than from the time of the write" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="46" description="Initial position along the runway" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="47" description="Initial lateral position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_k0" valueReference="48" description="Initial ground speed (steady state: drive force = road load, integrator preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="60" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="chi0" valueReference="49" description="Initial course and heading" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_g" valueReference="50" description="Mass of car plus platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="100" max="20000" start="1650"/>
    </ScalarVariable>
    <ScalarVariable name="flow_field" valueReference="51" description="Publish the car&apos;s flow field at the aircraft (wind_car_x/y/z): a 3-D Rankine body with its road image (Katz &amp; Plotkin); off = still air" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="flow_area" valueReference="52" description="Flow field: frontal area of car plus platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="50" start="2.6"/>
    </ScalarVariable>
    <ScalarVariable name="flow_length" valueReference="53" description="Flow field: source-sink distance (the body&apos;s length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="50" start="4.5"/>
    </ScalarVariable>
    <ScalarVariable name="flow_z_body" valueReference="54" description="Flow field: height of source and sink above the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="CdA" valueReference="55" description="Drag area C_d A_f (car plus platform and rack)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="20" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="C_rr" valueReference="56" description="Rolling-resistance coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.1" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="57" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.5" max="1.5" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="P_max" valueReference="58" description="Maximum drive power at the wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="1000" max="2000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="59" description="Tyre-road friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1.5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="k_drive" valueReference="60" description="Share of the weight on the driven axle (traction limit mu k_drive m_g g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="a_brake" valueReference="61" description="Braking deceleration limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="15" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="tau_drive" valueReference="62" description="First-order lag of powertrain and brakes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="63" description="Speed loop: closed-loop time constant of the response to V_k_des (K_pv = 1/tau_v + 1/tau_vi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.1" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_vi" valueReference="64" description="Speed loop: time constant of the integral pole (K_iv = 1/(tau_v tau_vi))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.1" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="T_t_v" valueReference="65" description="Speed loop: back-calculation anti-windup tracking time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.01" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="l_wb" valueReference="66" description="Wheelbase (BMW 320i)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="10" start="2.578"/>
    </ScalarVariable>
    <ScalarVariable name="l_r" valueReference="67" description="Centre of gravity to rear axle (BMW 320i)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="1.422"/>
    </ScalarVariable>
    <ScalarVariable name="delta_max" valueReference="68" description="Steering-angle limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.01" max="1.5" start="1.066"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot_max" valueReference="69" description="Steering-rate limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.01" max="10" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="K_chi" valueReference="70" description="Course gain: commanded course rate per course error (tau_chi = 1/K_chi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="20" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="a_y_max" valueReference="71" description="Lateral-acceleration limit of the course controller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="15" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="platform_height" valueReference="72" description="Height of the platform surface above the road (car roof plus rack and net)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="1.75"/>
    </ScalarVariable>
    <ScalarVariable name="platform_half_length" valueReference="73" description="Half-length of the platform footprint, along the car" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="platform_half_width" valueReference="74" description="Half-width of the platform footprint, across the car" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="20" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="dx_td_max" valueReference="75" description="Landing limit on |dx| at touchdown" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="dy_td_max" valueReference="76" description="Landing limit on |dy| at touchdown" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="dvz_td_max" valueReference="77" description="Landing limit on the relative sink speed at touchdown" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="20" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="dvz_crash" valueReference="78" description="Sink speed at touchdown above which the touchdown is a crash" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="dvxy_td_max" valueReference="79" description="Landing limit on the relative horizontal speed at touchdown" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="dt_internal" valueReference="80" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.00001" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="V_k_des_applied" valueReference="81" description="Speed command that f_est_applied and f_lat_est_applied belong to (the V_k_des of the first sub-step of the last doStep): a TDPA pairs the applied effort with it in any master" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chi_des_applied" valueReference="82" description="Course command that f_est_applied and f_lat_est_applied belong to" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="4 5" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="4 5" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="4 5" dependenciesKind="dependent dependent"/>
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
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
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
      <Unknown index="82"/>
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
