//! The paper's landing results as tests (targets R1-R8 and R10 of `docs/reproduction-targets.md`; R9,
//! zero delay from a synchronised start, is `tdpa-fmu/tests/fmu.rs`).
//!
//! Every run goes through the master library in-process on the packaged system `fmus/landing`
//! (run `scripts/package` first; `scripts/test` does it), in the system's own stepping order (the
//! SSD's annotation, the master's default), which makes the TDPA's effort prediction exact: the TDPAs
//! step first, then the links sample, then the vehicles apply the command.
//! The sweeps run in parallel threads (`System` is `Send + Sync`). Passivity is judged on the applied
//! quantities (`tdpa_x.margin`: received E_in minus the output energy of the commands sent with the
//! effort the vehicle reports as applied), and only in the epoch in which the PC is on.

use std::path::PathBuf;
use std::sync::OnceLock;

use landing_master::{Algorithm, Options, Series, Simulation, System};

/// Rounding allowance of the passivity margin: the PC's trigger threshold eps (1e-6 J).
const MARGIN_TOL: f64 = 1e-6;
const DELAYS: [f64; 9] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];

fn system() -> &'static System {
    static SYS: OnceLock<System> = OnceLock::new();
    SYS.get_or_init(|| {
        let p = conformance::root().join("fmus/landing");
        System::load(&p).unwrap_or_else(|e| panic!("{}: {e} (run scripts/package)", p.display()))
    })
}

fn ssv(name: &str) -> PathBuf {
    conformance::root().join("fmus/landing").join(name)
}

/// What one landing run gives.
#[derive(Debug, Clone)]
struct Run {
    label: String,
    landed: bool,
    crashed: bool,
    /// The aircraft reached the platform surface over the footprint (landed or outside the
    /// landing limits, not crashed).
    touchdown: bool,
    t_land: Option<f64>,
    retries: i64,
    /// Relative sink speed at touchdown (0 without a touchdown), m/s.
    dvz_td: f64,
    /// Fraction of PC-on steps with the PC active, aircraft and ground.
    duty_a: f64,
    duty_g: f64,
    /// Smallest applied-quantity margin in the PC-on epoch (+inf if the PC is never on), J.
    min_margin_a: f64,
    min_margin_g: f64,
    series: Series,
}

fn col<'a>(s: &'a Series, n: &str) -> &'a [f64] {
    s.column(n).unwrap_or_else(|| panic!("{n} not recorded"))
}

/// Run the landing with the `fig9.ssv` start (or another parameter set) and `sets` overrides, in
/// the master `algorithm`.
fn run(
    label: &str,
    ssvs: &[&str],
    sets: &[String],
    scenario: Option<&str>,
    stop: f64,
    algorithm: Algorithm,
) -> Run {
    let sys = system();
    let mut sim = Simulation::new(
        sys,
        Options {
            stop_time: Some(stop),
            algorithm,
            ssv_files: ssvs.iter().map(|n| ssv(n)).collect(),
            sets: sets.to_vec(),
            scenario: scenario.map(ssv),
            // A touchdown (in or outside the limits) is the verdict: the aircraft is carried from then
            // on (`a_landed_aircraft_is_carried_on_the_platform`).
            stop_when: vec!["ugv.touchdown".into(), "ugv.crashed".into()],
            record: [
                "ugv.landed",
                "ugv.crashed",
                "ugv.touchdown",
                "ugv.t_td",
                "ugv.dvz_td",
                "ugv.dx",
                "ugv.dy",
                "tdpa_a.n_retry",
                "tdpa_a.phase",
                "tdpa_a.pc_active",
                "tdpa_g.pc_active",
                "tdpa_a.margin",
                "tdpa_g.margin",
                "tdpa_a.V_k_des",
                "tdpa_g.V_k_des",
                "tdpa_a.tdpa_on",
                "tdpa_g.tdpa_on",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            decimation: 1,
            ..Options::default()
        },
    )
    .unwrap_or_else(|e| panic!("{label}: {e}"));
    sim.run().unwrap_or_else(|e| panic!("{label}: {e}"));
    let s = sim.take_series();
    let last = |n: &str| *col(&s, n).last().expect("rows");
    let landed = last("ugv.landed") > 0.5;
    let t_td = last("ugv.t_td");
    // Judge the PC only where it is on (rows with tdpa_on true, after its first row: the row at
    // the switch-on instant still holds the accounts of the PC-off epoch).
    let judge = |side: &str| {
        let on = col(&s, &format!("tdpa_{side}.tdpa_on"));
        let pc = col(&s, &format!("tdpa_{side}.pc_active"));
        let m = col(&s, &format!("tdpa_{side}.margin"));
        let (mut n, mut act, mut min) = (0usize, 0usize, f64::INFINITY);
        for k in 1..s.len() {
            if on[k] > 0.5 && on[k - 1] > 0.5 {
                n += 1;
                act += usize::from(pc[k] > 0.5);
                // A NaN margin makes the minimum NaN, which fails every `>=` bound.
                min = if m[k].is_nan() {
                    f64::NAN
                } else {
                    min.min(m[k])
                };
            }
        }
        (if n > 0 { act as f64 / n as f64 } else { 0.0 }, min)
    };
    let (duty_a, min_margin_a) = judge("a");
    let (duty_g, min_margin_g) = judge("g");
    Run {
        label: label.to_string(),
        landed,
        crashed: last("ugv.crashed") > 0.5,
        touchdown: last("ugv.touchdown") > 0.5,
        t_land: (landed && t_td >= 0.0).then_some(t_td),
        retries: last("tdpa_a.n_retry") as i64,
        dvz_td: last("ugv.dvz_td"),
        duty_a,
        duty_g,
        min_margin_a,
        min_margin_g,
        series: s,
    }
}

fn delay_sets(t: f64, on: bool) -> Vec<String> {
    vec![
        format!("link_ag.delay={t}"),
        format!("link_ga.delay={t}"),
        format!("tdpa_a.tdpa_on={on}"),
        format!("tdpa_g.tdpa_on={on}"),
    ]
}

/// Run every `(label, parameter sets, overrides)` of the Fig. 9 start for 150 s, one thread per run.
fn run_all(specs: Vec<(String, &'static [&'static str], Vec<String>)>) -> Vec<Run> {
    run_all_in(Algorithm::GaussSeidel, specs)
}

/// [`run_all`] in the master `algorithm`.
fn run_all_in(
    algorithm: Algorithm,
    specs: Vec<(String, &'static [&'static str], Vec<String>)>,
) -> Vec<Run> {
    std::thread::scope(|sc| {
        let hs: Vec<_> = specs
            .iter()
            .map(|(label, ssvs, sets)| {
                sc.spawn(move || run(label, ssvs, sets, None, 150.0, algorithm))
            })
            .collect();
        hs.into_iter().map(|h| h.join().expect("run")).collect()
    })
}

/// The Fig. 9 sweep over `DELAYS` with `extra` overrides, one thread per run.
fn sweep_with(on: bool, extra: &[&str]) -> Vec<Run> {
    sweep_ssv(on, &["fig9.ssv"], extra)
}

