//! Aerodynamic forces and moments of Beard & McLain chapter 4 (eqs. 4.18-4.20;
//! `docs/aircraft-model.md`, section 2) with linear stability derivatives, the stall blend of the lift
//! curve and the drag polar with `C_D_p`. Gravity and propulsion are added in [`crate::dynamics`].

use crate::kinematics::V3;
use fmi2_export::ClampOrNan;

use crate::params::Airframe;

/// Airspeed floor, m/s, for the rate non-dimensionalisation and for `beta`, so the divisions
/// stay defined at rest (`docs/aircraft-model.md`, section 2).
pub const VA_MIN: f64 = 1.0;

/// Air-relative flow angles and speed from the air-relative body velocity `(u_r, v_r, w_r)`.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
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
    /// `V_a^2` as summed from the components, m^2/s^2.
    pub v2: f64,
}

#[inline]
pub fn air_data(ur: f64, vr: f64, wr: f64) -> AirData {
    air_data_near(ur, vr, wr, None).0
}

/// Reference flow angles for [`air_data_near`] / [`air_data_series`] (a nearby, exactly evaluated
/// flow state).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AirRef {
    pub alpha: f64,
    pub beta: f64,
    pub ca: f64,
    pub sa: f64,
    /// `sin(beta)` of the reference.
    pub sb: f64,
    /// Taylor coefficients of `asin` about `sb`: `1/c`, `s/(2 c^3)`, `(1 + 2 s^2)/(6 c^5)`,
    /// `c = cos(beta)`.
    pub b1: f64,
    pub b2: f64,
    pub b3: f64,
}

impl AirRef {
    pub fn new(ad: AirData, sb: f64) -> Self {
        let ic = 1.0 / ((1.0 - sb) * (1.0 + sb)).max(1e-300).sqrt();
        let ic2 = ic * ic;
        AirRef {
            alpha: ad.alpha,
            beta: ad.beta,
            ca: ad.ca,
            sa: ad.sa,
            sb,
            b1: ic,
            b2: 0.5 * sb * ic2 * ic,
            b3: (1.0 + 2.0 * sb * sb) * ic2 * ic2 * ic / 6.0,
        }
    }
}

/// Speed, `cos/sin(alpha)` and `sin(beta)` from the components: `(AirData without angles, sin beta)`.
#[inline(always)]
fn air_speeds(ur: f64, vr: f64, wr: f64) -> (AirData, f64) {
    let rxz2 = ur * ur + wr * wr;
    let v2 = rxz2 + vr * vr;
    let va = v2.sqrt();
    let rxz = rxz2.sqrt();
    let (ca, sa) = if rxz > 0.0 {
        let k = 1.0 / rxz;
        (ur * k, wr * k)
    } else {
        (1.0, 0.0)
    };
    let inv_va = 1.0 / va.max(VA_MIN);
    let sb = (vr * inv_va).clamp_or_nan(-1.0, 1.0);
    let ad = AirData {
        va,
        inv_va,
        alpha: 0.0,
        beta: 0.0,
        ca,
        sa,
        v2,
    };
    (ad, sb)
}

