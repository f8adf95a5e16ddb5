//! Aerodynamic forces and moments of Beard & McLain chapter 4 (eqs. 4.18-4.20, reference note 1.3) with
//! linear stability derivatives, the stall blend of the lift curve and the drag polar with `C_D_p`.
//! Gravity and propulsion are added in [`crate::dynamics`].

use crate::kinematics::V3;

use crate::params::Airframe;

/// Airspeed floor, m/s, for the rate non-dimensionalisation and for `beta` (reference 1.3 "protect
/// divisions").
pub const VA_MIN: f64 = 1.0;

/// Air-relative flow angles and speed from the air-relative body velocity `(u_r, v_r, w_r)`.
#[derive(Debug, Clone, Copy, Default)]
pub struct AirData {
    /// Airspeed, m/s, and `1 / max(V_a, VA_MIN)`.
    pub va: f64,
    pub inv_va: f64,
    /// Angle of attack `atan2(w_r, u_r)`, rad.
    pub alpha: f64,
    /// Sideslip `asin(v_r / V_a)`, rad.
    pub beta: f64,
    /// `cos(alpha)`, `sin(alpha)` from the components (no trigonometric call).
    pub ca: f64,
    pub sa: f64,
}

#[inline]
pub fn air_data(ur: f64, vr: f64, wr: f64) -> AirData {
    air_data_near(ur, vr, wr, None).0
}

/// Reference flow angles of the first RK4 stage of a step, for [`air_data_near`].
#[derive(Debug, Clone, Copy, Default)]
pub struct AirRef {
    pub ad: AirData,
    /// `sin(beta)` and `1 / cos(beta)` of the reference.
    pub sb: f64,
    pub inv_cb: f64,
}

impl AirRef {
    pub fn new(ad: AirData, sb: f64) -> Self {
        AirRef {
            ad,
            sb,
            inv_cb: 1.0 / ((1.0 - sb) * (1.0 + sb)).max(1e-300).sqrt(),
        }
    }
}

/// [`air_data`], with the flow angles of the later RK4 stages obtained from the first stage's
/// (`reference`) by Taylor series instead of arc tangent and arc sine: within one internal step the
/// angles move by about 1e-4 rad, and the truncation errors are below 1e-18 rad.
/// - `alpha = alpha_r + asin(d)`, `d = sin(alpha - alpha_r) = sin(a) cos(a_r) - cos(a) sin(a_r)`, series
///   to `d^5` (used when `|d| < 1e-3` and the angle difference is below 90 deg);
/// - `beta = asin(s)` expanded about `s_r` to third order (used when `|s - s_r| < 1e-4`).
///
/// Otherwise the full functions are evaluated. Returns the air data and `sin(beta)`.
#[inline]
pub fn air_data_near(ur: f64, vr: f64, wr: f64, reference: Option<&AirRef>) -> (AirData, f64) {
    let rxz2 = ur * ur + wr * wr;
    let va = (rxz2 + vr * vr).sqrt();
    let rxz = rxz2.sqrt();
    let (ca, sa) = if rxz > 0.0 {
        let k = 1.0 / rxz;
        (ur * k, wr * k)
    } else {
        (1.0, 0.0)
    };
    let inv_va = 1.0 / va.max(VA_MIN);
    let sb = (vr * inv_va).clamp(-1.0, 1.0);
    let mut alpha = None;
    let mut beta = None;
    if let Some(r) = reference {
        let d = sa * r.ad.ca - ca * r.ad.sa;
        if d.abs() < 1e-3 && ca * r.ad.ca + sa * r.ad.sa > 0.0 {
            let d2 = d * d;
            alpha = Some(r.ad.alpha + d * (1.0 + d2 * (1.0 / 6.0 + d2 * 0.075)));
        }
        let ds = sb - r.sb;
        if ds.abs() < 1e-4 {
            let ic = r.inv_cb;
            let ic2 = ic * ic;
            let s = r.sb;
            beta = Some(
                r.ad.beta
                    + ic * ds
                        * (1.0 + ds * (0.5 * s * ic2 + ds * (1.0 + 2.0 * s * s) * ic2 * ic2 / 6.0)),
            );
        }
    }
    let ad = AirData {
        va,
        inv_va,
        alpha: alpha.unwrap_or_else(|| crate::fastmath::atan2(wr, ur)),
        beta: beta.unwrap_or_else(|| crate::fastmath::asin(sb)),
        ca,
        sa,
    };
    (ad, sb)
}