/// The Fig. 9 sweep with the parameter sets `ssvs` (applied in turn) and `extra` overrides.
fn sweep_ssv(on: bool, ssvs: &'static [&'static str], extra: &[&str]) -> Vec<Run> {
    run_all(
        DELAYS
            .iter()
            .map(|&t| {
                let label = format!("T = {t} s, TDPA {}", if on { "on" } else { "off" });
                let mut sets = delay_sets(t, on);
                sets.extend(extra.iter().map(|e| e.to_string()));
                (label, ssvs, sets)
            })
            .collect(),
    )
}

/// The Fig. 9 sweep (cached: several tests read it).
fn sweep(on: bool) -> &'static [Run] {
    static OFF: OnceLock<Vec<Run>> = OnceLock::new();
    static ON: OnceLock<Vec<Run>> = OnceLock::new();
    let cell = if on { &ON } else { &OFF };
    cell.get_or_init(|| sweep_with(on, &[]))
}

fn table(runs: &[Run]) -> String {
    runs.iter()
        .map(|r| {
            format!(
                "{}: landed {} crashed {} t_land {:?} retries {} sink {:.3} m/s duty {:.3}/{:.3} min margin {:.3e}/{:.3e} J\n",
                r.label, r.landed, r.crashed, r.t_land, r.retries, r.dvz_td, r.duty_a, r.duty_g, r.min_margin_a, r.min_margin_g
            )
        })
        .collect()
}

/// RMS of the aircraft's ground-speed command oscillation over [30, end] s.
fn v_cmd_rms(r: &Run) -> f64 {
    let v = col(&r.series, "tdpa_a.V_k_des");
    let sel: Vec<f64> = r
        .series
        .times
        .iter()
        .zip(v)
        .filter(|(t, _)| **t >= 30.0)
        .map(|(_, v)| *v)
        .collect();
    let n = sel.len().max(1) as f64;
    let mean = sel.iter().sum::<f64>() / n;
    (sel.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt()
}

/// The Fig. 9 sweep in still air (the fidelity targets' cell; turbulence is the touchdown study's).
fn still(on: bool) -> &'static [Run] {
    static OFF: OnceLock<Vec<Run>> = OnceLock::new();
    static ON: OnceLock<Vec<Run>> = OnceLock::new();
    let cell = if on { &ON } else { &OFF };
    cell.get_or_init(|| sweep_with(on, &["aircraft.turbulence=0"]))
}

/// The nominal time T0: the TDPA-off landing time at 0.1 s in still air.
fn t0() -> f64 {
    still(false)[0].t_land.expect("T0: TDPA off lands at 0.1 s")
}

/// RMS over [0, t_end] of the difference of a recorded command between two runs.
fn rms_diff(a: &Run, b: &Run, name: &str, t_end: f64) -> f64 {
    let (va, vb) = (col(&a.series, name), col(&b.series, name));
    let n = a
        .series
        .times
        .iter()
        .zip(&b.series.times)
        .take_while(|(ta, _)| **ta <= t_end)
        .count()
        .min(va.len())
        .min(vb.len());
    let s: f64 = (0..n).map(|k| (va[k] - vb[k]).powi(2)).sum();
    (s / n.max(1) as f64).sqrt()
}

/// R1 (paper Fig. 9, top): without the PO/PC it lands without retry at 0.1-0.3 s, at 0.1 s in 30-60 s.
#[test]
fn tdpa_off_lands_without_retry_at_0_1_to_0_3_s() {
    let runs = still(false);
    let tab = table(runs);
    eprintln!("{tab}");
    assert_r1(runs, &tab);
}

/// R1 on a TDPA-off sweep over `DELAYS`; returns its T0.
fn assert_r1(off: &[Run], tab: &str) -> f64 {
    for r in &off[..3] {
        assert!(r.landed && r.retries == 0, "R1 {}\n{tab}", r.label);
    }
    let t0 = off[0].t_land.expect("T0: TDPA off lands at 0.1 s");
    assert!((30.0..=60.0).contains(&t0), "R1 T0 = {t0}\n{tab}");
    t0
}

/// R2 (paper Fig. 9, top): at two or more of the delays 0.4-0.8 s at least one automatic retry (the
/// flare-initiation bound) and then a landing; at every delay 0.1-0.8 s it lands, with a landing time
/// that does not decrease with the delay (within 0.5 s).
#[test]
fn tdpa_off_retries_then_lands_up_to_0_8_s_later_with_the_delay() {
    let runs = still(false);
    assert_r2(runs, &table(runs));
}

/// R2 on a TDPA-off sweep over `DELAYS`.
fn assert_r2(runs: &[Run], tab: &str) {
    let mid = &runs[3..8];
    assert!(
        mid.iter().filter(|r| r.landed && r.retries >= 1).count() >= 2,
        "R2 retries then lands\n{tab}"
    );
    for r in &runs[..8] {
        assert!(r.landed, "R2 lands: {}\n{tab}", r.label);
    }
    for w in runs[..8].windows(2) {
        let (a, b) = (w[0].t_land.expect("lands"), w[1].t_land.expect("lands"));
        assert!(
            b >= a - 0.5,
            "R2 non-decreasing: {} then {}\n{tab}",
            w[0].label,
            w[1].label
        );
    }
}

/// R3 (paper Fig. 9, top): at 0.9 s no touchdown at all within 150 s. Not met: the lateral loop is
/// unstable at 0.9 s (delay margin 0.85 s), but the mode grows slowly from the small residual the
/// approach leaves (2.5 m limit cycle only after minutes in the margin runs); the first flare gate at
/// 35.7 s fails on |x_rel| = 0.72 m, and the second one at 45.8 s passes: it lands at 49.8 s
/// (README, "Reproducing the paper").
#[test]
#[ignore = "R3 not met in still air: TDPA off lands at 0.9 s after one retry (49.8 s); the lateral mode grows 2.2x per 15 s from the approach's 0.01-0.03 m residual, the along-track one is held to a 0.47 m cycle by TECS's speed-rate limit (README)"]
fn tdpa_off_never_touches_down_at_0_9_s() {
    let runs = still(false);
    let tab = table(runs);
    assert!(!runs[8].touchdown && !runs[8].crashed, "R3\n{tab}");
    let (a, b) = (v_cmd_rms(&runs[8]), v_cmd_rms(&runs[0]));
    assert!(a > 2.0 * b, "R3 V_cmd RMS {a} vs {b} at 0.1 s\n{tab}");
}

/// R4 and R8 in still air: with the PO/PC it lands within every limit at every delay 0.1-0.9 s with at
/// most one retry, a touchdown sink of at most 0.25 m/s, within 1.3 T0, and at 0.9 s within 1.15 T0
/// and in 30-70 s (the paper: about 45 s, with TDPA enabling the landing); the margin on the applied quantities (E_in + E0 - output energy of the
/// commands sent with the applied effort) never goes below -eps.
#[test]
fn tdpa_on_lands_everywhere_within_1_3_t0_and_at_0_9_s_within_1_15_t0() {
    let runs = still(true);
    let t0 = t0();
    let tab = format!("T0 = {t0:.2} s\n{}", table(runs));
    eprintln!("{tab}");
    assert_r4_r8(runs, t0, &tab);
}

