//! Wind: a steady vector, Dryden turbulence (MIL-F-8785C, low altitude) and a 1-cosine discrete gust
//! (`docs/turbulence.md`). All act on the aircraft through the air-relative velocity
//! `v_air = v_body - R^T (w_steady + w_gust) - turbulence_body` (Beard & McLain section 4.4).
//!
//! Wind vectors are the velocity of the air mass in the runway frame: components along `x`, `y` and up
//! (a headwind on a runway-aligned approach is `wind_x < 0`).
//!
//! ## Turbulence discretisation
//! The Dryden shaping filters (MIL-F-8785C section 3.7, MIL-HDBK-1797; body axes, `a = V_a / L`)
//! `H_u = sigma_u sqrt(2 V/(pi L_u)) / (s + a_u)`,
//! `H_v,w = sigma sqrt(3 V/(pi L)) (s + a/sqrt 3) / (s + a)^2`
//! are discretised *exactly* for the internal step `T` (`docs/turbulence.md`, section 3), so standard
//! deviation and autocorrelation at the sample instants equal those of the continuous model for any
//! `T`:
//!
//! - `u`: first-order Gauss-Markov `z' = e^{-aT} z + sqrt(1 - e^{-2aT}) eta`, `u_g = sigma_u z`.
//! - `v`, `w`: the second-order shape is the cascade of two first-order stages `x1 = n/(s+a)`,
//!   `x2 = x1/(s+a)`, output `sigma sqrt(3a) (x1 - a(1 - 1/sqrt 3) x2)`. In coordinates scaled to unit
//!   stationary variance, `z1 = sqrt(2a) x1`, `z2 = 2 a^{3/2} x2` (stationary correlation `1/sqrt 2` for
//!   every `a`), the exact transition is `z1' = e^{-aT} z1`, `z2' = e^{-aT}(z2 + sqrt 2 aT z1)` and the
//!   exact process-noise covariance with `x = 2aT` is
//!   `[[g0, g1/sqrt 2], [g1/sqrt 2, g2]]`, `g_n(x) = 1 - e^{-x} sum_{k<=n} x^k/k!`, sampled through its
//!   Cholesky factor. The output is `sigma (sqrt(3/2) z1 - (sqrt 3 - 1)/2 z2)` (unit variance times sigma).
//!
//! The Dryden transfer functions, as printed, give variance `sigma^2 / pi` for unit-intensity white
//! noise; the scaling above gives variance `sigma^2` exactly, which is what the spectra specify. The
//! autocorrelations are `e^{-a tau}` (`u`) and `(1 - a tau/2) e^{-a tau}` (`v`, `w`): at the lag
//! `tau = L/V` they are `e^-1` and `e^-1 / 2`.
//!
//! Scales and intensities (MIL-F-8785C low altitude as in JSBSim `FGWinds.cpp`; `h` in ft clipped to
//! [10, 1000]): `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`, `sigma_w = 0.1 W20`,
//! `sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4`, `W20` = 15 / 30 / 45 kt for light / moderate
//! / severe. Above 1000 ft the 1000 ft values are used (the medium-altitude blend is not modelled).
//! The filters use the current airspeed, floored at 5 m/s (frozen-turbulence assumption).
//!
//! The scales follow the aircraft's height by default, so near the ground `L_w = h` shrinks towards its
//! 10 ft floor and the vertical gusts become fast (a = V/L_w of 4-6.6 rad/s at 3-5 m and 20 m/s), faster
//! than the TECS height loop can reject. The parameter `turb_h_ref > 0` freezes the scales at one height instead, as the book's
//! Table 4.1 rows do (the reproduction's common setup: the 50 m row).

use crate::kinematics::V3;
use fmi2_export::ClampOrNan;
use fmi2_export::rng::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

const FT: f64 = 0.3048;
const KT: f64 = 1852.0 / 3600.0;
/// Airspeed floor of the shaping filters, m/s.
pub const VA_FLOOR: f64 = 5.0;

/// Turbulence scales and intensities at one altitude.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct DrydenScales {
    /// m/s
    pub sigma_u: f64,
    pub sigma_v: f64,
    pub sigma_w: f64,
    /// m
    pub l_u: f64,
    pub l_v: f64,
    pub l_w: f64,
}

/// `W20` (wind speed at 20 ft) of intensity 0..=3 (none, light, moderate, severe), m/s.
pub fn w20(intensity: i32) -> f64 {
    match intensity {
        1 => 15.0 * KT,
        2 => 30.0 * KT,
        3 => 45.0 * KT,
        _ => 0.0,
    }
}

/// Turbulence intensity selector that derives `W20` from the mean wind instead of the table of
/// [`w20`] (MIL-F-8785C 3.7.3: at low altitude `sigma_w = 0.1 W20`, `W20` the wind speed at 20 ft).
pub const INTENSITY_FROM_WIND: i32 = 4;

