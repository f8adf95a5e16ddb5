//! Landing state machine of the aircraft-side instance (paper section V; `docs/landing-criteria.md`).
//!
//! It works only from what the aircraft knows: its own height `h`, climb rate, roll angle, and the
//! delayed, extrapolated estimate of the platform's position and velocity (the same x̂_rel, ŷ_rel the
//! cooperative controller uses, and the packet velocity minus the own velocity). Its only output to the
//! vehicle is the height command `h_des` (plus the phase and the retry count for the record).
//! Heights relative to the platform: h_rel = h - h_platform.
//!
//! | phase | h_des | leaves when |
//! |---|---|---|
//! | APPROACH | h_platform + h_app | ‖p_rel‖ < r_sync -> SYNC |
//! | SYNC | h_platform + h_sync | ‖p_rel‖ < r_descent and ‖v_rel‖ < v_descent for t_descent, and h_des at the sync height, the aircraft within retry_h_tol of it -> DESCENT |
//! | DESCENT (flare gains) | ramps down at descent_rate towards h_platform + h_hold | ‖p_rel‖ > r_abort -> RETRY; h_rel <= h_flare + gate_h_tol: FLARE gate |
//! | FLARE gate (instant) | - | |x_rel| <= gate_x, |y_rel| <= gate_y, ‖v_rel‖ <= gate_v, |phi| <= gate_phi -> FINAL, else RETRY |
//! | FINAL (flare) | brakes to h_platform + h_hold (rate at most final_sink_rate) | h_des at the hold height and h_rel <= h_hold + gate_h_tol -> HOLD |
//! | HOLD (flare) | holds h_platform + h_hold | commit: |x_rel| <= commit_x, |y_rel| <= commit_y, ‖v_rel‖ <= commit_v, sink -h_dot <= commit_sink -> TOUCHDOWN; HOLD longer than t_hold_max -> RETRY |
//! | TOUCHDOWN (flare) | ramps down at td_sink_rate to h_platform - h_final_below, then on at td_settle_rate (0: holds); with td_from_height from the aircraft's height, at the approach's first commit that finds it below h_des | h_rel <= h_touch: LANDED if |x_rel| <= touch_x and |y_rel| <= touch_y, else RETRY |
//! | RETRY | climbs at climb_rate to h_platform + h_sync | h_rel >= h_sync - retry_h_tol -> SYNC |
//! | LANDED | goes on as in TOUCHDOWN (the contact itself is the ground vehicle's verdict) | terminal |
//!
//! In FINAL, HOLD and TOUCHDOWN a touchdown bound (|x_rel| <= touch_x, |y_rel| <= touch_y) violated
//! while h_rel > h_commit -> RETRY; below h_commit the aircraft is committed. The touchdown commit rule
//! (HOLD) follows PX4's fixed-wing landing: the aircraft does not sink onto the platform before the
//! relative position, speed and sink are within bounds, and goes around if they do not get there.
//!
//! Besides h_des the machine sends the rate of the commanded height trajectory `h_dot_des` (the ramp's
//! rate in the step, fed forward by TECS so that the height follows a ramp without a steady lag) and
//! the flare switch (DESCENT, FINAL, HOLD, TOUCHDOWN, RETRY, LANDED: a go-around near the platform needs the fast loop too; the aircraft's pitch loop tracks the height rate
//! with its flare gains). Every phase moves h_des along one trajectory with bounded rate and
//! vertical acceleration a_v_max (no steps in h_des or its rate into the TECS; the one exception is
//! the option `td_from_height`, off by default: at most once per approach, at the first commit that
//! finds the aircraft below it, h_des steps down to the aircraft, by the 0.17 m the flare left it
//! below the hold height in the still-air landing, and TECS's height-reference rate steps by that
//! distance over FW_T_ALT_TC, -0.06 m/s); APPROACH, SYNC and RETRY up at most at climb_rate, down
//! at most at level_sink_rate. With `landing_enabled = false` (the paper's Fig. 11: no vertical
//! alignment) the machine stays in SYNC and h_des = h_platform + h_sync forever.

use crate::Tdpa;
use fmi2_export::ClampOrNan;
use fmi2_export::VarTable;
use serde::{Deserialize, Serialize};

/// Phases (the FMU's Integer output `phase`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    #[default]
    Approach = 0,
    Sync = 1,
    Descent = 2,
    Final = 3,
    Retry = 4,
    Landed = 5,
    Hold = 6,
    Touchdown = 7,
}

/// Thresholds (the proposals of `docs/landing-criteria.md` as defaults; all parameters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LandingParams {
    pub enabled: bool,
    /// Height of the platform surface above the runway, m (must match the ground vehicle's).
    pub h_platform: f64,
    pub h_app: f64,
    pub h_sync: f64,
    pub h_flare: f64,
    pub r_sync: f64,
    pub r_descent: f64,
    pub v_descent: f64,
    pub t_descent: f64,
    pub descent_rate: f64,
    pub r_abort: f64,
    pub gate_x: f64,
    pub gate_y: f64,
    pub gate_v: f64,
    pub gate_phi: f64,
    pub gate_h_tol: f64,
    pub final_sink_rate: f64,
    pub h_final_below: f64,
    pub touch_x: f64,
    pub touch_y: f64,
    /// Hold height above the platform before the touchdown commit, m.
    pub h_hold: f64,
    /// Longest hold before a go-around, s.
    pub t_hold_max: f64,
    /// Commit bounds: |x_rel|, |y_rel| (m), relative horizontal speed (m/s), sink rate (m/s).
    pub commit_x: f64,
    pub commit_y: f64,
    pub commit_v: f64,
    pub commit_sink: f64,
    /// Ramp rate of h_des in TOUCHDOWN (the touchdown sink rate), m/s.
    pub td_sink_rate: f64,
    /// Rate at which h_des goes on down once it has reached h_platform - h_final_below (TOUCHDOWN and
    /// LANDED), m/s; 0 holds it there.
    pub td_settle_rate: f64,
    /// At most once per approach, at the first commit that finds the aircraft below h_des (the flare
    /// left it there), the touchdown ramp starts at the aircraft's height (the trajectory from where
    /// the aircraft is, as PX4's flare starts from the present height), instead of from the hold
    /// height, which the aircraft would wait for while it sinks at less than td_sink_rate (off by
    /// default; see README, "The landing state machine").
    pub td_from_height: bool,
    /// Largest vertical acceleration of the commanded height trajectory, m/s^2.
    pub a_v_max: f64,
    /// Rate of h_des down to a level (APPROACH, SYNC), m/s.
    pub level_sink_rate: f64,
    pub h_commit: f64,
    pub h_touch: f64,
    pub climb_rate: f64,
    pub retry_h_tol: f64,
}