/// R4 and R8 on a TDPA-on still-air sweep over `DELAYS`, against the TDPA-off sweep's T0.
fn assert_r4_r8(runs: &[Run], t0: f64, tab: &str) {
    for r in runs {
        assert!(r.landed && r.retries <= 1, "R4 {}\n{tab}", r.label);
        // Still air: far from the 0.5 m/s sink limit (measured 0.14 m/s).
        assert!(r.dvz_td <= 0.25, "R4 sink {}\n{tab}", r.label);
        let t = r.t_land.expect("lands");
        assert!(t <= 1.3 * t0, "R4 1.3 T0: {}\n{tab}", r.label);
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "R8 {}\n{tab}",
            r.label
        );
    }
    let t09 = runs[8].t_land.expect("lands at 0.9 s");
    assert!(t09 <= 1.15 * t0, "R4 0.9 s: {t09} vs T0 {t0}\n{tab}");
    assert!(
        (30.0..=70.0).contains(&t09),
        "R4 t_land(0.9) = {t09}\n{tab}"
    );
}

/// R5 (paper Fig. 10, top): at 0.1 s the PO/PC is almost negligible: TDPA on lands within 1.05 T0 and
/// each vehicle's desired ground speed after the PC differs from the TDPA-off one by less than
/// 0.3 m/s RMS over [0, min(t_td on, t_td off)]. Not met (README): 1.074 T0, 0.98 / 2.05 m/s. The
/// ground vehicle's first cooperative command (braking to 13.9 m/s and turning 21 deg towards the
/// aircraft) has a predicted output power of about 90 kW at its effort slopes, about 290 kJ over the
/// first 7 s against no input energy (the aircraft's speed-up only feeds the ground's TDPN once it
/// has happened): no initial storage that keeps the 0.9 s landing passive covers it.
#[test]
#[ignore = "R5 not met: at 0.1 s TDPA on lands at 1.074 T0 (42.74 / 39.79 s) with desired-speed differences of 0.98 / 2.05 m/s RMS (the ground vehicle's initial command needs ~290 kJ the link never supplies; README)"]
fn at_0_1_s_tdpa_is_negligible() {
    let (off, on) = (&still(false)[0], &still(true)[0]);
    let t0 = t0();
    let (ta, tb) = (on.t_land.expect("on lands"), off.t_land.expect("off lands"));
    let t_end = ta.min(tb);
    let da = rms_diff(on, off, "tdpa_a.V_k_des", t_end);
    let dg = rms_diff(on, off, "tdpa_g.V_k_des", t_end);
    let tab = format!("T0 {t0:.2} s, on {ta:.2} s, dV RMS a {da:.3} g {dg:.3} m/s");
    eprintln!("{tab}");
    assert!(ta <= 1.05 * t0, "R5 time: {tab}");
    assert!(da < 0.3 && dg < 0.3, "R5 desired speeds: {tab}");
}

/// R6: at 0.9 s the PC acts permanently (duty > 30 %). Not met with the initial storage: the aircraft
/// spends E0 while the gap closes, and its PC acts on 18 % of the steps at 0.9 s (the ground's on
/// 16 %; far more with the paper-literal accounting, `budget = 0`).
#[test]
#[ignore = "R6 not met with the default initial storage: PC duty 18 % (aircraft) / 16 % (ground) at 0.9 s in still air (README)"]
fn at_0_9_s_the_pc_acts_permanently() {
    let r = &still(true)[8];
    assert!(
        r.duty_a > 0.3 && r.duty_g > 0.3,
        "R6\n{}",
        table(std::slice::from_ref(r))
    );
}

/// Light turbulence (`fig9.ssv`, the touchdown study's cell): with the PO/PC the aircraft reaches the
/// platform at every delay with at most one retry and never crashes, and stays passive; at 0.9 s it
/// lands in 30-70 s with the PC acting on more than 30 % of the steps (R6). Met with the aircraft's
/// default 5 ms internal step (PC duty 57 % at 0.9 s); its Dryden samples (one per internal step)
/// are another realisation of seed 1 than the former 1 ms step's, with which the duty stayed below
/// 30 %, so the verdict depends on the realisation (README). Earlier, with the fidelity defaults: at 0.3 s (seed 1) the touchdown sinks at 1.27 m/s, a crash (also 1.18 m/s with
/// a 1 m/s descent ramp; with 0.75 m/s the 0.6 s run sinks at 1.26 m/s): without flare control the
/// sink near the platform is the gusts' (README). Passivity in turbulence is asserted by
/// `passivity_holds_in_the_turbulence_seeds_where_thrust_limits_act`.
#[test]
fn tdpa_on_sweep_reaches_the_platform_everywhere_and_stays_passive() {
    let runs = sweep(true);
    let tab = table(runs);
    eprintln!("{tab}");
    for r in runs {
        assert!(
            r.touchdown && !r.crashed && r.retries <= 1,
            "R4 {}\n{tab}",
            r.label
        );
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "R8 {}\n{tab}",
            r.label
        );
    }
    let t09 = runs[8].t_land.expect("lands at 0.9 s");
    assert!(
        (30.0..=70.0).contains(&t09),
        "R4 t_land(0.9) = {t09}\n{tab}"
    );
    assert!(runs[8].duty_a > 0.3, "R6 PC duty\n{tab}");
}

/// R4 in full: every touchdown within the landing limits, in light turbulence (`fig9.ssv`, seed 1).
/// With the flare loop the touchdown sink is the gusts' at the loop's bandwidth (std about 0.2 m/s near
/// the surface), so the verdict depends on the realisation: met with the aircraft's default 5 ms
/// internal step (largest sink 0.454 m/s, at 0.1 s), not with the former 1 ms step's realisation of
/// the same seed (0.590 m/s at 0.1 s; README, "Touchdown").
#[test]
fn tdpa_on_sweep_lands_within_the_limits_at_every_delay() {
    let runs = sweep(true);
    let tab = table(runs);
    for r in runs {
        assert!(r.landed && r.retries <= 1, "R4 {}\n{tab}", r.label);
    }
}

/// R8 beyond the Fig. 9 seed: turbulence seeds (found by `scripts/sweep.py`) in which the aircraft's
/// thrust command sat on a limit of TECS's speed path (V_dot_sp, thrust) while the PC moved the
/// speed command. With an effort model that was only the local slope, the effort predicted for the
/// modified command missed the applied one and the margin fell to -67, -24, -3.8 and -1.9 J; with the
/// clamped line (`T_line`, `T_cmd_lo`, `T_cmd_hi`) it stays above -eps in every one.
#[test]
fn passivity_holds_in_the_turbulence_seeds_where_thrust_limits_act() {
    let cases: [(f64, i64); 4] = [
        (0.9, 1816085911),
        (0.6, 1314926924),
        (0.3, 2137240795),
        (0.6, 1209486839),
    ];
    let runs = run_all(
        cases
            .iter()
            .map(|&(d, seed)| {
                let mut sets = delay_sets(d, true);
                sets.push(format!("aircraft.turb_seed={seed}"));
                let label = format!("T = {d} s, turbulence seed {seed}");
                (label, &["fig9.ssv"][..], sets)
            })
            .collect(),
    );
    assert_passive_on_the_platform(&runs, "R8");
}