/// MIL-F-8785C low-altitude scales at height `h` (m above the runway), intensity 0..=3.
pub fn low_altitude_scales(h: f64, intensity: i32) -> DrydenScales {
    low_altitude_scales_w20(h, w20(intensity))
}

/// MIL-F-8785C low-altitude scales at height `h` (m) for the wind speed `w20` at 20 ft (m/s).
pub fn low_altitude_scales_w20(h: f64, w20: f64) -> DrydenScales {
    let h_ft = (h / FT).clamp_or_nan(10.0, 1000.0);
    let base = 0.177 + 0.000823 * h_ft;
    // base^1.2 = base base^0.2 and base^0.4 = (base^0.2)^2 from one power.
    let p02 = (0.2 * base.ln()).exp();
    let p04 = p02 * p02;
    let l_uv = h_ft / (base * p02) * FT;
    let sigma_w = 0.1 * w20;
    let sigma_uv = sigma_w / p04;
    DrydenScales {
        sigma_u: sigma_uv,
        sigma_v: sigma_uv,
        sigma_w,
        l_u: l_uv,
        l_v: l_uv,
        l_w: h_ft * FT,
    }
}

/// Roughness length of MIL-F-8785C's wind-shear profile (3.7.3.3) for Category C (terminal) flight
/// phases, the landing: 0.15 ft, m. (Other phases use 2.0 ft.)
pub const Z0_CAT_C: f64 = 0.15 * FT;

/// A mean wind that blows from one direction with the speed `w20` at 20 ft (6.1 m), and optionally
/// MIL-F-8785C's logarithmic wind shear below and above it (3.7.3.3):
/// `u_w(h) = W20 ln(h / z0) / ln(20 ft / z0)`, `z0` = [`Z0_CAT_C`], `h` clipped to [`z0`, 1000 ft].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanWind {
    /// Wind speed at 20 ft, m/s (0: no mean wind).
    pub w20: f64,
    /// Direction the wind blows from, measured from the runway axis `x` towards `y`, rad
    /// (0: a headwind on a runway-aligned approach, pi/2: a crosswind from the right).
    pub from: f64,
    /// The logarithmic profile (false: `w20` at every height).
    pub shear: bool,
}

impl Default for MeanWind {
    /// No mean wind; when one is set it comes from the right with the shear profile.
    fn default() -> Self {
        MeanWind {
            w20: 0.0,
            from: std::f64::consts::FRAC_PI_2,
            shear: true,
        }
    }
}

impl MeanWind {
    /// Wind speed at height `h` (m above the runway), m/s.
    pub fn speed(&self, h: f64) -> f64 {
        if self.w20 == 0.0 {
            return 0.0;
        }
        if !self.shear {
            return self.w20;
        }
        let h = h.clamp_or_nan(Z0_CAT_C, 1000.0 * FT);
        self.w20 * (h / Z0_CAT_C).ln() / (20.0 * FT / Z0_CAT_C).ln()
    }

    /// Air velocity of the mean wind at height `h`, runway axes (x, y, down), m/s.
    pub fn ned(&self, h: f64) -> V3 {
        let u = self.speed(h);
        if u == 0.0 {
            return V3::zeros();
        }
        let (s, c) = self.from.sin_cos();
        V3::new(-u * c, -u * s, 0.0)
    }
}

/// Standard deviation of MIL-F-8785C's Dryden roll-rate gust `p_g` (rad/s): the integral over
/// `0 <= Omega < inf` of `Phi_p(Omega) = sigma_w^2 / L_w * 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2)`,
/// which is `sigma_w^2 * 0.8 pi^2 / (8 b L_w) * (pi L_w / (4 b))^(1/3)`; span `b` in m.
pub fn sigma_p(sigma_w: f64, l_w: f64, b: f64) -> f64 {
    sigma_w * (0.8 * PI * PI / (8.0 * b * l_w) * (PI * l_w / (4.0 * b)).cbrt()).sqrt()
}

/// `g_n(x) = 1 - e^{-x} sum_{k=0}^{n} x^k / k!`, accurate for small `x` (series `e^{-x} sum_{k>n}`).
pub fn g_n(n: u32, x: f64) -> f64 {
    if x > 0.5 {
        let mut term = 1.0;
        let mut s = 1.0;
        for k in 1..=n {
            term *= x / k as f64;
            s += term;
        }
        1.0 - (-x).exp() * s
    } else {
        // First term x^{n+1}/(n+1)!.
        let mut term = 1.0;
        for k in 1..=(n + 1) {
            term *= x / k as f64;
        }
        let mut s = 0.0;
        let mut k = n + 1;
        while k < n + 25 {
            s += term;
            k += 1;
            term *= x / k as f64;
        }
        (-x).exp() * s
    }
}