impl Default for LandingParams {
    fn default() -> Self {
        LandingParams {
            enabled: true,
            h_platform: 1.75,
            h_app: 15.0,
            h_sync: 5.0,
            h_flare: 1.5,
            r_sync: 100.0,
            r_descent: 2.0,
            v_descent: 1.0,
            t_descent: 2.0,
            descent_rate: 1.5,
            r_abort: 30.0,
            gate_x: 0.5,
            gate_y: 1.0,
            gate_v: 1.0,
            gate_phi: 10f64.to_radians(),
            gate_h_tol: 0.25,
            final_sink_rate: 1.5,
            h_final_below: 0.5,
            touch_x: 1.5,
            touch_y: 2.0,
            h_hold: 0.5,
            t_hold_max: 5.0,
            commit_x: 0.5,
            commit_y: 0.5,
            commit_v: 0.5,
            commit_sink: 0.4,
            td_sink_rate: 0.2,
            td_settle_rate: 0.0,
            td_from_height: false,
            a_v_max: 1.0,
            level_sink_rate: 1.5,
            h_commit: 0.3,
            h_touch: 0.0,
            climb_rate: 2.0,
            retry_h_tol: 0.5,
        }
    }
}

impl LandingParams {
    /// Cross-parameter checks; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let p = self;
        // The thresholds that must be > 0 are declared positive in `declare_parameters`: the layer
        // refuses a value <= 0 when it is set.
        for (n, v) in [
            ("h_platform", p.h_platform),
            ("t_descent", p.t_descent),
            ("gate_h_tol", p.gate_h_tol),
            ("h_final_below", p.h_final_below),
            ("td_settle_rate", p.td_settle_rate),
            ("h_commit", p.h_commit),
            ("h_touch", p.h_touch),
            ("retry_h_tol", p.retry_h_tol),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("parameter {n} = {v} must be finite and >= 0"));
            }
        }
        if !(p.h_flare < p.h_sync && p.h_sync <= p.h_app) {
            return Err(format!(
                "parameters h_flare = {} m, h_sync = {} m, h_app = {} m must satisfy h_flare < h_sync <= h_app",
                p.h_flare, p.h_sync, p.h_app
            ));
        }
        if !(p.r_descent < p.r_abort && p.r_abort <= p.r_sync) {
            return Err(format!(
                "parameters r_descent = {} m, r_abort = {} m, r_sync = {} m must satisfy r_descent < r_abort <= r_sync",
                p.r_descent, p.r_abort, p.r_sync
            ));
        }
        if !(p.h_hold < p.h_flare && p.h_commit < p.h_hold && p.h_touch < p.h_commit) {
            return Err(format!(
                "parameters h_touch = {} m, h_commit = {} m, h_hold = {} m, h_flare = {} m must satisfy h_touch < h_commit < h_hold < h_flare",
                p.h_touch, p.h_commit, p.h_hold, p.h_flare
            ));
        }
        if !(p.h_commit < p.h_flare && p.h_touch < p.h_flare) {
            return Err(format!(
                "parameters h_commit = {} m and h_touch = {} m must be below h_flare = {} m",
                p.h_commit, p.h_touch, p.h_flare
            ));
        }
        if p.retry_h_tol >= p.h_sync - p.h_flare {
            return Err(format!(
                "parameter retry_h_tol = {} m must be below h_sync - h_flare = {} m",
                p.retry_h_tol,
                p.h_sync - p.h_flare
            ));
        }
        Ok(())
    }
}

/// What the aircraft knows at this step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Extrapolated relative position platform minus aircraft, m (infinite without partner data).
    pub x_rel: f64,
    pub y_rel: f64,
    /// Partner's delayed velocity minus own velocity, m/s (infinite without partner data).
    pub v_rel: [f64; 2],
    /// Own height above the runway, m.
    pub h: f64,
    /// Own climb rate, m/s.
    pub h_dot: f64,
    /// Own roll angle, rad.
    pub phi: f64,
}

/// State of the machine.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LandingSm {
    pub phase: Phase,
    pub h_des: f64,
    /// Rate of h_des in the last step (the trajectory rate TECS feeds forward), m/s.
    pub h_dot_des: f64,
    /// Time spent in HOLD, s.
    pub t_hold: f64,
    /// Time the SYNC -> DESCENT condition has held, s.
    pub t_ok: f64,
    pub n_retry: u32,
    /// Relative position at the last flare gate (for the record), m.
    pub gate_x_rel: f64,
    pub gate_y_rel: f64,
    /// This approach's touchdown ramp has been started at the aircraft's height (`td_from_height`):
    /// once per approach, so that a go-back to HOLD and a second commit do not step h_des again.
    pub td_rebased: bool,
}