/// Every run is passive on the applied quantities (margin >= -eps on both sides) and reaches the
/// platform without a crash; `what` names the target in the message, with the table of all runs.
fn assert_passive_on_the_platform(runs: &[Run], what: &str) {
    let tab = table(runs);
    eprintln!("{tab}");
    for r in runs {
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "{what} {}\n{tab}",
            r.label
        );
        assert!(r.touchdown && !r.crashed, "{what}, R4 {}\n{tab}", r.label);
    }
}

/// The exact PC under model error (R8 with a wrong effort model): the model the PC sees is perturbed
/// on both vehicles (slope and offset +-20 %, a 0.1 s lag, 10 % seeded noise; the vehicles apply
/// their true effort), and the margin on the applied quantities stays >= -eps in the still-air landing
/// at 0.1, 0.5 and 0.9 s, each run reaching the platform without a crash, with the PC acting. What
/// keeps it is the pessimistic power's slope term and the held-effort gap (`tdpa-fmu/src/port.rs`,
/// `power_pessimistic`, `held_effort_gap`); without them the margin fell to -0.44 J (slope -20 %),
/// -0.94 J (lag) and -0.047 J (offset -20 %) at the first modified commands. (Slope -20 % is a true
/// slope 1.25 times the model's, outside `pc_safety`'s 1 +- 0.2: it is met by the bound's slack.)
#[test]
fn passivity_holds_under_effort_model_error() {
    passive_under_effort_model_error(&["fig9.ssv"]);
}

/// R8 under model error with the 22 m/s parameter set (`landing22.ssv`): the same 18 runs. Before the
/// PC's floor (`w_floor`) the offset -20 % run at 0.5 s stayed at -9.0e-4 J on the aircraft: its
/// thrust left the lower bound (0 N) within one step, beyond what the measured error allowed.
#[test]
fn passivity_holds_under_effort_model_error_in_the_22_m_s_set() {
    passive_under_effort_model_error(&["fig9.ssv", "landing22.ssv"]);
}

fn passive_under_effort_model_error(ssvs: &'static [&'static str]) {
    let errors: [(&str, &[&str]); 6] = [
        ("slope +20 %", &["model_err_slope=0.2"]),
        ("slope -20 %", &["model_err_slope=-0.2"]),
        ("offset +20 %", &["model_err_offset=0.2"]),
        ("offset -20 %", &["model_err_offset=-0.2"]),
        ("lag 0.1 s", &["model_err_lag=0.1"]),
        ("noise 10 %", &["model_err_noise=0.1", "model_err_seed=1"]),
    ];
    let runs = run_all(
        errors
            .iter()
            .flat_map(|&(name, sets)| [0.1, 0.5, 0.9].map(move |d| (name, sets, d)))
            .map(|(name, err, d)| {
                let mut sets = delay_sets(d, true);
                sets.push("aircraft.turbulence=0".into());
                for side in ["a", "g"] {
                    sets.extend(err.iter().map(|e| format!("tdpa_{side}.{e}")));
                }
                (format!("T = {d} s, {name}"), ssvs, sets)
            })
            .collect(),
    );
    assert_passive_on_the_platform(&runs, "R8 under model error");
    for r in &runs {
        assert!(r.duty_a + r.duty_g > 0.0, "the PC never acted: {}", r.label);
    }
}

/// R10: 0.5 s delay with 0.1 s uniform jitter and 10 % / 30 % loss: in light turbulence it still
/// reaches the platform without a crash, at most two retries, passive (the touchdown sink is the
/// turbulence's, as in R4); in still air it lands within every limit.
#[test]
fn jitter_and_loss_still_reach_the_platform_with_tdpa() {
    let cases: Vec<(f64, bool)> = [0.1, 0.3]
        .iter()
        .flat_map(|&p| [(p, true), (p, false)])
        .collect();
    let runs = run_all(
        cases
            .iter()
            .map(|&(p, turbulent)| {
                let mut sets = delay_sets(0.5, true);
                sets.push(format!("link_ag.loss={p}"));
                sets.push(format!("link_ga.loss={p}"));
                if !turbulent {
                    sets.push("aircraft.turbulence=0".into());
                }
                let air = if turbulent {
                    "light turbulence"
                } else {
                    "still air"
                };
                let label = format!("loss {p}, {air}");
                (label, &["fig9.ssv", "robust.ssv"][..], sets)
            })
            .collect(),
    );
    let tab = table(&runs);
    eprintln!("{tab}");
    for (r, &(_, turbulent)) in runs.iter().zip(&cases) {
        assert!(
            r.touchdown && !r.crashed && r.retries <= 2,
            "R10 {}\n{tab}",
            r.label
        );
        assert!(turbulent || r.landed, "R10 {}\n{tab}", r.label);
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "R10/R8 {}\n{tab}",
            r.label
        );
    }
}

fn peak(s: &Series, name: &str, t0: f64, t1: f64) -> f64 {
    s.times
        .iter()
        .zip(col(s, name))
        .filter(|(t, _)| **t >= t0 && **t < t1)
        .fold(0.0f64, |m, (_, v)| m.max(v.abs()))
}

/// Fig. 11 runs (aligned, 2 s one-way delay and a crosswind gust at 5 s, PO/PC on at 30 s), the
/// default 2-D port and the paper's scalar port.
fn fig11_runs() -> &'static [Run] {
    static RUNS: OnceLock<Vec<Run>> = OnceLock::new();
    RUNS.get_or_init(|| {
        std::thread::scope(|sc| {
            let hs: Vec<_> = [1, 0]
                .iter()
                .map(|&port| {
                    sc.spawn(move || {
                        let sets =
                            vec![format!("tdpa_a.port={port}"), format!("tdpa_g.port={port}")];
                        run(
                            &format!("port {port}"),
                            &["fig11.ssv"],
                            &sets,
                            Some("fig11.json"),
                            90.0,
                            Algorithm::GaussSeidel,
                        )
                    })
                })
                .collect();
            hs.into_iter().map(|h| h.join().expect("run")).collect()
        })
    })
}

/// Local maxima of |v| over [t0, t1), as (time, value).
fn peaks(s: &Series, name: &str, t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let v = col(s, name);
    let t = &s.times;
    (1..v.len().saturating_sub(1))
        .filter(|&k| t[k] >= t0 && t[k] < t1)
        .filter(|&k| v[k].abs() >= v[k - 1].abs() && v[k].abs() > v[k + 1].abs())
        .map(|k| (t[k], v[k].abs()))
        .collect()
}

/// The Fig. 11 runs and their report, printed.
fn fig11_printed() -> (&'static [Run], String) {
    let runs = fig11_runs();
    let rep = fig11_report(runs);
    eprintln!("{rep}");
    (runs, rep)
}

