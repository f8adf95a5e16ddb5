//! The time at which a sampled input holds.
//!
//! A Gauss-Seidel master hands an FMU the outputs of an FMU it stepped before, which hold at the end
//! of the step (t + h); a Jacobi master hands over the outputs of the step's start (t). An input whose
//! value the FMU extrapolates over its step (a position, with its velocity) needs to know which, so
//! its source publishes its own time and the FMU takes it as the sample's time stamp. Without a
//! stamp the FMU takes the value as holding at the communication point (the FMI 2.0 meaning of an
//! input set before `fmi2DoStep(t, h)`). A stamp more than one step from the model time is no time
//! a master can give a sample of this step (a host that holds an unconnected input at 0, or a wrong
//! connection): the FMU ignores it, with a warning (`Model::take_warning`).

use serde::{Deserialize, Serialize};

/// The time stamp written to a stamp input since the last communication step began.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct InputStamp {
    /// The value last written, s (what the input reads back).
    pub value: f64,
    given: bool,
    /// The warning of an ignored stamp, for `Model::take_warning`; once per instance, so that a
    /// host holding an unconnected input at 0 is told once, not every step.
    warning: Option<String>,
    warned: bool,
}

impl InputStamp {
    /// A write of the stamp input.
    pub fn set(&mut self, t: f64) {
        self.value = t;
        self.given = true;
    }

    /// At the start of the communication step [t, t + h]: the stamp written to the input `name`
    /// since the previous one began, if any. It must lie within one step of t (the two masters'
    /// cases are t and t + h); one that does not would move the sample by its velocity times the
    /// difference, so it is ignored (None) and a warning is kept for [`InputStamp::take_warning`].
    pub fn take(&mut self, name: &str, t: f64, h: f64) -> Option<f64> {
        if !std::mem::take(&mut self.given) {
            return None;
        }
        let tol = 1e-9 * (1.0 + t.abs() + h);
        if (self.value - t).abs() <= h + tol {
            return Some(self.value);
        }
        if !std::mem::replace(&mut self.warned, true) {
            self.warning = Some(format!(
                "input {name} ignored, its inputs taken at the time of their write (warned once): \
                 time stamp {} s is not within one communication step (h = {h} s) of the model time \
                 {t} s (connect it to the time output of the FMU whose outputs it stamps, or leave it \
                 unconnected)",
                self.value
            ));
        }
        None
    }

    /// The warning of an ignored stamp, once.
    pub fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stamp_is_taken_once_and_checked_against_the_step() {
        let mut s = InputStamp::default();
        assert_eq!(s.take("t_a", 1.0, 0.01), None);
        s.set(1.01);
        assert_eq!(s.take("t_a", 1.0, 0.01), Some(1.01));
        assert_eq!(
            s.take("t_a", 1.01, 0.01),
            None,
            "taken: the next step has none"
        );
        s.set(1.0);
        assert_eq!(s.take("t_a", 1.0, 0.01), Some(1.0));
        assert_eq!(s.take_warning(), None);
        s.set(0.0);
        assert_eq!(s.take("t_a", 1.0, 0.01), None, "ignored");
        let e = s.take_warning().expect("a warning");
        assert!(
            e.contains("input t_a ignored")
                && e.contains("time stamp 0 s")
                && e.contains("h = 0.01 s"),
            "{e}"
        );
        assert_eq!(s.value, 0.0, "the input reads back what was written");
        s.set(0.0);
        assert_eq!(s.take("t_a", 1.01, 0.01), None);
        assert_eq!(s.take_warning(), None, "warned once");
    }
}
