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
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputStamp {
    /// The value last written, s (what the input reads back).
    pub value: f64,
    given: bool,
}

impl InputStamp {
    /// A write of the stamp input.
    pub fn set(&mut self, t: f64) {
        self.value = t;
        self.given = true;
    }

    /// At the start of the communication step [t, t + h]: the stamp written since the previous one
    /// began, if any; it must lie within one step of t (the two masters' cases are t and t + h).
    /// Err: it does not, and extrapolating from it would move the sample by its velocity times the
    /// difference (the caller ignores it and says so).
    pub fn take(&mut self, t: f64, h: f64) -> Result<Option<f64>, String> {
        if !std::mem::take(&mut self.given) {
            return Ok(None);
        }
        let tol = 1e-9 * (1.0 + t.abs() + h);
        if (self.value - t).abs() > h + tol {
            return Err(format!(
                "time stamp {} s is not within one communication step (h = {h} s) of the model time {t} s \
                 (connect it to the time output of the FMU whose outputs it stamps, or leave it unconnected)",
                self.value
            ));
        }
        Ok(Some(self.value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stamp_is_taken_once_and_checked_against_the_step() {
        let mut s = InputStamp::default();
        assert_eq!(s.take(1.0, 0.01), Ok(None));
        s.set(1.01);
        assert_eq!(s.take(1.0, 0.01), Ok(Some(1.01)));
        assert_eq!(
            s.take(1.01, 0.01),
            Ok(None),
            "taken: the next step has none"
        );
        s.set(1.0);
        assert_eq!(s.take(1.0, 0.01), Ok(Some(1.0)));
        s.set(0.0);
        let e = s.take(1.0, 0.01).unwrap_err();
        assert!(
            e.contains("time stamp 0 s") && e.contains("h = 0.01 s"),
            "{e}"
        );
        assert_eq!(s.value, 0.0, "the input reads back what was written");
    }
}