fn fig11_report(runs: &[Run]) -> String {
    let mut rep = String::new();
    for r in runs {
        let s = &r.series;
        let w: Vec<String> = (0..6)
            .map(|i| {
                let a = 15.0 * i as f64;
                format!(
                    "[{a},{}) {:.2}/{:.2}",
                    a + 15.0,
                    peak(s, "ugv.dx", a, a + 15.0),
                    peak(s, "ugv.dy", a, a + 15.0)
                )
            })
            .collect();
        rep += &format!(
            "{}: peak |x|/|y| {}; |y| peaks 12-30 s {:?}; min margin {:.3e}/{:.3e}\n",
            r.label,
            w.join(" "),
            peaks(s, "ugv.dy", 12.0, 30.0)
                .iter()
                .map(|(t, v)| format!("{t:.1}:{v:.2}"))
                .collect::<Vec<_>>(),
            r.min_margin_a,
            r.min_margin_g
        );
    }
    rep
}

/// R7 as the paper shows Fig. 11 (default 2-D port), its first half: before 30 s the lateral
/// oscillation grows (successive peaks of |y_rel| after 12 s increase, the last at least 1.5 times the
/// first). Not met (README): the peaks are 1.98, 4.05, 9.97, 8.89, 2.91, 10.48 m; they are not
/// monotone because the saturated lateral command (dv_y_max) bounds the cycle from 18 s on.
#[test]
#[ignore = "R7 not met: growth before 30 s not monotone (peaks 1.98, 4.05, 9.97, 8.89, 2.91, 10.48 m: the saturated lateral command bounds the cycle from 18 s; README)"]
fn fig11_grows_before_switch_on() {
    let (runs, rep) = fig11_printed();
    let s = &runs[0].series;
    let p = peaks(s, "ugv.dy", 12.0, 30.0);
    assert!(p.len() >= 2, "R7 peaks\n{rep}");
    assert!(p.windows(2).all(|w| w[1].1 > w[0].1), "R7 growth\n{rep}");
    assert!(p[p.len() - 1].1 >= 1.5 * p[0].1, "R7 growth 1.5x\n{rep}");
}

/// R7 as the paper shows Fig. 11 (default 2-D port), its second half: after the switch-on each 15 s
/// window's peak |y_rel| is at most 0.7 times the previous window's until it is below 0.3 m, and over
/// [75, 90) s both |x_rel| and |y_rel| stay below 0.3 m. Measured: 8.72 m in [30, 45) s, then 0.12,
/// 0.10 and 0.11 m; |x_rel| 0.23 m over [75, 90) s (the PC's flow-scaling path; with the admittance
/// path, `pc_path = 0`, a 0.84 m lateral cycle remains).
#[test]
fn fig11_converges_after_switch_on() {
    let (runs, rep) = fig11_printed();
    let s = &runs[0].series;
    let mut prev = peak(s, "ugv.dy", 30.0, 45.0);
    for a in [45.0, 60.0, 75.0] {
        let now = peak(s, "ugv.dy", a, a + 15.0);
        if prev >= 0.3 {
            assert!(now <= 0.7 * prev, "R7 decay at {a} s\n{rep}");
        }
        prev = now;
    }
    assert!(peak(s, "ugv.dx", 75.0, 90.0) < 0.3, "R7 x\n{rep}");
    assert!(peak(s, "ugv.dy", 75.0, 90.0) < 0.3, "R7 y\n{rep}");
}

/// R7 as `docs/reproduction-targets.md` states it, and R8, in Fig. 11: with the default 2-D port the
/// peak in [20, 30) s exceeds the one in [5, 15) s (growth), |x_rel| and |y_rel| stay below 1 m over
/// [75, 90) s (measured 0.23 / 0.13 m); from the switch-on epoch on, the applied-quantity margin of
/// both ports never goes below -eps, with either port (the scalar port is reported beside the
/// default).
#[test]
fn fig11_grows_settles_within_1_m_and_stays_passive() {
    let (runs, rep) = fig11_printed();
    let s = &runs[0].series;
    let early = peak(s, "ugv.dx", 5.0, 15.0).max(peak(s, "ugv.dy", 5.0, 15.0));
    let late = peak(s, "ugv.dx", 20.0, 30.0).max(peak(s, "ugv.dy", 20.0, 30.0));
    assert!(late > early, "R7 growth\n{rep}");
    assert!(peak(s, "ugv.dx", 75.0, 90.0) < 1.0, "R7 x\n{rep}");
    assert!(peak(s, "ugv.dy", 75.0, 90.0) < 1.0, "R7 y 2-D\n{rep}");
    for r in runs {
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "R8 {}\n{rep}",
            r.label
        );
    }
}

/// Success of one run in the touchdown study's sense: lands within every touchdown limit, with at most
/// one retry, within 150 s.
fn success(r: &Run) -> bool {
    r.landed && r.retries <= 1 && r.t_land.is_some_and(|t| t <= 150.0)
}

/// Light-turbulence runs (`fig9.ssv`, TDPA on), one per (one-way delay, turbulence seed).
fn turbulent(runs: impl Iterator<Item = (f64, i64)>) -> Vec<Run> {
    run_all(
        runs.map(|(t, seed)| {
            let mut sets = delay_sets(t, true);
            sets.push(format!("aircraft.turb_seed={seed}"));
            (format!("T = {t} s, seed {seed}"), &["fig9.ssv"][..], sets)
        })
        .collect(),
    )
}

/// The light-turbulence cell over `seeds`: every delay of `DELAYS` with each seed, TDPA on.
fn turbulent_cell(seeds: std::ops::RangeInclusive<i64>) -> Vec<Run> {
    turbulent(seeds.flat_map(|seed| DELAYS.map(|t| (t, seed))))
}

/// The touchdown study's runs: run k at delay `DELAYS[k % 9]` with its own turbulence seed `seeds[k]`
/// (light turbulence, TDPA on), as `scripts/touchdown_study.py` runs them by default.
fn turbulent_study(seeds: std::ops::RangeInclusive<i64>) -> Vec<Run> {
    turbulent(
        seeds
            .enumerate()
            .map(|(k, seed)| (DELAYS[k % DELAYS.len()], seed)),
    )
}

/// Touchdown target 1: light turbulence (`fig9.ssv`), TDPA on, 9 delays x seeds 1-5: at least 43 of
/// the 45 runs succeed (the flare's climb-rate loop, the touchdown commit rule, ground effect). Not
/// met: 40 of 45; seed 2 touches down at 0.56-0.59 m/s at 0.2-0.5 s and at 0.62 m/s after one retry at
/// 0.8 s (40 of 45 with the PC's admittance path, `pc_path = 0`; README, Touchdown). At 22 m/s with
/// the other targets kept (`landing22.ssv`) 42 of 45.
#[test]
#[ignore = "not met: 40 of 45 succeed (seed 2 sinks at 0.56-0.59 m/s at 0.2-0.5 s and at 0.62 m/s after one retry at 0.8 s); at 22 m/s with every other target kept (fmus/landing/landing22.ssv and its neighbours) 41-43 of 45, about 0.92 over 828 runs, passing or not with 0.05 m/s of Z_sat_max_a; README, Touchdown"]
fn light_turbulence_at_least_43_of_45_runs_succeed() {
    let runs = turbulent_cell(1..=5);
    let tab = table(&runs);
    eprintln!("{tab}");
    let n = runs.iter().filter(|r| success(r)).count();
    assert!(n >= 43, "{n} of {} succeed\n{tab}", runs.len());
    for r in &runs {
        assert!(
            r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
            "R8 {}\n{tab}",
            r.label
        );
    }
}

