//! Electric motor and propeller of McLain's addendum to Beard & McLain (`docs/aircraft-model.md`,
//! sections 1-2).
//!
//! The motor (speed constant `K_V = K_Q`, resistance `R`, no-load current `i0`) drives a propeller with
//! quadratic thrust and torque coefficients in the advance ratio. The rotor speed `Omega` solves
//! `a Omega^2 + b Omega + c = 0` with
//! `a = rho D^5 C_Q0 / (2 pi)^2`, `b = rho D^4 C_Q1 V_a / (2 pi) + K_Q^2 / R`,
//! `c = rho D^3 C_Q2 V_a^2 - K_Q V_in / R + K_Q i0`, `V_in = V_max delta_t`.
//! Since `b > 0`, a positive root exists exactly when `c < 0`; otherwise `Omega` is clamped at zero
//! (`docs/aircraft-model.md`, section 2: without it the model gives hundreds of newtons of negative
//! thrust). The root is computed in the cancellation-free form `Omega = -2c / (b + sqrt(b^2 - 4ac))`.
//!
//! Negative thrust is allowed: at `delta_t = 0` the propeller windmills (`T = -14.4 N` at 20 m/s). This
//! sets TECS's available sink rate (about 4 m/s at 20 m/s, `docs/aircraft-model.md`, section 3).
//!
//! Because thrust is quadratic in `Omega` and `Omega` fixes `V_in` in closed form, the inverse map
//! thrust -> throttle is closed form too ([`Propulsion::throttle_for_thrust`]); TECS uses it to turn its
//! thrust command in newtons into a throttle.

use crate::params::Airframe;
use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Propulsion coefficients precomputed from the airframe at initialization.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Propulsion {
    /// Torque: `Q = aq Omega^2 + bq V Omega + cq V^2`, N m.
    aq: f64,
    bq: f64,
    cq: f64,
    /// Thrust: `T = at Omega^2 + bt V Omega + ct V^2`, N.
    at: f64,
    bt: f64,
    ct: f64,
    /// Motor: `K_Q^2 / R`, `K_Q / R`, `K_Q i0`.
    kq2_r: f64,
    kq_r: f64,
    kq_i0: f64,
    v_max: f64,
    /// Reciprocals of constants used in divisions.
    inv_kq_r_vmax: f64,
    inv_2at: f64,
}

/// Result of the forward model.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PropOut {
    /// Thrust along body x, N.
    pub thrust: f64,
    /// Propeller torque on the airframe (subtracted from the roll moment), N m.
    pub torque: f64,
    /// Rotor speed, rad/s (>= 0).
    pub omega: f64,
}

impl Propulsion {
    pub fn new(af: &Airframe) -> Self {
        let (rho, d) = (af.rho, af.d_prop);
        let d2 = d * d;
        let d3 = d2 * d;
        let d4 = d3 * d;
        let d5 = d4 * d;
        Propulsion {
            aq: rho * d5 * af.c_q0 / (4.0 * PI * PI),
            bq: rho * d4 * af.c_q1 / (2.0 * PI),
            cq: rho * d3 * af.c_q2,
            at: rho * d4 * af.c_t0 / (4.0 * PI * PI),
            bt: rho * d3 * af.c_t1 / (2.0 * PI),
            ct: rho * d2 * af.c_t2,
            kq2_r: af.k_q * af.k_q / af.r_motor,
            kq_r: af.k_q / af.r_motor,
            kq_i0: af.k_q * af.i0,
            v_max: af.v_max,
            inv_kq_r_vmax: af.r_motor / (af.k_q * af.v_max),
            inv_2at: 2.0 * PI * PI / (rho * d4 * af.c_t0),
        }
    }

    /// Rotor speed at throttle `delta_t` and airspeed `va`, rad/s, clamped at zero.
    #[inline]
    pub fn omega(&self, delta_t: f64, va: f64) -> f64 {
        let a = self.aq;
        let b = self.bq * va + self.kq2_r;
        let c = self.cq * va * va - self.kq_r * self.v_max * delta_t + self.kq_i0;
        if c >= 0.0 {
            return 0.0;
        }
        -2.0 * c / (b + (b * b - 4.0 * a * c).sqrt())
    }

    #[inline]
    pub fn thrust_at(&self, omega: f64, va: f64) -> f64 {
        self.at * omega * omega + self.bt * va * omega + self.ct * va * va
    }

    #[inline]
    pub fn torque_at(&self, omega: f64, va: f64) -> f64 {
        self.aq * omega * omega + self.bq * va * omega + self.cq * va * va
    }

    /// The part of the rotor-speed equation's constant term that the throttle sets,
    /// `K_Q i0 - K_Q V_max delta_t / R` (constant while the throttle is held).
    #[inline]
    pub fn motor_term(&self, delta_t: f64) -> f64 {
        self.kq_i0 - self.kq_r * self.v_max * delta_t
    }

    /// [`Propulsion::forward`] with the held [`Propulsion::motor_term`] `c0` and `V_a^2` supplied (the RK4
    /// stages of one step share the throttle). Same result to rounding.
    #[inline(always)]
    pub fn forward_held(&self, c0: f64, va: f64, v2: f64) -> PropOut {
        let a = self.aq;
        let b = self.bq * va + self.kq2_r;
        let c = self.cq * v2 + c0;
        let omega = if c >= 0.0 {
            0.0
        } else {
            -2.0 * c / (b + (b * b - 4.0 * a * c).sqrt())
        };
        let vo = va * omega;
        let o2 = omega * omega;
        PropOut {
            thrust: self.at * o2 + self.bt * vo + self.ct * v2,
            torque: self.aq * o2 + self.bq * vo + self.cq * v2,
            omega,
        }
    }

