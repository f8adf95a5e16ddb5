//! The positivity rule of the variable table (`Var::positive`): a value <= 0 or NaN set for a positive
//! parameter is refused by `fmi2SetReal` with a log naming the variable, the value and the rule, and the
//! variable keeps its value; `check_table` refuses a positive declaration whose start value is not > 0.

use fmi2_export::{
    Instance, Model, ModelError, ModelInfo, Status, StepOutcome, VarTable, xml::check_table,
};
use serde::{Deserialize, Serialize};

/// A decay `x' = -x / tau` whose time constant must be > 0; `start_tau` is its default.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Decay {
    tau: f64,
    span: f64,
    x: f64,
}

impl Default for Decay {
    fn default() -> Self {
        Decay {
            tau: 0.5,
            span: 2.0,
            x: 1.0,
        }
    }
}

impl Model for Decay {
    const INFO: ModelInfo = ModelInfo {
        name: "Decay",
        description: "First-order decay for the positivity rule",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        t.parameter("tau", "Time constant", fmi2_export::field!(tau))
            .unit("s")
            .positive();
        // Positivity combined with an upper bound.
        t.parameter("span", "A length", fmi2_export::field!(span))
            .unit("m")
            .max(10.0)
            .positive();
        t.output("x", "State", |m| m.x).unit("1");
    }

    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        Ok(())
    }

    fn max_step(&self) -> f64 {
        0.01
    }

    fn step(&mut self, _t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        self.x -= dt * self.x / self.tau;
        Ok(StepOutcome::Continue)
    }
}

fn last_log(i: &Instance<Decay>) -> String {
    i.logs()
        .last()
        .map(|r| r.message.clone())
        .unwrap_or_default()
}

#[test]
fn non_positive_values_are_refused_at_set_and_the_value_is_kept() {
    let mut i = Instance::<Decay>::new("decay");
    for bad in [0.0, -0.0, -1.0, -1e-300] {
        assert_eq!(i.set("tau", bad), Status::Error, "tau = {bad}");
        let msg = last_log(&i);
        // Messages write a number longer than 24 characters in its exponent form (-1e-300).
        let shown = match format!("{bad}") {
            d if d.len() > 24 => format!("{bad:?}"),
            d => d,
        };
        assert!(
            msg.contains(&format!("parameter tau = {shown} s must be > 0")),
            "{msg}"
        );
        assert!(msg.contains("tau keeps its value"), "{msg}");
        assert_eq!(i.get("tau"), 0.5, "tau keeps its value after {bad}");
    }
    // NaN is not positive either (refused as non-finite, naming the variable).
    assert_eq!(i.set("tau", f64::NAN), Status::Error);
    let msg = last_log(&i);
    assert!(msg.contains("tau") && msg.contains("NaN"), "{msg}");
    assert_eq!(i.get("tau"), 0.5);
    // With a range: above the range and non-positive values are both refused.
    assert_eq!(i.set("span", 11.0), Status::Error);
    assert!(last_log(&i).contains("outside its range"));
    assert_eq!(i.set("span", 0.0), Status::Error);
    assert!(last_log(&i).contains("parameter span = 0 m must be > 0"));
    assert_eq!(i.get("span"), 2.0);
    // A refused value in a batch leaves every variable of the batch as it was.
    let (tau, span) = (
        Instance::<Decay>::vr("tau").unwrap(),
        Instance::<Decay>::vr("span").unwrap(),
    );
    assert_eq!(i.set_real(&[tau, span], &[0.25, -3.0]), Status::Error);
    assert_eq!(i.get("tau"), 0.5);
    // Positive values are accepted, also tiny ones, and the instance initializes and steps.
    assert_eq!(i.set("tau", 1e-300), Status::Ok);
    assert_eq!(i.get("tau"), 1e-300);
    assert_eq!(i.set("tau", 0.25), Status::Ok);
    assert_eq!(i.get("tau"), 0.25);
    assert_eq!(i.set("span", 10.0), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    assert!((i.get("x") - 0.96).abs() < 1e-12);
}

/// The same model with a start value that violates its own declaration.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct BadStart(f64);

impl Default for BadStart {
    fn default() -> Self {
        BadStart(0.0)
    }
}

impl Model for BadStart {
    const INFO: ModelInfo = ModelInfo {
        name: "BadStart",
        description: "A positive parameter whose start value is 0",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        t.parameter(
            "tau",
            "Time constant",
            (|m: &Self| m.0, |m: &mut Self, v| m.0 = v),
        )
        .unit("s")
        .positive();
    }

    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        Ok(())
    }

    fn max_step(&self) -> f64 {
        f64::INFINITY
    }

    fn step(&mut self, _t: f64, _dt: f64) -> Result<StepOutcome, ModelError> {
        Ok(StepOutcome::Continue)
    }
}

#[test]
fn check_table_refuses_a_start_value_that_is_not_positive() {
    let mut t = VarTable::<BadStart>::default();
    BadStart::variables(&mut t);
    let e = check_table(&t).unwrap_err();
    assert!(e.contains("start 0 of tau is not > 0"), "{e}");
    // The positive start values of `Decay` pass.
    let mut t = VarTable::<Decay>::default();
    Decay::variables(&mut t);
    assert_eq!(check_table(&t), Ok(()));
}