/// Wilson score interval (95 %) of `k` successes in `n` runs.
fn wilson95(k: usize, n: usize) -> (f64, f64) {
    let (k, n, z) = (k as f64, n as f64, 1.96_f64);
    let p = k / n;
    let den = 1.0 + z * z / n;
    let mid = (p + z * z / (2.0 * n)) / den;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / den;
    (mid - half, mid + half)
}

#[test]
fn wilson_interval_matches_a_hand_value() {
    // 190 of 207: p = 0.9179; the score interval (z = 1.96) is [0.8724, 0.9481].
    let (lo, hi) = wilson95(190, 207);
    assert!(
        (lo - 0.8724).abs() < 1e-4 && (hi - 0.9481).abs() < 1e-4,
        "{lo} {hi}"
    );
}

/// Touchdown target 2: the study of `scripts/touchdown_study.py` (207 runs, each with its own seed,
/// 1001-1207, which no other test uses; delays 0.1-0.9 s in turn, light turbulence, TDPA on): the
/// Wilson 95 % lower bound of the success rate is at least 0.90. Independent seeds, because the Wilson
/// interval assumes independent runs (with one seed per cycle of nine delays, one gust fails a seed at
/// several delays). Not met: 178 of 207 succeed (0.860, interval 0.806-0.901): 25 touch down outside
/// the limits (22 on the sink) and 4 need a second retry. The seed sets from 2001, 3001 and 4001 give
/// 190, 178 and 181; the 828 runs together 0.878 (0.854-0.899; 0.870 with the PC's admittance path),
/// while a lower bound of 0.90 from 207 runs needs a rate of about 0.94 (docs/touchdown_study.md).
#[test]
#[ignore = "not met: 178 of 207 succeed, Wilson 95 % lower bound 0.806 (< 0.90); 828 runs on four seed sets give 0.878 (0.854-0.899): touchdowns outside the limits, mostly on the sink; at 22 m/s with every other target kept (fmus/landing/landing22.ssv and its neighbours) 757-767 of 828 (about 0.92, against the 0.94 that 195 of 207 needs) and 192-197 of 207 (docs/touchdown-sensitivity.md, README)"]
fn touchdown_study_wilson_lower_bound_at_least_0_90() {
    let runs = turbulent_study(1001..=1207);
    let n = runs.iter().filter(|r| success(r)).count();
    let (lo, hi) = wilson95(n, runs.len());
    assert!(
        lo >= 0.90,
        "{n} of {} succeed, Wilson 95 % [{lo:.3}, {hi:.3}]\n{}",
        runs.len(),
        table(&runs)
    );
}

/// Touchdown target 3: in still air every run at every delay succeeds (TDPA on and off), and at 0.5 s
/// (TDPA on) the time from the start of the last DESCENT to the touchdown is at most 11 s (the
/// feed-forward of the trajectory rate and the flare; 22.4 s before them).
#[test]
fn still_air_every_run_succeeds_and_the_descent_takes_at_most_11_s() {
    let (on, off) = (still(true), still(false));
    let tab = format!("{}{}", table(on), table(off));
    for r in on.iter().chain(&off[..8]) {
        assert!(success(r), "{}\n{tab}", r.label);
    }
    let d = descent_time(&on[4]);
    eprintln!("0.5 s: touchdown {d:.2} s after the start of the last DESCENT");
    assert!(d <= 11.0, "DESCENT to touchdown {d} s\n{tab}");
}

/// Time from the start of the last DESCENT to the landing, s.
fn descent_time(r: &Run) -> f64 {
    let (t, ph) = (&r.series.times, col(&r.series, "tdpa_a.phase"));
    let start = (1..t.len())
        .rev()
        .find(|&k| ph[k] == 2.0 && ph[k - 1] != 2.0)
        .map(|k| t[k])
        .expect("a DESCENT");
    r.t_land.expect("lands") - start
}

/// The 22 m/s landing shipped as `fmus/landing/landing22.ssv` (README, "Why the unmet targets stay
/// unmet"; docs/touchdown-sensitivity.md) keeps the still-air targets that hold with the default: R1,
/// R2, R4 with R8 (against its own T0), every TDPA-on run and the TDPA-off runs up to 0.8 s succeed,
/// and the descent from DESCENT to touchdown at 0.5 s takes at most 11 s. The set is in effect: both
/// vehicles' speed commands start at its v_land of 22 m/s.
#[test]
fn the_22_m_s_parameter_set_keeps_r1_r2_r4_and_the_11_s_descent() {
    const SETS: &[&str] = &["fig9.ssv", "landing22.ssv"];
    let (off, on) = std::thread::scope(|sc| {
        let off = sc.spawn(|| sweep_ssv(false, SETS, &["aircraft.turbulence=0"]));
        let on = sweep_ssv(true, SETS, &["aircraft.turbulence=0"]);
        (off.join().expect("off"), on)
    });
    let tab = format!("{}{}", table(&off), table(&on));
    eprintln!("{tab}");
    for r in on.iter().chain(&off) {
        for side in ["a", "g"] {
            let v = col(&r.series, &format!("tdpa_{side}.V_k_des"))[0];
            assert_eq!(v, 22.0, "22 m/s in effect: {} tdpa_{side}\n{tab}", r.label);
        }
    }
    let t0 = assert_r1(&off, &tab);
    assert_r2(&off, &tab);
    assert_r4_r8(&on, t0, &tab);
    for r in on.iter().chain(&off[..8]) {
        assert!(success(r), "{}\n{tab}", r.label);
    }
    let d = descent_time(&on[4]);
    assert!(d <= 11.0, "DESCENT to touchdown {d} s\n{tab}");
}

/// Touchdown target 4 (contact and capture): after a touchdown within the limits the aircraft is
/// carried by the platform: for 10 s its position relative to the platform centre and its height stay
/// those of the touchdown while the car drives on. In the system's Gauss-Seidel order the aircraft
/// receives the car's state of the step's end, in Jacobi that of its start; the car's `t_state` tells
/// the aircraft which (without it, in the Gauss-Seidel order, the offset drifted by the change of the
/// car's speed times the step).
#[test]
fn a_landed_aircraft_is_carried_on_the_platform_for_10_s() {
    carried_for_10_s(Algorithm::GaussSeidel);
}

/// The same as a Jacobi master (libcosim, FMPy) steps it.
#[test]
fn a_landed_aircraft_is_carried_on_the_platform_for_10_s_in_jacobi() {
    carried_for_10_s(Algorithm::Jacobi);
}

