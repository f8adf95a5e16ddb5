//! Tests of the export layer with a small model: a first-order lag `x' = (k u - x) / tau` with a
//! counter, a Boolean, a string parameter and a stop condition that exercises the Discard path.

use fmi2_export::{
    Instance, Model, ModelError, ModelInfo, State, Status, StepOutcome, VarTable, rng::Rng,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Lag {
    tau: f64,
    k: f64,
    gain_tunable: f64,
    u: f64,
    x: f64,
    x0: f64,
    x_stop: f64,
    steps: i32,
    noisy: bool,
    label: String,
    rng: Rng,
    dt: f64,
}

/// The start values of the FMU.
impl Default for Lag {
    fn default() -> Self {
        Lag {
            tau: 0.5,
            k: 2.0,
            gain_tunable: 1.0,
            u: 1.0,
            x: 0.0,
            x0: 0.0,
            x_stop: 1e9,
            steps: 0,
            noisy: false,
            label: "lag".to_string(),
            rng: Rng::default(),
            dt: 0.001,
        }
    }
}

impl Model for Lag {
    const INFO: ModelInfo = ModelInfo {
        name: "Lag",
        description: "First-order lag for layer tests",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        t.parameter("tau", "Time constant", fmi2_export::field!(tau))
            .unit("s")
            .range(1e-3, 100.0);
        t.parameter("k", "Gain", fmi2_export::field!(k)).unit("1");
        t.parameter(
            "g",
            "Tunable output gain",
            fmi2_export::field!(gain_tunable),
        )
        .unit("1")
        .tunable();
        t.parameter("x0", "Initial state", fmi2_export::field!(x0))
            .unit("1");
        t.parameter(
            "x_stop",
            "Stop when x exceeds this",
            fmi2_export::field!(x_stop),
        )
        .unit("1");
        t.parameter("dt", "Internal step", fmi2_export::field!(dt))
            .unit("s")
            .range(1e-6, 1.0);
        t.parameter("noisy", "Add noise", fmi2_export::field!(noisy));
        t.parameter(
            "label",
            "A label",
            (|m| m.label.clone(), |m, v| m.label = v),
        );
        t.input("u", "Input", fmi2_export::field!(u)).unit("1");
        t.output("x", "State", |m| m.x * m.gain_tunable).unit("1");
        t.output("steps", "Internal steps taken", |m| m.steps);
    }

    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        if self.k < 0.0 {
            return Err(ModelError::new(format!(
                "parameter k = {} must be >= 0",
                self.k
            )));
        }
        self.x = self.x0;
        self.rng = Rng::new(1);
        Ok(())
    }

    fn max_step(&self) -> f64 {
        self.dt
    }

    fn step(&mut self, _t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        let noise = if self.noisy {
            1e-3 * self.rng.normal()
        } else {
            0.0
        };
        self.x += dt * (self.k * self.u - self.x) / self.tau + noise;
        self.steps += 1;
        if self.x > self.x_stop {
            return Ok(StepOutcome::Terminate(format!("x = {} > x_stop", self.x)));
        }
        Ok(StepOutcome::Continue)
    }
}

fn ready() -> Instance<Lag> {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.init(0.0, None), Status::Ok);
    i
}

fn has_log(i: &Instance<Lag>, needle: &str) -> bool {
    i.logs().iter().any(|r| r.message.contains(needle))
}

#[test]
fn lag_follows_exact_discrete_solution() {
    let mut i = ready();
    for k in 0..100 {
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
    }
    // Forward Euler at 1 ms of x' = (2 - x)/0.5 over 1 s: x = 2 (1 - (1 - 0.002)^1000).
    let want = 2.0 * (1.0 - (1.0f64 - 0.002).powi(1000));
    assert!(
        (i.get("x") - want).abs() < 1e-12,
        "{} vs {want}",
        i.get("x")
    );
    assert_eq!(i.get_int("steps"), 1000);
}

#[test]
fn sub_steps_split_any_step_equally() {
    let mut i = ready();
    assert_eq!(i.do_step(0.0, 0.0025), Status::Ok); // 3 sub-steps of 0.8333 ms
    assert_eq!(i.get_int("steps"), 3);
    assert_eq!(i.do_step(0.0025, 0.001), Status::Ok); // exactly one
    assert_eq!(i.get_int("steps"), 4);
    assert!((i.time() - 0.0035).abs() < 1e-15);
}

