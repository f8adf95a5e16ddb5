//! Cooperative position-synchronisation controller (paper section III and eqs. 1, 18-21).
//!
//! Each vehicle extrapolates the partner's delayed position over the packet's *measured* age (eqs. 20,
//! 21), runs one PID per runway axis on the extrapolated relative position, adds the velocity
//! feed-forward (aircraft: `v_land`; ground vehicle: the delayed aircraft x-velocity) and turns the
//! command vector into ground speed and course (eq. 1). The along-track component is clipped to Z_sat
//! *before* the norm (`docs/tdpa-reduced-study.md`, finding 9) and the norm is clipped to Z_sat again,
//! so that what reaches the passivity controller is the saturated command of the paper's Figs. 7 and
//! 8.
//!
//! Sign convention (`docs/tdpa-design.md`, section 1): x_rel = x_g - x_a (platform minus aircraft).
//! The aircraft speeds up when the platform is ahead (C_XA = +PID(x̂_rel,a)), the ground vehicle slows
//! down when it is ahead (C_XG = -PID(x̂_rel,g)); the same in y. We implement this as one PID acting
//! on `s * x̂_rel` with `s = +1` (aircraft) or `s = -1` (ground).

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// Gains and limits of one axis' PID controller (C_X or C_Y).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidGains {
    /// Proportional gain, 1/s (m/s of command per m of relative position).
    pub kp: f64,
    /// Integral gain, 1/s^2.
    pub ki: f64,
    /// Derivative gain, 1 (m/s of command per m/s of relative-position rate).
    pub kd: f64,
    /// Time constant of the first-order filter on the derivative, s (0 = plain backward difference).
    pub t_f: f64,
    /// Output limit |C| <= u_max, m/s: the synchronisation authority (`docs/landing-criteria.md`,
    /// timing check).
    pub u_max: f64,
}

impl PidGains {
    /// The along-track controller C_X: kp = kd = 1.5, ki = 0 (docs/delay-margin-gains.md,
    /// docs/tdpa-reduced-study.md finding 1), authority 7 m/s (the aircraft's speed-up from v_land to
    /// the envelope's 26 m/s plus margin, docs/landing-criteria.md timing check).
    pub const ALONG_TRACK: PidGains = PidGains {
        kp: 1.5,
        ki: 0.0,
        kd: 1.5,
        t_f: 0.02,
        u_max: 7.0,
    };

    /// The lateral controller C_Y, tuned in the full system: kp = 1.0 1/s, kd = 0.55 put the lateral
    /// delay margin at 0.85 s one way (README, "Tuning in the full system"); authority 5 m/s.
    pub const LATERAL: PidGains = PidGains {
        kp: 1.0,
        ki: 0.0,
        kd: 0.55,
        t_f: 0.02,
        u_max: 5.0,
    };
}

/// State of one PID: the derivative filter and the integrator.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Pid {
    /// Filtered error e_f (output of 1/(T_f s + 1) applied to the error), m.
    pub e_f: f64,
    /// Integral of the error, m s.
    pub integ: f64,
    /// The filter holds a value (false until the first sample, to avoid a derivative kick).
    pub primed: bool,
}

/// One PID evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidOut {
    /// Saturated output, m/s.
    pub u: f64,
    /// Filtered derivative of the error, m/s.
    pub d: f64,
}

impl Pid {
    /// Forget everything (used when the partner's data become available for the first time).
    pub fn reset(&mut self) {
        *self = Pid::default();
    }

    /// Advance by `dt` with error `e` (m) and return the saturated output.
    ///
    /// Derivative: D(s) = kd s / (T_f s + 1) on the error (the setpoint is 0, so this is the derivative
    /// of the estimate, `docs/tdpa-reduced-study.md` finding 8), discretised with backward Euler,
    /// which is stable for every dt and reduces to the backward difference for T_f = 0:
    ///   e_f(k) = (T_f e_f(k-1) + dt e(k)) / (T_f + dt),   d(k) = (e_f(k) - e_f(k-1)) / dt.
    ///
    /// Anti-windup by conditional integration: the integrator only moves if the output is not saturated
    /// or the error drives it back out of saturation. `hold_pos` / `hold_neg` freeze the integrator in
    /// the positive / negative direction when a downstream limit (Z_sat on the along-track command) is
    /// active in that direction.
    pub fn update(
        &mut self,
        g: &PidGains,
        e: f64,
        dt: f64,
        hold_pos: bool,
        hold_neg: bool,
    ) -> PidOut {
        if !self.primed {
            self.e_f = e;
            self.primed = true;
        }
        let e_f_prev = self.e_f;
        let den = g.t_f + dt;
        self.e_f = if den > 0.0 {
            (g.t_f * self.e_f + dt * e) / den
        } else {
            e
        };
        let d = if dt > 0.0 {
            (self.e_f - e_f_prev) / dt
        } else {
            0.0
        };
        let u_pd = g.kp * e + g.kd * d;
        let integ_new = self.integ + e * dt;
        let u_try = u_pd + g.ki * integ_new;
        let sat_pos = u_try > g.u_max || hold_pos;
        let sat_neg = u_try < -g.u_max || hold_neg;
        // Integrating moves the output by ki * e * dt: refuse it when it pushes into an active limit.
        let push = g.ki * e;
        let blocked = (push > 0.0 && sat_pos) || (push < 0.0 && sat_neg);
        if !blocked {
            self.integ = integ_new;
        }
        let u = (u_pd + g.ki * self.integ).clamp_or_nan(-g.u_max, g.u_max);
        PidOut { u, d }
    }
}

