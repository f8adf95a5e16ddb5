//! Master semantics on systems of Channel FMUs: Gauss-Seidel order and Jacobi lag, initial-value
//! propagation, scenario timing, stop conditions, decimation, CSV output, containers.
//!
//! With delay 0 and send period = step h a channel is a one-step sample-and-hold: the packet
//! sampled from `in_x` during the step that starts at t is delivered at the end of that step, so
//! `out_x(t + h) = in_x` as held during [t, t + h) (Channel README: a packet becomes visible at the
//! first communication point at or after its arrival).

mod common;

use common::*;
use landing_master::options::OrderSource;
use landing_master::{Algorithm, Options, Simulation, StopReason, System};

const H: f64 = 0.01;

fn series_opts(alg: Algorithm) -> Options {
    Options {
        algorithm: alg,
        scenario: Some(data_path("step_at_1s.json")),
        record: vec!["a.out_x".into(), "b.out_x".into(), "c.out_x".into()],
        ..Options::default()
    }
}

#[test]
fn gauss_seidel_order_comes_from_the_connections() {
    let sys = load_folder("gs_order", "series.ssd");
    let sim = Simulation::new(&sys, Options::default()).unwrap();
    // SSD order is c, b, a; the signal flows a -> b -> c.
    assert_eq!(sim.step_order_names(), vec!["a", "b", "c"]);
    assert!(sim.gauss_seidel_order().lagged.is_empty());
    let jac = Simulation::new(
        &sys,
        Options {
            algorithm: Algorithm::Jacobi,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(jac.step_order_names(), vec!["c", "b", "a"]);
}

/// series.ssd with the stepping-order annotation `order` on its system.
fn series_with_stepping_order(order: &str) -> String {
    let text = data("series.ssd");
    assert!(text.contains("  </ssd:System>"));
    text.replacen(
        "  </ssd:System>",
        &format!(
            r#"    <ssd:Annotations>
      <ssc:Annotation type="org.uav-ugv-landing.stepping-order">
        <ul:SteppingOrder xmlns:ul="urn:uav-ugv-landing:ssp" order="{order}"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>"#
        ),
        1,
    )
}

#[test]
fn the_ssd_stepping_order_is_the_default_and_order_overrides_it() {
    let d = folder_system(
        "gs_order_annotated",
        &series_with_stepping_order("c, b,a"),
        &[],
    );
    let sys = System::load(&d).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(sys.stepping_order, Some(vec![0, 1, 2]));
    let sim = Simulation::new(&sys, Options::default()).unwrap();
    // Against the signal flow a -> b -> c: every edge lagged, unlike the derived order a, b, c.
    assert_eq!(sim.step_order_names(), vec!["c", "b", "a"]);
    assert_eq!(sim.order_source(), OrderSource::Annotation);
    assert_eq!(sim.gauss_seidel_order().lagged, vec![(1, 0), (2, 1)]);
    let flag = |names: &[&str]| Options {
        order: Some(names.iter().map(|s| s.to_string()).collect()),
        ..series_opts(Algorithm::GaussSeidel)
    };
    let sim = Simulation::new(&sys, flag(&["a", "b", "c"])).unwrap();
    assert_eq!(sim.step_order_names(), vec!["a", "b", "c"]);
    assert_eq!(sim.order_source(), OrderSource::Flag);
    drop(sim);
    // The annotated run is the run with --order c,b,a, bitwise; the derived order gives another.
    let (s_ann, annotated) = run(&sys, series_opts(Algorithm::GaussSeidel));
    assert_eq!(s_ann.order, vec!["c", "b", "a"]);
    assert_eq!(s_ann.order_source, OrderSource::Annotation);
    assert!(
        s_ann
            .to_string()
            .contains("order             c -> b -> a (the SSD's stepping-order annotation)\n"),
        "{s_ann}"
    );
    assert_eq!(s_ann.to_json()["order_source"], "ssd-annotation");
    assert_eq!(s_ann.to_json()["order"], serde_json::json!(["c", "b", "a"]));
    let (_, flagged) = run(&sys, flag(&["c", "b", "a"]));
    assert_eq!(annotated, flagged);
    let plain = load_folder("gs_order_plain", "series.ssd");
    let (s_plain, derived) = run(&plain, series_opts(Algorithm::GaussSeidel));
    assert_eq!(s_plain.order_source, OrderSource::Connections);
    assert_eq!(s_plain.order, vec!["a", "b", "c"]);
    assert_ne!(annotated, derived);
}

#[test]
fn jacobi_lags_exactly_one_step_per_edge_where_gauss_seidel_does_not() {
    let sys = load_folder("gs_vs_jacobi", "series.ssd");
    let (_, gs) = run(&sys, series_opts(Algorithm::GaussSeidel));
    let (_, jac) = run(&sys, series_opts(Algorithm::Jacobi));
    let first = |s: &landing_master::Series, c: &str| first_row(s, c, |v| v == 5.0).unwrap();
    // The override applies before the step that starts at t = 1 s; a's output shows it at 1 s + h.
    let ka = first(&gs, "a.out_x");
    assert!((gs.times[ka] - (1.0 + H)).abs() < 1e-12, "{}", gs.times[ka]);
    assert_eq!(first(&jac, "a.out_x"), ka);
    // Gauss-Seidel: b and c step after their feeder and see its new output: no lag.
    assert_eq!(first(&gs, "b.out_x"), ka);
    assert_eq!(first(&gs, "c.out_x"), ka);
    // Jacobi: one step per edge.
    assert_eq!(first(&jac, "b.out_x"), ka + 1);
    assert_eq!(first(&jac, "c.out_x"), ka + 2);
    // Before the change everything is 0 in both.
    for s in [&gs, &jac] {
        for c in ["a.out_x", "b.out_x", "c.out_x"] {
            assert!(s.column(c).unwrap()[..ka].iter().all(|&v| v == 0.0));
        }
    }
}

#[test]
fn loop_of_two_channels_counts_once_per_step_in_gauss_seidel_and_every_other_step_in_jacobi() {
    let sys = load_folder("loop", "loop.ssd");
    let rec = || Options {
        record: vec!["a.out_x".into(), "b.out_x".into(), "a.in_x".into()],
        ..Options::default()
    };
    let sim = Simulation::new(&sys, rec()).unwrap();
    assert_eq!(sim.step_order_names(), vec!["a", "b"]);
    assert_eq!(sim.gauss_seidel_order().lagged, vec![(1, 0)]);
    drop(sim);
    let (s_gs, gs) = run(&sys, rec());
    let (_, jac) = run(
        &sys,
        Options {
            algorithm: Algorithm::Jacobi,
            ..rec()
        },
    );
    assert_eq!(s_gs.steps, 100);
    assert_eq!(gs.len(), 101);
    // Initial-value propagation through b -> a (offset 1): a.in_x = b.out_x + 1 = 1 at t0.
    assert_eq!(gs.column("a.in_x").unwrap()[0], 1.0);
    assert_eq!(jac.column("a.in_x").unwrap()[0], 1.0);
    for n in 0..gs.len() {
        // Gauss-Seidel: one lagged edge (b -> a), so the loop takes one step per round.
        assert_eq!(gs.column("b.out_x").unwrap()[n], n as f64, "row {n}");
        assert_eq!(gs.column("a.out_x").unwrap()[n], n as f64, "row {n}");
        // Jacobi: both edges lagged, two steps per round.
        assert_eq!(
            jac.column("a.out_x").unwrap()[n],
            n.div_ceil(2) as f64,
            "row {n}"
        );
        assert_eq!(jac.column("b.out_x").unwrap()[n], (n / 2) as f64, "row {n}");
    }
}

#[test]
fn scenario_events_apply_before_the_step_that_starts_at_or_after_their_time() {
    let sys = load_folder("events", "series.ssd");
    let dir = scratch("events_files");
    let sc = dir.join("sc.json");
    // 1.005 s lies between two communication points: applied before the step that starts at 1.01.
    // b.in_x is driven by a.out_x: a bias shifts the connection's value, a reset removes it.
    std::fs::write(
        &sc,
        r#"{"defaults": {"action": "override"},
            "events": [
              {"time": 1.005, "model": "a", "variable": "in_x", "value": 5},
              {"time": 1.5, "model": "a", "variable": "in_x", "action": "reset"},
              {"time": 0.5, "model": "b", "variable": "in_x", "action": "bias", "value": 2.5},
              {"time": 0.8, "model": "b", "variable": "in_x", "action": "reset"}
            ],
            "end": 2.0}"#,
    )
    .unwrap();
    let (summary, s) = run(
        &sys,
        Options {
            scenario: Some(sc),
            record: vec!["a.out_x".into(), "b.out_x".into(), "a.in_x".into()],
            ..Options::default()
        },
    );
    assert_eq!(summary.events_applied, 4);
    let t = |i: usize| s.times[i];
    let ka = first_row(&s, "a.out_x", |v| v == 5.0).unwrap();
    assert!((t(ka) - 1.02).abs() < 1e-12, "{}", t(ka));
    // Reset at 1.5: a.in_x gets back its value before the first event (0).
    let kr = ka
        + s.column("a.out_x").unwrap()[ka..]
            .iter()
            .position(|&v| v == 0.0)
            .unwrap();
    assert!((t(kr) - 1.51).abs() < 1e-12, "{}", t(kr));
    assert_eq!(s.at("a.in_x", 1.6), Some(0.0));
    // Bias on the connected input from 0.5 to 0.8: b.out_x = a.out_x + 2.5 = 2.5.
    let kb = first_row(&s, "b.out_x", |v| v == 2.5).unwrap();
    assert!((t(kb) - 0.51).abs() < 1e-12, "{}", t(kb));
    assert_eq!(s.at("b.out_x", 0.8), Some(2.5));
    assert_eq!(s.at("b.out_x", 0.81), Some(0.0));
    // After 1.02 b follows a's override.
    assert_eq!(s.at("b.out_x", 1.2), Some(5.0));
}

#[test]
fn stop_conditions_stop_after_the_step_at_which_they_hold() {
    let sys = load_folder("stop_when", "series.ssd");
    let stop = |alg, conds: &[&str]| {
        run(
            &sys,
            Options {
                stop_when: conds.iter().map(|c| c.to_string()).collect(),
                ..series_opts(alg)
            },
        )
    };
    // Real comparison: c sees the change at 1.01 (GS) or two steps later (Jacobi).
    let (s, series) = stop(Algorithm::GaussSeidel, &["c.out_x>3", "c.out_x<-1"]);
    assert_eq!(s.stop_reason, StopReason::Condition);
    assert_eq!(s.steps, 101);
    assert_eq!(s.fired.len(), 1);
    assert_eq!(s.fired[0].condition, "c.out_x>3");
    assert!((s.fired[0].time - 1.01).abs() < 1e-12);
    assert!((s.end_time - 1.01).abs() < 1e-12);
    assert!((series.times.last().unwrap() - 1.01).abs() < 1e-12);
    let (s, _) = stop(Algorithm::Jacobi, &["c.out_x >= 5"]);
    assert_eq!(s.steps, 103);
    // Boolean: the first packet (sent at t0) is delivered at the end of the first step.
    let (s, _) = stop(Algorithm::GaussSeidel, &["c.valid"]);
    assert_eq!((s.steps, s.fired[0].step), (1, 1));
    // Integer: one packet per step, so n_sent reaches 10 after step 10; both conditions listed
    // when they hold at the same step.
    let (s, _) = stop(Algorithm::GaussSeidel, &["a.n_sent>=10", "b.n_sent==10"]);
    assert_eq!(s.steps, 10);
    assert_eq!(s.fired.len(), 2);
    assert!((s.end_time - 0.1).abs() < 1e-12);
    // Never true: runs to the stop time.
    let (s, _) = stop(Algorithm::GaussSeidel, &["c.valid==false"]);
    assert_eq!(s.stop_reason, StopReason::StopTime);
    assert_eq!(s.steps, 200);
}

#[test]
fn decimation_keeps_every_nth_step_and_the_first_and_last_rows_and_csv_matches() {
    let sys = load_folder("decimation", "series.ssd");
    let dir = scratch("decimation_out");
    let csv = dir.join("out.csv");
    let (summary, s) = run(
        &sys,
        Options {
            decimation: 7,
            output_file: Some(csv.clone()),
            ..series_opts(Algorithm::GaussSeidel)
        },
    );
    let n = summary.steps;
    assert_eq!(n, 200);
    let expect_rows = 1 + n / 7 + u64::from(n % 7 != 0);
    assert_eq!(s.len() as u64, expect_rows);
    assert_eq!(summary.rows_written as u64, expect_rows);
    assert_eq!(s.times[0], 0.0);
    assert!((s.times[1] - 7.0 * H).abs() < 1e-12);
    assert_eq!(*s.times.last().unwrap(), 2.0);
    assert!((s.times[s.len() - 2] - 196.0 * H).abs() < 1e-12);

    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time,a.out_x,b.out_x,c.out_x");
    assert_eq!(lines.len(), s.len() + 1);
    assert_eq!(lines[1], "0,0.0,0.0,0.0");
    assert_eq!(lines[2], "0.07,0.0,0.0,0.0");
    assert_eq!(*lines.last().unwrap(), "2,5.0,5.0,5.0");
    for (i, line) in lines[1..].iter().enumerate() {
        let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert!((f[0] - s.times[i]).abs() < 1e-9);
        for (j, name) in s.names.iter().enumerate() {
            assert_eq!(f[j + 1], s.column(name).unwrap()[i]);
        }
    }
}

#[test]
fn csv_writes_integers_and_booleans_as_numbers() {
    let sys = load_folder("csv_types", "series.ssd");
    let csv = scratch("csv_types_out").join("t.csv");
    let (_, s) = run(
        &sys,
        Options {
            stop_time: Some(0.05),
            record: vec!["a.n_sent".into(), "a.valid".into(), "a.age".into()],
            output_file: Some(csv.clone()),
            ..Options::default()
        },
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time,a.n_sent,a.valid,a.age");
    // Before the first delivery: 0 packets, not valid, age = time since start.
    assert_eq!(lines[1], "0,0,0,0.0");
    assert_eq!(lines[2], "0.01,1,1,0.01");
    assert_eq!(
        s.column("a.n_sent").unwrap(),
        &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    );
}

#[test]
fn record_all_outputs_and_instance_wildcards() {
    let sys = load_folder("record_all", "series.ssd");
    let n_out = sys.models[0]
        .vars
        .iter()
        .filter(|v| v.causality == landing_master::system::Causality::Output)
        .count();
    assert!(n_out > 20, "{n_out}");
    let sim = Simulation::new(
        &sys,
        Options {
            record_all_outputs: true,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(sim.series().names.len(), 3 * n_out);
    assert_eq!(sim.series().names[0], "c.out_x");
    let sim = Simulation::new(
        &sys,
        Options {
            record: vec!["b.*".into(), "b.out_x".into()],
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(sim.series().names.len(), n_out);
    assert!(sim.series().names.iter().all(|n| n.starts_with("b.")));
}

#[test]
fn ssp_zip_folder_and_bare_ssd_run_the_same() {
    let text = data("series.ssd");
    let folder = folder_system("containers_folder", &text, &[]);
    let zip = ssp_system("containers_zip", Some(&text), &[]);
    let bare_dir = folder_system("containers_bare", &text, &[]);
    let bare = bare_dir.join("other-name.ssd");
    std::fs::rename(bare_dir.join("SystemStructure.ssd"), &bare).unwrap();
    let mut results = Vec::new();
    for p in [&folder, &zip, &bare] {
        let sys = System::load(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        results.push(run(&sys, series_opts(Algorithm::GaussSeidel)).1);
    }
    assert_eq!(results[0].len(), 201);
    assert_eq!(results[0], results[1]);
    assert_eq!(results[0], results[2]);
}

#[test]
fn one_system_runs_many_simulations_also_in_parallel() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<System>();
    let sys = load_folder("reuse", "loop.ssd");
    let rec = || Options {
        record: vec!["b.out_x".into()],
        stop_time: Some(0.5),
        ..Options::default()
    };
    let (_, first) = run(&sys, rec());
    let (_, second) = run(&sys, rec());
    assert_eq!(first, second);
    let parallel: Vec<_> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..2).map(|_| s.spawn(|| run(&sys, rec()).1)).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel[0], first);
    assert_eq!(parallel[1], first);
}

#[test]
fn values_can_be_read_after_the_run_and_steps_can_be_driven_one_by_one() {
    let sys = load_folder("stepwise", "loop.ssd");
    let mut sim = Simulation::new(
        &sys,
        Options {
            stop_time: Some(0.05),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(sim.num_steps(), 5);
    sim.initialize().unwrap();
    assert_eq!(sim.get("a.in_x").unwrap(), landing_master::Value::Real(1.0));
    let mut n = 0;
    while sim.step().unwrap() {
        n += 1;
    }
    assert_eq!(n + 1, 5);
    assert_eq!(sim.time(), 0.05);
    let summary = sim.finish().unwrap();
    assert_eq!(summary.steps, 5);
    assert_eq!(
        sim.get("b.out_x").unwrap(),
        landing_master::Value::Real(5.0)
    );
    assert_eq!(
        sim.get("a.send_period").unwrap(),
        landing_master::Value::Real(0.01)
    );
    assert!(sim.get("a.nope").is_err());
}

#[test]
fn landing_summary_appears_only_with_the_landing_instances_and_skips_missing_variables() {
    // Channels named like the landing instances: none of the landing variables exist, so the
    // report is there and empty (no error).
    let text = data("series.ssd")
        .replace("name=\"c\"", "name=\"ugv\"")
        .replace("name=\"b\"", "name=\"tdpa_g\"")
        .replace("name=\"a\"", "name=\"tdpa_a\"")
        .replace("\"a\"", "\"tdpa_a\"")
        .replace("\"b\"", "\"tdpa_g\"")
        .replace("\"c\"", "\"ugv\"");
    let d = folder_system("landing_named", &text, &[]);
    let sys = System::load(&d).unwrap();
    let (s, _) = run(
        &sys,
        Options {
            stop_time: Some(0.1),
            ..Options::default()
        },
    );
    assert_eq!(s.domain.len(), 1);
    assert_eq!(s.domain[0].name, "landing");
    assert!(s.domain[0].entries.is_empty());
    let plain = load_folder("landing_plain", "series.ssd");
    let (s, _) = run(
        &plain,
        Options {
            stop_time: Some(0.1),
            ..Options::default()
        },
    );
    assert!(s.domain.is_empty());
    let json = s.to_json();
    assert_eq!(json["steps"], 10);
    assert_eq!(json["stop_reason"], "stop_time");
    assert_eq!(json["algorithm"], "gauss-seidel");
}

#[test]
fn default_experiment_and_base_step_size_are_used_and_options_override_them() {
    let sys = load_folder("experiment", "series.ssd");
    assert_eq!(sys.base_step_size, Some(0.01));
    let sim = Simulation::new(&sys, Options::default()).unwrap();
    assert_eq!(
        (sim.start_time(), sim.stop_time(), sim.step_size()),
        (0.0, 2.0, 0.01)
    );
    assert_eq!(sim.num_steps(), 200);
    let sim = Simulation::new(
        &sys,
        Options {
            start_time: Some(1.0),
            stop_time: Some(1.5),
            step_size: Some(0.02),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(sim.num_steps(), 25);
    // No base step in loop.ssd: the FMU's DefaultExperiment stepSize (Channel: 0.01 s).
    let lp = load_folder("experiment_loop", "loop.ssd");
    assert_eq!(lp.base_step_size, None);
    let sim = Simulation::new(&lp, Options::default()).unwrap();
    assert_eq!(sim.step_size(), lp.models[0].default_step.unwrap());
    // A stop time that is not a whole number of steps: the last step is shorter and ends there.
    let (s, series) = run(
        &sys,
        Options {
            stop_time: Some(0.055),
            record: vec!["a.n_sent".into()],
            ..Options::default()
        },
    );
    assert_eq!(s.steps, 6);
    assert_eq!(*series.times.last().unwrap(), 0.055);
}

/// A user's algorithm through the `CoSimAlgorithm` trait: Jacobi stepping in reverse SSD order with
/// the inputs of all instances set first. Every connection is lagged one step whatever the order, so
/// it must reproduce the built-in Jacobi bit for bit; the built-in Gauss-Seidel differs.
struct ReverseJacobi {
    gs: landing_master::order::Order,
    order: Vec<usize>,
}

impl landing_master::CoSimAlgorithm for ReverseJacobi {
    fn name(&self) -> &'static str {
        "reverse-jacobi"
    }
    fn step_order(&self) -> &[usize] {
        &self.order
    }
    fn gauss_seidel_order(&self) -> &landing_master::order::Order {
        &self.gs
    }
    fn describe(&self, _sys: &System) -> Vec<String> {
        vec!["reverse Jacobi".into()]
    }
    fn step(
        &mut self,
        x: &mut landing_master::instances::Instances,
        t: f64,
        dt: f64,
    ) -> landing_master::Result<()> {
        for &c in &self.order {
            x.set_inputs(c)?;
        }
        for &c in &self.order {
            x.do_step(c, t, dt)?;
        }
        for &c in &self.order {
            x.get_outputs(c)?;
        }
        Ok(())
    }
}

#[test]
fn a_user_algorithm_plugs_in_through_the_trait() {
    let sys = load_folder("user_algorithm", "series.ssd");
    let mut sim = Simulation::new(&sys, series_opts(Algorithm::GaussSeidel)).unwrap();
    let gs = sim.gauss_seidel_order().clone();
    let n = gs.order.len();
    sim.set_algorithm(Box::new(ReverseJacobi {
        gs,
        order: (0..n).rev().collect(),
    }))
    .unwrap();
    // The SSD lists c, b, a.
    assert_eq!(sim.step_order_names(), vec!["a", "b", "c"]);
    let summary = sim.run().unwrap();
    assert_eq!(summary.algorithm, "reverse-jacobi");
    let mine = sim.take_series();
    let (_, jac) = run(&sys, series_opts(Algorithm::Jacobi));
    let (_, seidel) = run(&sys, series_opts(Algorithm::GaussSeidel));
    for c in ["a.out_x", "b.out_x", "c.out_x"] {
        assert_eq!(mine.column(c), jac.column(c), "{c}");
    }
    assert_ne!(mine.column("c.out_x"), seidel.column("c.out_x"));
    // Only before initialization.
    assert!(
        sim.set_algorithm(Box::new(ReverseJacobi {
            gs: sim.gauss_seidel_order().clone(),
            order: vec![],
        }))
        .is_err()
    );
}
