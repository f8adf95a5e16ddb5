//! Faults injected into the default landing (TDPA on, 0.5 s one-way delay, still air; it touches
//! down at 43.42 s, DESCENT begins at 35.65 s): link blackouts, heavy and bursty loss, delay spikes,
//! asymmetric delays, and an FMU that fails in the middle of the run. Each case states its expected
//! outcome; in every landing case there is no crash, no touchdown outside the limits, and the
//! passivity margin of both TDPA sides (the accounting after the PC, on the applied quantities:
//! `tdpa_x.margin`) stays >= -eps. The README's fault-injection table gives the measured outcomes.

use std::sync::OnceLock;

use conformance::{master, root};

use landing_master::{Options, Simulation, System};

/// The PC's trigger threshold (J): the rounding allowance of the passivity margin.
const EPS: f64 = 1e-6;
/// Start of DESCENT in the default landing, s (`tdpa_a.phase` turns 2).
const T_DESCENT: f64 = 35.65;

fn system() -> &'static System {
    static SYS: OnceLock<System> = OnceLock::new();
    SYS.get_or_init(|| {
        System::load(root().join("fmus/Landing.ssp"))
            .unwrap_or_else(|e| panic!("{e} (run scripts/package first)"))
    })
}

/// What a run did (`t_td` is read through `Debug`, in the messages).
#[derive(Debug)]
#[allow(dead_code)]
struct Outcome {
    landed: bool,
    touchdown: bool,
    crashed: bool,
    t_end: f64,
    t_td: f64,
    retries: f64,
    /// Smallest passivity margin of the aircraft's and the ground's side, J.
    min_margin: (f64, f64),
    /// Largest |offset| over the last 10 s (formation kept?), m.
    last_offset: f64,
}

/// Both links get `key = value`.
fn both(key: &str, value: f64) -> Vec<String> {
    vec![
        format!("link_ag.{key}={value}"),
        format!("link_ga.{key}={value}"),
    ]
}

