//! Channel FMU: one direction of the delayed, lossy radio link between the aircraft and the ground
//! vehicle (`docs/channel-model.md`; a landing uses two instances, aircraft -> ground and ground ->
//! aircraft, with the delays T_f and T_b of paper eqs. 8, 9, 20, 21).
//!
//! Each `fmi2DoStep(t, h)` is one call of [`Model::step`] (`max_step` is infinite). In it the sender
//! samples the inputs `in_*` (their values at `t`, held over the step) into a packet at every send
//! instant t0 + k * `send_period` in [t, t + h), and the receiver takes every packet whose arrival time
//! is at most t + h. The receiver holds the newest packet by send time; its lanes are `out_*`, its send
//! time `t_sent` and its age `age` = t + h - `t_sent`. Resolution: arrival times are exact inside the
//! model, but a packet becomes visible at the first communication point at or after its arrival and
//! after its send time, i.e. at most one communication step late; `t_sent` and `age` are exact, so an
//! extrapolation with `age` (eqs. 20, 21) is exact. See `README.md` for the full description.

#![deny(unsafe_code)]

pub mod buffer;
pub mod delay;
pub mod lanes;
pub mod link;
pub mod loss;
mod variables;

/// Tolerance for comparing two times, s: times within it are the same instant. Importers compute
/// communication points as `t0 + n h` or by accumulating `t += h`, which differ in the last bits; the
/// export layer compares communication points with the same tolerance.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

use fmi2_export::{Model, ModelError, ModelInfo, StepOutcome, VarTable};
use serde::{Deserialize, Serialize};

use delay::{DelaySchedule, Jitter, JitterModel, N_BREAKPOINTS};
use lanes::{LANES, N_LANES};
use link::{Link, LinkConfig, MAX_CAPACITY};
use loss::{Blackouts, LossModel, N_BLACKOUTS};

/// Parameters (all fixed at initialization). Units in the variable table; the defaults (the FMU's
/// start values) in `Default`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Send period, s.
    pub send_period: f64,
    /// Constant one-way delay before the first breakpoint, s.
    pub delay: f64,
    /// Breakpoints of the delay schedule (send time s, delay from then on s).
    pub delay_step_time: [f64; N_BREAKPOINTS],
    pub delay_after: [f64; N_BREAKPOINTS],
    /// Bound of every nominal delay and of the jitter, s; sizes the buffer.
    pub max_delay: f64,
    /// Jitter half-width (uniform) or standard deviation (Gaussian), s.
    pub jitter: f64,
    /// 0 = uniform, 1 = Gaussian.
    pub jitter_model: i32,
    /// Bernoulli loss probability.
    pub loss: f64,
    /// 0 = Bernoulli, 1 = Gilbert-Elliott.
    pub loss_model: i32,
    pub p_gb: f64,
    pub p_bg: f64,
    pub loss_good: f64,
    pub loss_bad: f64,
    /// Blackout windows (start s, duration s).
    pub blackout_start: [f64; N_BLACKOUTS],
    pub blackout_duration: [f64; N_BLACKOUTS],
    /// `link_up` needs an arrival within this time, s.
    pub link_timeout: f64,
    pub seed: i32,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            send_period: 0.02,
            delay: 0.0,
            // 1e9 s: never.
            delay_step_time: [1e9; N_BREAKPOINTS],
            delay_after: [0.0; N_BREAKPOINTS],
            max_delay: 10.0,
            jitter: 0.0,
            jitter_model: 0,
            loss: 0.0,
            loss_model: 0,
            p_gb: 0.01,
            p_bg: 0.25,
            loss_good: 0.0,
            loss_bad: 1.0,
            blackout_start: [0.0; N_BLACKOUTS],
            blackout_duration: [0.0; N_BLACKOUTS],
            link_timeout: 0.5,
            seed: 1,
        }
    }
}

/// Outputs, refreshed at every communication point.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub lanes: [f64; N_LANES],
    pub t_sent: f64,
    pub age: f64,
    pub valid: bool,
    pub link_up: bool,
    pub delay_nominal: f64,
    pub n_sent: i32,
    pub n_delivered: i32,
    pub n_lost: i32,
    pub n_out_of_order: i32,
    pub n_overflow: i32,
    pub n_in_flight: i32,
}