/// [`air_data`] with the flow angles obtained from a nearby `reference` by Taylor series instead of
/// arc tangent and arc sine: within one internal step the angles move by about 1e-4 rad, and the
/// truncation errors are below 1e-18 rad.
/// - `alpha = alpha_r + asin(d)`, `d = sin(alpha - alpha_r) = (w_r cos(a_r) - u_r sin(a_r)) / |(u_r, w_r)|`,
///   series to `d^5` (valid when `|d| < 1e-3` and the angle difference is below 90 deg);
/// - `beta = asin(s)` expanded about `s_r` to third order (valid when `|s - s_r| < 1e-4`).
///
/// The arithmetic is arranged for short dependency chains (this is on the critical path of every RK4
/// stage). Returns the air data and `d`, or `None` when a series is not valid.
#[inline(always)]
pub fn air_data_series(ur: f64, vr: f64, wr: f64, r: &AirRef) -> Option<(AirData, f64)> {
    let rxz2 = ur * ur + wr * wr;
    let v2 = rxz2 + vr * vr;
    let va = v2.sqrt();
    let rxz = rxz2.sqrt();
    let k = 1.0 / rxz;
    let inv_va = 1.0 / va.max(VA_MIN);
    // sin and cos of (alpha - alpha_r), unnormalised, then normalised by the same 1/|(u_r, w_r)|.
    let d = (wr * r.ca - ur * r.sa) * k;
    let cos_d = ur * r.ca + wr * r.sa;
    let sb = vr * inv_va;
    let ds = sb - r.sb;
    if !(rxz > 0.0 && d.abs() < 1e-3 && cos_d > 0.0 && ds.abs() < 1e-4 && sb.abs() <= 1.0) {
        return None;
    }
    let d2 = d * d;
    let d_alpha = d + (d * d2) * (1.0 / 6.0 + 0.075 * d2);
    let ad = AirData {
        va,
        inv_va,
        alpha: r.alpha + d_alpha,
        beta: (r.beta + r.b1 * ds) + (ds * ds) * (r.b2 + r.b3 * ds),
        ca: ur * k,
        sa: wr * k,
        v2,
    };
    Some((ad, d))
}

/// [`air_data`], by [`air_data_series`] from `reference` when that is valid, else with the full
/// functions. Returns the air data and `sin(beta)`.
#[inline]
pub fn air_data_near(ur: f64, vr: f64, wr: f64, reference: Option<&AirRef>) -> (AirData, f64) {
    if let Some(r) = reference
        && let Some((ad, _)) = air_data_series(ur, vr, wr, r)
    {
        return (ad, (vr * ad.inv_va).clamp_or_nan(-1.0, 1.0));
    }
    let (mut ad, sb) = air_speeds(ur, vr, wr);
    ad.alpha = crate::fastmath::atan2(wr, ur);
    ad.beta = crate::fastmath::asin(sb);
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
    (V3::new(fx, fy, fz), V3::new(l, m, n))
}

/// Degree of [`SigmaSeries`].
pub const SIGMA_SERIES_DEGREE: usize = 6;
/// Range of [`SigmaSeries`]: `|M sin(alpha - alpha_ref)| <= SIGMA_SERIES_MAX`.
pub const SIGMA_SERIES_MAX: f64 = 0.01;

/// The stall blend [`stall_sigma`] as a Taylor polynomial in `d = sin(alpha - alpha_ref)` about a
/// reference angle, for the hot path: a polynomial has a much shorter dependency chain than an
/// exponential and a division, and `sigma` is on the critical path of every RK4 stage; taking it in `d`
/// (which [`air_data_series`] has first) rather than in `alpha - alpha_ref` shortens the chain further.
///
/// `sigma = s1 + s2 - s1 s2` with the logistic functions `s1 = 1 / (1 + e1)` of `z1 = M (alpha - alpha0)`
/// and `s2 = 1 / (1 + e2)` of `z2 = -M (alpha + alpha0)` (the two-exponential form of eq. 4.10). The
/// Taylor coefficients `a_k` of a logistic `L(z0 + eps)` follow from `L' = L (1 - L)`:
/// `a_0 = L`, `a_1 = L (1 - L)`, `(k + 1) a_{k+1} = a_k (1 - 2 L) - sum_{i=1}^{k-1} a_i a_{k-i}`
/// (with `1 - L` evaluated as the complementary fraction, no cancellation); the polynomial in
/// `delta = alpha - alpha_ref` is then composed with `delta = asin(d) = d + d^3/6 + 3 d^5/40 + ...`.
/// The logistic's nearest poles (`z = +- i pi`) are at least `pi` away from any real `z0`, so `|a_k|`
/// decays like `pi^-k`, and for `|M d| <= 0.01` the terms beyond `d^6` are of order 1e-18 in absolute
/// value: the polynomial equals `sigma` to rounding (`sigma` is in [0, 1] and enters the lift
/// coefficient as `sigma (C_flat - C_lin)`). Test `sigma_series_matches_stall_sigma` (reference angles
/// from -0.8 to 1.2 rad, through the blend).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SigmaSeries {
    pub c: [f64; SIGMA_SERIES_DEGREE + 1],
}