/// Extrapolated relative position along one axis, x_rel = x_g - x_a (eqs. 20, 21).
///
/// Aircraft side (eq. 20): x̂_rel,a = x_g(t - T) + T v_xg(t - T) - x_a.
/// Ground side (eq. 21):   x̂_rel,g = x_g - x_a(t - T) - T v_xa(t - T).
/// Both are `s * (p_r + T v_r - p_own)` with s = +1 for the aircraft and -1 for the ground vehicle, where
/// `age` = T is the packet's measured age (clamped at 0), not a nominal delay (`docs/tdpa-design.md`,
/// pitfall i).
pub fn extrapolated_rel(side_sign: f64, p_own: f64, p_r: f64, v_r: f64, age: f64) -> f64 {
    side_sign * (p_r + age.max(0.0) * v_r - p_own)
}

/// Envelope of the command transformation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Envelope {
    /// Z_sat lower bound on ground speed, m/s.
    pub v_min: f64,
    /// Z_sat upper bound on ground speed, m/s.
    pub v_max: f64,
    /// Course limit |chi| <= chi_max, rad.
    pub chi_max: f64,
}

/// The command after the transformation of eq. 1 and Z_sat, before the passivity controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Ground-speed command, m/s (within Z_sat).
    pub v: f64,
    /// Course command, rad (within +-chi_max).
    pub chi: f64,
    /// The along-track component was clipped at Z_sat's upper (+1) or lower (-1) bound, else 0.
    pub x_clip: i8,
}

impl Command {
    /// Command vector in runway axes, m/s.
    pub fn vector(&self) -> [f64; 2] {
        [self.v * self.chi.cos(), self.v * self.chi.sin()]
    }
}