/// Stall blend `sigma(alpha)` (Beard & McLain eq. 4.10)
/// `(1 + e1 + e2) / ((1 + e1)(1 + e2))`, `e1 = e^{-M(a - a0)}`, `e2 = e^{M(a + a0)}`, computed with one
/// exponential and one division: with `E = e^{M a}`, `K = e^{M a0}` (precomputed), `e1 = K/E`, `e2 = K E`,
/// and multiplying through by `E`: `sigma = (E + K + K E^2) / ((E + K)(1 + K E))`. For `|alpha| <= pi`
/// nothing overflows (`K E^2 <= e^{338}`).
#[inline]
pub fn stall_sigma(af: &Airframe, alpha: f64) -> f64 {
    let e = (af.m_blend * alpha).exp();
    let k = af.exp_m_alpha0;
    (e + k + k * e * e) / ((e + k) * (1.0 + k * e))
}

/// Lift coefficient of the wing with the flat-plate blend beyond the stall (eq. 4.9).
#[inline]
pub fn c_l_of_alpha(af: &Airframe, alpha: f64) -> f64 {
    let sigma = stall_sigma(af, alpha);
    let sa = alpha.sin();
    let flat = 2.0 * alpha.signum() * sa * sa * alpha.cos();
    (1.0 - sigma) * (af.c_l_0 + af.c_l_alpha * alpha) + sigma * flat
}

/// Same as [`c_l_of_alpha`] with `sin/cos(alpha)` supplied (the hot path has them from the velocity).
#[inline]
fn c_l_fast(af: &Airframe, alpha: f64, sa: f64, ca: f64) -> f64 {
    let sigma = stall_sigma(af, alpha);
    let flat = 2.0 * alpha.signum() * sa * sa * ca;
    (1.0 - sigma) * (af.c_l_0 + af.c_l_alpha * alpha) + sigma * flat
}

/// Drag polar (eq. 4.11): `C_D_p + (C_L0 + C_La alpha)^2 / (pi e AR)`.
#[inline]
pub fn c_d_of_alpha(af: &Airframe, alpha: f64) -> f64 {
    let cl = af.c_l_0 + af.c_l_alpha * alpha;
    af.c_d_p + af.k_induced * cl * cl
}

/// Control-surface deflections, rad (positive elevator = trailing edge down).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Surfaces {
    pub de: f64,
    pub da: f64,
    pub dr: f64,
}