/// Height-command trajectory with bounded rate and vertical acceleration (a stand-in for PX4's
/// jerk-limited trajectory generator): the commanded rate moves by at most `a_max dt` per step towards
/// the largest rate (at most `rate`) from which the target can still be reached at `a_max`,
/// `sqrt(2 a_max |target - h|)`; the height never passes the target. Returns (h, h_dot).
fn track(h: f64, h_dot: f64, target: f64, rate: f64, a_max: f64, dt: f64) -> (f64, f64) {
    let dist = target - h;
    if dist == 0.0 {
        return (h, 0.0);
    }
    // The largest rate from which braking by a_max dt per step stops within |dist| (the discrete form
    // of sqrt(2 a |dist|), so that the rate reaches zero at the target without a step).
    let adt = a_max * dt;
    let v_stop = adt * ((0.25 + 2.0 * dist.abs() / (adt * dt)).sqrt() - 0.5);
    let v_des = dist.signum() * rate.min(v_stop);
    let dv = a_max * dt;
    let v = h_dot + (v_des - h_dot).clamp_or_nan(-dv, dv);
    let next = h + v * dt;
    if (target - next) * dist <= 0.0 {
        (target, 0.0)
    } else {
        (next, v)
    }
}

impl LandingSm {
    /// Initial state: APPROACH at h_platform + h_app (SYNC at h_platform + h_sync when disabled).
    /// `active` is false on the ground-vehicle side (h_des is then the platform height, unused).
    pub fn new(p: &LandingParams, active: bool) -> Self {
        let (phase, h_des) = if !active {
            (Phase::Approach, p.h_platform)
        } else if p.enabled {
            (Phase::Approach, p.h_platform + p.h_app)
        } else {
            (Phase::Sync, p.h_platform + p.h_sync)
        };
        LandingSm {
            phase,
            h_des,
            ..Default::default()
        }
    }

    /// Move h_des along the trajectory towards `target` at most at `rate`.
    fn track(&mut self, p: &LandingParams, target: f64, rate: f64, dt: f64) {
        (self.h_des, self.h_dot_des) =
            track(self.h_des, self.h_dot_des, target, rate, p.a_v_max, dt);
    }

    /// TOUCHDOWN and LANDED: down at td_sink_rate to the aim point h_platform - h_final_below below
    /// the surface, then on at td_settle_rate (the aim point bounds the touchdown sink; without the
    /// settle rate the aircraft can float in ground effect above it in still air).
    fn track_touchdown(&mut self, p: &LandingParams, dt: f64) {
        let aim = p.h_platform - p.h_final_below;
        if self.h_des > aim || p.td_settle_rate == 0.0 {
            self.track(p, aim, p.td_sink_rate, dt);
        } else {
            // No target below: the trajectory accelerates to the settle rate and keeps it.
            self.track(p, f64::NEG_INFINITY, p.td_settle_rate, dt);
        }
    }

    /// Towards a level (APPROACH, SYNC, RETRY): up at climb_rate, down at level_sink_rate (a rate that stays
    /// inside TECS's height-reference rate limits, FW_T_SINK_R_SP = 2 m/s, so that the thrust stays
    /// affine in the height command and the PC's effort model exact).
    fn track_level(&mut self, p: &LandingParams, target: f64, dt: f64) {
        let rate = if target > self.h_des {
            p.climb_rate
        } else {
            p.level_sink_rate
        };
        self.track(p, target, rate, dt);
    }

    fn retry(&mut self) {
        self.phase = Phase::Retry;
        self.n_retry += 1;
        self.t_ok = 0.0;
        self.t_hold = 0.0;
    }

    /// The aircraft flies with its flare gains (the phases below the flare gate).
    pub fn flare(&self) -> bool {
        matches!(
            self.phase,
            Phase::Descent
                | Phase::Final
                | Phase::Hold
                | Phase::Touchdown
                | Phase::Retry
                | Phase::Landed
        )
    }

