//! Start values: SSD parameter bindings (inline, .ssv source, prefix, system level), --ssv files
//! and --set overrides, in that order of precedence. Observed through the channels' outputs
//! (`delay_nominal` is the delay schedule at the current time) and by recording the parameters.

mod common;

use common::*;
use landing_master::{Options, Simulation, System, Value};

fn rec() -> Options {
    Options {
        record: vec![
            "a.delay_nominal".into(),
            "b.delay_nominal".into(),
            "c.delay_nominal".into(),
            "b.seed".into(),
            "a.delay".into(),
        ],
        ..Options::default()
    }
}

fn all(s: &landing_master::Series, col: &str, v: f64) -> bool {
    s.column(col).unwrap().iter().all(|&x| x == v)
}

#[test]
fn ssd_bindings_inline_ssv_source_prefix_and_system_level_are_applied() {
    let sys = load_folder("bindings", "params.ssd");
    let names: Vec<String> = sys
        .parameters
        .iter()
        .map(|a| format!("{}={}", sys.name_of(a.target), a.value))
        .collect();
    // Component bindings in document order, then the system's.
    assert_eq!(
        names,
        vec![
            "a.send_period=0.01",
            "a.delay=0.05",
            "b.delay=0.1",
            "b.seed=3",
            "c.delay_step_time=0.5",
            "c.delay_after=0.3",
            "c.delay=0.2",
        ]
    );
    let (_, s) = run(&sys, rec());
    assert!(all(&s, "a.delay_nominal", 0.05));
    assert!(all(&s, "a.delay", 0.05));
    assert!(all(&s, "b.delay_nominal", 0.1));
    assert!(all(&s, "b.seed", 3.0));
    // c: delay 0.2 until the breakpoint at 0.5 s, then delay_after 0.3.
    assert_eq!(s.at("c.delay_nominal", 0.0), Some(0.2));
    assert_eq!(s.at("c.delay_nominal", 0.49), Some(0.2));
    assert_eq!(s.at("c.delay_nominal", 0.5), Some(0.3));
    assert_eq!(s.at("c.delay_nominal", 2.0), Some(0.3));
}

#[test]
fn a_bound_delay_delays_the_packet() {
    let sys = load_folder("bound_delay", "params.ssd");
    let (_, s) = run(
        &sys,
        Options {
            scenario: Some(data_path("step_at_1s.json")),
            record: vec!["a.out_x".into()],
            ..Options::default()
        },
    );
    // Sampled during the step that starts at 1 s, arriving 0.05 s later, visible at the first
    // communication point at or after the arrival.
    let k = first_row(&s, "a.out_x", |v| v == 5.0).unwrap();
    assert!(
        s.times[k] >= 1.05 - 1e-9 && s.times[k] < 1.06 + 1e-9,
        "{}",
        s.times[k]
    );
    assert!(s.times[k - 1] < 1.05 - 1e-9);
}

#[test]
fn ssv_files_then_set_override_the_ssd_bindings() {
    let sys = load_folder("overrides", "params.ssd");
    let (_, s) = run(
        &sys,
        Options {
            ssv_files: vec![data_path("override.ssv")],
            ..rec()
        },
    );
    assert!(all(&s, "a.delay_nominal", 0.07));
    assert!(all(&s, "b.seed", 9.0));
    assert!(all(&s, "b.delay_nominal", 0.1));
    let mut sim = Simulation::new(
        &sys,
        Options {
            ssv_files: vec![data_path("override.ssv")],
            sets: vec![
                "a.delay=0.09".into(),
                "b.seed=4".into(),
                "c.delay = 0.25".into(),
            ],
            ..rec()
        },
    )
    .unwrap();
    let origins: Vec<&str> = sim
        .start_values()
        .iter()
        .map(|a| a.origin.as_str())
        .collect();
    assert_eq!(origins.len(), 7 + 2 + 3);
    assert!(
        origins[7].ends_with("override.ssv line 5"),
        "{}",
        origins[7]
    );
    assert_eq!(origins[9], "--set 'a.delay=0.09'");
    sim.run().unwrap();
    let s = sim.series();
    assert!(all(s, "a.delay_nominal", 0.09));
    assert!(all(s, "b.seed", 4.0));
    assert_eq!(s.at("c.delay_nominal", 0.2), Some(0.25));
    assert_eq!(sim.get("b.seed").unwrap(), Value::Integer(4));
}

#[test]
fn set_accepts_each_type_of_the_model_description() {
    let sys = load_folder("set_types", "params.ssd");
    // Real, Integer; Booleans are covered by value parsing (the Channel has no Boolean parameter).
    let mut sim = Simulation::new(
        &sys,
        Options {
            sets: vec![
                "a.max_delay=2.5".into(),
                "a.jitter_model=1".into(),
                "a.in_y=-3e-1".into(),
            ],
            stop_time: Some(0.1),
            ..Options::default()
        },
    )
    .unwrap();
    sim.run().unwrap();
    assert_eq!(sim.get("a.max_delay").unwrap(), Value::Real(2.5));
    assert_eq!(sim.get("a.jitter_model").unwrap(), Value::Integer(1));
    // An unconnected input set at the start keeps its value and is sampled into the packets
    // (a's delay is 0.05 s: delivered well before 0.1 s).
    assert_eq!(sim.get("a.in_y").unwrap(), Value::Real(-0.3));
    assert_eq!(sim.get("a.out_y").unwrap(), Value::Real(-0.3));
}

#[test]
fn ssv_source_inside_an_ssp_archive() {
    let b = data("b.ssv");
    let p = ssp_system(
        "bindings_zip",
        Some(&data("params.ssd")),
        &[("resources/b.ssv", &b)],
    );
    let sys = System::load(&p).unwrap();
    let (_, s) = run(&sys, rec());
    assert!(all(&s, "b.delay_nominal", 0.1));
    assert!(all(&s, "b.seed", 3.0));
}
