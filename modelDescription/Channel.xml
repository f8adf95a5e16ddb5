<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Channel" guid="{1dd37b8e-a755-8253-91df-0fdc38f884fe}" description="One direction of a delayed, jittered, lossy radio link: timestamped packets of 16 lanes, newest-by-send-time hold, age for extrapolation" author="The uav-ugv-landing developers" version="0.1.0" copyright="Copyright (c) 2026 The uav-ugv-landing developers" license="MIT OR Apache-2.0 (texts in documentation/LICENSE-MIT.txt, documentation/LICENSE-APACHE.txt)" generationTool="fmi2-export (uav-ugv-landing)" generationDateAndTime="2026-12-18T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Channel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="in_x" valueReference="1" description="Sender side: position x (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_y" valueReference="2" description="Sender side: position y (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_h" valueReference="3" description="Sender side: altitude h (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_vx" valueReference="4" description="Sender side: velocity x (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_vy" valueReference="5" description="Sender side: velocity y (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_vz" valueReference="6" description="Sender side: velocity z (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_V" valueReference="7" description="Sender side: ground speed V_k (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_f" valueReference="8" description="Sender side: TDPA effort f (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_e_in" valueReference="9" description="Sender side: TDPA cumulative input energy E_in (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="J" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_epoch" valueReference="10" description="Sender side: energy-account epoch counter (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_f_lat" valueReference="11" description="Sender side: lateral TDPA effort (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_aux1" valueReference="12" description="Sender side: 2-D TDPA effort x (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_aux2" valueReference="13" description="Sender side: 2-D TDPA effort y (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_aux3" valueReference="14" description="Sender side: spare lane 3 (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_aux4" valueReference="15" description="Sender side: spare lane 4 (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="in_aux5" valueReference="16" description="Sender side: spare lane 5 (sampled into each packet)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="out_x" valueReference="17" description="Receiver side: position x of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="out_y" valueReference="18" description="Receiver side: position y of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="out_h" valueReference="19" description="Receiver side: altitude h of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="out_vx" valueReference="20" description="Receiver side: velocity x of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="out_vy" valueReference="21" description="Receiver side: velocity y of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="out_vz" valueReference="22" description="Receiver side: velocity z of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="out_V" valueReference="23" description="Receiver side: ground speed V_k of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="out_f" valueReference="24" description="Receiver side: TDPA effort f of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="out_e_in" valueReference="25" description="Receiver side: TDPA cumulative input energy E_in of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="out_epoch" valueReference="26" description="Receiver side: energy-account epoch counter of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="out_f_lat" valueReference="27" description="Receiver side: lateral TDPA effort of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="out_aux1" valueReference="28" description="Receiver side: 2-D TDPA effort x of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="out_aux2" valueReference="29" description="Receiver side: 2-D TDPA effort y of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="out_aux3" valueReference="30" description="Receiver side: spare lane 3 of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="out_aux4" valueReference="31" description="Receiver side: spare lane 4 of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="out_aux5" valueReference="32" description="Receiver side: spare lane 5 of the held packet" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_sent" valueReference="33" description="Send time of the held packet (the start time until the first delivery)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="age" valueReference="34" description="Age of the held packet, current time minus t_sent: the exact staleness for extrapolation" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="valid" valueReference="35" description="At least one packet has been delivered (otherwise the out_ lanes are 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="link_up" valueReference="36" description="A packet arrived within link_timeout and no blackout is active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="delay_nominal" valueReference="37" description="Nominal one-way delay of a packet sent now (schedule, without jitter)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="n_sent" valueReference="38" description="Packets sent" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_delivered" valueReference="39" description="Packets delivered (arrived newer than the held packet)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_lost" valueReference="40" description="Packets lost (loss model or blackout, counted when sent)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_out_of_order" valueReference="41" description="Packets dropped on arrival because a newer one was already held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_overflow" valueReference="42" description="Packets dropped because the fixed buffer was full (0 for a valid configuration)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="n_in_flight" valueReference="43" description="Packets sent and not yet arrived" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="send_period" valueReference="44" description="Send period of the sender (first packet at the start time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="1000" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="delay" valueReference="45" description="Constant one-way delay (until delay_step_time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_step_time" valueReference="46" description="Send time from which the delay is delay_after (1e9 = never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="delay_after" valueReference="47" description="One-way delay of packets sent from delay_step_time on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_step_time2" valueReference="48" description="Send time from which the delay is delay_after2 (1e9 = never; &gt;= delay_step_time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="delay_after2" valueReference="49" description="One-way delay of packets sent from delay_step_time2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_step_time3" valueReference="50" description="Send time from which the delay is delay_after3 (1e9 = never; &gt;= delay_step_time2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="delay_after3" valueReference="51" description="One-way delay of packets sent from delay_step_time3 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_delay" valueReference="52" description="Bound of delay, delay_after* and jitter; sizes the packet buffer once at initialization" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="jitter" valueReference="53" description="Delay jitter: half-width (jitter_model 0) or standard deviation (1); arrival never before send" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="jitter_model" valueReference="54" description="0 = uniform in [-jitter, +jitter], 1 = Gaussian with sigma = jitter (truncated at 4 sigma)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loss" valueReference="55" description="Bernoulli packet-loss probability (loss_model 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loss_model" valueReference="56" description="0 = Bernoulli (loss), 1 = Gilbert-Elliott (p_gb, p_bg, loss_good, loss_bad)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_gb" valueReference="57" description="Gilbert-Elliott: good -&gt; bad transition probability per packet" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="p_bg" valueReference="58" description="Gilbert-Elliott: bad -&gt; good transition probability per packet (mean burst 1/p_bg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="loss_good" valueReference="59" description="Gilbert-Elliott: loss probability in the good state" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loss_bad" valueReference="60" description="Gilbert-Elliott: loss probability in the bad state" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blackout_start" valueReference="61" description="Start of blackout window 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blackout_duration" valueReference="62" description="Duration of blackout window 1 (0 = none): packets in flight during it are lost" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blackout_start2" valueReference="63" description="Start of blackout window 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blackout_duration2" valueReference="64" description="Duration of blackout window 2 (0 = none): packets in flight during it are lost" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link_timeout" valueReference="65" description="link_up is false when no packet arrived for longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="66" description="Seed of the jitter and loss draws (same seed, same run)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