fn carried_for_10_s(algorithm: Algorithm) {
    let sys = system();
    let mut sets = delay_sets(0.5, true);
    sets.push("aircraft.turbulence=0".into());
    let mut sim = Simulation::new(
        sys,
        Options {
            stop_time: Some(70.0),
            algorithm,
            ssv_files: vec![ssv("fig9.ssv")],
            sets,
            record: [
                "ugv.landed",
                "ugv.t_td",
                "ugv.x",
                "ugv.y",
                "ugv.V_k",
                "aircraft.x",
                "aircraft.y",
                "aircraft.h",
                "aircraft.carried",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            decimation: 1,
            ..Options::default()
        },
    )
    .expect("simulation");
    sim.run().expect("run");
    let s = sim.take_series();
    let t_td = *col(&s, "ugv.t_td").last().unwrap();
    assert!(
        *col(&s, "ugv.landed").last().unwrap() > 0.5 && t_td > 0.0 && t_td < 55.0,
        "{t_td}"
    );
    let (t, xa, ya, h) = (
        &s.times,
        col(&s, "aircraft.x"),
        col(&s, "aircraft.y"),
        col(&s, "aircraft.h"),
    );
    let (xg, yg, vg, carried) = (
        col(&s, "ugv.x"),
        col(&s, "ugv.y"),
        col(&s, "ugv.V_k"),
        col(&s, "aircraft.carried"),
    );
    let k0 = t
        .iter()
        .position(|&x| x > t_td + 0.1)
        .expect("after the touchdown");
    let (ox, oy) = (xa[k0] - xg[k0], ya[k0] - yg[k0]);
    assert!(
        ox.abs() <= 1.5 && oy.abs() <= 2.0,
        "on the platform: {ox} {oy}"
    );
    let mut n = 0;
    for k in k0..t.len() {
        if t[k] > t_td + 10.1 {
            break;
        }
        n += 1;
        assert!(carried[k] > 0.5, "carried at {}", t[k]);
        assert!(
            // Within 1 mm: inside a communication step the car's position is extrapolated with its
            // velocity (at most a_brake dt^2 / 2 = 0.3 mm off at 6 m/s^2), reset at each step.
            (xa[k] - xg[k] - ox).abs() < 1e-3 && (ya[k] - yg[k] - oy).abs() < 1e-3,
            "moves with the car at {}: {} {}",
            t[k],
            xa[k] - xg[k],
            ya[k] - yg[k]
        );
        assert!(
            (h[k] - h[k0]).abs() < 1e-9 && (h[k] - 1.75).abs() < 0.05,
            "height {} at {}",
            h[k],
            t[k]
        );
        assert!(vg[k] > 10.0, "the car drives on at {}", t[k]);
    }
    assert!(n >= 990, "10 s after the touchdown: {n} rows");
}

/// A still-air landing of the R8 tests at one-way delay `d` (TDPA on, `fig9.ssv` with its turbulence
/// off), run to the touchdown or a crash with every step recorded: `extra` sets on top, `step` the
/// communication step (None: the system's), and the columns each side's margin recomputation needs
/// (`tdpa_{a,g}.` `fx_sent`, `fy_sent`, `E_in`, `E0`, `v_land`, `margin`) plus `record`.
fn still_air_r8_run(
    algorithm: Algorithm,
    step: Option<f64>,
    d: f64,
    extra: &[String],
    record: &[String],
) -> Series {
    let mut sets = delay_sets(d, true);
    sets.push("aircraft.turbulence=0".into());
    sets.extend_from_slice(extra);
    let mut names: Vec<String> = ["a", "g"]
        .iter()
        .flat_map(|s| {
            ["fx_sent", "fy_sent", "E_in", "E0", "v_land", "margin"]
                .map(move |v| format!("tdpa_{s}.{v}"))
        })
        .collect();
    names.extend_from_slice(record);
    let mut sim = Simulation::new(
        system(),
        Options {
            stop_time: Some(150.0),
            step_size: step,
            algorithm,
            ssv_files: vec![ssv("fig9.ssv")],
            sets,
            stop_when: vec!["ugv.touchdown".into(), "ugv.crashed".into()],
            record: names,
            decimation: 1,
            ..Options::default()
        },
    )
    .expect("simulation");
    sim.run().expect("run");
    sim.take_series()
}

/// The true margin of `tdpa_{side}` (J), recomputed from a run's records: credit (received E_in of the
/// step before, plus E0) minus the sum of dt max(f_applied . (u - v_land e_x), 0), with the effort the
/// TDPA sent at row k (the one the vehicle applied in its step ending at row k - 1) and the command `u`
/// in effect for it, the row `lag` steps back of `(v, chi)`. Returns the smallest margin and the
/// largest difference from the FMU's own `margin`.
fn recomputed_margin(s: &Series, side: &str, (v, chi): (&[f64], &[f64]), lag: usize) -> (f64, f64) {
    let c = |n: &str| col(s, &format!("tdpa_{side}.{n}"));
    let (fx, fy, e_in, e0, v_land, fmu_margin) = (
        c("fx_sent"),
        c("fy_sent"),
        c("E_in"),
        c("E0"),
        c("v_land"),
        c("margin"),
    );
    let (mut out, mut min, mut off) = (0.0, f64::INFINITY, 0.0f64);
    for k in 2..s.len() {
        let dt = s.times[k] - s.times[k - 1];
        let (vk, ck) = (v[k - lag], chi[k - lag]);
        let p = fx[k] * (vk * ck.cos() - v_land[k]) + fy[k] * vk * ck.sin();
        out += dt * p.max(0.0);
        let m = e_in[k - 1] + e0[k] - out;
        min = f64::min(min, m);
        off = off.max((m - fmu_margin[k]).abs());
    }
    (min, off)
}

/// R8 in a Jacobi master (libcosim, FMPy): the margin on the applied quantities stays >= -eps in the
/// still-air landing at 0.1, 0.5 and 0.9 s. In Jacobi the vehicle applies the TDPA's command of step k
/// in step k + 1, and the TDPA receives that applied effort in step k + 2, so the margin is recomputed
/// here from the recorded commands and efforts with the command actually in effect: credit (received
/// E_in of the step before, plus E0) minus the sum of dt max(f_applied . (u_k - v_land e_x), 0). What
/// makes it hold is the vehicles' echo of the command they applied (`V_k_des_applied`,
/// `chi_des_applied` into the TDPA's `v_applied`, `chi_applied`): the TDPA pairs the effort with it.
/// Without the echo (the TDPA pairing with the command of step k + 1, right in the SSD's stepping
/// order only) the true margin fell to -1161 J on the ground at 0.1 s and -911 J at 0.9 s. The FMU's
/// own `margin` must equal the recomputation.
#[test]
fn passivity_holds_in_a_jacobi_master() {
    let mut worst = Vec::new();
    for d in [0.1, 0.5, 0.9] {
        let record: Vec<String> = ["a", "g"]
            .iter()
            .flat_map(|s| ["V_k_des", "chi_des"].map(move |v| format!("tdpa_{s}.{v}")))
            .collect();
        let s = still_air_r8_run(Algorithm::Jacobi, None, d, &[], &record);
        for side in ["a", "g"] {
            // The TDPA's own command of two steps before (Jacobi), not the vehicle's echo.
            let cmd = (
                col(&s, &format!("tdpa_{side}.V_k_des")),
                col(&s, &format!("tdpa_{side}.chi_des")),
            );
            let (min, off) = recomputed_margin(&s, side, cmd, 2);
            // The FMU's own margin pairs them the same way (the echo): not only the recomputation.
            assert!(
                off < 1e-6,
                "{d} s, tdpa_{side}: margin differs from the recomputation by {off} J"
            );
            worst.push((d, side, min));
        }
    }
    eprintln!("{worst:?}");
    for &(d, side, m) in &worst {
        assert!(
            m >= -MARGIN_TOL,
            "R8 in Jacobi at {d} s, tdpa_{side}: {m} J\n{worst:?}"
        );
    }
}

/// The true aircraft and ground margins of still-air landings at 0.1, 0.5 and 0.9 s for
/// each (master, `dt_autopilot`, communication step), recomputed from the recorded efforts with the
/// command each vehicle reports it applied (`V_k_des_applied`, `chi_des_applied`); the FMU's `margin`
/// must equal the recomputation, every run must land, and every margin must stay >= -eps (R8).
fn assert_passive_with_a_slower_autopilot(cases: &[(Algorithm, f64, f64)]) {
    let mut worst = Vec::new();
    for &(algorithm, dt_ap, h) in cases {
        for d in [0.1, 0.5, 0.9] {
            let mut record: Vec<String> = ["aircraft", "ugv"]
                .iter()
                .flat_map(|i| {
                    ["V_k_des_applied", "chi_des_applied"].map(move |v| format!("{i}.{v}"))
                })
                .collect();
            record.push("ugv.landed".into());
            let extra = [format!("aircraft.dt_autopilot={dt_ap}")];
            let s = still_air_r8_run(algorithm, Some(h), d, &extra, &record);
            let case = format!("{algorithm:?}, dt_autopilot {dt_ap} s, step {h} s, {d} s");
            assert!(
                col(&s, "ugv.landed").last() == Some(&1.0),
                "{case}: no landing"
            );
            for (side, inst) in [("a", "aircraft"), ("g", "ugv")] {
                // The command the vehicle echoed in the step whose effort arrives.
                let cmd = (
                    col(&s, &format!("{inst}.V_k_des_applied")),
                    col(&s, &format!("{inst}.chi_des_applied")),
                );
                let (min, off) = recomputed_margin(&s, side, cmd, 1);
                assert!(
                    off < 1e-6,
                    "{case}, tdpa_{side}: margin differs from the recomputation by {off} J"
                );
                worst.push((case.clone(), side, min));
            }
        }
    }
    eprintln!("{worst:?}");
    for (case, side, m) in &worst {
        assert!(
            m >= &-MARGIN_TOL,
            "R8 {case}, tdpa_{side}: {m} J\n{worst:?}"
        );
    }
}

/// R8 with a slower autopilot in light turbulence, in both masters: `dt_autopilot` 0.02 / 0.03 /
/// 0.05 s, delays 0.1-0.9 s in steps of 0.2 s, `fig9.ssv` seeds 1-3 (45 runs per master). A gust within
/// the step before a tick can move the effort by more than the model and the measured error allow
/// (Jacobi, 0.03 s, 0.7 s, seed 2: TECS's lower thrust bound fell from 5.6 N to 0.07 N, -0.0035 J);
/// the PC's floor of the observer (`w_floor`, 0.01 J of E0) pays such a misprediction.
#[test]
fn passivity_holds_with_a_slower_autopilot_in_turbulence_in_both_masters() {
    for algorithm in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let specs: Vec<_> = [0.02, 0.03, 0.05]
            .into_iter()
            .flat_map(|dt_ap| {
                [0.1, 0.3, 0.5, 0.7, 0.9]
                    .into_iter()
                    .flat_map(move |d| (1..=3).map(move |seed| (dt_ap, d, seed)))
            })
            .map(|(dt_ap, d, seed)| {
                let mut sets = delay_sets(d, true);
                sets.push(format!("aircraft.dt_autopilot={dt_ap}"));
                sets.push(format!("aircraft.turb_seed={seed}"));
                let label = format!("{algorithm:?}, dt_autopilot {dt_ap} s, {d} s, seed {seed}");
                (label, &["fig9.ssv"][..], sets)
            })
            .collect();
        assert_eq!(specs.len(), 45);
        let runs = run_all_in(algorithm, specs);
        let tab = table(&runs);
        eprintln!("{tab}");
        // Passivity is the target here; the touchdown verdict is not (with dt_autopilot 0.05 s one
        // run, 0.1 s and seed 3 in Gauss-Seidel, touches down at 1.09 m/s, a crash), but every run
        // must reach the platform, so that the margin covers a whole approach.
        for r in &runs {
            assert!(
                r.min_margin_a >= -MARGIN_TOL && r.min_margin_g >= -MARGIN_TOL,
                "R8 in turbulence with a slower autopilot {}\n{tab}",
                r.label
            );
            assert!(r.touchdown, "{}: no touchdown\n{tab}", r.label);
        }
    }
}