/// Eq. 1 with the saturations. u = (ff_x + C_X, C_Y), then
/// 1. u_x clipped to Z_sat (`docs/tdpa-reduced-study.md` finding 9: the plain norm of a large
///    negative along-track component would be a large positive speed);
/// 2. u_y clipped to the course cone |u_y| <= u_x tan(chi_max), and to |u| <= V_max with along-track
///    priority (|u_y| <= sqrt(V_max^2 - u_x^2)), so that a saturated lateral command never changes the
///    along-track component (clipping chi after taking |u| would: at chi_max, V cos chi > u_x);
/// 3. V = |u| (then in [V_min, V_max] by construction), chi = atan2(u_y, u_x) (eq. 1 with atan2).
///
/// Eqs. 18 and 19 are read as the norm of this command *vector* (`docs/tdpa-design.md` section 1;
/// `docs/paper-ambiguities.md` item 2): the feed-forward v_g(t - T_b) and -v_land terms of eq. 18
/// cancel against the ones added back before Z_sat in Figs. 7 and 8, so what reaches Z_sat is |u|.
pub fn transform(ff_x: f64, c_x: f64, c_y: f64, env: &Envelope) -> Command {
    let ux_raw = ff_x + c_x;
    let x_clip = if ux_raw > env.v_max {
        1
    } else if ux_raw < env.v_min {
        -1
    } else {
        0
    };
    let ux = ux_raw.clamp_or_nan(env.v_min, env.v_max);
    let uy_cone = ux * env.chi_max.tan();
    let uy_speed = (env.v_max * env.v_max - ux * ux).max(0.0).sqrt();
    let uy_max = uy_cone.min(uy_speed);
    let uy = c_y.clamp_or_nan(-uy_max, uy_max);
    let chi = uy.atan2(ux);
    let v = ux.hypot(uy).clamp_or_nan(env.v_min, env.v_max);
    Command { v, chi, x_clip }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env() -> Envelope {
        Envelope {
            v_min: 15.0,
            v_max: 25.0,
            chi_max: 30f64.to_radians(),
        }
    }

    #[test]
    fn extrapolation_removes_the_bias_of_a_delayed_position() {
        // Partner at constant 20 m/s, packet 0.9 s old: the delayed position lags by 18 m.
        let (v, age) = (20.0, 0.9);
        let x_own = 100.0;
        let x_partner_now = 150.0;
        let x_r = x_partner_now - v * age;
        let a = extrapolated_rel(1.0, x_own, x_r, v, age);
        assert!((a - 50.0).abs() < 1e-12, "{a}");
        // Without the extrapolation the estimate would be biased by v*T = 18 m.
        assert!((extrapolated_rel(1.0, x_own, x_r, v, 0.0) - 32.0).abs() < 1e-12);
        // Ground side of eq. 21 with the roles swapped: x_g - x_a(t-T) - T v_xa.
        let g = extrapolated_rel(-1.0, x_partner_now, x_own - v * age, v, age);
        assert!((g - 50.0).abs() < 1e-12, "{g}");
    }

    #[test]
    fn pid_hand_computed_values() {
        let g = PidGains {
            kp: 2.0,
            ki: 0.5,
            kd: 1.0,
            t_f: 0.1,
            u_max: 100.0,
        };
        let mut p = Pid::default();
        let dt = 0.01;
        // First sample primes the filter: no derivative kick.
        let o = p.update(&g, 1.0, dt, false, false);
        assert!((o.d).abs() < 1e-15);
        assert!((o.u - (2.0 + 0.5 * 0.01)).abs() < 1e-15);
        // Second sample e = 2: e_f = (0.1*1 + 0.01*2)/0.11 = 1.090909..., d = 0.0909.../0.01
        let o = p.update(&g, 2.0, dt, false, false);
        let e_f = (0.1 * 1.0 + 0.01 * 2.0) / 0.11;
        let d = (e_f - 1.0) / 0.01;
        assert!((o.d - d).abs() < 1e-12);
        assert!((o.u - (2.0 * 2.0 + 1.0 * d + 0.5 * (0.01 + 0.02))).abs() < 1e-12);
    }

    #[test]
    fn pid_derivative_of_a_ramp_tends_to_its_slope_and_t_f_zero_is_backward_difference() {
        let mut g = PidGains {
            kp: 0.0,
            ki: 0.0,
            kd: 1.0,
            t_f: 0.05,
            u_max: 1e9,
        };
        let mut p = Pid::default();
        let mut d = 0.0;
        for k in 0..200 {
            d = p.update(&g, 3.0 * k as f64 * 0.01, 0.01, false, false).d;
        }
        assert!((d - 3.0).abs() < 1e-9, "{d}");
        g.t_f = 0.0;
        let mut p = Pid::default();
        p.update(&g, 1.0, 0.01, false, false);
        let o = p.update(&g, 1.5, 0.01, false, false);
        assert!((o.d - 50.0).abs() < 1e-9);
    }

    #[test]
    fn pid_anti_windup_freezes_integrator_in_saturation() {
        let g = PidGains {
            kp: 1.0,
            ki: 1.0,
            kd: 0.0,
            t_f: 0.0,
            u_max: 5.0,
        };
        let mut p = Pid::default();
        for _ in 0..1000 {
            let o = p.update(&g, 10.0, 0.01, false, false);
            assert_eq!(o.u, 5.0);
        }
        assert_eq!(p.integ, 0.0, "integrator wound up");
        // Error reverses: the output leaves saturation immediately.
        let o = p.update(&g, -1.0, 0.01, false, false);
        assert!((o.u - (-1.0 - 0.01)).abs() < 1e-12);
        // A downstream hold in the positive direction blocks positive integration only.
        let mut p = Pid::default();
        p.update(&g, 1.0, 0.01, true, false);
        assert_eq!(p.integ, 0.0);
        p.update(&g, -1.0, 0.01, true, false);
        assert!((p.integ + 0.01).abs() < 1e-15);
    }

    #[test]
    fn transform_is_eq1_with_clipping_before_the_norm() {
        let e = env();
        // Plain case: u = (20 + 3, 4).
        let c = transform(20.0, 3.0, 4.0, &e);
        assert!((c.v - (23.0f64).hypot(4.0)).abs() < 1e-12);
        assert!((c.chi - (4.0f64).atan2(23.0)).abs() < 1e-12);
        assert_eq!(c.x_clip, 0);
        // Large negative along-track component: clipped to 15 first (plain norm would give 30 m/s).
        let c = transform(20.0, -50.0, 0.0, &e);
        assert_eq!(c.v, 15.0);
        assert_eq!(c.chi, 0.0);
        assert_eq!(c.x_clip, -1);
        // Norm above Z_sat: the lateral part gives way, the along-track component stays 25.
        let c = transform(20.0, 5.0, 5.0, &e);
        assert!((c.v - 25.0).abs() < 1e-12);
        assert_eq!(c.chi, 0.0);
        let c = transform(20.0, 2.0, 14.0, &e);
        assert!((c.v - 25.0).abs() < 1e-12);
        assert!((c.vector()[0] - 22.0).abs() < 1e-12);
        assert!((c.vector()[1] - (625.0f64 - 484.0).sqrt()).abs() < 1e-12);
        // Course cone: |u_y| <= u_x tan(30 deg), along-track kept.
        let c = transform(15.0, 0.0, 15.0, &e);
        assert!((c.chi - 30f64.to_radians()).abs() < 1e-12);
        assert!((c.vector()[0] - 15.0).abs() < 1e-12);
        let v = c.vector();
        assert!((v[0].hypot(v[1]) - c.v).abs() < 1e-12);
    }
}
