//! One-way delay of a packet: a piecewise-constant schedule over the send time plus seeded jitter
//! (`docs/channel-model.md`: delivery time = send time + T + jitter, never earlier than the send time).

use fmi2_export::ClampOrNan;
use fmi2_export::rng::Rng;
use serde::{Deserialize, Serialize};

use crate::time_tolerance;

/// Number of breakpoints of the delay schedule (`delay_step_time`, `..2`, `..3`).
pub const N_BREAKPOINTS: usize = 3;

/// Gaussian jitter samples are truncated at this many standard deviations, so that every packet's delay
/// has a hard bound and the in-flight buffer can be sized once (probability of truncation 6.3e-5).
pub const GAUSS_TRUNCATION: f64 = 4.0;

/// Piecewise-constant nominal one-way delay, s, as a function of the packet's SEND time: a packet keeps
/// the delay it was sent with, so packets already in flight at a breakpoint are not affected.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct DelaySchedule {
    /// Delay before the first breakpoint, s.
    pub delay: f64,
    /// (breakpoint time s, delay from that time on s), non-decreasing in time.
    pub steps: [(f64, f64); N_BREAKPOINTS],
}

impl DelaySchedule {
    /// Nominal delay of a packet sent at `t_send`, s. The delay changes AT the breakpoint: a packet sent
    /// exactly at `delay_step_time` (within [`time_tolerance`]) already has `delay_after`.
    pub fn at(&self, t_send: f64) -> f64 {
        let mut d = self.delay;
        for &(t_step, d_after) in &self.steps {
            if t_send >= t_step - time_tolerance(t_step) {
                d = d_after;
            }
        }
        d
    }

    /// Largest nominal delay of the schedule, s (for the record; the buffer is sized by `max_delay`).
    pub fn largest(&self) -> f64 {
        self.steps.iter().fold(self.delay, |m, &(_, d)| m.max(d))
    }
}

/// Shape of the jitter distribution.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum JitterModel {
    /// Uniform on [-jitter, +jitter] (scenario R10 of `docs/reproduction-targets.md`: 0.5 s +- 0.1 s).
    #[default]
    Uniform,
    /// Normal with standard deviation `jitter`, truncated at +-[`GAUSS_TRUNCATION`] sigma.
    Gaussian,
}

impl JitterModel {
    /// From the FMU's Integer parameter `jitter_model`.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(JitterModel::Uniform),
            1 => Some(JitterModel::Gaussian),
            _ => None,
        }
    }
}

/// Seeded jitter of the one-way delay.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Jitter {
    pub model: JitterModel,
    /// Half-width (uniform) or standard deviation (Gaussian), s.
    pub amplitude: f64,
}

impl Jitter {
    /// One jitter sample, s. Always consumes the same number of random draws for a given model (also when
    /// the amplitude is 0), so that the loss sequence of a seed never depends on the jitter setting.
    pub fn sample(&self, rng: &mut Rng) -> f64 {
        match self.model {
            JitterModel::Uniform => self.amplitude * (2.0 * rng.uniform() - 1.0),
            JitterModel::Gaussian => {
                self.amplitude
                    * rng
                        .normal()
                        .clamp_or_nan(-GAUSS_TRUNCATION, GAUSS_TRUNCATION)
            }
        }
    }

    /// Largest |sample|, s: what the buffer must hold beyond the largest nominal delay.
    pub fn margin(&self) -> f64 {
        match self.model {
            JitterModel::Uniform => self.amplitude,
            JitterModel::Gaussian => GAUSS_TRUNCATION * self.amplitude,
        }
    }
}

/// Actual one-way delay of a packet sent at `t_send`, s: nominal delay plus jitter, clipped at 0 so that
/// no packet arrives before it was sent (`docs/channel-model.md`).
pub fn packet_delay(schedule: &DelaySchedule, jitter: &Jitter, t_send: f64, rng: &mut Rng) -> f64 {
    (schedule.at(t_send) + jitter.sample(rng)).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_switches_at_the_breakpoints_by_send_time() {
        let s = DelaySchedule {
            delay: 0.0,
            steps: [(5.0, 2.0), (10.0, 0.5), (1e9, 0.5)],
        };
        assert_eq!(s.at(0.0), 0.0);
        assert_eq!(s.at(4.999), 0.0);
        assert_eq!(s.at(5.0), 2.0);
        assert_eq!(s.at(9.99), 2.0);
        assert_eq!(s.at(10.0), 0.5);
        assert_eq!(s.largest(), 2.0);
    }

    #[test]
    fn jitter_is_bounded_by_its_margin_and_delay_never_negative() {
        let mut rng = Rng::new(3);
        let sched = DelaySchedule {
            delay: 0.01,
            steps: [(1e9, 0.0); N_BREAKPOINTS],
        };
        for model in [JitterModel::Uniform, JitterModel::Gaussian] {
            let j = Jitter {
                model,
                amplitude: 0.05,
            };
            let mut clipped = 0;
            for _ in 0..100_000 {
                let x = j.sample(&mut rng);
                assert!(x.abs() <= j.margin());
                let d = packet_delay(&sched, &j, 0.0, &mut rng);
                assert!(d >= 0.0);
                if d == 0.0 {
                    clipped += 1;
                }
            }
            // Nominal 0.01 s with +-0.05 s jitter: P(clip) = 0.4 (uniform), Phi(-0.2) = 0.42 (Gaussian).
            let frac = clipped as f64 / 100_000.0;
            let expected = match model {
                JitterModel::Uniform => 0.4,
                JitterModel::Gaussian => 0.420_740,
            };
            // Binomial standard error 0.00156; 4 sigma.
            assert!((frac - expected).abs() < 0.0063, "{model:?}: {frac}");
        }
    }
}
