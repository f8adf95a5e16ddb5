//! PI ground-speed controller with road-load feed-forward, set-point weighting and back-calculation
//! anti-windup (the paper's "simple PI", section II-B; gains from `docs/ground-vehicle-model.md`,
//! section 3).
//!
//! ```text
//! F_cmd = F_ff(v) + m_g [ K_pv (b_v V_des - v) + K_iv z ]            (request = f_est)
//! z_dot = (V_des - v) + (sat(F_cmd) - F_cmd) / (m_g K_iv T_t)         (anti-windup, Astrom & Hagglund)
//! F_ff(v) = 0.5 rho C_d A v^2 + C_rr m_g g                            (road load at the measured speed)
//! ```
//!
//! Design by pole placement: with F_ff cancelling the road load, the speed loop (drive lag neglected)
//! is `s^2 + K_pv s + K_iv` with poles 1/tau_v and 1/tau_vi, so
//! `K_pv = 1/tau_v + 1/tau_vi`, `K_iv = 1/(tau_v tau_vi)`. The set-point weight
//! `b_v = (1/tau_v) / K_pv` puts the zero of the command path `(b_v K_pv s + K_iv)` on the slow pole
//! 1/tau_vi, so the response to the command is exactly first order, `V/V_des = 1/(tau_v s + 1)`,
//! while the integrator (slow pole) still removes any model error. The defaults tau_v = 2 s,
//! tau_vi = 10 s give the design note's K_pv = 0.6 1/s and K_iv = 0.05 1/s^2
//! (`docs/ground-vehicle-model.md`, section 3: closed loop roughly first order with tau_g about 1.5-2
//! s); without the set-point weight (b_v = 1) the same gains overshoot a 20 -> 25 m/s step by 7-10 %
//! with a 10 s tail.
//!
//! Why F_ff(v) and not F_ff(V_des): with the feed-forward at the measured speed the request is exactly
//! affine in the command, `F_cmd(V') = F_cmd(V) + m_g K_pv b_v (V' - V) = F_cmd(V) + (m_g/tau_v)(V' - V)`,
//! so the TDPA can predict the effort of the command it is about to send without error
//! (`docs/tdpa-reduced-study.md`, finding 3). F_ff(V_des) would make it quadratic in the command.
//!
//! Anti-windup by back-calculation with T_t = tau_vi (default): conditional integration (stopping
//! the integrator while saturated) was tried and leaves a creeping tail after saturated steps (2 %
//! settling 14 s for 28 -> 12 m/s, 23 s for 12 -> 28 m/s), because the command path relies on the
//! integrator accumulating the transient error; no anti-windup overshoots a 12 -> 28 m/s step by
//! 5.5 %. Back-calculation with T_t = tau_vi settles both in 7-8 s without overshoot (design study in
//! the README; the FMU test `saturating_steps_settle_without_windup` checks it).

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

use crate::longitudinal;
use crate::params::Params;

/// Commands are clipped to +-this before use so that no input can overflow the arithmetic; the
/// request is exactly affine in the command inside this band, m/s.
pub const V_CMD_ABS_MAX: f64 = 1e3;

/// Bound of the integrator state (robustness only; never reached in operation), m.
const Z_ABS_MAX: f64 = 1e7;

/// Controller gains derived from the design time constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Proportional gain, 1/s.
    pub k_pv: f64,
    /// Integral gain, 1/s^2.
    pub k_iv: f64,
    /// Set-point weight, 1.
    pub b_v: f64,
}

impl Gains {
    pub fn from_params(p: &Params) -> Self {
        let k_pv = 1.0 / p.tau_v + 1.0 / p.tau_vi;
        let k_iv = 1.0 / (p.tau_v * p.tau_vi);
        Gains {
            k_pv,
            k_iv,
            b_v: (1.0 / p.tau_v) / k_pv,
        }
    }
}

/// Feed-forward F_ff(v): the road load at the measured speed, N.
pub fn feed_forward(p: &Params, v: f64) -> f64 {
    longitudinal::road_load(p, v)
}

/// Controller state: the integral of the speed error.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SpeedController {
    /// Integral of (V_des - v), m.
    pub z: f64,
}

impl SpeedController {
    /// Integrator preset so that the command V_des = v0 holds the speed v0 from t = 0:
    /// F_cmd(v0, v0) = F_ff(v0)  =>  z0 = (1 - b_v) K_pv v0 / K_iv  (= tau_v v0 with this design).
    pub fn steady(p: &Params, v0: f64) -> Self {
        let g = Gains::from_params(p);
        SpeedController {
            z: (1.0 - g.b_v) * g.k_pv * v0 / g.k_iv,
        }
    }

    /// The total force the controller asks of the drive at speed v for the command v_des, before the
    /// actuator limits: the ground side's TDPA effort f_est (paper section IV-B;
    /// `docs/ground-vehicle-model.md`, section 6, option (i)), N.
    pub fn request(&self, p: &Params, v: f64, v_des: f64) -> f64 {
        let g = Gains::from_params(p);
        let v_des = v_des.clamp_or_nan(-V_CMD_ABS_MAX, V_CMD_ABS_MAX);
        feed_forward(p, v) + p.m_g * (g.k_pv * (g.b_v * v_des - v) + g.k_iv * self.z)
    }

    /// Exact slope of [`request`](Self::request) with respect to the command: m_g K_pv b_v = m_g / tau_v,
    /// N.s/m. Independent of the state, so the affine prediction is exact.
    pub fn slope(p: &Params) -> f64 {
        let g = Gains::from_params(p);
        p.m_g * g.k_pv * g.b_v
    }

    /// Advance the integrator by dt: `f_req` is this sub-step's request and `f_sat` its saturated value.
    pub fn step(&mut self, p: &Params, v: f64, v_des: f64, f_req: f64, f_sat: f64, dt: f64) {
        let g = Gains::from_params(p);
        let e = v_des.clamp_or_nan(-V_CMD_ABS_MAX, V_CMD_ABS_MAX) - v;
        // Back-calculation: while the actuator saturates, bleed the integrator towards the value that
        // would make the request equal the deliverable force, with time constant T_t.
        let z_dot = e + (f_sat - f_req) / (p.m_g * g.k_iv * p.t_t_v);
        self.z = (self.z + dt * z_dot).clamp_or_nan(-Z_ABS_MAX, Z_ABS_MAX);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_design_reproduces_reference_gains() {
        let g = Gains::from_params(&Params::default());
        assert!((g.k_pv - 0.6).abs() < 1e-15);
        assert!((g.k_iv - 0.05).abs() < 1e-15);
        assert!((g.b_v - 5.0 / 6.0).abs() < 1e-15);
        assert!((SpeedController::slope(&Params::default()) - 825.0).abs() < 1e-9);
    }

    #[test]
    fn preset_integrator_requests_road_load() {
        let p = Params::default();
        let c = SpeedController::steady(&p, 20.0);
        assert!((c.z - 40.0).abs() < 1e-12);
        let f = c.request(&p, 20.0, 20.0);
        assert!((f - longitudinal::road_load(&p, 20.0)).abs() < 1e-9);
    }

    #[test]
    fn request_is_affine_in_the_command() {
        let p = Params::default();
        let c = SpeedController { z: 37.0 };
        let s = SpeedController::slope(&p);
        let f0 = c.request(&p, 21.3, 19.0);
        for dv in [-7.0, -0.01, 0.5, 9.0] {
            let f1 = c.request(&p, 21.3, 19.0 + dv);
            assert!((f1 - (f0 + s * dv)).abs() < 1e-9 * f1.abs().max(1.0));
        }
    }
}