/// `[g_0(x), g_1(x), g_2(x)]` of [`g_n`] in one pass (the hot path of [`gm2_step`]): one exponential,
/// and for small `x` one shared series `S = sum_{k>=3} x^k/k!` (`g_2 = e^{-x} S`, `g_1 = e^{-x}(x^2/2 + S)`,
/// `g_0 = e^{-x}(x + x^2/2 + S)`), summed until the terms no longer change it. `e_mx` is `e^{-x}`.
/// Same values as [`g_n`] to rounding.
#[inline]
pub fn g_012(x: f64, e_mx: f64) -> [f64; 3] {
    if x > 0.5 {
        let s1 = 1.0 + x;
        let s2 = s1 + x * (x / 2.0);
        [1.0 - e_mx, 1.0 - e_mx * s1, 1.0 - e_mx * s2]
    } else {
        let h2 = x * (x / 2.0);
        let mut term = h2 * (x / 3.0);
        let mut sum = 0.0;
        let mut k = 3.0;
        // Terms shrink by x/k <= 1/6 at least; 25 terms as in g_n bound the loop.
        for _ in 0..25 {
            let next = sum + term;
            if next == sum {
                break;
            }
            sum = next;
            k += 1.0;
            term *= x / k;
        }
        [e_mx * (x + (h2 + sum)), e_mx * (h2 + sum), e_mx * sum]
    }
}

/// Exact one-step update of a unit-variance first-order Gauss-Markov state.
#[inline]
pub fn gm1_step(z: &mut f64, a: f64, dt: f64, eta: f64) {
    // 1 - e^{-2 a dt} = (1 - e^{-a dt}) (1 + e^{-a dt}), with 1 - e^{-a dt} from expm1 (no cancellation).
    let em1 = (-a * dt).exp_m1();
    let phi = 1.0 + em1;
    let q = (-em1 * (1.0 + phi)).max(0.0).sqrt();
    *z = phi * *z + q * eta;
}

/// Exact one-step update of the scaled second-order Dryden state (module docs).
#[inline]
pub fn gm2_step(z: &mut [f64; 2], a: f64, dt: f64, eta1: f64, eta2: f64) {
    let at = a * dt;
    let x = 2.0 * at;
    let e = (-at).exp();
    let [g0, g1, g2] = g_012(x, e * e);
    let l11 = g0.max(0.0).sqrt();
    let l21 = if l11 > 0.0 {
        g1 * FRAC_1_SQRT_2 / l11
    } else {
        0.0
    };
    let l22 = (g2 - l21 * l21).max(0.0).sqrt();
    let z1 = z[0];
    z[0] = e * z1 + l11 * eta1;
    z[1] = e * (z[1] + SQRT_2 * at * z1) + l21 * eta1 + l22 * eta2;
}

/// Output of the scaled second-order state, unit variance.
#[inline]
pub fn gm2_output(z: &[f64; 2]) -> f64 {
    (1.5f64).sqrt() * z[0] - 0.5 * (3f64.sqrt() - 1.0) * z[1]
}

/// The optional rotational gusts of MIL-F-8785C's Dryden form (3.7.2.2), for span `b`:
/// - `p_g = dw_g/dy` (the p-gust), its own first-order process with the corner `pi V / (4 b)` and the
///   deviation [`sigma_p`];
/// - `q_g = -dw_g/dx = -(s/V) / (1 + 4 b s / (pi V)) w_g` and `r_g = dv_g/dx = (s/V) / (1 + 3 b s / (pi V)) v_g`
///   (frozen turbulence: `d/dx = (1/V) d/dt`), the derivative of the linear gusts averaged over the
///   wing and the fuselage by the span-wise low-pass filters.
///
/// Signs follow Etkin (Dynamics of Atmospheric Flight, 1972, ch. 13): the aerodynamic forces see the
/// rates `p - p_g`, `q - q_g`, `r - r_g`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RotationalGusts {
    /// The p-gust on.
    pub p_gust: bool,
    /// The q- and r-gusts (span-wise filters) on.
    pub qr_gust: bool,
    /// Wing span, m.
    pub b: f64,
}

/// Dryden turbulence generator: state, seeded RNG and the last body-axis sample (held over a step).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Dryden {
    pub intensity: i32,
    /// Wind speed at 20 ft that sets the intensities, m/s.
    pub w20: f64,
    pub rot: RotationalGusts,
    z_p: f64,
    /// Span-wise low-passed `w_g` and `v_g` (states of the q- and r-gust filters), m/s.
    w_f: f64,
    v_f: f64,
    /// Body-axis rotational gusts `(p_g, q_g, r_g)` of the last update, rad/s.
    pub rates: V3,
    z_u: f64,
    z_v: [f64; 2],
    z_w: [f64; 2],
    rng: Rng,
    /// Body-axis turbulence velocity `(u_g, v_g, w_g)` of the last update, m/s.
    pub gust: V3,
    /// Scales used in the last update.
    pub scales: DrydenScales,
    /// Height at which the scales are evaluated, m; 0: the aircraft's current height.
    pub h_ref: f64,
}