    /// Advance by dt.
    pub fn step(&mut self, p: &LandingParams, o: &Observation, dt: f64) {
        if !p.enabled {
            self.phase = Phase::Sync;
            self.h_des = p.h_platform + p.h_sync;
            self.h_dot_des = 0.0;
            return;
        }
        let d = o.x_rel.hypot(o.y_rel);
        let v = o.v_rel[0].hypot(o.v_rel[1]);
        let h_rel = o.h - p.h_platform;
        // NaN-safe comparisons: a missing estimate never passes a "<" guard.
        match self.phase {
            Phase::Approach => {
                self.track_level(p, p.h_platform + p.h_app, dt);
                if d < p.r_sync {
                    self.phase = Phase::Sync;
                    self.t_ok = 0.0;
                }
            }
            Phase::Sync => {
                self.track_level(p, p.h_platform + p.h_sync, dt);
                let close = d < p.r_descent && v < p.v_descent;
                if close {
                    self.t_ok += dt;
                } else {
                    self.t_ok = 0.0;
                }
                // Descend only once h_des has reached the sync height (not while still ramping down),
                // and only while the condition holds now (t_descent = 0 must not skip it).
                let at_sync = (self.h_des - (p.h_platform + p.h_sync)).abs() < 1e-9
                    && (h_rel - p.h_sync).abs() <= p.retry_h_tol;
                if close && self.t_ok >= p.t_descent && at_sync {
                    self.phase = Phase::Descent;
                }
            }
            Phase::Descent => {
                // The ramp runs on towards the hold height: the flare (FINAL) bends it from where the
                // aircraft passes the gate, without a step in the commanded rate.
                self.track(p, p.h_platform + p.h_hold, p.descent_rate, dt);
                if d.is_nan() || d > p.r_abort {
                    self.retry();
                } else if h_rel <= p.h_flare + p.gate_h_tol {
                    // Flare gate (instantaneous).
                    self.gate_x_rel = o.x_rel;
                    self.gate_y_rel = o.y_rel;
                    let pass = o.x_rel.abs() <= p.gate_x
                        && o.y_rel.abs() <= p.gate_y
                        && v <= p.gate_v
                        && o.phi.abs() <= p.gate_phi;
                    if pass {
                        self.phase = Phase::Final;
                        self.td_rebased = false;
                    } else {
                        self.retry();
                    }
                }
            }
            Phase::Final | Phase::Hold | Phase::Touchdown => {
                let inside = o.x_rel.abs() <= p.touch_x && o.y_rel.abs() <= p.touch_y;
                if !inside && h_rel > p.h_commit {
                    self.retry();
                    return;
                }
                let h_hold = p.h_platform + p.h_hold;
                match self.phase {
                    Phase::Final => {
                        // The flare: the trajectory goes on from the descent and brakes to the hold
                        // height at the vertical-acceleration limit (no step in the commanded rate).
                        self.track(p, h_hold, p.final_sink_rate, dt);
                        if self.h_des <= h_hold && h_rel <= p.h_hold + p.gate_h_tol {
                            self.phase = Phase::Hold;
                            self.t_hold = 0.0;
                        }
                    }
                    Phase::Hold => {
                        self.track(p, h_hold, p.final_sink_rate, dt);
                        let commit = o.x_rel.abs() <= p.commit_x
                            && o.y_rel.abs() <= p.commit_y
                            && v <= p.commit_v
                            && -o.h_dot <= p.commit_sink;
                        if commit {
                            self.phase = Phase::Touchdown;
                            if p.td_from_height && !self.td_rebased && o.h < self.h_des {
                                // Down to the aircraft, without an upward commanded rate.
                                self.h_des = o.h;
                                self.h_dot_des = self.h_dot_des.min(0.0);
                                self.td_rebased = true;
                            }
                        } else {
                            self.t_hold += dt;
                            if self.t_hold > p.t_hold_max {
                                self.retry();
                            }
                        }
                    }
                    _ => {
                        // Still above the commit height and sinking faster than the commit bound
                        // (a gust): back to the hold height; the time already held counts on.
                        if h_rel > p.h_commit && -o.h_dot > p.commit_sink {
                            self.phase = Phase::Hold;
                            self.track(p, h_hold, p.final_sink_rate, dt);
                            return;
                        }
                        self.track_touchdown(p, dt);
                        if h_rel <= p.h_touch {
                            if inside {
                                self.phase = Phase::Landed;
                            } else {
                                self.retry();
                            }
                        }
                    }
                }
            }
            Phase::Retry => {
                self.track_level(p, p.h_platform + p.h_sync, dt);
                if h_rel >= p.h_sync - p.retry_h_tol {
                    self.phase = Phase::Sync;
                    self.t_ok = 0.0;
                }
            }
            // Keep sinking onto the surface: the touchdown itself is the ground vehicle's verdict.
            Phase::Landed => {
                self.track_touchdown(p, dt);
            }
        }
    }
}