/// The Channel FMU model.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Channel {
    pub p: Params,
    /// Sender lanes `in_*`.
    pub u: [f64; N_LANES],
    pub link: Link,
    /// Start time of the experiment, s.
    pub t0: f64,
    pub y: Outputs,
}

/// Counter as an FMI Integer (saturates; 2^31 packets at 50 Hz would take 1.4 years).
fn count(n: u64) -> i32 {
    i32::try_from(n).unwrap_or(i32::MAX)
}

impl Channel {
    /// Refuse a bad parameter set with a message that names the parameter.
    fn validate(&self) -> Result<(), ModelError> {
        let p = &self.p;
        let fail = |msg: String| Err(ModelError::new(msg));
        if p.send_period <= 0.0 {
            return fail(format!(
                "parameter send_period = {} s must be > 0",
                p.send_period
            ));
        }
        if p.max_delay < 0.0 {
            return fail(format!(
                "parameter max_delay = {} s must be >= 0",
                p.max_delay
            ));
        }
        let mut delays = vec![("delay", p.delay)];
        for (name, d) in ["delay_after", "delay_after2", "delay_after3"]
            .into_iter()
            .zip(p.delay_after)
        {
            delays.push((name, d));
        }
        delays.push(("jitter", p.jitter));
        for (name, d) in delays {
            if d < 0.0 {
                return fail(format!("parameter {name} = {d} s must be >= 0"));
            }
            if d > p.max_delay {
                return fail(format!(
                    "parameter {name} = {d} s exceeds max_delay = {} s (raise max_delay to allow it)",
                    p.max_delay
                ));
            }
        }
        let names = ["delay_step_time", "delay_step_time2", "delay_step_time3"];
        for i in 1..N_BREAKPOINTS {
            if p.delay_step_time[i] < p.delay_step_time[i - 1] {
                return fail(format!(
                    "parameter {} = {} s must not be before {} = {} s",
                    names[i],
                    p.delay_step_time[i],
                    names[i - 1],
                    p.delay_step_time[i - 1]
                ));
            }
        }
        for (name, x) in [
            ("loss", p.loss),
            ("p_gb", p.p_gb),
            ("p_bg", p.p_bg),
            ("loss_good", p.loss_good),
            ("loss_bad", p.loss_bad),
        ] {
            if !(0.0..=1.0).contains(&x) {
                return fail(format!(
                    "parameter {name} = {x} is a probability and must be in [0, 1]"
                ));
            }
        }
        if JitterModel::from_code(p.jitter_model).is_none() {
            return fail(format!(
                "parameter jitter_model = {} must be 0 (uniform) or 1 (Gaussian)",
                p.jitter_model
            ));
        }
        if !(0..=1).contains(&p.loss_model) {
            return fail(format!(
                "parameter loss_model = {} must be 0 (Bernoulli) or 1 (Gilbert-Elliott)",
                p.loss_model
            ));
        }
        for (name, d) in ["blackout_duration", "blackout_duration2"]
            .into_iter()
            .zip(p.blackout_duration)
        {
            if d < 0.0 {
                return fail(format!("parameter {name} = {d} s must be >= 0"));
            }
        }
        if p.link_timeout < 0.0 {
            return fail(format!(
                "parameter link_timeout = {} s must be >= 0",
                p.link_timeout
            ));
        }
        Ok(())
    }

    fn config(&self, start_time: f64) -> LinkConfig {
        let p = &self.p;
        let mut steps = [(0.0, 0.0); N_BREAKPOINTS];
        for (i, s) in steps.iter_mut().enumerate() {
            *s = (p.delay_step_time[i], p.delay_after[i]);
        }
        let mut windows = [(0.0, 0.0); N_BLACKOUTS];
        for (i, w) in windows.iter_mut().enumerate() {
            *w = (p.blackout_start[i], p.blackout_duration[i]);
        }
        LinkConfig {
            t0: start_time,
            send_period: p.send_period,
            schedule: DelaySchedule {
                delay: p.delay,
                steps,
            },
            jitter: Jitter {
                model: JitterModel::from_code(p.jitter_model).unwrap_or_default(),
                amplitude: p.jitter,
            },
            loss: if p.loss_model == 1 {
                LossModel::GilbertElliott {
                    p_gb: p.p_gb,
                    p_bg: p.p_bg,
                    loss_good: p.loss_good,
                    loss_bad: p.loss_bad,
                }
            } else {
                LossModel::Bernoulli { loss: p.loss }
            },
            blackouts: Blackouts { windows },
            link_timeout: p.link_timeout,
            max_delay: p.max_delay,
        }
    }

