//! The communication time grid: t_n = t0 + n h, computed, never accumulated; the last point is the
//! stop time exactly, so the last step may be shorter.

use crate::error::{Error, Result};
use crate::options::Options;
use crate::summary::fmt_exact;
use crate::system::System;

/// The communication points of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    pub t0: f64,
    pub t_end: f64,
    /// Communication step, s.
    pub h: f64,
    pub n_steps: u64,
}

/// The most communication steps of one run: 2^53, the largest count whose every point `t0 + n h`
/// is computed from an exactly represented `n` (far beyond any run that ends: at 10^5 steps per
/// second it is 2,800 years).
pub const MAX_STEPS: f64 = 9_007_199_254_740_992.0;

/// Number of steps from `t0` to `t_end` with step `h`: the ratio rounded when it is a whole number
/// to 1e-9 relative, else rounded up (a shorter last step); at least one (a span shorter than the
/// step is one step of the span).
pub(crate) fn num_steps(t0: f64, t_end: f64, h: f64) -> u64 {
    let ratio = (t_end - t0) / h;
    let r = ratio.round();
    let n = if (ratio - r).abs() <= 1e-9 * r.max(1.0) {
        r
    } else {
        ratio.ceil()
    };
    n.max(1.0) as u64
}

impl TimeGrid {
    /// Communication point `n` (the stop time from `n_steps` on).
    pub fn time_at(&self, n: u64) -> f64 {
        if n >= self.n_steps {
            self.t_end
        } else {
            self.t0 + n as f64 * self.h
        }
    }

    /// The grid of `opts` on `sys`: start time from the options, else the SSD's DefaultExperiment,
    /// else 0; stop time from the options, else the SSD (required); step from the options, else the
    /// SSD's `osp:FixedStepAlgorithm baseStepSize`, else the smallest FMU DefaultExperiment stepSize,
    /// else 0.01 s. Returns the grid and the warnings it gives (a stop time that is not a whole
    /// number of steps).
    pub(crate) fn resolve(sys: &System, opts: &Options) -> Result<(TimeGrid, Vec<String>)> {
        let t0 = opts.start_time.or(sys.start_time).unwrap_or(0.0);
        let t_end = opts.stop_time.or(sys.stop_time).ok_or_else(|| {
            Error::usage(
                "no stop time: give --stop-time or a stopTime in the SSD's ssd:DefaultExperiment",
            )
        })?;
        let fmu_step = sys
            .models
            .iter()
            .filter_map(|m| m.default_step)
            .filter(|h| *h > 0.0)
            .reduce(f64::min);
        let h = opts
            .step_size
            .or(sys.base_step_size)
            .or(fmu_step)
            .unwrap_or(0.01);
        if !t0.is_finite() || !t_end.is_finite() {
            return Err(Error::usage("start and stop time must be finite"));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::usage(format!(
                "step size {} s must be > 0",
                fmt_exact(h)
            )));
        }
        if t_end <= t0 {
            return Err(Error::usage(format!(
                "stop time {} s must be after the start time {} s",
                fmt_exact(t_end),
                fmt_exact(t0)
            )));
        }
        let ratio = (t_end - t0) / h;
        if ratio.is_nan() || ratio > MAX_STEPS {
            return Err(Error::usage(format!(
                "step size {} s from {} s to {} s is {ratio:.3e} steps, more than the {MAX_STEPS:.3e} \
                 a run can count: give a larger --step-size or a shorter span",
                fmt_exact(h),
                fmt_exact(t0),
                fmt_exact(t_end)
            )));
        }
        // Distinct communication points: h well above the rounding of the largest time (FMUs
        // compare communication points with a relative tolerance of 1e-9).
        let t_max = t0.abs().max(t_end.abs());
        if h < 1e-12 * t_max {
            return Err(Error::usage(format!(
                "step size {} s is below 1e-12 of the time {} s: the communication points would \
                 not be distinct in double precision",
                fmt_exact(h),
                fmt_exact(t_max)
            )));
        }
        let n_steps = num_steps(t0, t_end, h);
        let mut warnings = Vec::new();
        let last = t_end - (t0 + (n_steps - 1) as f64 * h);
        if (last - h).abs() > 1e-9 * h {
            let rigid: Vec<&str> = sys
                .components
                .iter()
                .filter(|c| !sys.models[c.model].can_handle_variable_step)
                .map(|c| c.name.as_str())
                .collect();
            warnings.push(format!(
                "the stop time is not a whole number of steps: the last step is {} s{}",
                crate::summary::fmt_g(last),
                if rigid.is_empty() {
                    String::new()
                } else {
                    format!(
                        " although {} declare canHandleVariableCommunicationStepSize=false",
                        rigid.join(", ")
                    )
                }
            ));
        }
        Ok((
            TimeGrid {
                t0,
                t_end,
                h,
                n_steps,
            },
            warnings,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_count_tolerates_float_ratios() {
        assert_eq!(num_steps(0.0, 1.0, 0.1), 10);
        assert_eq!(num_steps(0.0, 60.0, 0.01), 6000);
        assert_eq!(num_steps(0.0, 1.05, 0.1), 11);
        assert_eq!(num_steps(1.0, 1.3, 0.1), 3);
        // A span shorter than the step: one step (it was 0 for a step >= 1e9 spans).
        assert_eq!(num_steps(0.0, 1.0, 1e9), 1);
        assert_eq!(num_steps(0.0, 1.0, 1e300), 1);
        assert_eq!(num_steps(0.0, 1.0, 2.0), 1);
    }
}