/// Aerodynamic force (body axes, N) and moment (body axes, N m), gravity and propeller excluded.
#[inline]
pub fn aero_forces_moments(
    af: &Airframe,
    ad: &AirData,
    p: f64,
    q: f64,
    r: f64,
    s: &Surfaces,
) -> (V3, V3) {
    let va = ad.va;
    let qbar_s = 0.5 * af.rho * va * va * af.s;
    let inv_2va = 0.5 * ad.inv_va;
    let (qn, pn, rn) = (q * af.c * inv_2va, p * af.b * inv_2va, r * af.b * inv_2va);
    let alpha = ad.alpha;
    let beta = ad.beta;
    let f_lift =
        qbar_s * (c_l_fast(af, alpha, ad.sa, ad.ca) + af.c_l_q * qn + af.c_l_delta_e * s.de);
    let f_drag = qbar_s * (c_d_of_alpha(af, alpha) + af.c_d_q * qn + af.c_d_delta_e * s.de);
    let fx = -ad.ca * f_drag + ad.sa * f_lift;
    let fz = -ad.sa * f_drag - ad.ca * f_lift;
    let fy = qbar_s
        * (af.c_y_0
            + af.c_y_beta * beta
            + af.c_y_p * pn
            + af.c_y_r * rn
            + af.c_y_delta_a * s.da
            + af.c_y_delta_r * s.dr);
    let l = qbar_s
        * af.b
        * (af.c_ell_0
            + af.c_ell_beta * beta
            + af.c_ell_p * pn
            + af.c_ell_r * rn
            + af.c_ell_delta_a * s.da
            + af.c_ell_delta_r * s.dr);
    let m =
        qbar_s * af.c * (af.c_m_0 + af.c_m_alpha * alpha + af.c_m_q * qn + af.c_m_delta_e * s.de);
    let n = qbar_s
        * af.b
        * (af.c_n_0
            + af.c_n_beta * beta
            + af.c_n_p * pn
            + af.c_n_r * rn
            + af.c_n_delta_a * s.da
            + af.c_n_delta_r * s.dr);
    ([fx, fy, fz], [l, m, n])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stall_blend_matches_the_two_exponential_form_and_is_symmetric() {
        let af = Airframe::aerosonde();
        for &a in &[-3.0, -0.6, -0.47, -0.1, 0.0, 0.1, 0.3, 0.47, 0.8, 3.1] {
            let m = af.m_blend;
            let a0 = af.alpha0;
            let e1 = (-m * (a - a0)).exp();
            let e2 = (m * (a + a0)).exp();
            let direct = (1.0 + e1 + e2) / ((1.0 + e1) * (1.0 + e2));
            let s = stall_sigma(&af, a);
            assert!(
                (s - direct).abs() < 1e-12 * direct.max(1e-300) + 1e-15,
                "{a}"
            );
            assert!((s - stall_sigma(&af, -a)).abs() < 1e-12);
            assert!((0.0..=1.0).contains(&s));
        }
        // Linear region: sigma ~ 1e-10 at 0, one half at the blend centre.
        assert!(stall_sigma(&af, 0.0) < 1e-9);
        assert!((stall_sigma(&af, af.alpha0) - 0.5).abs() < 1e-9);
    }

    #[test]
    fn near_air_data_equals_full_air_data() {
        let (r, sb) = air_data_near(20.0, 1.0, 2.0, None);
        let aref = AirRef::new(r, sb);
        for &(du, dv, dw) in &[(0.0, 0.0, 0.0), (1e-3, -2e-4, 3e-3), (-2e-3, 1e-3, -1e-3)] {
            let (n, _) = air_data_near(20.0 + du, 1.0 + dv, 2.0 + dw, Some(&aref));
            let f = air_data(20.0 + du, 1.0 + dv, 2.0 + dw);
            assert!((n.alpha - f.alpha).abs() < 1e-16, "{}", n.alpha - f.alpha);
            assert!((n.beta - f.beta).abs() < 1e-16, "{}", n.beta - f.beta);
            assert!((n.alpha - (2.0 + dw).atan2(20.0 + du)).abs() < 1e-15);
        }
    }

    #[test]
    fn linear_region_coefficients() {
        let af = Airframe::aerosonde();
        let a = 0.08;
        assert!((c_l_of_alpha(&af, a) - (0.23 + 5.61 * a)).abs() < 1e-8);
        let cl = 0.23 + 5.61 * a;
        let ar = af.b * af.b / af.s;
        let want = 0.043 + cl * cl / (std::f64::consts::PI * 0.9 * ar);
        assert!((c_d_of_alpha(&af, a) - want).abs() < 1e-15);
    }

    #[test]
    fn forces_in_body_axes_for_level_flow() {
        // alpha = beta = 0 at 20 m/s: fx = -drag, fz = -lift.
        let af = Airframe::aerosonde();
        let ad = air_data(20.0, 0.0, 0.0);
        assert_eq!(ad.alpha, 0.0);
        assert_eq!(ad.beta, 0.0);
        let (f, m) = aero_forces_moments(&af, &ad, 0.0, 0.0, 0.0, &Surfaces::default());
        let qs = 0.5 * af.rho * 400.0 * af.s;
        assert!((f[0] + qs * c_d_of_alpha(&af, 0.0)).abs() < 1e-9);
        assert!((f[2] + qs * c_l_of_alpha(&af, 0.0)).abs() < 1e-9);
        assert!(f[1].abs() < 1e-12 && m[0].abs() < 1e-12 && m[2].abs() < 1e-12);
        assert!((m[1] - qs * af.c * af.c_m_0).abs() < 1e-9);
    }
}