fn run(label: &str, sets: Vec<String>) -> Outcome {
    let mut sim = Simulation::new(
        system(),
        Options {
            stop_time: Some(150.0),
            sets,
            stop_when: vec!["ugv.touchdown".into(), "ugv.crashed".into()],
            record: [
                "ugv.landed",
                "ugv.touchdown",
                "ugv.crashed",
                "ugv.t_td",
                "ugv.dx",
                "ugv.dy",
                "tdpa_a.n_retry",
                "tdpa_a.margin",
                "tdpa_g.margin",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            ..Options::default()
        },
    )
    .unwrap_or_else(|e| panic!("{label}: {e}"));
    sim.run().unwrap_or_else(|e| panic!("{label}: {e}"));
    let s = sim.take_series();
    let col = |n: &str| s.column(n).unwrap_or_else(|| panic!("{n}"));
    let last = |n: &str| *col(n).last().unwrap();
    let t = &s.times;
    let t_end = *t.last().unwrap();
    // The margin from the second row on (the first holds the accounts before the first exchange).
    let min_of = |n: &str| col(n)[1..].iter().copied().fold(f64::INFINITY, f64::min);
    let (dx, dy) = (col("ugv.dx"), col("ugv.dy"));
    let last_offset = t
        .iter()
        .zip(dx.iter().zip(dy))
        .filter(|(ti, _)| **ti >= t_end - 10.0)
        .map(|(_, (x, y))| x.hypot(*y))
        .fold(0.0, f64::max);
    let o = Outcome {
        landed: last("ugv.landed") > 0.5,
        touchdown: last("ugv.touchdown") > 0.5,
        crashed: last("ugv.crashed") > 0.5,
        t_end,
        t_td: last("ugv.t_td"),
        retries: last("tdpa_a.n_retry"),
        min_margin: (min_of("tdpa_a.margin"), min_of("tdpa_g.margin")),
        last_offset,
    };
    eprintln!("{label}: {o:?}");
    o
}

/// Every case: no crash, no touchdown outside the limits, the margin >= -eps on both sides.
fn safe(label: &str, o: &Outcome) {
    assert!(!o.crashed, "{label}: crashed: {o:?}");
    assert!(
        !o.touchdown || o.landed,
        "{label}: a touchdown outside the limits: {o:?}"
    );
    assert!(
        o.min_margin.0 >= -EPS && o.min_margin.1 >= -EPS,
        "{label}: passivity margin below -eps: {o:?}"
    );
}

fn lands(label: &str, o: &Outcome) {
    safe(label, o);
    assert!(o.landed, "{label}: does not land: {o:?}");
}

/// Lands, or keeps the formation (no touchdown, within 5 m of the platform over the last 10 s of
/// the 150 s run).
fn lands_or_keeps_formation(label: &str, o: &Outcome) {
    safe(label, o);
    assert!(
        o.landed || (!o.touchdown && o.t_end >= 150.0 - 1e-9 && o.last_offset < 5.0),
        "{label}: neither lands nor keeps formation: {o:?}"
    );
}

#[test]
fn link_blackouts_during_the_approach_land_possibly_after_a_retry() {
    for d in [2.0, 5.0, 10.0] {
        let label = format!("blackout of {d} s from 10 s");
        let mut sets = both("blackout_start", 10.0);
        sets.extend(both("blackout_duration", d));
        lands(&label, &run(&label, sets));
    }
}

#[test]
fn link_blackouts_from_the_start_of_descent_go_around_or_land_within_the_limits() {
    for d in [2.0, 5.0, 10.0] {
        let label = format!("blackout of {d} s from DESCENT ({T_DESCENT} s)");
        let mut sets = both("blackout_start", T_DESCENT);
        sets.extend(both("blackout_duration", d));
        let o = run(&label, sets);
        safe(&label, &o);
        assert!(
            o.landed || o.retries >= 1.0,
            "{label}: neither a go-around nor a landing: {o:?}"
        );
    }
}

#[test]
fn half_the_packets_lost_or_lost_in_bursts_still_lands() {
    lands(
        "50 % Bernoulli loss",
        &run("50 % Bernoulli loss", both("loss", 0.5)),
    );
    // Gilbert-Elliott: good -> bad 0.01, bad -> good 0.25 per packet, every packet lost in the bad
    // state (mean burst of 4 packets, 3.8 % lost on average).
    lands(
        "Gilbert-Elliott bursts",
        &run("Gilbert-Elliott bursts", both("loss_model", 1.0)),
    );
}

#[test]
fn ninety_percent_loss_or_delay_spikes_to_5_s_land_or_keep_formation() {
    let label = "90 % Bernoulli loss";
    lands_or_keeps_formation(label, &run(label, both("loss", 0.9)));
    // The one-way delay jumps from 0.5 s to 5 s at 20 s and back at 22 s, on both links.
    let label = "delay spike to 5 s over [20, 22] s";
    let mut sets = both("delay_step_time", 20.0);
    sets.extend(both("delay_after", 5.0));
    sets.extend(both("delay_step_time2", 22.0));
    sets.extend(both("delay_after2", 0.5));
    lands_or_keeps_formation(label, &run(label, sets));
}

#[test]
fn asymmetric_delays_land() {
    for (tf, tb) in [(0.2, 0.8), (0.8, 0.2), (0.1, 0.9)] {
        let label = format!("T_f = {tf} s, T_b = {tb} s");
        let sets = vec![format!("link_ag.delay={tf}"), format!("link_ga.delay={tb}")];
        lands(&label, &run(&label, sets));
    }
}

/// An FMU that returns Error in the middle of the run: the master stops with that error, naming the
/// instance, the call and the time, and every row written so far stays in the file.
#[test]
fn an_fmu_error_in_the_middle_of_the_run_stops_it_and_keeps_the_rows() {
    let dir = std::env::temp_dir().join(format!("fault-injection-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // At 20 s the aircraft's ground-speed command is biased by 1e308 m/s: its thrust line becomes
    // non-finite and its fmi2DoStep returns Error.
    let scenario = dir.join("fail.json");
    std::fs::write(
        &scenario,
        r#"{"events":[{"time":20,"model":"aircraft","variable":"V_k_des","action":"bias","value":1e308}]}"#,
    )
    .unwrap();
    let csv = dir.join("rows.csv");
    let out = std::process::Command::new(master())
        .arg(root().join("fmus/Landing.ssp"))
        .args(["--stop-time", "60", "--scenario"])
        .arg(&scenario)
        .arg("--output-file")
        .arg(&csv)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("instance 'aircraft' (Aircraft): fmi2DoStep(t = 20")
            && err.contains("returned Error at t = 20 s")
            && err.contains("became non-finite"),
        "{err}"
    );
    let rows = std::fs::read_to_string(&csv).unwrap();
    let n = rows.lines().count() - 1;
    assert_eq!(n, 2001, "the rows of t = 0 .. 20 s");
    assert!(
        err.contains("the 2001 rows recorded up to the error are in"),
        "{err}"
    );
    assert!(rows.lines().last().unwrap().starts_with("20,"));
    std::fs::remove_dir_all(&dir).ok();
}