/// R8 with a slower autopilot: `dt_autopilot` of two, three and five communication steps, and the default
/// 5 ms autopilot under a 2.5 ms step (which also ticks every second step), in the SSD's stepping
/// order. The autopilot reads its speed and course commands only at its ticks and keeps them in effect
/// until the next, so every step of the hold draws the command's power again: the aircraft publishes
/// its period (`t_cmd_hold`) and the PC reserves a command's energy over it, and the aircraft's effort
/// line is referenced to the command in effect (the echo). Before: -0.18 / -0.18 / -0.19 J (aircraft,
/// 0.1 / 0.5 / 0.9 s, 0.02 s); with the reserve alone -0.022 J; the default autopilot under a 2.5 ms
/// step -0.049 / -0.051 J.
#[test]
fn passivity_holds_with_a_slower_autopilot() {
    let cases = [
        (Algorithm::GaussSeidel, 0.02, 0.01),
        (Algorithm::GaussSeidel, 0.03, 0.01),
        (Algorithm::GaussSeidel, 0.05, 0.01),
        (Algorithm::GaussSeidel, 0.005, 0.0025),
    ];
    assert_passive_with_a_slower_autopilot(&cases);
}

/// R8 with a slower autopilot in a Jacobi master (libcosim, FMPy): as above, with the unseen step of
/// a held command counted as spent (`PcInput::unseen`) and one step of the effort model's drift
/// counted over the hold (`PcInput::model_prev`). Before the drift term: -0.0017 J at 0.03 s, 0.5 s
/// (a command read at a tick with no credit left was predicted at -0.038 N from the one-step-stale
/// model, near a kink of the clamped line that TECS's thrust line moved across at 0.067 N per step,
/// and applied 0.029 N for three steps); before the unseen step, -0.146 J.
#[test]
fn passivity_holds_with_a_slower_autopilot_in_a_jacobi_master() {
    let cases = [
        (Algorithm::Jacobi, 0.02, 0.01),
        (Algorithm::Jacobi, 0.03, 0.01),
        (Algorithm::Jacobi, 0.05, 0.01),
        (Algorithm::Jacobi, 0.005, 0.0025),
    ];
    assert_passive_with_a_slower_autopilot(&cases);
}
