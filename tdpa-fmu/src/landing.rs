//! Landing state machine of the aircraft-side instance (issue 6 item 2; domain reference section 6).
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
//! | SYNC | h_platform + h_sync | ‖p_rel‖ < r_descent and ‖v_rel‖ < v_descent for t_descent, and h_des at the sync height -> DESCENT |
//! | DESCENT | ramps down at descent_rate to h_platform + h_flare | ‖p_rel‖ > r_abort -> RETRY; h_rel <= h_flare + gate_h_tol: FLARE gate |
//! | FLARE gate (instant) | - | |x_rel| <= gate_x, |y_rel| <= gate_y, ‖v_rel‖ <= gate_v, |phi| <= gate_phi -> FINAL, else RETRY |
//! | FINAL | ramps down at final_sink_rate to h_platform - h_final_below | h_rel <= h_touch: LANDED if |x_rel| <= touch_x and |y_rel| <= touch_y, else RETRY; a bound violated while h_rel > h_commit -> RETRY |
//! | RETRY | climbs at climb_rate to h_platform + h_sync | h_rel >= h_sync - retry_h_tol -> SYNC |
//! | LANDED | holds the last h_des | terminal |
//!
//! In APPROACH, SYNC and RETRY h_des moves towards its target at most at climb_rate (no steps into the
//! TECS). With `landing_enabled = false` (the paper's Fig. 11: no vertical alignment) the machine stays
//! in SYNC and h_des = h_platform + h_sync forever.

use crate::Tdpa;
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
}

/// Thresholds (reference section 6 proposals as defaults; all parameters).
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
            r_descent: 20.0,
            v_descent: 100.0,
            t_descent: 0.0,
            descent_rate: 1.5,
            r_abort: 30.0,
            gate_x: 0.25,
            gate_y: 1.0,
            gate_v: 1.0,
            gate_phi: 10f64.to_radians(),
            gate_h_tol: 0.25,
            final_sink_rate: 0.5,
            h_final_below: 0.5,
            touch_x: 1.5,
            touch_y: 2.0,
            h_commit: 0.3,
            h_touch: 0.05,
            climb_rate: 2.0,
            retry_h_tol: 0.5,
        }
    }
}

impl LandingParams {
    /// Cross-parameter checks; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let p = self;
        let pos = [
            ("h_app", p.h_app),
            ("h_sync", p.h_sync),
            ("h_flare", p.h_flare),
            ("r_sync", p.r_sync),
            ("r_descent", p.r_descent),
            ("v_descent", p.v_descent),
            ("descent_rate", p.descent_rate),
            ("r_abort", p.r_abort),
            ("gate_x", p.gate_x),
            ("gate_y", p.gate_y),
            ("gate_v", p.gate_v),
            ("gate_phi", p.gate_phi),
            ("final_sink_rate", p.final_sink_rate),
            ("touch_x", p.touch_x),
            ("touch_y", p.touch_y),
            ("climb_rate", p.climb_rate),
        ];
        for (n, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("parameter {n} = {v} must be finite and > 0"));
            }
        }
        for (n, v) in [
            ("h_platform", p.h_platform),
            ("t_descent", p.t_descent),
            ("gate_h_tol", p.gate_h_tol),
            ("h_final_below", p.h_final_below),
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
    /// Time the SYNC -> DESCENT condition has held, s.
    pub t_ok: f64,
    pub n_retry: u32,
    /// Relative position at the last flare gate (for the record), m.
    pub gate_x_rel: f64,
    pub gate_y_rel: f64,
}