impl Dryden {
    /// A generator with its filter states drawn from the stationary distribution (so statistics hold
    /// from t = 0), evaluated at height `h` (or at `h_ref` when it is > 0: scales frozen at one
    /// altitude, as in the book's Table 4.1 rows).
    ///
    /// `w20` is the wind speed at 20 ft that sets the intensity: the table's for intensity 1..=3, the
    /// mean wind's for [`INTENSITY_FROM_WIND`].
    pub fn new(
        seed: u64,
        intensity: i32,
        w20: f64,
        h: f64,
        h_ref: f64,
        rot: RotationalGusts,
    ) -> Self {
        let mut d = Dryden {
            intensity,
            w20,
            rot,
            h_ref,
            rng: Rng::new(seed),
            ..Default::default()
        };
        if intensity > 0 {
            d.z_u = d.rng.normal();
            for z in [&mut d.z_v, &mut d.z_w] {
                let (n1, n2) = (d.rng.normal(), d.rng.normal());
                z[0] = n1;
                z[1] = FRAC_1_SQRT_2 * n1 + FRAC_1_SQRT_2 * n2;
            }
            // Drawn only when on, so that the linear gusts of a seed do not change with the option.
            if rot.p_gust {
                d.z_p = d.rng.normal();
            }
            d.scales = low_altitude_scales_w20(d.scale_height(h), w20);
            d.gust = d.output();
            // The span-wise filters start at rest on the first sample (q_g = r_g = 0).
            d.w_f = d.gust[2];
            d.v_f = d.gust[1];
            d.rates = V3::new(d.p_output(), 0.0, 0.0);
        }
        d
    }

    fn p_output(&self) -> f64 {
        if !self.rot.p_gust {
            return 0.0;
        }
        sigma_p(self.scales.sigma_w, self.scales.l_w, self.rot.b) * self.z_p
    }

    /// The height the scales are evaluated at: `h_ref` when set, else the current height `h`.
    fn scale_height(&self, h: f64) -> f64 {
        if self.h_ref > 0.0 { self.h_ref } else { h }
    }

    fn output(&self) -> V3 {
        let s = &self.scales;
        V3::new(
            s.sigma_u * self.z_u,
            s.sigma_v * gm2_output(&self.z_v),
            s.sigma_w * gm2_output(&self.z_w),
        )
    }

    /// Advance by `dt` at airspeed `va` and height `h`; returns the new body-axis sample.
    pub fn step(&mut self, dt: f64, va: f64, h: f64) -> V3 {
        if self.intensity <= 0 {
            return V3::zeros();
        }
        self.scales = low_altitude_scales_w20(self.scale_height(h), self.w20);
        self.advance(dt, va);
        self.gust
    }

    /// Advance with the current scales kept (used by the statistics tests at a fixed altitude).
    pub fn advance(&mut self, dt: f64, va: f64) -> V3 {
        let v = va.max(VA_FLOOR);
        let s = self.scales;
        let eta = self.rng.normal();
        gm1_step(&mut self.z_u, v / s.l_u, dt, eta);
        let (e1, e2) = (self.rng.normal(), self.rng.normal());
        gm2_step(&mut self.z_v, v / s.l_v, dt, e1, e2);
        let (e1, e2) = (self.rng.normal(), self.rng.normal());
        gm2_step(&mut self.z_w, v / s.l_w, dt, e1, e2);
        self.gust = self.output();
        let b = self.rot.b;
        if self.rot.p_gust {
            let eta = self.rng.normal();
            gm1_step(&mut self.z_p, PI * v / (4.0 * b), dt, eta);
            self.rates[0] = self.p_output();
        }
        if self.rot.qr_gust {
            // (s/V) / (1 + tau s) = (1 - 1/(1 + tau s)) / (V tau): the sample minus its low-pass, with
            // the low-pass advanced exactly for an input held over the step.
            let (tau_q, tau_r) = (4.0 * b / (PI * v), 3.0 * b / (PI * v));
            let (kq, kr) = ((-dt / tau_q).exp(), (-dt / tau_r).exp());
            self.w_f = kq * self.w_f + (1.0 - kq) * self.gust[2];
            self.v_f = kr * self.v_f + (1.0 - kr) * self.gust[1];
            self.rates[1] = -(self.gust[2] - self.w_f) / (v * tau_q);
            self.rates[2] = (self.gust[1] - self.v_f) / (v * tau_r);
        }
        self.gust
    }
}

