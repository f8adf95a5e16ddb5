//! Shared helpers of the integration tests: an initialized instance and a master loop.
#![allow(dead_code)]

use fmi2_export::{Instance, Status};
use ugv_fmu::Ugv;

/// Communication step of the tests, s (the model's default experiment step).
pub const H: f64 = 0.01;

/// An initialized instance with the given parameter/input overrides (set before initialization).
pub fn instance(overrides: &[(&str, f64)]) -> Instance<Ugv> {
    let mut inst = Instance::<Ugv>::new("ugv-test");
    for (name, v) in overrides {
        assert_eq!(inst.set(name, *v), Status::Ok, "set {name} = {v}");
    }
    assert_eq!(inst.init(0.0, None), Status::Ok, "init: {:?}", inst.logs());
    inst
}

/// One communication step from the instance's current time.
pub fn step(inst: &mut Instance<Ugv>) {
    let t = inst.time();
    assert_eq!(
        inst.do_step(t, H),
        Status::Ok,
        "do_step at {t}: {:?}",
        inst.logs()
    );
}

/// First time at which `f` becomes true in a sampled series, linearly interpolated.
pub fn first_crossing(ts: &[f64], ys: &[f64], level: f64) -> Option<f64> {
    for k in 1..ys.len() {
        let (a, b) = (ys[k - 1] - level, ys[k] - level);
        if a < 0.0 && b >= 0.0 {
            return Some(ts[k - 1] + (ts[k] - ts[k - 1]) * (-a) / (b - a));
        }
    }
    None
}