impl SigmaSeries {
    /// Coefficients at `alpha_ref`, rad.
    pub fn new(af: &Airframe, alpha_ref: f64) -> Self {
        const N: usize = SIGMA_SERIES_DEGREE + 1;
        // Logistic Taylor coefficients (in eps) from the value and its complement.
        fn logistic(l: f64, lc: f64) -> [f64; N] {
            let mut a = [0.0; N];
            a[0] = l;
            a[1] = l * lc;
            let one_m_2l = lc - l;
            for k in 1..N - 1 {
                let mut s = a[k] * one_m_2l;
                // Constant trip counts (unrolled): the terms with 1 <= i <= k - 1.
                for i in 1..N - 1 {
                    if i < k {
                        s -= a[i] * a[k - i];
                    }
                }
                a[k + 1] = s / (k + 1) as f64;
            }
            a
        }
        let m = af.m_blend;
        let e = (m * alpha_ref).exp();
        let k = af.exp_m_alpha0;
        // s1 = E / (E + K), complement K / (E + K); s2 = 1 / (1 + K E), complement K E / (1 + K E).
        let i1 = 1.0 / (e + k);
        let i2 = 1.0 / (1.0 + k * e);
        let a1 = logistic(e * i1, k * i1);
        let a2 = logistic(i2, k * e * i2);
        // Powers of +-M: d/d delta of z1 is M, of z2 is -M.
        let mut b1 = [0.0; N];
        let mut b2 = [0.0; N];
        let mut mk = 1.0;
        for i in 0..N {
            b1[i] = a1[i] * mk;
            b2[i] = if i % 2 == 0 { a2[i] * mk } else { -a2[i] * mk };
            mk *= m;
        }
        // sigma = s1 + s2 - s1 s2, truncated product.
        let mut cd = [0.0; N];
        for i in 0..N {
            let mut prod = 0.0;
            for j in 0..N {
                if j <= i {
                    prod += b1[j] * b2[i - j];
                }
            }
            cd[i] = b1[i] + b2[i] - prod;
        }
        // Compose with delta = asin(d) = d + d^3/6 + 3 d^5/40 + ...: to d^6, delta^2 = d^2 + d^4/3 +
        // 8 d^6/45, delta^3 = d^3 + d^5/2, delta^4 = d^4 + 2 d^6/3, delta^5 = d^5, delta^6 = d^6.
        let c = [
            cd[0],
            cd[1],
            cd[2],
            cd[3] + cd[1] / 6.0,
            cd[4] + cd[2] / 3.0,
            cd[5] + 0.5 * cd[3] + 0.075 * cd[1],
            cd[6] + (2.0 / 3.0) * cd[4] + (8.0 / 45.0) * cd[2],
        ];
        SigmaSeries { c }
    }

    /// `sigma(alpha_ref + asin(d))`, Estrin's scheme.
    #[inline(always)]
    pub fn eval(&self, d: f64) -> f64 {
        let c = &self.c;
        let d2 = d * d;
        let d4 = d2 * d2;
        let p01 = c[0] + c[1] * d;
        let p23 = c[2] + c[3] * d;
        let p45 = c[4] + c[5] * d;
        (p01 + d2 * p23) + d4 * (p45 + d2 * c[6])
    }
}

