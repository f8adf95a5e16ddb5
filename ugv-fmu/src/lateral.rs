//! Lateral plant: kinematic single-track model referred to the centre of gravity (CommonRoad "KS"
//! with the slip angle of the CoG; Althoff et al., IEEE IV 2017; `docs/ground-vehicle-model.md`,
//! section 4), with an ideal rate-limited steering servo:
//!
//! ```text
//! x_dot = v cos(psi + beta),  y_dot = v sin(psi + beta),  psi_dot = v cos(beta) tan(delta) / l_wb
//! beta  = atan(l_r tan(delta) / l_wb),   delta_dot = sat((delta_cmd - delta)/dt, +-delta_dot_max)
//! ```
//!
//! Runway frame: `x` along the runway, `y` to the right, `h` up; heading psi and course
//! chi = psi + beta are measured from the runway axis towards +y, so a positive steering angle turns
//! the car towards +y.

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

use crate::params::Params;

/// Wrap an angle into (-pi, pi], rad.
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::PI;
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI { w + 2.0 * PI } else { w }
}

/// Slip angle of the centre of gravity for steering angle delta, rad.
pub fn slip_angle(p: &Params, delta: f64) -> f64 {
    slip_of_tan(p, delta.tan())
}

/// Slip angle from tan(delta) (the functions here share one tan per state), rad.
pub fn slip_of_tan(p: &Params, tan_delta: f64) -> f64 {
    (p.l_r * tan_delta / p.l_wb).atan()
}

/// Path curvature of the centre of gravity, cos(beta) tan(delta) / l_wb, 1/m.
pub fn curvature(p: &Params, delta: f64) -> f64 {
    let tan_delta = delta.tan();
    slip_of_tan(p, tan_delta).cos() * tan_delta / p.l_wb
}

/// Steering angle whose steady path curvature is `kappa` (exact inverse of [`curvature`]), rad.
/// With c = l_r / l_wb and k = l_wb kappa: tan(delta) = k / sqrt(1 - (c k)^2). Curvatures beyond the
/// kinematic maximum 1/l_r map to +-pi/2 (the caller clips to delta_max).
pub fn steering_for_curvature(p: &Params, kappa: f64) -> f64 {
    use std::f64::consts::FRAC_PI_2;
    let k = p.l_wb * kappa;
    let ck = p.l_r / p.l_wb * k;
    let den = 1.0 - ck * ck;
    if den <= 1e-12 {
        FRAC_PI_2.copysign(k)
    } else {
        (k / den.sqrt()).atan()
    }
}

/// Lateral (planar) state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LatState {
    /// Position of the centre of gravity (platform centre) along the runway, m.
    pub x: f64,
    /// Lateral position, right of the runway axis, m.
    pub y: f64,
    /// Heading (yaw) angle, rad, in (-pi, pi].
    pub psi: f64,
    /// Front-wheel steering angle, rad.
    pub delta: f64,
}

impl LatState {
    /// Course chi = psi + beta, rad, in (-pi, pi].
    pub fn course(&self, p: &Params) -> f64 {
        wrap_pi(self.psi + slip_angle(p, self.delta))
    }

    /// Advance by dt with the speed going from `v0` to `v1` (trapezoidal speed for the position,
    /// explicit Euler for the angles) and the steering command `delta_cmd` held.
    pub fn step(&mut self, p: &Params, v0: f64, v1: f64, delta_cmd: f64, dt: f64) {
        let tan_delta = self.delta.tan();
        self.step_with_slip(
            p,
            v0,
            v1,
            delta_cmd,
            dt,
            tan_delta,
            slip_of_tan(p, tan_delta),
        );
    }

    /// [`LatState::step`] given tan(delta) and the slip angle of the present delta (a caller that
    /// has them already saves the trigonometry; the same values, so the same bits).
    #[allow(clippy::too_many_arguments)]
    pub fn step_with_slip(
        &mut self,
        p: &Params,
        v0: f64,
        v1: f64,
        delta_cmd: f64,
        dt: f64,
        tan_delta: f64,
        beta: f64,
    ) {
        let v = 0.5 * (v0 + v1);
        // One tan and one atan for the slip angle and the curvature (the same values as
        // `slip_angle` and `curvature` give: the same operations in the same order).
        let chi = self.psi + beta;
        self.x += dt * v * chi.cos();
        self.y += dt * v * chi.sin();
        let kappa = beta.cos() * tan_delta / p.l_wb;
        self.psi = wrap_pi(self.psi + dt * v * kappa);
        // Ideal servo with a rate limit (CommonRoad: |v_delta| <= v_delta_max), then the angle limit.
        let max_change = p.delta_dot_max * dt;
        let d = (delta_cmd - self.delta).clamp_or_nan(-max_change, max_change);
        self.delta = (self.delta + d).clamp_or_nan(-p.delta_max, p.delta_max);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_is_into_half_open_interval() {
        assert_eq!(wrap_pi(PI), PI);
        assert!((wrap_pi(-PI) - PI).abs() < 1e-15);
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_pi(0.1 + 6.0 * PI) - 0.1).abs() < 1e-12);
        assert!(wrap_pi(1e12).abs() <= PI);
    }

    #[test]
    fn curvature_inverse_is_exact() {
        let p = Params::default();
        for kappa in [-0.3, -0.01, 0.0, 0.004, 0.2] {
            let d = steering_for_curvature(&p, kappa);
            assert!((curvature(&p, d) - kappa).abs() < 1e-12, "kappa {kappa}");
        }
    }

    #[test]
    fn constant_steering_drives_a_circle_of_the_kinematic_radius() {
        let p = Params::default();
        let delta = 0.05;
        let r = 1.0 / curvature(&p, delta);
        let mut s = LatState {
            delta,
            ..Default::default()
        };
        let v = 10.0;
        let dt = 1e-3;
        // One full circle.
        let n = (2.0 * PI * r / v / dt).round() as usize;
        let mut max_dev: f64 = 0.0;
        // Circle centre: to the right of the initial course direction.
        let beta = slip_angle(&p, delta);
        let (cx, cy) = (-r * beta.sin(), r * beta.cos());
        for _ in 0..n {
            s.step(&p, v, v, delta, dt);
            let dist = ((s.x - cx).powi(2) + (s.y - cy).powi(2)).sqrt();
            max_dev = max_dev.max((dist - r).abs());
        }
        // Euler drift of a 1 ms step on a 51 m radius, one lap: well below 5 cm.
        assert!(
            max_dev < 0.05,
            "max deviation {max_dev} m from radius {r} m"
        );
        assert!(
            s.x.abs() < 0.05 && s.y.abs() < 0.05,
            "back at start: {} {}",
            s.x,
            s.y
        );
    }
}