fn toward(x: f64, target: f64, rate: f64, dt: f64) -> f64 {
    let d = rate * dt;
    x + (target - x).clamp(-d, d)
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

    fn retry(&mut self) {
        self.phase = Phase::Retry;
        self.n_retry += 1;
        self.t_ok = 0.0;
    }

    /// Advance by dt.
    pub fn step(&mut self, p: &LandingParams, o: &Observation, dt: f64) {
        if !p.enabled {
            self.phase = Phase::Sync;
            self.h_des = p.h_platform + p.h_sync;
            return;
        }
        let d = o.x_rel.hypot(o.y_rel);
        let v = o.v_rel[0].hypot(o.v_rel[1]);
        let h_rel = o.h - p.h_platform;
        // NaN-safe comparisons: a missing estimate never passes a "<" guard.
        match self.phase {
            Phase::Approach => {
                self.h_des = toward(self.h_des, p.h_platform + p.h_app, p.climb_rate, dt);
                if d < p.r_sync {
                    self.phase = Phase::Sync;
                    self.t_ok = 0.0;
                }
            }
            Phase::Sync => {
                self.h_des = toward(self.h_des, p.h_platform + p.h_sync, p.climb_rate, dt);
                let close = d < p.r_descent && v < p.v_descent;
                if close {
                    self.t_ok += dt;
                } else {
                    self.t_ok = 0.0;
                }
                // Descend only once h_des has reached the sync height (not while still ramping down),
                // and only while the condition holds now (t_descent = 0 must not skip it).
                let at_sync = (self.h_des - (p.h_platform + p.h_sync)).abs() < 1e-9;
                if close && self.t_ok >= p.t_descent && at_sync {
                    self.phase = Phase::Descent;
                }
            }
            Phase::Descent => {
                self.h_des = toward(self.h_des, p.h_platform + p.h_flare, p.descent_rate, dt);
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
                    } else {
                        self.retry();
                    }
                }
            }
            Phase::Final => {
                self.h_des = toward(
                    self.h_des,
                    p.h_platform - p.h_final_below,
                    p.final_sink_rate,
                    dt,
                );
                let inside = o.x_rel.abs() <= p.touch_x && o.y_rel.abs() <= p.touch_y;
                if h_rel <= p.h_touch {
                    if inside {
                        self.phase = Phase::Landed;
                    } else {
                        self.retry();
                    }
                } else if !inside && h_rel > p.h_commit {
                    self.retry();
                }
            }
            Phase::Retry => {
                self.h_des = toward(self.h_des, p.h_platform + p.h_sync, p.climb_rate, dt);
                if h_rel >= p.h_sync - p.retry_h_tol {
                    self.phase = Phase::Sync;
                    self.t_ok = 0.0;
                }
            }
            Phase::Landed => {}
        }
    }
}