/// The aerodynamic model of [`aero_forces_moments`] rearranged for the hot path: the rate
/// non-dimensionalisation (`b/2`, `c/2`), the mass and the inertia matrix are folded into the
/// coefficients once at initialization, and the roll and yaw moments go straight into angular
/// accelerations through the inverse inertia (`Gamma_3`, `Gamma_4`, `Gamma_8`, `1/Jy` of Beard & McLain
/// p. 36). [`AeroModel::hold`] then folds the control-surface terms in once per internal step
/// ([`AeroHeld`]), so that an RK4 stage evaluates only the terms that depend on the flow state and the
/// body rates. The result equals [`aero_forces_moments`] followed by the inverse inertia up to rounding
/// (test `held_aero_model_equals_the_reference_form`).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AeroModel {
    /// `rho S / 2` and `rho S / (2 m)`.
    hrs: f64,
    hrs_m: f64,
    c_l_0: f64,
    c_l_alpha: f64,
    k_ind: f64,
    c_d_p: f64,
    c_l_delta_e: f64,
    c_d_delta_e: f64,
    /// `C_L_q c/2`, `C_D_q c/2`.
    clq: f64,
    cdq: f64,
    /// Side force: `C_Y_0`, `C_Y_delta_a`, `C_Y_delta_r`, `C_Y_beta`, `C_Y_p b/2`, `C_Y_r b/2`.
    cy0: f64,
    cy_da: f64,
    cy_dr: f64,
    cyb: f64,
    cyp: f64,
    cyr: f64,
    /// Roll acceleration `Gamma_3 l + Gamma_4 n` per `qbar S`: constant, per `delta_a`, `delta_r`,
    /// `beta`, and per `p`, `r` (times `1 / V_a`).
    p0: f64,
    p_da: f64,
    p_dr: f64,
    pb: f64,
    pp: f64,
    pr: f64,
    /// Yaw acceleration `Gamma_4 l + Gamma_8 n`, same layout.
    r0: f64,
    r_da: f64,
    r_dr: f64,
    rb: f64,
    rp: f64,
    rr: f64,
    /// Pitch acceleration `m / Jy`: constant, per `delta_e`, `alpha`, `q` (times `1 / V_a`).
    m0: f64,
    m_de: f64,
    ma: f64,
    mq: f64,
}

/// [`AeroModel`] at held control-surface positions (one internal step).
#[derive(Debug, Clone, Copy)]
pub struct AeroHeld<'a> {
    pub model: &'a AeroModel,
    /// `C_L_delta_e delta_e`, `C_D_p + C_D_delta_e delta_e`, side-force, roll, yaw and pitch constants.
    cl_held: f64,
    cd_held: f64,
    cy_held: f64,
    p_held: f64,
    r_held: f64,
    m_held: f64,
    /// Ground-effect factors on the linear lift and on the induced drag (1 in free air).
    k_lift: f64,
    k_ind_ge: f64,
}

/// Specific aerodynamic force (body axes, N/kg) and the angular acceleration of the aerodynamic moment
/// (body axes, rad/s^2). The force is affine in the stall blend: `f = f0 + sigma fs` (only the lift
/// depends on `sigma`); the caller adds `sigma fs` last, because `sigma` comes last.
#[derive(Debug, Clone, Copy, Default)]
pub struct AeroSpecific {
    pub f0: V3,
    pub fs: V3,
    pub w: V3,
}

