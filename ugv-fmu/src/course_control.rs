//! P course controller with a lateral-acceleration limit (paper section II-B: "a P-controller was
//! sufficient for accurate course control"; `docs/ground-vehicle-model.md`, section 5).
//!
//! ```text
//! a_y_cmd   = V_k K_chi wrap(chi_des - chi)                      (request; f_lat_est = m_g a_y_cmd)
//! a_y_sat   = sat(a_y_cmd, +-a_y_max)
//! delta_cmd = sat(delta(kappa = a_y_sat / V_k^2), +-delta_max)   (exact kinematic inverse)
//! ```
//!
//! The design note writes the controller as delta_cmd = K wrap(chi_cmd - chi), whose course time
//! constant l_wb/(v K) depends on the speed. Commanding the course rate K_chi wrap(chi_des - chi) and
//! inverting the kinematics gives chi_dot = K_chi (chi_des - chi), a first-order course response with
//! tau_chi = 1/K_chi at every speed (default 1 s, the design note's design point at 20 m/s), and a
//! lateral-force request m_g V K_chi (chi_des - chi) of exactly the form of the 2-D TDPA port's lateral
//! effort b V (chi_cmd - chi) (`docs/tdpa-reduced-study.md`, finding 5).

use crate::lateral;
use crate::params::Params;
use fmi2_export::ClampOrNan;

/// Speeds below this are treated as this speed when inverting the kinematics (no division by zero;
/// at such speeds the requested curvature is clipped by delta_max anyway), m/s.
pub const V_STEER_MIN: f64 = 0.1;

/// Lateral acceleration the course controller asks for at speed v, before the limit, m/s^2.
pub fn a_y_request(p: &Params, v: f64, chi: f64, chi_des: f64) -> f64 {
    v * p.k_chi * lateral::wrap_pi(chi_des - chi)
}

/// Exact slope of [`a_y_request`] with respect to chi_des (away from the wrap at +-pi), m/s^2/rad.
pub fn a_y_slope(p: &Params, v: f64) -> f64 {
    v * p.k_chi
}

/// Steering command for a lateral-acceleration request at speed v, after the a_y and delta limits, rad.
pub fn steering_command(p: &Params, v: f64, a_y_req: f64) -> f64 {
    let a = a_y_req.clamp_or_nan(-p.a_y_max, p.a_y_max);
    let vv = v.max(V_STEER_MIN);
    let kappa = a / (vv * vv);
    lateral::steering_for_curvature(p, kappa).clamp_or_nan(-p.delta_max, p.delta_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_wraps_the_error_the_short_way() {
        let p = Params::default();
        // From 170 deg to -170 deg is +20 deg, not -340 deg.
        let a = a_y_request(&p, 20.0, 170f64.to_radians(), (-170f64).to_radians());
        assert!((a - 20.0 * 20f64.to_radians()).abs() < 1e-12);
    }

    #[test]
    fn steering_respects_both_limits() {
        let p = Params::default();
        // 4 m/s^2 at 20 m/s: delta about l_wb a / v^2 = 0.0258 rad.
        let d = steering_command(&p, 20.0, 100.0);
        assert!((d - 0.02578).abs() < 1e-4, "{d}");
        assert!((crate::lateral::curvature(&p, d) * 400.0 - 4.0).abs() < 1e-9);
        // At walking speed the angle limit acts.
        assert_eq!(steering_command(&p, 0.5, 4.0), p.delta_max);
        assert_eq!(steering_command(&p, 0.0, -4.0), -p.delta_max);
    }
}