    /// Outputs at time `t_now` from the receiver's state.
    fn refresh_outputs(&mut self, t_now: f64) {
        let l = &self.link;
        let y = &mut self.y;
        match l.held {
            Some(h) => {
                y.lanes = h.lanes;
                y.t_sent = h.t_sent;
                y.valid = true;
            }
            None => {
                // Before the first delivery: zero lanes, and the start time as send time, so that
                // `age` is the time since the start (no information newer than that exists).
                y.lanes = [0.0; N_LANES];
                y.t_sent = self.t0;
                y.valid = false;
            }
        }
        y.age = t_now - y.t_sent;
        y.link_up = l.link_up(t_now);
        y.delay_nominal = l.cfg.schedule.at(t_now);
        let c = l.counters;
        y.n_sent = count(c.sent);
        y.n_delivered = count(c.delivered);
        y.n_lost = count(c.lost);
        y.n_out_of_order = count(c.out_of_order);
        y.n_overflow = count(c.overflow);
        y.n_in_flight = count(l.in_flight_len() as u64);
    }
}

impl Model for Channel {
    // No output declares a dependency (`ModelStructure/Outputs` says `dependencies=""`): outputs at
    // t come from packets delivered by steps that ended at or before t, so writing an input never
    // changes an output of the same instant.
    const INFO: ModelInfo = ModelInfo {
        name: "Channel",
        description: "One direction of a delayed, jittered, lossy radio link: timestamped packets of 16 \
                      lanes, newest-by-send-time hold, age for extrapolation",
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        variables::declare(t);
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.validate()?;
        let cfg = self.config(start_time);
        let capacity = cfg.capacity();
        if capacity > MAX_CAPACITY as f64 {
            return Err(ModelError::new(format!(
                "parameters send_period = {} s and max_delay = {} s (jitter margin {} s) need {capacity} \
                 buffer slots, more than {MAX_CAPACITY}: raise send_period or lower max_delay",
                self.p.send_period,
                self.p.max_delay,
                cfg.jitter.margin()
            )));
        }
        self.t0 = start_time;
        self.link = Link::new(cfg, self.p.seed, capacity as usize);
        self.refresh_outputs(start_time);
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        self.validate().map_err(|e| e.to_string())?;
        self.link.in_flight.check()
    }

    /// The packets sent in a step of `h` (one per send period), each a send and a receive.
    fn events_in_step(&self, h: f64) -> f64 {
        h / self.p.send_period
    }

    /// Event-driven: one call per communication step.
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }

    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        self.link.advance(t, dt, &self.u);
        self.refresh_outputs(t + dt);
        Ok(StepOutcome::Continue)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Spoil = fn(&mut Channel);

    fn start_model() -> Channel {
        fmi2_export::Meta::<Channel>::new().start_model()
    }

    #[test]
    fn initialize_itself_refuses_values_the_declared_ranges_would_stop() {
        // The layer refuses these at set time; initialize checks them again (a model built another
        // way, e.g. from a restored state, must not run with them).
        let cases: [(&str, Spoil); 6] = [
            ("send_period", |m| m.p.send_period = 0.0),
            ("delay", |m| m.p.delay = -1.0),
            ("loss", |m| m.p.loss = 1.5),
            ("loss_model", |m| m.p.loss_model = 3),
            ("blackout_duration2", |m| m.p.blackout_duration[1] = -0.1),
            ("link_timeout", |m| m.p.link_timeout = -1.0),
        ];
        for (name, spoil) in cases {
            let mut m = start_model();
            spoil(&mut m);
            let e = m.initialize(0.0).expect_err(name);
            assert!(e.0.contains(&format!("parameter {name} = ")), "{name}: {e}");
        }
        let mut m = start_model();
        assert_eq!(m.initialize(0.0), Ok(()));
        assert_eq!(m.link.in_flight.capacity(), 500 + link::CAPACITY_SLACK);
        assert!(!m.y.valid && m.y.t_sent == 0.0 && m.y.age == 0.0 && !m.y.link_up);
    }
}

// The 34 fmi2* C functions of Channel.so.
fmi2_export::export_fmu!(Channel);