/// 1-cosine discrete gust with ramp-up, hold and ramp-down (MIL-F-8785C; JSBSim's time form,
/// `docs/turbulence.md`, section 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gust {
    /// Start time, s.
    pub t0: f64,
    /// Amplitude `V_m`, m/s (0 disables the gust).
    pub amp: f64,
    /// Direction of the air motion, from the runway axis towards `y`, rad (pi/2 = crosswind to the right).
    pub dir: f64,
    /// Ramp-up, hold and ramp-down durations, s.
    pub t_up: f64,
    pub t_hold: f64,
    pub t_down: f64,
}

impl Default for Gust {
    /// Off (amplitude 0); when switched on, the paper's Fig. 11 shape: a crosswind from 5 s, 2 s up,
    /// 3 s hold, 2 s down.
    fn default() -> Self {
        Gust {
            t0: 5.0,
            amp: 0.0,
            dir: std::f64::consts::FRAC_PI_2,
            t_up: 2.0,
            t_hold: 3.0,
            t_down: 2.0,
        }
    }
}

impl Gust {
    /// Gust speed at time `t`, m/s.
    pub fn magnitude(&self, t: f64) -> f64 {
        if self.amp == 0.0 {
            return 0.0;
        }
        let mut tau = t - self.t0;
        if tau < 0.0 {
            return 0.0;
        }
        if tau < self.t_up {
            return self.amp * 0.5 * (1.0 - (PI * tau / self.t_up).cos());
        }
        tau -= self.t_up;
        if tau < self.t_hold {
            return self.amp;
        }
        tau -= self.t_hold;
        if tau < self.t_down {
            return self.amp * 0.5 * (1.0 + (PI * tau / self.t_down).cos());
        }
        0.0
    }

    /// Gust velocity in NED at time `t`, m/s.
    #[inline]
    pub fn ned(&self, t: f64) -> V3 {
        let m = self.magnitude(t);
        if m == 0.0 {
            return V3::zeros();
        }
        V3::new(m * self.dir.cos(), m * self.dir.sin(), 0.0)
    }
}

/// The turbulence reference height and the 1-cosine gust's parameters in the Aircraft FMU's variable
/// table, declared after the ground-effect switch (`src/variables.rs` calls [`declare`], the
/// ground-effect switch and this in that order, so the value references are unchanged).
pub(crate) fn declare_gust(t: &mut fmi2_export::VarTable<crate::Aircraft>) {
    t.parameter(
        "turb_h_ref",
        "Height at which the Dryden scales and intensities are evaluated; 0: the aircraft's current \
        height (MIL-F-8785C low altitude, L_w = h)",
        fmi2_export::field!(p.turb_h_ref),
    )
    .unit("m")
    .range(0.0, 10000.0);
    t.parameter(
        "gust_t0",
        "Start time of the 1-cosine gust",
        fmi2_export::field!(p.gust.t0),
    )
    .unit("s")
    .range(0.0, 1e6);
    t.parameter(
        "gust_amp",
        "Amplitude of the 1-cosine gust (0 = off)",
        fmi2_export::field!(p.gust.amp),
    )
    .unit("m/s")
    .range(-50.0, 50.0);
    t.parameter(
        "gust_dir",
        "Direction of the gust air motion, from the runway axis towards y (pi/2: crosswind to the \
        right)",
        fmi2_export::field!(p.gust.dir),
    )
    .unit("rad")
    .range(-std::f64::consts::TAU, std::f64::consts::TAU);
    t.parameter(
        "gust_t_up",
        "Ramp-up duration of the gust",
        fmi2_export::field!(p.gust.t_up),
    )
    .unit("s")
    .min(0.0);
    t.parameter(
        "gust_t_hold",
        "Hold duration of the gust",
        fmi2_export::field!(p.gust.t_hold),
    )
    .unit("s")
    .min(0.0);
    t.parameter(
        "gust_t_down",
        "Ramp-down duration of the gust",
        fmi2_export::field!(p.gust.t_down),
    )
    .unit("s")
    .min(0.0);
}