#[test]
fn illegal_calls_are_refused_with_a_log_and_lose_nothing() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.do_step(0.0, 0.01), Status::Error);
    assert!(has_log(
        &i,
        "fmi2DoStep: Illegal call sequence: not allowed in state Instantiated"
    ));
    assert_eq!(i.state(), State::Instantiated);
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    assert_eq!(i.init(0.0, Some(1.0)), Status::Ok);
    // Wrong communication point, h <= 0, NaN h, past the stop time.
    assert_eq!(i.do_step(0.5, 0.01), Status::Error);
    assert!(has_log(
        &i,
        "expected currentCommunicationPoint = 0 but was 0.5"
    ));
    assert_eq!(i.do_step(0.0, 0.0), Status::Error);
    assert_eq!(i.do_step(0.0, -0.01), Status::Error);
    assert_eq!(i.do_step(0.0, f64::NAN), Status::Error);
    assert_eq!(i.do_step(0.0, 1.5), Status::Error);
    assert!(has_log(&i, "passes the defined stop time 1"));
    // A tolerance-close communication point is accepted, and the stop time itself is reachable.
    assert_eq!(i.do_step(1e-13, 0.5), Status::Ok);
    assert_eq!(i.do_step(0.5, 0.5 + 1e-12), Status::Ok);
    assert_eq!(i.state(), State::StepComplete);
    assert_eq!(i.setup_experiment(0.0, None), Status::Error);
}

#[test]
fn no_stop_time_means_no_limit() {
    let mut i = ready();
    assert_eq!(i.do_step(0.0, 50.0), Status::Ok);
}

#[test]
fn bad_values_are_refused_and_the_old_value_kept() {
    let mut i = ready();
    let u = Instance::<Lag>::vr("u").unwrap();
    let before = i.get("u");
    assert_eq!(i.set_real(&[u], &[f64::NAN]), Status::Error);
    assert!(has_log(&i, "non-finite value NaN for u refused"));
    assert_eq!(i.set_real(&[u], &[f64::INFINITY]), Status::Error);
    assert_eq!(i.get("u"), before);
    // A batch with one bad value changes nothing.
    let g = Instance::<Lag>::vr("g").unwrap();
    assert_eq!(i.set_real(&[g, u], &[3.0, f64::NAN]), Status::Error);
    assert_eq!(i.model().gain_tunable, 1.0);
    // Fixed parameter after initialization; tunable parameter accepted.
    assert_eq!(i.set("k", 3.0), Status::Error);
    assert!(has_log(
        &i,
        "fixed parameter k cannot be set after initialization"
    ));
    assert_eq!(i.set("g", 3.0), Status::Ok);
    // Outputs and time cannot be set; unknown references and wrong types are refused.
    assert_eq!(i.set("x", 1.0), Status::Error);
    assert!(has_log(&i, "x has causality output and cannot be set"));
    assert_eq!(i.set_real(&[0], &[1.0]), Status::Error);
    assert_eq!(i.set_real(&[999], &[1.0]), Status::Error);
    assert!(has_log(&i, "unknown value reference 999"));
    let steps = Instance::<Lag>::vr("steps").unwrap();
    let mut v = [0.0];
    assert_eq!(i.get_real(&[steps], &mut v), Status::Error);
    assert!(has_log(&i, "is of type Integer, not Real"));
    assert_eq!(i.get_real(&[u, g], &mut v), Status::Error);
    assert_eq!(i.state(), State::StepComplete);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
}

#[test]
fn parameter_ranges_and_initialize_refusals_name_the_parameter() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.set("tau", 0.0), Status::Error);
    assert!(has_log(
        &i,
        "parameter tau = 0 s is outside its range [0.001, 100]"
    ));
    assert_eq!(i.set("k", -1.0), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Error);
    assert!(has_log(&i, "parameter k = -1 must be >= 0"));
    // Still in initialization mode: correct the value and retry.
    assert_eq!(i.state(), State::InitializationMode);
    assert_eq!(i.set("k", 1.0), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
}

#[test]
fn discard_reports_terminated_and_last_successful_time() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.set("x_stop", 0.5), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Ok);
    let mut t = 0.0;
    let mut status = Status::Ok;
    for _ in 0..100 {
        status = i.do_step(t, 0.01);
        if status != Status::Ok {
            break;
        }
        t += 0.01;
    }
    assert_eq!(status, Status::Discard);
    assert!(i.terminated());
    // x crosses 0.5 after 144 internal steps (2(1 - 0.998^n) > 0.5).
    let n = (0.75f64.ln() / 0.998f64.ln()).ceil();
    assert!((i.last_successful_time() - n * 0.001).abs() < 1e-9);
    assert_eq!(i.state(), State::StepFailed);
    assert_eq!(i.do_step(i.time(), 0.01), Status::Error);
    assert_eq!(i.terminate(), Status::Ok);
}

fn run(i: &mut Instance<Lag>, from: usize, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for k in from..from + n {
        assert_eq!(i.set("u", (k as f64 * 0.1).sin()), Status::Ok);
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
        out.push(i.get("x"));
    }
    out
}