/// Declare the landing parameters in the FMU's variable table.
pub fn declare_parameters(t: &mut VarTable<Tdpa>) {
    t.parameter(
        "landing_enabled",
        "Landing state machine active (false: hold h_des = h_platform + h_sync, the paper's Fig. \
        11)",
        fmi2_export::field!(p.landing.enabled),
    );
    t.parameter(
        "h_platform",
        "Height of the platform surface above the runway (must match the ground vehicle's)",
        fmi2_export::field!(p.landing.h_platform),
    )
    .unit("m")
    .range(0.0, 20.0);
    t.parameter(
        "h_app",
        "APPROACH height above the platform",
        fmi2_export::field!(p.landing.h_app),
    )
    .unit("m")
    .range(0.0, 500.0)
    .positive();
    t.parameter(
        "h_sync",
        "SYNC (formation) height above the platform",
        fmi2_export::field!(p.landing.h_sync),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "h_flare",
        "Height above the platform at which the flare gate is evaluated",
        fmi2_export::field!(p.landing.h_flare),
    )
    .unit("m")
    .range(0.0, 50.0)
    .positive();
    t.parameter(
        "r_sync",
        "APPROACH -> SYNC when the horizontal distance is below r_sync",
        fmi2_export::field!(p.landing.r_sync),
    )
    .unit("m")
    .range(0.0, 1000.0)
    .positive();
    t.parameter(
        "r_descent",
        "SYNC -> DESCENT needs the distance below r_descent ...",
        fmi2_export::field!(p.landing.r_descent),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "v_descent",
        "... and the relative speed below v_descent ...",
        fmi2_export::field!(p.landing.v_descent),
    )
    .unit("m/s")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "t_descent",
        "... for t_descent",
        fmi2_export::field!(p.landing.t_descent),
    )
    .unit("s")
    .range(0.0, 100.0);
    t.parameter(
        "descent_rate",
        "Ramp rate of h_des in DESCENT",
        fmi2_export::field!(p.landing.descent_rate),
    )
    .unit("m/s")
    .range(0.0, 20.0)
    .positive();
    t.parameter(
        "r_abort",
        "DESCENT -> RETRY when the distance exceeds r_abort",
        fmi2_export::field!(p.landing.r_abort),
    )
    .unit("m")
    .range(0.0, 1000.0)
    .positive();
    t.parameter(
        "gate_x",
        "Flare gate bound on |x_rel|",
        fmi2_export::field!(p.landing.gate_x),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "gate_y",
        "Flare gate bound on |y_rel|",
        fmi2_export::field!(p.landing.gate_y),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "gate_v",
        "Flare gate bound on the relative horizontal speed",
        fmi2_export::field!(p.landing.gate_v),
    )
    .unit("m/s")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "gate_phi",
        "Flare gate bound on |roll|",
        fmi2_export::field!(p.landing.gate_phi),
    )
    .unit("rad")
    .range(0.0, std::f64::consts::FRAC_PI_2)
    .positive();
    t.parameter(
        "gate_h_tol",
        "The gate is evaluated once h_rel <= h_flare + gate_h_tol",
        fmi2_export::field!(p.landing.gate_h_tol),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "final_sink_rate",
        "Largest rate of h_des in FINAL (the flare, down to the hold height)",
        fmi2_export::field!(p.landing.final_sink_rate),
    )
    .unit("m/s")
    .range(0.0, 20.0)
    .positive();
    t.parameter(
        "h_final_below",
        "TOUCHDOWN ramps h_des to h_platform - h_final_below (aim below the surface)",
        fmi2_export::field!(p.landing.h_final_below),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "touch_x",
        "Touchdown bound on |x_rel|",
        fmi2_export::field!(p.landing.touch_x),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "touch_y",
        "Touchdown bound on |y_rel|",
        fmi2_export::field!(p.landing.touch_y),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "h_hold",
        "Hold height above the platform before the touchdown commit (FINAL ramps to it, HOLD holds \
        it)",
        fmi2_export::field!(p.landing.h_hold),
    )
    .unit("m")
    .range(0.0, 10.0)
    .positive();
    t.parameter(
        "t_hold_max",
        "Longest HOLD before a go-around",
        fmi2_export::field!(p.landing.t_hold_max),
    )
    .unit("s")
    .range(0.0, 600.0)
    .positive();
    t.parameter(
        "commit_x",
        "Touchdown commit bound on |x_rel|",
        fmi2_export::field!(p.landing.commit_x),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "commit_y",
        "Touchdown commit bound on |y_rel|",
        fmi2_export::field!(p.landing.commit_y),
    )
    .unit("m")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "commit_v",
        "Touchdown commit bound on the relative horizontal speed",
        fmi2_export::field!(p.landing.commit_v),
    )
    .unit("m/s")
    .range(0.0, 100.0)
    .positive();
    t.parameter(
        "commit_sink",
        "Touchdown commit bound on the sink rate -h_dot",
        fmi2_export::field!(p.landing.commit_sink),
    )
    .unit("m/s")
    .range(0.0, 10.0)
    .positive();
    t.parameter(
        "level_sink_rate",
        "Rate of h_des down to a level (APPROACH, SYNC): inside TECS's 2 m/s height-reference limit",
        fmi2_export::field!(p.landing.level_sink_rate),
    ).unit("m/s").range(0.0, 20.0)
    .positive();
    t.parameter(
        "a_v_max",
        "Largest vertical acceleration of the commanded height trajectory (every phase)",
        fmi2_export::field!(p.landing.a_v_max),
    )
    .unit("m/s2")
    .range(0.0, 1e9)
    .positive();
    t.parameter(
        "td_sink_rate",
        "Ramp rate of h_des in TOUCHDOWN (the touchdown sink rate)",
        fmi2_export::field!(p.landing.td_sink_rate),
    )
    .unit("m/s")
    .range(0.0, 10.0)
    .positive();
    t.parameter(
        "h_commit",
        "Below h_commit a violated bound no longer triggers a go-around",
        fmi2_export::field!(p.landing.h_commit),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "h_touch",
        "Touchdown when h_rel <= h_touch",
        fmi2_export::field!(p.landing.h_touch),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "climb_rate",
        "Rate of h_des in APPROACH, SYNC and RETRY",
        fmi2_export::field!(p.landing.climb_rate),
    )
    .unit("m/s")
    .range(0.0, 20.0)
    .positive();
    t.parameter(
        "retry_h_tol",
        "RETRY -> SYNC when h_rel >= h_sync - retry_h_tol",
        fmi2_export::field!(p.landing.retry_h_tol),
    )
    .unit("m")
    .range(0.0, 10.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.01;

    /// Thresholds the hand-computed sequences below are worked out for (a 1.5 m platform, a 10 m sync
    /// radius, a 2 s dwell within 1.5 m and 1 m/s, 0.75 m/s descent, a 3 m abort radius, a 1 m gate,
    /// 2 m/s climb): the tests check the machine's logic, independently of the landing's defaults.
    fn hand_params() -> LandingParams {
        LandingParams {
            h_platform: 1.5,
            r_sync: 10.0,
            r_descent: 1.5,
            v_descent: 1.0,
            t_descent: 2.0,
            descent_rate: 0.75,
            r_abort: 3.0,
            gate_x: 1.0,
            climb_rate: 2.0,
            // Instant rate changes, so that the ramps below are straight lines.
            a_v_max: 1e9,
            ..LandingParams::default()
        }
    }

    #[test]
    fn a_zero_dwell_still_needs_the_descent_condition() {
        // t_descent = 0 once let SYNC descend at once, far from the partner (the dwell counter started
        // at 0 >= 0); now the condition must hold at the step itself.
        let p = LandingParams {
            t_descent: 0.0,
            ..hand_params()
        };
        let mut sm = LandingSm {
            phase: Phase::Sync,
            h_des: p.h_platform + p.h_sync,
            ..Default::default()
        };
        for _ in 0..100 {
            sm.step(&p, &obs(5.0, 0.0, 6.5), DT);
        }
        assert_eq!(sm.phase, Phase::Sync);
        sm.step(&p, &obs(1.0, 0.0, 6.5), DT);
        assert_eq!(sm.phase, Phase::Descent);
    }

    fn obs(d: f64, v: f64, h: f64) -> Observation {
        Observation {
            x_rel: d,
            y_rel: 0.0,
            v_rel: [v, 0.0],
            h,
            h_dot: 0.0,
            phi: 0.0,
        }
    }

    /// Run until the phase changes (or `max` steps), the aircraft following h_des exactly.
    fn run_until_change(
        sm: &mut LandingSm,
        p: &LandingParams,
        max: usize,
        mut o: impl FnMut(f64) -> Observation,
    ) -> usize {
        let ph = sm.phase;
        for k in 1..=max {
            let h = sm.h_des;
            sm.step(p, &o(h), DT);
            if sm.phase != ph {
                return k;
            }
        }
        max
    }

    #[test]
    fn nominal_landing_sequence_and_its_timing() {
        // The numbers below are worked out for a 1.5 m platform.
        let p = hand_params();
        let mut sm = LandingSm::new(&p, true);
        assert_eq!((sm.phase, sm.h_des), (Phase::Approach, 16.5));
        // Far away: stays in APPROACH.
        assert_eq!(
            run_until_change(&mut sm, &p, 500, |h| obs(50.0, 3.0, h)),
            500
        );
        // Inside r_sync = 10 m: SYNC at once.
        assert_eq!(run_until_change(&mut sm, &p, 10, |h| obs(8.0, 0.5, h)), 1);
        assert_eq!(sm.phase, Phase::Sync);
        // h_des ramps 16.5 -> 6.5 down at level_sink_rate 1.5 m/s (6.67 s); the 2 s dwell runs
        // meanwhile, DESCENT starts when the sync height is reached.
        let k = run_until_change(&mut sm, &p, 3000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Descent);
        assert!((665..=669).contains(&k), "{k}");
        assert!(sm.flare());
        // DESCENT: 6.5 -> h_rel <= 1.75 at 0.75 m/s (3.25 / 0.75 = 4.33 s), then the gate passes.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Final);
        assert!((433..=435).contains(&k), "{k}");
        assert_eq!(sm.gate_x_rel, 0.5);
        assert!((sm.h_dot_des + 0.75).abs() < 1e-9, "{}", sm.h_dot_des);
        // FINAL: from 3.25 m to the hold height 2.0 m at final_sink_rate 1.5 m/s (0.83 s): HOLD.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Hold);
        assert!((82..=86).contains(&k), "{k}");
        // Within the commit bounds (0.5 m, 0.2 m/s, no sink): TOUCHDOWN at once.
        assert_eq!(run_until_change(&mut sm, &p, 10, |h| obs(0.5, 0.2, h)), 1);
        assert_eq!(sm.phase, Phase::Touchdown);
        // TOUCHDOWN: 0.5 m at td_sink_rate 0.2 m/s (2.5 s) down to the surface: LANDED, terminal.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Landed);
        assert!((249..=252).contains(&k), "{k}");
        assert_eq!(sm.n_retry, 0);
        sm.step(&p, &obs(50.0, 9.0, 0.0), DT);
        assert_eq!(sm.phase, Phase::Landed);
        assert!(
            (sm.h_dot_des + 0.2).abs() < 1e-9,
            "it keeps sinking: {}",
            sm.h_dot_des
        );
    }

    #[test]
    fn touchdown_holds_the_aim_point_or_goes_on_at_the_settle_rate() {
        // The aircraft floats 0.1 m above the platform (ground effect in still air) while h_des ramps
        // at 0.1 m/s to the aim point 0.1 m below the surface, at the default vertical acceleration.
        let params = |settle: f64| LandingParams {
            td_sink_rate: 0.1,
            h_final_below: 0.1,
            td_settle_rate: settle,
            ..LandingParams::default()
        };
        let float = |phase: Phase, h_des: f64, settle: f64| {
            let p = params(settle);
            let mut sm = LandingSm {
                phase,
                h_des,
                ..Default::default()
            };
            (0..2000)
                .map(|_| {
                    sm.step(&p, &obs(0.0, 0.0, p.h_platform + 0.1), DT);
                    assert_eq!(sm.phase, phase);
                    (sm.h_des, sm.h_dot_des)
                })
                .collect::<Vec<_>>()
        };
        let p = params(0.0);
        let (aim, hold) = (p.h_platform - p.h_final_below, p.h_platform + p.h_hold);
        // Without a settle rate the aim point is reached within 6.2 s and held.
        let held = float(Phase::Touchdown, hold, 0.0);
        assert!(
            held[620..].iter().all(|&(h, v)| h == aim && v == 0.0),
            "{:?}",
            held[620]
        );
        // With 0.05 m/s it reaches the aim point on the same trajectory, then goes on down,
        // accelerating within a_v_max dt per step to the settle rate and never faster.
        let t = float(Phase::Touchdown, hold, 0.05);
        let k = t
            .iter()
            .position(|&(h, _)| h <= aim)
            .expect("reaches the aim");
        assert!((590..=620).contains(&k), "{k}");
        assert!(t[..=k] == held[..=k]);
        for (i, w) in t.windows(2).enumerate() {
            let bound = if i + 1 > k { -0.05 } else { -0.1 };
            assert!(w[1].1 >= bound - 1e-12, "{i}: {w:?}");
            assert!((w[1].1 - w[0].1).abs() <= DT + 1e-12, "{i}: {w:?}");
        }
        let (h_end, v_end) = t[1999];
        assert!((v_end + 0.05).abs() < 1e-12, "{v_end}");
        assert!(h_end < aim - 0.05 * (1999 - k - 10) as f64 * DT, "{h_end}");
        // LANDED goes on the same way from the aim point; without a settle rate it stays there.
        let landed = float(Phase::Landed, aim, 0.05);
        assert!((landed[1999].1 + 0.05).abs() < 1e-12, "{:?}", landed[1999]);
        assert!(
            landed[1999].0 < aim - 0.05 * 1900.0 * DT,
            "{:?}",
            landed[1999]
        );
        assert!(
            float(Phase::Landed, aim, 0.0)
                .iter()
                .all(|&(h, v)| h == aim && v == 0.0)
        );
    }

    #[test]
    fn the_hold_commits_only_within_its_bounds_and_goes_around_after_t_hold_max() {
        let p = hand_params();
        let hold = || LandingSm {
            phase: Phase::Hold,
            h_des: p.h_platform + p.h_hold,
            ..Default::default()
        };
        let h = p.h_platform + p.h_hold;
        // Too far along-track (0.6 > commit_x = 0.5 m), too fast, or sinking too fast: it waits ...
        for o in [obs(0.6, 0.0, h), obs(0.2, 0.6, h), {
            let mut o = obs(0.2, 0.0, h);
            o.h_dot = -0.5;
            o
        }] {
            let mut sm = hold();
            sm.step(&p, &o, DT);
            assert_eq!(sm.phase, Phase::Hold, "{o:?}");
            // ... and goes around once it has waited longer than t_hold_max = 5 s.
            let k = run_until_change(&mut sm, &p, 1000, |_| o);
            assert_eq!((sm.phase, sm.n_retry), (Phase::Retry, 1));
            assert!((499..=501).contains(&k), "{k}");
        }
        // A touchdown bound violated above h_commit: go-around at once.
        let mut sm = hold();
        sm.step(&p, &obs(1.6, 0.0, h), DT);
        assert_eq!(sm.phase, Phase::Retry);
        // Inside: commit.
        let mut sm = hold();
        sm.step(&p, &obs(0.4, 0.4, h), DT);
        assert_eq!(sm.phase, Phase::Touchdown);
    }

    #[test]
    fn with_td_from_height_the_touchdown_ramp_starts_at_the_aircraft_below_h_des() {
        // The flare brought the aircraft 0.17 m below the hold height; it commits at once.
        let h_hold = hand_params().h_platform + hand_params().h_hold;
        let commit = |from_height: bool, h: f64| {
            let p = LandingParams {
                td_from_height: from_height,
                ..hand_params()
            };
            let mut sm = LandingSm {
                phase: Phase::Hold,
                h_des: h_hold,
                ..Default::default()
            };
            sm.step(&p, &obs(0.0, 0.0, h), DT);
            assert_eq!(sm.phase, Phase::Touchdown);
            sm.h_des
        };
        assert_eq!(commit(true, h_hold - 0.17), h_hold - 0.17);
        // Off (the default), or an aircraft above h_des: the ramp starts at h_des.
        assert_eq!(commit(false, h_hold - 0.17), h_hold);
        assert_eq!(commit(true, h_hold + 0.1), h_hold);
        // Once per approach: after a go-back to HOLD (a gust sinks it faster than commit_sink above
        // h_commit) HOLD climbs h_des back towards the hold height, and the second commit starts the
        // ramp from there, without a second step and without an upward rate fed forward by the step.
        let p = LandingParams {
            td_from_height: true,
            ..hand_params()
        };
        let h = h_hold - 0.17;
        assert!(h - p.h_platform > p.h_commit);
        let mut sm = LandingSm {
            phase: Phase::Hold,
            h_des: h_hold,
            ..Default::default()
        };
        sm.step(&p, &obs(0.0, 0.0, h), DT);
        assert_eq!((sm.phase, sm.h_des), (Phase::Touchdown, h));
        let mut gust = obs(0.0, 0.0, h);
        gust.h_dot = -(p.commit_sink + 0.1);
        sm.step(&p, &gust, DT);
        assert_eq!(sm.phase, Phase::Hold);
        for _ in 0..20 {
            sm.step(&p, &gust, DT);
            assert_eq!(sm.phase, Phase::Hold);
        }
        assert!(sm.h_des > h, "{}", sm.h_des);
        sm.step(&p, &obs(0.0, 0.0, h), DT);
        assert_eq!(sm.phase, Phase::Touchdown);
        assert!(sm.h_des > h, "no second step: {}", sm.h_des);
        // The step keeps no upward rate: a commit while HOLD still climbs starts the ramp at rest.
        let mut sm = LandingSm {
            phase: Phase::Hold,
            h_des: h_hold - 0.05,
            h_dot_des: 0.3,
            ..Default::default()
        };
        sm.step(&p, &obs(0.0, 0.0, h), DT);
        assert_eq!(
            (sm.phase, sm.h_des, sm.h_dot_des),
            (Phase::Touchdown, h, 0.0)
        );
        // No step while the aircraft is above h_des; the first commit that finds it below steps.
        let mut sm = LandingSm {
            phase: Phase::Hold,
            h_des: h_hold,
            ..Default::default()
        };
        sm.step(&p, &obs(0.0, 0.0, h_hold + 0.05), DT);
        assert_eq!(
            (sm.phase, sm.h_des, sm.td_rebased),
            (Phase::Touchdown, h_hold, false)
        );
        sm.phase = Phase::Hold;
        sm.step(&p, &obs(0.0, 0.0, h), DT);
        assert_eq!(
            (sm.phase, sm.h_des, sm.td_rebased),
            (Phase::Touchdown, h, true)
        );
        // Passing the flare gate begins a new approach, which may step again.
        let mut sm = LandingSm {
            phase: Phase::Descent,
            h_des: 3.3,
            td_rebased: true,
            ..Default::default()
        };
        sm.step(&p, &obs(0.2, 0.2, 3.2), DT);
        assert_eq!((sm.phase, sm.td_rebased), (Phase::Final, false));
    }

    #[test]
    fn the_trajectory_limits_rate_and_vertical_acceleration() {
        // From rest towards a target 10 m below at most 1.5 m/s and 1 m/s^2: the rate ramps up in 1.5 s,
        // cruises, brakes, and stops exactly at the target, never faster than allowed.
        let (mut h, mut v) = (10.0, 0.0);
        let mut k = 0;
        while h > 0.0 && k < 10_000 {
            let (h1, v1) = track(h, v, 0.0, 1.5, 1.0, DT);
            // Every rate change is within a_max dt; the step that reaches the target ends the rate
            // from below 2 a_max dt (the discrete braking curve), not with a jump.
            let dv_max = if h1 == 0.0 { 2.0 * DT } else { DT };
            assert!(
                v1 >= -1.5 - 1e-12 && (v1 - v).abs() <= dv_max + 1e-12,
                "{k}: {v} -> {v1}"
            );
            assert!(h1 >= 0.0 && h1 < h);
            (h, v) = (h1, v1);
            k += 1;
            if k == 150 {
                assert!((v + 1.5).abs() < 1e-9, "{v}");
            }
        }
        assert_eq!((h, v), (0.0, 0.0));
        // 10 m at 1.5 m/s plus the 1.5 s lost to the ramps: about 8.2 s.
        assert!((810..=830).contains(&k), "{k}");
    }

    #[test]
    fn sync_dwell_restarts_when_the_condition_breaks() {
        // The numbers below are worked out for a 1.5 m platform.
        let p = hand_params();
        let mut sm = LandingSm {
            phase: Phase::Sync,
            h_des: p.h_platform + p.h_sync,
            ..Default::default()
        };
        for _ in 0..150 {
            sm.step(&p, &obs(1.0, 0.5, 6.5), DT);
        }
        assert!((sm.t_ok - 1.5).abs() < 1e-9);
        // Too fast relative speed once: dwell restarts.
        sm.step(&p, &obs(1.0, 1.5, 6.5), DT);
        assert_eq!(sm.t_ok, 0.0);
        let k = run_until_change(&mut sm, &p, 1000, |_| obs(1.0, 0.5, 6.5));
        assert_eq!(k, 200);
        // A missing estimate (no packet yet) never counts.
        let mut sm = LandingSm {
            phase: Phase::Sync,
            h_des: p.h_platform + p.h_sync,
            ..Default::default()
        };
        let inf = Observation {
            x_rel: f64::INFINITY,
            y_rel: f64::INFINITY,
            v_rel: [f64::INFINITY; 2],
            h: 6.5,
            h_dot: 0.0,
            phi: 0.0,
        };
        for _ in 0..1000 {
            sm.step(&p, &inf, DT);
        }
        assert_eq!(sm.phase, Phase::Sync);
    }

    #[test]
    fn flare_gate_failure_goes_around_and_returns_to_sync() {
        // The numbers below are worked out for a 1.5 m platform.
        let p = hand_params();
        let mut sm = LandingSm {
            phase: Phase::Descent,
            h_des: 6.5,
            ..Default::default()
        };
        // 1.2 m along-track at the gate: |x_rel| > gate_x = 1.0 -> RETRY.
        run_until_change(&mut sm, &p, 2000, |h| obs(1.2, 0.2, h));
        assert_eq!((sm.phase, sm.n_retry), (Phase::Retry, 1));
        assert_eq!(sm.gate_x_rel, 1.2);
        // Climb at 2 m/s from the gate (h_rel 1.75 m) to h_rel >= 4.5 m: 1.375 s, then SYNC.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(1.2, 0.2, h));
        assert_eq!(sm.phase, Phase::Sync);
        assert!((137..=140).contains(&k), "{k}");
        // Roll beyond 10 deg also fails the gate.
        let mut sm = LandingSm {
            phase: Phase::Descent,
            h_des: 3.3,
            ..Default::default()
        };
        let mut o = obs(0.2, 0.2, 3.2);
        o.phi = 0.2;
        sm.step(&p, &o, DT);
        assert_eq!((sm.phase, sm.n_retry), (Phase::Retry, 1));
        // Relative speed above gate_v fails too.
        let mut sm = LandingSm {
            phase: Phase::Descent,
            h_des: 3.3,
            ..Default::default()
        };
        sm.step(&p, &obs(0.2, 1.1, 3.2), DT);
        assert_eq!(sm.phase, Phase::Retry);
    }

    #[test]
    fn descent_aborts_beyond_r_abort_and_final_respects_the_commit_height() {
        // The numbers below are worked out for a 1.5 m platform.
        let p = hand_params();
        let mut sm = LandingSm {
            phase: Phase::Descent,
            h_des: 6.0,
            ..Default::default()
        };
        sm.step(&p, &obs(2.9, 0.0, 6.0), DT);
        assert_eq!(sm.phase, Phase::Descent);
        sm.step(&p, &obs(3.1, 0.0, 6.0), DT);
        assert_eq!((sm.phase, sm.n_retry), (Phase::Retry, 1));
        // FINAL: a violated touchdown bound above h_commit (0.3 m) -> RETRY ...
        let mut sm = LandingSm {
            phase: Phase::Final,
            h_des: 2.5,
            ..Default::default()
        };
        sm.step(&p, &obs(1.6, 0.0, 2.4), DT);
        assert_eq!(sm.phase, Phase::Retry);
        // ... below it the aircraft is committed; reaching the surface outside the bounds is a
        // go-around attempt (the ground vehicle decides whether it crashed), inside them LANDED.
        let td = |h_des: f64| LandingSm {
            phase: Phase::Touchdown,
            h_des,
            ..Default::default()
        };
        let mut sm = td(1.7);
        sm.step(&p, &obs(1.6, 0.0, 1.7), DT);
        assert_eq!(sm.phase, Phase::Touchdown);
        sm.step(&p, &obs(1.6, 0.0, 1.5), DT);
        assert_eq!(sm.phase, Phase::Retry);
        let mut sm = td(1.6);
        sm.step(&p, &obs(1.4, 0.0, 1.5), DT);
        assert_eq!(sm.phase, Phase::Landed);
    }

    #[test]
    fn disabled_holds_the_sync_height_forever() {
        let p = LandingParams {
            enabled: false,
            h_platform: 1.5,
            ..Default::default()
        };
        let mut sm = LandingSm::new(&p, true);
        assert_eq!((sm.phase, sm.h_des), (Phase::Sync, 6.5));
        for _ in 0..5000 {
            sm.step(&p, &obs(0.0, 0.0, 6.5), DT);
        }
        assert_eq!((sm.phase, sm.h_des, sm.n_retry), (Phase::Sync, 6.5, 0));
    }

    #[test]
    fn threshold_validation_names_the_parameter() {
        let p = LandingParams {
            r_abort: 1.0,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("r_abort"));
        let p = LandingParams {
            h_hold: 0.2,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("h_hold"));
        // (descent_rate <= 0 is refused when set: `tests/fmu.rs`.)
        assert!(LandingParams::default().validate().is_ok());
    }
}