impl AeroModel {
    pub fn new(af: &Airframe) -> Self {
        let (b, c) = (af.b, af.c);
        let hb = 0.5 * b;
        let hc = 0.5 * c;
        // Roll (g_l = Gamma_3, g_n = Gamma_4) or yaw (Gamma_4, Gamma_8) acceleration per qbar S of a
        // pair of roll / yaw moment coefficients.
        let ang = |g_l: f64, g_n: f64, c_ell: f64, c_n: f64| b * (g_l * c_ell + g_n * c_n);
        let kc = c * af.inv_jy;
        AeroModel {
            hrs: 0.5 * af.rho * af.s,
            hrs_m: 0.5 * af.rho * af.s * af.inv_mass,
            c_l_0: af.c_l_0,
            c_l_alpha: af.c_l_alpha,
            k_ind: af.k_induced,
            c_d_p: af.c_d_p,
            c_l_delta_e: af.c_l_delta_e,
            c_d_delta_e: af.c_d_delta_e,
            clq: af.c_l_q * hc,
            cdq: af.c_d_q * hc,
            cy0: af.c_y_0,
            cy_da: af.c_y_delta_a,
            cy_dr: af.c_y_delta_r,
            cyb: af.c_y_beta,
            cyp: af.c_y_p * hb,
            cyr: af.c_y_r * hb,
            p0: ang(af.g3, af.g4, af.c_ell_0, af.c_n_0),
            p_da: ang(af.g3, af.g4, af.c_ell_delta_a, af.c_n_delta_a),
            p_dr: ang(af.g3, af.g4, af.c_ell_delta_r, af.c_n_delta_r),
            pb: ang(af.g3, af.g4, af.c_ell_beta, af.c_n_beta),
            pp: hb * ang(af.g3, af.g4, af.c_ell_p, af.c_n_p),
            pr: hb * ang(af.g3, af.g4, af.c_ell_r, af.c_n_r),
            r0: ang(af.g4, af.g8, af.c_ell_0, af.c_n_0),
            r_da: ang(af.g4, af.g8, af.c_ell_delta_a, af.c_n_delta_a),
            r_dr: ang(af.g4, af.g8, af.c_ell_delta_r, af.c_n_delta_r),
            rb: ang(af.g4, af.g8, af.c_ell_beta, af.c_n_beta),
            rp: hb * ang(af.g4, af.g8, af.c_ell_p, af.c_n_p),
            rr: hb * ang(af.g4, af.g8, af.c_ell_r, af.c_n_r),
            m0: kc * af.c_m_0,
            m_de: kc * af.c_m_delta_e,
            ma: kc * af.c_m_alpha,
            mq: kc * hc * af.c_m_q,
        }
    }

    /// Fold the held control-surface deflections in (once per internal step).
    #[inline]
    pub fn hold(&self, s: &Surfaces) -> AeroHeld<'_> {
        self.hold_ge(s, &crate::ground_effect::GroundEffect::FREE_AIR)
    }

    /// [`AeroModel::hold`] with ground-effect factors for the step ([`crate::ground_effect`]).
    #[inline]
    pub fn hold_ge(&self, s: &Surfaces, ge: &crate::ground_effect::GroundEffect) -> AeroHeld<'_> {
        AeroHeld {
            k_lift: ge.k_lift,
            k_ind_ge: ge.k_induced,
            model: self,
            cl_held: self.c_l_delta_e * s.de,
            cd_held: self.c_d_p + self.c_d_delta_e * s.de,
            cy_held: self.cy0 + self.cy_da * s.da + self.cy_dr * s.dr,
            p_held: self.p0 + self.p_da * s.da + self.p_dr * s.dr,
            r_held: self.r0 + self.r_da * s.da + self.r_dr * s.dr,
            m_held: self.m0 + self.m_de * s.de,
        }
    }
}