/// The steady wind, mean wind and Dryden turbulence parameters in the Aircraft FMU's variable table
/// (`src/variables.rs` calls this at their place, then the ground-effect switch, then
/// [`declare_gust`], so the value references are unchanged).
pub(crate) fn declare(t: &mut fmi2_export::VarTable<crate::Aircraft>) {
    t.parameter(
        "wind_x",
        "Steady wind (air velocity) along the runway",
        fmi2_export::field!(p.wind_x),
    )
    .unit("m/s")
    .range(-50.0, 50.0);
    t.parameter(
        "wind_y",
        "Steady wind (air velocity) towards y",
        fmi2_export::field!(p.wind_y),
    )
    .unit("m/s")
    .range(-50.0, 50.0);
    t.parameter(
        "wind_h",
        "Steady wind (air velocity) upwards",
        fmi2_export::field!(p.wind_h),
    )
    .unit("m/s")
    .range(-50.0, 50.0);
    t.parameter(
        "turbulence",
        "Dryden turbulence (MIL-F-8785C low altitude): 0 none, 1 light, 2 moderate, 3 severe (W20 = \
        15, 30, 45 kt), 4 from the mean wind (W20 = wind_w20)",
        fmi2_export::field!(p.turbulence),
    )
    .int_range(0, INTENSITY_FROM_WIND);
    t.parameter(
        "wind_w20",
        "Mean wind speed at 20 ft (6.1 m), blowing from wind_from (MIL-F-8785C W20; 0 = none); \
        added to wind_x/y/h",
        fmi2_export::field!(p.mean_wind.w20),
    )
    .unit("m/s")
    .range(0.0, 30.0);
    t.parameter(
        "wind_from",
        "Direction the mean wind blows from, from the runway axis towards y (0: headwind, pi/2: \
        crosswind from the right)",
        fmi2_export::field!(p.mean_wind.from),
    )
    .unit("rad")
    .range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);
    t.parameter(
        "wind_shear",
        "Mean wind with MIL-F-8785C's logarithmic shear profile W20 ln(h/z0)/ln(20 ft/z0), z0 = \
        0.15 ft (Category C); false: W20 at every height",
        fmi2_export::field!(p.mean_wind.shear),
    );
    t.parameter(
        "turb_p_gust",
        "Dryden p-gust (roll-rate gust across the span, MIL-F-8785C)",
        fmi2_export::field!(p.turb_rot.p_gust),
    );
    t.parameter(
        "turb_qr_gust",
        "Dryden q- and r-gusts through the span-wise filters 1/(1 + 4bs/(pi V)) and 1/(1 + 3bs/(pi \
        V)) (MIL-F-8785C)",
        fmi2_export::field!(p.turb_rot.qr_gust),
    );
    t.parameter(
        "turb_seed",
        "Seed of the turbulence random sequence",
        fmi2_export::field!(p.turb_seed),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_follow_the_height_unless_a_reference_height_is_set() {
        let mut follow = Dryden::new(3, 1, w20(1), 50.0, 0.0, RotationalGusts::default());
        let mut frozen = Dryden::new(3, 1, w20(1), 50.0, 50.0, RotationalGusts::default());
        assert_eq!(follow.scales, low_altitude_scales(50.0, 1));
        assert_eq!(frozen.scales, low_altitude_scales(50.0, 1));
        follow.step(0.01, 20.0, 2.0);
        frozen.step(0.01, 20.0, 2.0);
        // 2 m is below the 10 ft floor: L_w = 3.048 m when following, 50 m when frozen.
        assert!(
            (follow.scales.l_w - 3.048).abs() < 1e-12,
            "{}",
            follow.scales.l_w
        );
        assert_eq!(frozen.scales, low_altitude_scales(50.0, 1));
    }

    #[test]
    fn low_altitude_scales_match_reference_check_values() {
        // `docs/turbulence.md`, section 2: at 50 m, L_u = 202 m, L_w = 50 m, light: sigma_w = 0.77,
        // sigma_u = 1.23 m/s.
        let s = low_altitude_scales(50.0, 1);
        assert!((s.l_u - 202.0).abs() < 1.0, "{}", s.l_u);
        assert!((s.l_w - 50.0).abs() < 1e-9);
        assert!((s.sigma_w - 0.772).abs() < 0.002);
        assert!((s.sigma_u - 1.23).abs() < 0.01);
        // At 10 m: L_u = 67 m, L_w = 10 m, sigma_u = 1.46 m/s.
        let s = low_altitude_scales(10.0, 1);
        assert!((s.l_u - 67.0).abs() < 1.0 && (s.l_w - 10.0).abs() < 1e-9);
        assert!((s.sigma_u - 1.46).abs() < 0.01);
        assert_eq!(low_altitude_scales(30.0, 0).sigma_u, 0.0);
        // Moderate and severe scale sigma by 2 and 3.
        let (l, m, sv) = (
            low_altitude_scales(30.0, 1),
            low_altitude_scales(30.0, 2),
            low_altitude_scales(30.0, 3),
        );
        assert!((m.sigma_w / l.sigma_w - 2.0).abs() < 1e-12);
        assert!((sv.sigma_u / l.sigma_u - 3.0).abs() < 1e-12);
    }

    #[test]
    fn g_n_series_and_direct_forms_agree() {
        for n in 0..3 {
            for &x in &[1e-6, 1e-3, 0.1, 0.49, 0.5, 0.51, 2.0, 10.0] {
                let direct = {
                    let mut term = 1.0;
                    let mut s = 1.0;
                    for k in 1..=n {
                        term *= x / k as f64;
                        s += term;
                    }
                    1.0 - (-x).exp() * s
                };
                let g = g_n(n, x);
                // The direct form loses digits for small x; compare relative where it is reliable.
                if x >= 0.1 {
                    assert!(
                        (g - direct).abs() <= 1e-12 * g.abs().max(1e-300) * 1e3,
                        "{n} {x}"
                    );
                }
                // Leading term x^{n+1}/(n+1)! for small x.
                if x <= 1e-3 {
                    let fact: f64 = (1..=(n + 1)).map(|k| k as f64).product();
                    let lead = x.powi(n as i32 + 1) / fact;
                    assert!((g / lead - 1.0).abs() < 2.0 * x, "{n} {x}");
                }
            }
        }
    }

    #[test]
    fn g_012_matches_g_n() {
        for &x in &[1e-9, 1e-6, 8e-4, 1e-3, 0.1, 0.49, 0.5, 0.51, 2.0, 10.0] {
            let g = g_012(x, (-x).exp());
            for (n, gn) in g.iter().enumerate() {
                let want = g_n(n as u32, x);
                assert!(
                    (gn - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
                    "{n} {x}: {gn} {want}"
                );
            }
        }
    }

    /// Long-run statistics of the discretised filters at a fixed airspeed and scale: standard deviations
    /// and the normalised autocorrelation at lag L/V against the continuous model, at a fine and at a
    /// coarse step (the discretisation is exact at any step).
    fn statistics(dt: f64, n: usize, seed: u64) -> ([f64; 3], [f64; 3]) {
        let mut d = Dryden::new(seed, 2, w20(2), 30.0, 0.0, RotationalGusts::default());
        let s = d.scales;
        let va = 20.0;
        let lags = [
            (s.l_u / va / dt).round() as usize,
            (s.l_v / va / dt).round() as usize,
            (s.l_w / va / dt).round() as usize,
        ];
        let maxlag = *lags.iter().max().unwrap();
        let mut ring = vec![[0.0f64; 3]; maxlag + 1];
        let (mut sum2, mut sumlag, mut cnt) = ([0.0f64; 3], [0.0f64; 3], [0usize; 3]);
        for k in 0..n {
            let g = d.advance(dt, va);
            ring[k % (maxlag + 1)] = g.into();
            for c in 0..3 {
                sum2[c] += g[c] * g[c];
                if k >= lags[c] {
                    let old = ring[(k - lags[c]) % (maxlag + 1)][c];
                    sumlag[c] += g[c] * old;
                    cnt[c] += 1;
                }
            }
        }
        let sig = [s.sigma_u, s.sigma_v, s.sigma_w];
        let mut std = [0.0; 3];
        let mut rho = [0.0; 3];
        for c in 0..3 {
            let var = sum2[c] / n as f64;
            std[c] = var.sqrt() / sig[c];
            rho[c] = sumlag[c] / cnt[c] as f64 / var;
        }
        (std, rho)
    }

    #[test]
    fn turbulence_statistics_match_the_continuous_model_at_fine_and_coarse_steps() {
        let e1 = (-1.0f64).exp();
        // Continuous model at lag L/V: u e^-1, v and w e^-1 / 2.
        let want_rho = [e1, 0.5 * e1, 0.5 * e1];
        // Fine step 10 ms over 1e5 s of turbulence (L_u/V = 7.6 s, so about 6500 correlation times).
        let (std, rho) = statistics(0.01, 10_000_000, 11);
        for c in 0..3 {
            assert!(
                (std[c] - 1.0).abs() < 0.05,
                "channel {c}: std/sigma = {}",
                std[c]
            );
            assert!(
                (rho[c] - want_rho[c]).abs() < 0.03,
                "channel {c}: rho = {}",
                rho[c]
            );
        }
        // Coarse step 0.25 s: exact discretisation keeps the same statistics.
        let (std, rho) = statistics(0.25, 2_000_000, 12);
        for c in 0..3 {
            assert!(
                (std[c] - 1.0).abs() < 0.05,
                "coarse channel {c}: {}",
                std[c]
            );
            assert!(
                (rho[c] - want_rho[c]).abs() < 0.03,
                "coarse channel {c}: {}",
                rho[c]
            );
        }
    }

    #[test]
    fn same_seed_same_sequence() {
        let mut a = Dryden::new(5, 3, w20(3), 20.0, 0.0, RotationalGusts::default());
        let mut b = Dryden::new(5, 3, w20(3), 20.0, 0.0, RotationalGusts::default());
        let mut c = Dryden::new(6, 3, w20(3), 20.0, 0.0, RotationalGusts::default());
        let mut differs = false;
        for _ in 0..1000 {
            let (ga, gb, gc) = (
                a.step(0.001, 20.0, 20.0),
                b.step(0.001, 20.0, 20.0),
                c.step(0.001, 20.0, 20.0),
            );
            assert_eq!(ga, gb);
            differs |= ga != gc;
        }
        assert!(differs);
    }

    #[test]
    fn one_minus_cosine_gust_profile() {
        let g = Gust {
            t0: 5.0,
            amp: 5.0,
            dir: std::f64::consts::FRAC_PI_2,
            t_up: 2.0,
            t_hold: 3.0,
            t_down: 2.0,
        };
        assert_eq!(g.magnitude(4.99), 0.0);
        assert!((g.magnitude(6.0) - 2.5).abs() < 1e-12);
        assert_eq!(g.magnitude(8.0), 5.0);
        assert!((g.magnitude(11.0) - 2.5).abs() < 1e-12);
        assert_eq!(g.magnitude(12.0), 0.0);
        let v = g.ned(8.0);
        assert!(v[0].abs() < 1e-12 && (v[1] - 5.0).abs() < 1e-12 && v[2] == 0.0);
    }

    #[test]
    fn mean_wind_follows_the_log_profile_of_mil_f_8785c() {
        let w = MeanWind {
            w20: 10.0,
            from: std::f64::consts::FRAC_PI_2,
            shear: true,
        };
        // W20 at 20 ft by definition; ln(2 m / 0.15 ft) / ln(20 ft / 0.15 ft) = 0.7722 at 2 m.
        assert!((w.speed(20.0 * FT) - 10.0).abs() < 1e-12);
        assert!((w.speed(2.0) - 7.722).abs() < 1e-3, "{}", w.speed(2.0));
        assert_eq!(w.speed(0.0), 0.0);
        assert_eq!(w.speed(-1.0), 0.0);
        // Above 1000 ft the 1000 ft value.
        assert_eq!(w.speed(1000.0), w.speed(1000.0 * FT));
        // From the right: the air moves towards -y.
        let v = w.ned(20.0 * FT);
        assert!(v[0].abs() < 1e-12 && (v[1] + 10.0).abs() < 1e-12 && v[2] == 0.0);
        let flat = MeanWind { shear: false, ..w };
        assert_eq!(flat.speed(0.5), 10.0);
        assert_eq!(MeanWind::default().ned(5.0), V3::zeros());
    }

    #[test]
    fn rotational_gusts_match_the_dryden_spectra() {
        // At 3 m (L_w on its 10 ft floor, close to the span): the regime of the landing.
        let rot = RotationalGusts {
            p_gust: true,
            qr_gust: true,
            b: 2.8956,
        };
        let (dt, va, n) = (0.002, 20.0, 2_000_000);
        let mut d = Dryden::new(11, 1, w20(1), 3.0, 0.0, rot);
        let s = d.scales;
        let mut sum2 = [0.0f64; 3];
        for _ in 0..n {
            d.advance(dt, va);
            for (acc, r) in sum2.iter_mut().zip(d.rates.iter()) {
                *acc += r * r;
            }
        }
        let std = sum2.map(|v| (v / n as f64).sqrt());
        // p: the closed form of the integral of Phi_p.
        let want_p = sigma_p(s.sigma_w, s.l_w, rot.b);
        assert!(
            (std[0] / want_p - 1.0).abs() < 0.03,
            "p {} {want_p}",
            std[0]
        );
        // q and r: the integral of (Omega^2 / (1 + (c b Omega / pi)^2)) Phi(Omega) by quadrature
        // (Omega = tan(theta) / L maps [0, inf) onto [0, pi/2)).
        let var = |l: f64, sigma: f64, cb: f64| {
            let m = 200_000;
            let mut acc = 0.0;
            for k in 0..m {
                let th = (k as f64 + 0.5) / m as f64 * 0.5 * PI;
                let x = th.tan();
                let om = x / l;
                let dom = (1.0 + x * x) / l * (0.5 * PI / m as f64);
                let phi =
                    sigma * sigma * l / PI * (1.0 + 3.0 * x * x) / ((1.0 + x * x) * (1.0 + x * x));
                acc += om * om / (1.0 + (cb * om / PI).powi(2)) * phi * dom;
            }
            acc
        };
        let want_q = var(s.l_w, s.sigma_w, 4.0 * rot.b).sqrt();
        let want_r = var(s.l_v, s.sigma_v, 3.0 * rot.b).sqrt();
        assert!(
            (std[1] / want_q - 1.0).abs() < 0.03,
            "q {} {want_q}",
            std[1]
        );
        assert!(
            (std[2] / want_r - 1.0).abs() < 0.03,
            "r {} {want_r}",
            std[2]
        );
        // Off: no rates, and the linear gusts of the seed are unchanged.
        let mut off = Dryden::new(11, 1, w20(1), 3.0, 0.0, RotationalGusts::default());
        let mut qr = Dryden::new(
            11,
            1,
            w20(1),
            3.0,
            0.0,
            RotationalGusts {
                p_gust: false,
                ..rot
            },
        );
        for _ in 0..100 {
            assert_eq!(off.advance(0.01, va), qr.advance(0.01, va));
            assert_eq!(off.rates, V3::zeros());
        }
    }
}
