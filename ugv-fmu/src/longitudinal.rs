//! Longitudinal plant: point-mass road-load model with a power- and traction-limited drive, a braking
//! limit and a first-order powertrain/brake lag (`docs/ground-vehicle-model.md`, section 2, standard
//! road-load physics):
//!
//! ```text
//! m_g v_dot = F_x - 0.5 rho C_d A v^2 - C_rr m_g g                 (flat road, no wind)
//! F_x_dot   = (sat(F_cmd) - F_x) / tau_drive,  sat to [-m_g a_brake, F_max(v)]
//! F_max(v)  = min(mu k_drive m_g g, P_max / max(v, 1 m/s))
//! ```
//!
//! The car does not reverse: the speed is bounded below by 0, and at standstill the brakes and the
//! rolling resistance hold it (they are reaction forces there, not driving ones).

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

use crate::params::{G, Params};

/// Below this speed the power limit is evaluated at this speed (P/v is unbounded at rest), m/s.
pub const V_POWER_MIN: f64 = 1.0;

/// Aerodynamic drag 0.5 rho C_d A v |v|, N.
pub fn aero_drag(p: &Params, v: f64) -> f64 {
    0.5 * p.rho * p.cd_a * v * v.abs()
}

/// Rolling resistance C_rr m_g g, N (magnitude; it opposes the motion).
pub fn rolling_resistance(p: &Params) -> f64 {
    p.c_rr * p.m_g * G
}

/// Road load at a moving speed v > 0 (drag plus rolling resistance), N. This is also the speed
/// controller's feed-forward F_ff(v) (`docs/ground-vehicle-model.md` section 3, evaluated at the
/// measured speed, see speed_control.rs).
pub fn road_load(p: &Params, v: f64) -> f64 {
    aero_drag(p, v) + rolling_resistance(p)
}

/// Largest drive force at speed v: traction limit mu k_drive m_g g or power limit P_max / v, N.
pub fn f_drive_max(p: &Params, v: f64) -> f64 {
    let traction = p.mu * p.k_drive * p.m_g * G;
    let power = p.p_max / v.max(V_POWER_MIN);
    traction.min(power)
}

/// Largest braking force m_g a_brake, N (the force limit is -f_brake_max).
pub fn f_brake_max(p: &Params) -> f64 {
    p.m_g * p.a_brake
}

/// The actuator limits: a force request clipped to [-m_g a_brake, F_max(v)], N.
pub fn saturate(p: &Params, v: f64, f: f64) -> f64 {
    f.clamp_or_nan(-f_brake_max(p), f_drive_max(p, v))
}

/// Longitudinal acceleration for the applied force `f_x` at speed `v`, m/s^2. At standstill the car
/// only moves off when the drive force exceeds the rolling resistance; a braking force holds it.
pub fn accel(p: &Params, v: f64, f_x: f64) -> f64 {
    if v > 0.0 {
        (f_x - road_load(p, v)) / p.m_g
    } else {
        let roll = rolling_resistance(p);
        if f_x > roll {
            (f_x - roll) / p.m_g
        } else {
            0.0
        }
    }
}

/// Longitudinal state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LongState {
    /// Ground speed (speed of the centre of gravity), m/s, >= 0.
    pub v: f64,
    /// Applied drive force (after lag and limits), N; negative = braking.
    pub f_x: f64,
}

impl LongState {
    /// Steady state at speed v: the drive force equals the road load.
    pub fn steady(p: &Params, v: f64) -> Self {
        let v = v.max(0.0);
        let f_x = if v > 0.0 { road_load(p, v) } else { 0.0 };
        LongState { v, f_x }
    }

    /// Advance by `dt` with the saturated force request `f_sat` held. Explicit Euler for the speed
    /// (dt = 1 ms against time constants >= 0.3 s), the exact zero-order-hold solution for the lag.
    /// The lag output is clipped again to the limits at the new speed, so that the power limit
    /// P_max / v holds at every instant (an engine cannot deliver more power while the lag catches up).
    pub fn step(&mut self, p: &Params, f_sat: f64, dt: f64) {
        let a = accel(p, self.v, self.f_x);
        let v_new = (self.v + dt * a).max(0.0);
        let alpha = 1.0 - (-dt / p.tau_drive).exp();
        let f_new = self.f_x + alpha * (f_sat - self.f_x);
        self.v = v_new;
        self.f_x = saturate(p, v_new, f_new);
    }

    /// Acceleration at this state, m/s^2.
    pub fn accel(&self, p: &Params) -> f64 {
        accel(p, self.v, self.f_x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn road_load_at_20_mps_matches_reference() {
        // docs/ground-vehicle-model.md, section 2: about 294 N aerodynamic plus 194 N rolling at
        // 20 m/s, 490 N in total.
        let p = Params::default();
        assert!((aero_drag(&p, 20.0) - 294.0).abs() < 0.5);
        assert!((rolling_resistance(&p) - 194.2).abs() < 0.1);
        assert!((road_load(&p, 20.0) - 488.2).abs() < 0.5);
    }

    #[test]
    fn drive_limit_is_power_above_traction_speed() {
        let p = Params::default();
        // docs/ground-vehicle-model.md, section 2: F_max 5 kN at 20 m/s.
        assert!((f_drive_max(&p, 20.0) - 5000.0).abs() < 1e-9);
        // Traction limit 1.0 * 0.5 * 1650 * 9.81 = 8093 N below P/F = 12.36 m/s.
        assert!((f_drive_max(&p, 5.0) - 8093.25).abs() < 0.01);
        assert!((f_drive_max(&p, 0.0) - 8093.25).abs() < 0.01);
        assert_eq!(saturate(&p, 20.0, 1e6), 5000.0);
        assert_eq!(saturate(&p, 20.0, -1e6), -9900.0);
    }

    #[test]
    fn standstill_is_held_by_brakes_and_rolling_resistance() {
        let p = Params::default();
        let mut s = LongState {
            v: 0.0,
            f_x: -5000.0,
        };
        for _ in 0..1000 {
            s.step(&p, -5000.0, 1e-3);
        }
        assert_eq!(s.v, 0.0);
        assert_eq!(accel(&p, 0.0, 100.0), 0.0);
        assert!(accel(&p, 0.0, 1194.2) > 0.6 - 1e-3);
    }

    #[test]
    fn steady_state_holds_speed() {
        let p = Params::default();
        let mut s = LongState::steady(&p, 20.0);
        let f = s.f_x;
        for _ in 0..10_000 {
            s.step(&p, f, 1e-3);
        }
        assert!((s.v - 20.0).abs() < 1e-9);
    }
}
