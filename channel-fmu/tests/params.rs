//! Parameters and reproducibility: bad parameters are refused (at set time by the declared range or
//! at initialization by the cross-checks) with a log that names the parameter; the same seed gives
//! the same run, another seed another run; a saved state continues bit for bit.

mod common;
use common::*;

use channel_fmu::Channel;
use fmi2_export::{Instance, Status};

enum Val {
    R(f64),
    I(i32),
}

/// Apply `settings`; the last one is the bad value. It must be refused either by its set call or by
/// the initialization, with an error log containing ` <name> = ` (the parameter and its value).
fn assert_refused(settings: &[(&str, Val)], culprit: &str) -> &'static str {
    let mut inst = Instance::<Channel>::new("channel");
    let mut refused_at = "";
    for (name, v) in settings {
        let s = match v {
            Val::R(x) => inst.set(name, *x),
            Val::I(x) => inst.set_int(name, *x),
        };
        if s != Status::Ok {
            assert_eq!(s, Status::Error);
            refused_at = "set";
        }
    }
    if refused_at.is_empty() {
        assert_eq!(inst.init(0.0, None), Status::Error, "{culprit} accepted");
        refused_at = "initialization";
    }
    let needle = format!(" {culprit} = ");
    let logs = inst.logs();
    assert!(
        logs.iter()
            .any(|r| r.status == Status::Error && r.message.contains(&needle)),
        "no error log naming {culprit}: {logs:?}"
    );
    refused_at
}

#[test]
fn bad_parameters_are_refused_with_a_log_naming_them() {
    use Val::*;
    let cases: Vec<(Vec<(&str, Val)>, &str)> = vec![
        (vec![("delay", R(-0.1))], "delay"),
        (vec![("delay_after", R(-1.0))], "delay_after"),
        (vec![("jitter", R(-0.01))], "jitter"),
        (vec![("loss", R(1.5))], "loss"),
        (vec![("loss", R(-0.1))], "loss"),
        (vec![("p_bg", R(2.0))], "p_bg"),
        (vec![("send_period", R(0.0))], "send_period"),
        (vec![("send_period", R(-0.02))], "send_period"),
        (vec![("blackout_duration", R(-1.0))], "blackout_duration"),
        (vec![("link_timeout", R(-1.0))], "link_timeout"),
        (vec![("jitter_model", I(2))], "jitter_model"),
        (vec![("loss_model", I(-1))], "loss_model"),
        // Cross-checks at initialization.
        (vec![("delay", R(11.0))], "delay"),
        (vec![("delay_after3", R(12.0))], "delay_after3"),
        (vec![("jitter", R(10.5))], "jitter"),
        (vec![("max_delay", R(1.0)), ("delay", R(2.0))], "delay"),
        (
            vec![("delay_step_time", R(10.0)), ("delay_step_time2", R(5.0))],
            "delay_step_time2",
        ),
        (vec![("send_period", R(1e-5))], "send_period"),
    ];
    for (settings, culprit) in &cases {
        let at = assert_refused(settings, culprit);
        eprintln!("{culprit} refused at {at}");
    }
}

#[test]
fn a_refused_initialization_can_be_corrected_and_retried() {
    let mut inst = Instance::<Channel>::new("channel");
    assert_eq!(inst.set("delay", 12.0), Status::Ok);
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert_eq!(inst.set("max_delay", 12.0), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.model().link.in_flight.capacity(), 600 + 4);
    assert_eq!(inst.do_step(0.0, 0.01), Status::Ok);
}

/// A lossy, jittery, reordering run: per step (t_sent, out_x, age, counters), as bits.
fn trace(seed: i32, steps: usize) -> Vec<[u64; 6]> {
    let mut inst = channel(
        &[
            ("delay", 0.3),
            ("jitter", 0.1),
            ("loss", 0.2),
            ("send_period", 0.02),
        ],
        &[("seed", seed)],
    );
    (0..steps)
        .map(|m| {
            let t = m as f64 * 0.01;
            assert_eq!(inst.set("in_x", (3.0 * t).sin()), Status::Ok);
            assert_eq!(inst.do_step(t, 0.01), Status::Ok);
            let o = observe(&mut inst, t + 0.01);
            [
                o.t_sent.to_bits(),
                o.x.to_bits(),
                o.age.to_bits(),
                o.n_lost as u64,
                o.n_out_of_order as u64,
                o.n_delivered as u64,
            ]
        })
        .collect()
}

#[test]
fn same_seed_same_run_other_seed_other_run() {
    let a = trace(42, 3000);
    let b = trace(42, 3000);
    let c = trace(43, 3000);
    assert_eq!(a, b);
    let differing = a.iter().zip(&c).filter(|(x, y)| x != y).count();
    eprintln!("seed 42 vs 43: {differing} of 3000 steps differ");
    assert!(differing > 2000, "another seed gives another run");
}

#[test]
fn restored_state_continues_bit_for_bit() {
    let mut inst = channel(
        &[
            ("delay", 0.3),
            ("jitter", 0.1),
            ("p_gb", 0.1),
            ("p_bg", 0.3),
        ],
        &[("loss_model", 1), ("jitter_model", 1), ("seed", 8)],
    );
    let step = |inst: &mut Instance<Channel>, m: usize| {
        let t = m as f64 * 0.01;
        assert_eq!(inst.set("in_x", t * t), Status::Ok);
        assert_eq!(inst.do_step(t, 0.01), Status::Ok);
        let o = observe(inst, t + 0.01);
        (
            o.t_sent.to_bits(),
            o.x.to_bits(),
            o.n_lost,
            o.n_out_of_order,
        )
    };
    for m in 0..500 {
        step(&mut inst, m);
    }
    let saved = inst.save_state();
    let bytes = inst.serialize_state(&saved).unwrap();
    let first: Vec<_> = (500..1500).map(|m| step(&mut inst, m)).collect();
    let restored = inst.deserialize_state(&bytes).unwrap();
    assert_eq!(inst.restore_state(&restored), Status::Ok);
    let second: Vec<_> = (500..1500).map(|m| step(&mut inst, m)).collect();
    assert_eq!(first, second);
}