/// Declare the landing parameters in the FMU's variable table.
pub fn declare_parameters(t: &mut VarTable<Tdpa>) {
    t.boolean_parameter("landing_enabled", "Landing state machine active (false: hold h_des = h_platform + h_sync, the paper's Fig. 11)", |m| m.p.landing.enabled, |m, v| m.p.landing.enabled = v)
        .start_bool(true);
    macro_rules! real {
        ($name:literal, $field:ident, $unit:literal, $start:expr, $lo:expr, $hi:expr, $desc:literal) => {
            t.real_parameter(
                $name,
                $desc,
                |m| m.p.landing.$field,
                |m, v| m.p.landing.$field = v,
            )
            .unit($unit)
            .start($start)
            .range($lo, $hi);
        };
    }
    let d = LandingParams::default();
    real!(
        "h_platform",
        h_platform,
        "m",
        d.h_platform,
        0.0,
        20.0,
        "Height of the platform surface above the runway (must match the ground vehicle's)"
    );
    real!(
        "h_app",
        h_app,
        "m",
        d.h_app,
        0.0,
        500.0,
        "APPROACH height above the platform"
    );
    real!(
        "h_sync",
        h_sync,
        "m",
        d.h_sync,
        0.0,
        100.0,
        "SYNC (formation) height above the platform"
    );
    real!(
        "h_flare",
        h_flare,
        "m",
        d.h_flare,
        0.0,
        50.0,
        "Height above the platform at which the flare gate is evaluated"
    );
    real!(
        "r_sync",
        r_sync,
        "m",
        d.r_sync,
        0.0,
        1000.0,
        "APPROACH -> SYNC when the horizontal distance is below r_sync"
    );
    real!(
        "r_descent",
        r_descent,
        "m",
        d.r_descent,
        0.0,
        100.0,
        "SYNC -> DESCENT needs the distance below r_descent ..."
    );
    real!(
        "v_descent",
        v_descent,
        "m/s",
        d.v_descent,
        0.0,
        100.0,
        "... and the relative speed below v_descent ..."
    );
    real!(
        "t_descent",
        t_descent,
        "s",
        d.t_descent,
        0.0,
        100.0,
        "... for t_descent"
    );
    real!(
        "descent_rate",
        descent_rate,
        "m/s",
        d.descent_rate,
        0.0,
        20.0,
        "Ramp rate of h_des in DESCENT"
    );
    real!(
        "r_abort",
        r_abort,
        "m",
        d.r_abort,
        0.0,
        1000.0,
        "DESCENT -> RETRY when the distance exceeds r_abort"
    );
    real!(
        "gate_x",
        gate_x,
        "m",
        d.gate_x,
        0.0,
        100.0,
        "Flare gate bound on |x_rel|"
    );
    real!(
        "gate_y",
        gate_y,
        "m",
        d.gate_y,
        0.0,
        100.0,
        "Flare gate bound on |y_rel|"
    );
    real!(
        "gate_v",
        gate_v,
        "m/s",
        d.gate_v,
        0.0,
        100.0,
        "Flare gate bound on the relative horizontal speed"
    );
    real!(
        "gate_phi",
        gate_phi,
        "rad",
        d.gate_phi,
        0.0,
        std::f64::consts::FRAC_PI_2,
        "Flare gate bound on |roll|"
    );
    real!(
        "gate_h_tol",
        gate_h_tol,
        "m",
        d.gate_h_tol,
        0.0,
        10.0,
        "The gate is evaluated once h_rel <= h_flare + gate_h_tol"
    );
    real!(
        "final_sink_rate",
        final_sink_rate,
        "m/s",
        d.final_sink_rate,
        0.0,
        20.0,
        "Ramp rate of h_des in FINAL"
    );
    real!(
        "h_final_below",
        h_final_below,
        "m",
        d.h_final_below,
        0.0,
        10.0,
        "FINAL ramps h_des to h_platform - h_final_below (aim below the surface)"
    );
    real!(
        "touch_x",
        touch_x,
        "m",
        d.touch_x,
        0.0,
        100.0,
        "Touchdown bound on |x_rel|"
    );
    real!(
        "touch_y",
        touch_y,
        "m",
        d.touch_y,
        0.0,
        100.0,
        "Touchdown bound on |y_rel|"
    );
    real!(
        "h_commit",
        h_commit,
        "m",
        d.h_commit,
        0.0,
        10.0,
        "Below h_commit a violated bound no longer triggers a go-around"
    );
    real!(
        "h_touch",
        h_touch,
        "m",
        d.h_touch,
        0.0,
        10.0,
        "Touchdown when h_rel <= h_touch"
    );
    real!(
        "climb_rate",
        climb_rate,
        "m/s",
        d.climb_rate,
        0.0,
        20.0,
        "Rate of h_des in APPROACH, SYNC and RETRY"
    );
    real!(
        "retry_h_tol",
        retry_h_tol,
        "m",
        d.retry_h_tol,
        0.0,
        10.0,
        "RETRY -> SYNC when h_rel >= h_sync - retry_h_tol"
    );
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
        // h_des ramps 16.5 -> 6.5 at 2 m/s (5 s); the 2 s dwell runs meanwhile, DESCENT starts when
        // the sync height is reached.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Descent);
        assert!((499..=501).contains(&k), "{k}");
        // DESCENT: 6.5 -> h_rel <= 1.75 at 0.75 m/s (3.25 / 0.75 = 4.33 s), then the gate passes.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Final);
        assert!((433..=435).contains(&k), "{k}");
        assert_eq!(sm.gate_x_rel, 0.5);
        // FINAL: from 1.75 m at 0.5 m/s to h_rel <= 0.05 m (3.4 s): LANDED, terminal.
        let k = run_until_change(&mut sm, &p, 2000, |h| obs(0.5, 0.2, h));
        assert_eq!(sm.phase, Phase::Landed);
        assert!((339..=342).contains(&k), "{k}");
        assert_eq!(sm.n_retry, 0);
        let h = sm.h_des;
        sm.step(&p, &obs(50.0, 9.0, 0.0), DT);
        assert_eq!((sm.phase, sm.h_des), (Phase::Landed, h));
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
        // ... below it the aircraft is committed; touching down outside the bounds is a go-around
        // attempt (the ground vehicle decides whether it crashed), inside them LANDED.
        let mut sm = LandingSm {
            phase: Phase::Final,
            h_des: 1.7,
            ..Default::default()
        };
        sm.step(&p, &obs(1.6, 0.0, 1.7), DT);
        assert_eq!(sm.phase, Phase::Final);
        sm.step(&p, &obs(1.6, 0.0, 1.54), DT);
        assert_eq!(sm.phase, Phase::Retry);
        let mut sm = LandingSm {
            phase: Phase::Final,
            h_des: 1.6,
            ..Default::default()
        };
        sm.step(&p, &obs(1.4, 0.0, 1.54), DT);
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
            r_abort: 20.0,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("r_abort"));
        let p = LandingParams {
            descent_rate: 0.0,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("descent_rate"));
        assert!(LandingParams::default().validate().is_ok());
    }
}