#[test]
fn reset_and_rerun_is_bitwise_identical() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.set_bool("noisy", true), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Ok);
    let a = run(&mut i, 0, 200);
    assert_eq!(i.reset(), Status::Ok);
    assert!(!i.model().noisy, "reset restores start values");
    assert_eq!(i.set_bool("noisy", true), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Ok);
    let b = run(&mut i, 0, 200);
    assert_eq!(
        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

#[test]
fn save_restore_and_serialize_continue_bitwise() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.set_bool("noisy", true), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Ok);
    run(&mut i, 0, 50);
    let snap = i.save_state();
    let bytes = i.serialize_state(&snap).unwrap();
    let straight = run(&mut i, 50, 100);
    assert_eq!(i.restore_state(&snap), Status::Ok);
    let restored = run(&mut i, 50, 100);
    let snap2 = i.deserialize_state(&bytes).unwrap();
    assert_eq!(i.restore_state(&snap2), Status::Ok);
    let deserialized = run(&mut i, 50, 100);
    let bits = |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&straight), bits(&restored));
    assert_eq!(bits(&straight), bits(&deserialized));
}

#[test]
fn corrupt_or_foreign_states_are_refused() {
    let i = ready();
    let bytes = i.serialize_state(&i.save_state()).unwrap();
    let mut bad = bytes.clone();
    bad[0] = b'X';
    assert!(
        i.deserialize_state(&bad)
            .unwrap_err()
            .contains("not a serialized FMU state")
    );
    let mut v2 = bytes.clone();
    v2[8] = 99;
    assert!(
        i.deserialize_state(&v2)
            .unwrap_err()
            .contains("format version 99")
    );
    let mut foreign = bytes.clone();
    foreign[17] ^= 0x01; // a character of the GUID
    assert!(
        i.deserialize_state(&foreign)
            .unwrap_err()
            .contains("belongs to GUID")
    );
    assert!(
        i.deserialize_state(&bytes[..bytes.len() - 3])
            .unwrap_err()
            .contains("corrupt")
    );
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(
        i.deserialize_state(&longer)
            .unwrap_err()
            .contains("corrupt")
    );
    assert!(i.deserialize_state(&bytes[..10]).is_err());
}

#[test]
fn instances_on_two_threads_match_sequential_runs() {
    let seq: Vec<Vec<f64>> = (0..2)
        .map(|_| {
            let mut i = Instance::<Lag>::new("lag");
            i.set_bool("noisy", true);
            i.init(0.0, None);
            run(&mut i, 0, 300)
        })
        .collect();
    let par: Vec<Vec<f64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..2)
            .map(|_| {
                s.spawn(|| {
                    let mut i = Instance::<Lag>::new("lag");
                    i.set_bool("noisy", true);
                    i.init(0.0, None);
                    run(&mut i, 0, 300)
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(seq, par);
}

#[test]
fn debug_logging_switches_categories() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
    i.init(0.0, None);
    assert!(!has_log(&i, "initialized"), "logEvents is off");
    assert_eq!(i.set_debug_logging(true, &["logEvents"]), Status::Ok);
    i.terminate();
    assert!(has_log(&i, "terminated"));
    assert_eq!(
        i.set_debug_logging(true, &["noSuchCategory"]),
        Status::Error
    );
    assert!(has_log(&i, "unknown log category \"noSuchCategory\""));
}

#[test]
fn model_description_is_well_formed() {
    let meta = fmi2_export::Meta::<Lag>::new();
    let xml = &meta.xml;
    assert!(xml.contains(&format!("guid=\"{}\"", meta.guid)));
    assert!(xml.contains("<ScalarVariable name=\"time\" valueReference=\"0\""));
    assert!(xml.contains("name=\"tau\" valueReference=\"1\""));
    assert!(xml.contains("<Real unit=\"s\" min=\"0.001\" max=\"100\" start=\"0.5\"/>"));
    // Outputs x (index 11) and steps (index 12), states of the lag that no input moves at the same
    // instant (neither declares a dependency); both are initial unknowns.
    assert!(xml.contains(
        "<Outputs>\n      <Unknown index=\"11\" dependencies=\"\" dependenciesKind=\"\"/>\n      \
         <Unknown index=\"12\" dependencies=\"\" dependenciesKind=\"\"/>"
    ));
    assert!(xml.contains("<InitialUnknowns>\n      <Unknown index=\"11\"/>"));
    assert!(xml.contains("<Unit name=\"m/s\"") || !xml.contains("unit=\"m/s\""));
    assert!(xml.contains("canGetAndSetFMUstate=\"true\""));
    assert!(xml.contains("<Category name=\"logStatusError\""));
}

#[test]
fn reads_in_initialization_mode_show_the_initialized_outputs() {
    let mut i = Instance::<Lag>::new("lag");
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set("x0", 0.7), Status::Ok);
    // A trial initialization of a copy answers the read; the model itself is untouched until exit.
    assert_eq!(i.get("x"), 0.7);
    assert_eq!(i.model().x, 0.0);
    assert_eq!(i.set("x0", 0.9), Status::Ok);
    assert_eq!(i.get("x"), 0.9);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.get("x"), 0.9);
    assert_eq!(i.model().x, 0.9);
}