    /// Forward model: thrust, torque and rotor speed.
    #[inline]
    pub fn forward(&self, delta_t: f64, va: f64) -> PropOut {
        let omega = self.omega(delta_t, va);
        PropOut {
            thrust: self.thrust_at(omega, va),
            torque: self.torque_at(omega, va),
            omega,
        }
    }

    /// Throttle (unclamped) that holds rotor speed `omega` at airspeed `va` (motor torque balance).
    #[inline]
    fn throttle_for_omega(&self, omega: f64, va: f64) -> f64 {
        (self.aq * omega * omega
            + (self.bq * va + self.kq2_r) * omega
            + self.cq * va * va
            + self.kq_i0)
            * self.inv_kq_r_vmax
    }

    /// Rotor speed of least thrust: thrust is `at O^2 + bt V O + ...` with `bt < 0`, so at airspeed it
    /// first dips (by `(bt V)^2 / 4 at`, about 1 N at 20 m/s) before it rises.
    #[inline]
    fn omega_min_thrust(&self, va: f64) -> f64 {
        (-self.bt * va * self.inv_2at).max(0.0)
    }

    /// Least and greatest thrust reachable with `delta_t` in [0, 1] at airspeed `va`, N.
    #[inline]
    pub fn thrust_limits(&self, va: f64) -> (f64, f64) {
        let t_max = self.thrust_at(self.omega(1.0, va), va);
        let om = self.omega_min_thrust(va);
        let t_min = if self.throttle_for_omega(om, va) >= 0.0 {
            self.thrust_at(om, va)
        } else {
            self.thrust_at(self.omega(0.0, va), va)
        };
        (t_min, t_max.max(t_min))
    }

    /// Closed-form inverse: the throttle in [0, 1] whose thrust at `va` is `thrust` (on the rising branch
    /// of thrust over rotor speed), clamped at the ends. Exact inverse of [`Propulsion::forward`] for every
    /// thrust between [`Propulsion::thrust_limits`].
    #[inline]
    pub fn throttle_for_thrust(&self, thrust: f64, va: f64) -> f64 {
        let om_min = self.omega_min_thrust(va);
        let t_dip = self.thrust_at(om_min, va);
        let omega = if thrust <= t_dip {
            om_min
        } else {
            // Larger root of at O^2 + bt V O + (ct V^2 - T) = 0 (no cancellation: -bt V >= 0).
            let bb = self.bt * va;
            let cc = self.ct * va * va - thrust;
            (-bb + (bb * bb - 4.0 * self.at * cc).max(0.0).sqrt()) * self.inv_2at
        };
        self.throttle_for_omega(omega, va).clamp_or_nan(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_throttle_thrust_matches_the_aircraft_model_note() {
        let p = Propulsion::new(&Airframe::aerosonde());
        // `docs/aircraft-model.md`, section 3: 84.6 N static, 50.1 N at 20 m/s, 37.8 N at 25 m/s.
        assert!((p.forward(1.0, 0.0).thrust - 84.6).abs() < 0.05);
        assert!((p.forward(1.0, 20.0).thrust - 50.1).abs() < 0.05);
        assert!((p.forward(1.0, 25.0).thrust - 37.8).abs() < 0.05);
        // Windmilling at zero throttle: -14.4 N at 20 m/s (`docs/aircraft-model.md`, section 2).
        assert!((p.forward(0.0, 20.0).thrust + 14.4).abs() < 0.05);
        // `docs/aircraft-model.md`, section 3: zero thrust needs delta_t = 0.53 at 20 m/s.
        assert!((p.throttle_for_thrust(0.0, 20.0) - 0.53).abs() < 0.01);
    }

    #[test]
    fn rotor_speed_is_never_negative() {
        let p = Propulsion::new(&Airframe::aerosonde());
        for &va in &[0.0, 5.0, 20.0, 40.0, 80.0] {
            for k in 0..=20 {
                let o = p.omega(k as f64 / 20.0, va);
                assert!(o >= 0.0 && o.is_finite());
            }
        }
        // Static, zero throttle: c = K_Q i0 > 0, so the rotor stands still.
        assert_eq!(p.omega(0.0, 0.0), 0.0);
    }

    #[test]
    fn inverse_thrust_map_round_trips() {
        let p = Propulsion::new(&Airframe::aerosonde());
        for &va in &[12.0, 17.0, 20.0, 23.0, 26.0, 30.0] {
            let (t_min, t_max) = p.thrust_limits(va);
            assert!(t_min < 0.0 && t_max > 20.0, "{va}: {t_min} {t_max}");
            for k in 0..=50 {
                let t = t_min + (t_max - t_min) * k as f64 / 50.0;
                let dt = p.throttle_for_thrust(t, va);
                assert!((0.0..=1.0).contains(&dt));
                let back = p.forward(dt, va).thrust;
                assert!((back - t).abs() < 1e-9, "va {va} T {t} -> {dt} -> {back}");
            }
            // Beyond the limits the throttle saturates.
            assert_eq!(p.throttle_for_thrust(t_max + 5.0, va), 1.0);
            assert!(
                (p.forward(p.throttle_for_thrust(t_min - 5.0, va), va).thrust - t_min).abs() < 1e-9
            );
        }
    }
}
