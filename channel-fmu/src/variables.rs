//! The Channel FMU's variable table: every variable once, with its unit, range and description; the
//! start values are the model's `Default` (read by the layer through each getter).

use super::*;

/// Declare the variables (value references follow this order; `time` is 0).
pub(crate) fn declare(t: &mut VarTable<Channel>) {
    // Inputs, then outputs, then parameters: the lanes keep their value references when a
    // parameter is added.
    for (i, l) in LANES.iter().enumerate() {
        t.input(
            l.input,
            l.in_description,
            (move |m| m.u[i], move |m, v| m.u[i] = v),
        )
        .unit(l.unit);
    }
    for (i, l) in LANES.iter().enumerate() {
        t.output(l.output, l.out_description, move |m| m.y.lanes[i])
            .unit(l.unit)
            .discrete();
    }
    t.output(
        "t_sent",
        "Send time of the held packet (the start time until the first delivery)",
        |m| m.y.t_sent,
    )
    .unit("s")
    .discrete();
    t.output(
        "age",
        "Age of the held packet, current time minus t_sent: the exact staleness for extrapolation",
        |m| m.y.age,
    )
    .unit("s");
    t.output(
        "valid",
        "At least one packet has been delivered (otherwise the out_ lanes are 0)",
        |m| m.y.valid,
    );
    t.output(
        "link_up",
        "A packet arrived within link_timeout and no blackout is active",
        |m| m.y.link_up,
    );
    t.output(
        "delay_nominal",
        "Nominal one-way delay of a packet sent now (schedule, without jitter)",
        |m| m.y.delay_nominal,
    )
    .unit("s")
    .discrete();
    t.output("n_sent", "Packets sent", |m| m.y.n_sent);
    t.output(
        "n_delivered",
        "Packets delivered (arrived newer than the held packet)",
        |m| m.y.n_delivered,
    );
    t.output(
        "n_lost",
        "Packets lost (loss model or blackout, counted when sent)",
        |m| m.y.n_lost,
    );
    t.output(
        "n_out_of_order",
        "Packets dropped on arrival because a newer one was already held",
        |m| m.y.n_out_of_order,
    );
    t.output(
        "n_overflow",
        "Packets dropped because the fixed buffer was full (0 for a valid configuration)",
        |m| m.y.n_overflow,
    );
    t.output("n_in_flight", "Packets sent and not yet arrived", |m| {
        m.y.n_in_flight
    });

    t.parameter(
        "send_period",
        "Send period of the sender (first packet at the start time)",
        fmi2_export::field!(p.send_period),
    )
    .unit("s")
    .range(1e-6, 1e3);
    t.parameter(
        "delay",
        "Constant one-way delay (until delay_step_time)",
        fmi2_export::field!(p.delay),
    )
    .unit("s")
    .min(0.0);
    let steps: [(&'static str, &'static str, &'static str, &'static str); N_BREAKPOINTS] = [
        (
            "delay_step_time",
            "Send time from which the delay is delay_after (1e9 = never)",
            "delay_after",
            "One-way delay of packets sent from delay_step_time on",
        ),
        (
            "delay_step_time2",
            "Send time from which the delay is delay_after2 (1e9 = never; >= delay_step_time)",
            "delay_after2",
            "One-way delay of packets sent from delay_step_time2 on",
        ),
        (
            "delay_step_time3",
            "Send time from which the delay is delay_after3 (1e9 = never; >= delay_step_time2)",
            "delay_after3",
            "One-way delay of packets sent from delay_step_time3 on",
        ),
    ];
    for (i, (tn, td, dn, dd)) in steps.into_iter().enumerate() {
        t.parameter(
            tn,
            td,
            (
                move |m| m.p.delay_step_time[i],
                move |m, v| m.p.delay_step_time[i] = v,
            ),
        )
        .unit("s")
        .range(-1e9, 1e9);
        t.parameter(
            dn,
            dd,
            (
                move |m| m.p.delay_after[i],
                move |m, v| m.p.delay_after[i] = v,
            ),
        )
        .unit("s")
        .min(0.0);
    }
    t.parameter(
        "max_delay",
        "Bound of delay, delay_after* and jitter; sizes the packet buffer once at initialization",
        fmi2_export::field!(p.max_delay),
    )
    .unit("s")
    .min(0.0);
    t.parameter(
        "jitter",
        "Delay jitter: half-width (jitter_model 0) or standard deviation (1); arrival never before \
        send",
        fmi2_export::field!(p.jitter),
    )
    .unit("s")
    .min(0.0);
    t.parameter(
        "jitter_model",
        "0 = uniform in [-jitter, +jitter], 1 = Gaussian with sigma = jitter (truncated at 4 sigma)",
        fmi2_export::field!(p.jitter_model),
    )
    .int_range(0, 1);
    t.parameter(
        "loss",
        "Bernoulli packet-loss probability (loss_model 0)",
        fmi2_export::field!(p.loss),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "loss_model",
        "0 = Bernoulli (loss), 1 = Gilbert-Elliott (p_gb, p_bg, loss_good, loss_bad)",
        fmi2_export::field!(p.loss_model),
    )
    .int_range(0, 1);
    t.parameter(
        "p_gb",
        "Gilbert-Elliott: good -> bad transition probability per packet",
        fmi2_export::field!(p.p_gb),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "p_bg",
        "Gilbert-Elliott: bad -> good transition probability per packet (mean burst 1/p_bg)",
        fmi2_export::field!(p.p_bg),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "loss_good",
        "Gilbert-Elliott: loss probability in the good state",
        fmi2_export::field!(p.loss_good),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "loss_bad",
        "Gilbert-Elliott: loss probability in the bad state",
        fmi2_export::field!(p.loss_bad),
    )
    .unit("1")
    .range(0.0, 1.0);
    let windows: [(&'static str, &'static str, &'static str, &'static str); N_BLACKOUTS] = [
        (
            "blackout_start",
            "Start of blackout window 1",
            "blackout_duration",
            "Duration of blackout window 1 (0 = none): packets in flight during it are lost",
        ),
        (
            "blackout_start2",
            "Start of blackout window 2",
            "blackout_duration2",
            "Duration of blackout window 2 (0 = none): packets in flight during it are lost",
        ),
    ];
    for (i, (sn, sd, dn, dd)) in windows.into_iter().enumerate() {
        t.parameter(
            sn,
            sd,
            (
                move |m| m.p.blackout_start[i],
                move |m, v| m.p.blackout_start[i] = v,
            ),
        )
        .unit("s")
        .range(-1e9, 1e9);
        t.parameter(
            dn,
            dd,
            (
                move |m| m.p.blackout_duration[i],
                move |m, v| m.p.blackout_duration[i] = v,
            ),
        )
        .unit("s")
        .min(0.0);
    }
    t.parameter(
        "link_timeout",
        "link_up is false when no packet arrived for longer than this",
        fmi2_export::field!(p.link_timeout),
    )
    .unit("s")
    .min(0.0);
    t.parameter(
        "seed",
        "Seed of the jitter and loss draws (same seed, same run)",
        fmi2_export::field!(p.seed),
    );
}