impl AeroHeld<'_> {
    /// Evaluate at the flow state `ad` and body rates `p, q, r` (rad/s); the stall blend is applied by
    /// the caller (see [`AeroSpecific`]).
    #[inline(always)]
    pub fn eval(&self, ad: &AirData, p: f64, q: f64, r: f64) -> AeroSpecific {
        let m = self.model;
        let alpha = ad.alpha;
        let beta = ad.beta;
        let (ca, sa) = (ad.ca, ad.sa);
        // qbar S = rho S V^2 / 2, and qbar S / V_a for the rate terms (the rates are made
        // non-dimensional with 1 / max(V_a, VA_MIN), as in aero_forces_moments).
        let qs = m.hrs * ad.v2;
        let w = qs * ad.inv_va;
        let qs_m = m.hrs_m * ad.v2;
        let w_m = qs_m * ad.inv_va;
        // Lift coefficient (eq. 4.9): C_lin + sigma (C_flat - C_lin), plus the elevator term.
        let cl_lin = self.k_lift * (m.c_l_0 + m.c_l_alpha * alpha);
        let flat = 2.0 * alpha.signum() * sa * sa * ca;
        let c_l0 = cl_lin + self.cl_held;
        let c_ls = flat - cl_lin;
        let c_d = self.cd_held + self.k_ind_ge * m.k_ind * cl_lin * cl_lin;
        let lift_q = w_m * (m.clq * q);
        let lift0 = qs_m * c_l0 + lift_q;
        let lift_s = qs_m * c_ls;
        let drag = qs_m * c_d + w_m * (m.cdq * q);
        let fy = qs_m * (self.cy_held + m.cyb * beta) + w_m * (m.cyp * p + m.cyr * r);
        AeroSpecific {
            f0: V3::new(sa * lift0 - ca * drag, fy, -sa * drag - ca * lift0),
            fs: V3::new(sa * lift_s, 0.0, -ca * lift_s),
            w: V3::new(
                qs * (self.p_held + m.pb * beta) + w * (m.pp * p + m.pr * r),
                qs * (self.m_held + m.ma * alpha) + w * (m.mq * q),
                qs * (self.r_held + m.rb * beta) + w * (m.rp * p + m.rr * r),
            ),
        }
    }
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
    fn sigma_series_matches_stall_sigma() {
        let af = Airframe::aerosonde();
        let mut worst: f64 = 0.0;
        // Reference angles from the linear region through the blend to deep stall, both signs.
        for i in 0..=160 {
            let a_ref = -0.8 + 2.0 * i as f64 / 160.0;
            let ser = SigmaSeries::new(&af, a_ref);
            assert!(
                (ser.eval(0.0) - stall_sigma(&af, a_ref)).abs() < 3e-16,
                "{a_ref}"
            );
            for j in -10..=10 {
                let d = SIGMA_SERIES_MAX / af.m_blend * j as f64 / 10.0;
                let a = a_ref + d.asin();
                // The direct form is itself uncertain by its slope times the rounding of alpha.
                let h = 1e-6;
                let slope = (stall_sigma(&af, a + h) - stall_sigma(&af, a - h)) / (2.0 * h);
                let tol = 2.0 * slope.abs() * f64::EPSILON * a.abs().max(0.5);
                let err = (ser.eval(d) - stall_sigma(&af, a)).abs() - tol;
                worst = worst.max(err);
            }
        }
        // sigma is in [0, 1]; the lift uses sigma (C_flat - C_lin): absolute error is what counts.
        assert!(
            worst < 4e-16,
            "worst absolute error beyond rounding {worst:e}"
        );
    }

    #[test]
    fn held_aero_model_equals_the_reference_form() {
        let af = Airframe::aerosonde();
        let model = AeroModel::new(&af);
        let s = Surfaces {
            de: -0.21,
            da: 0.05,
            dr: -0.03,
        };
        let held = model.hold(&s);
        for &(u, v, w, p, q, r) in &[
            (20.0, 1.0, 2.0, 0.1, -0.2, 0.05),
            (15.0, -2.0, 6.0, -0.4, 0.3, -0.2),
            (0.5, 0.1, 0.2, 0.0, 0.1, 0.0),
        ] {
            let ad = air_data(u, v, w);
            let sigma = stall_sigma(&af, ad.alpha);
            let (f, m) = aero_forces_moments(&af, &ad, p, q, r, &s);
            let a = held.eval(&ad, p, q, r);
            let fs = [
                a.f0[0] + sigma * a.fs[0],
                a.f0[1] + sigma * a.fs[1],
                a.f0[2] + sigma * a.fs[2],
            ];
            let w_ref = [
                af.g3 * m[0] + af.g4 * m[2],
                m[1] / af.jy,
                af.g4 * m[0] + af.g8 * m[2],
            ];
            for i in 0..3 {
                let fr = f[i] / af.mass;
                assert!(
                    (fs[i] - fr).abs() <= 1e-14 * (1.0 + fr.abs()),
                    "f{i}: {} {fr}",
                    fs[i]
                );
                assert!(
                    (a.w[i] - w_ref[i]).abs() <= 1e-14 * (1.0 + w_ref[i].abs()),
                    "w{i}: {} {}",
                    a.w[i],
                    w_ref[i]
                );
            }
        }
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
