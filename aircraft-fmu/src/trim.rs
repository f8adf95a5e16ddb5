//! Trim of the airframe model (`docs/aircraft-model.md`, section 3).
//!
//! 1. [`TrimTable`]: wings-level, unaccelerated *level* trim (`gamma = 0`, `beta = 0`, no rates) as a
//!    function of airspeed, tabulated at initialization every 0.25 m/s from 10 to 50 m/s and
//!    interpolated linearly (error below 1e-3 N in thrust). For a trial `alpha` the elevator follows from
//!    zero pitching moment, `alpha` is found by bisection on the body-z force balance and the thrust
//!    follows from the body-x balance. TECS uses it for its thrust feed-forward `T_trim(V_a)` (also the
//!    `T_trim` output), its pitch feed-forward `alpha_trim` and the elevator feed-forward `delta_e_trim`.
//! 2. [`full_trim`]: the complete 6-DOF steady straight and level flight at the initial ground speed and
//!    course, in the given steady wind, solved by Newton's method on 9 unknowns
//!    (`alpha, beta, phi, theta, psi, V_a, delta_e, delta_a, delta_t`; no rudder) for 9 equations
//!    (six body accelerations zero, `h_dot = 0`, `V_k = V_k0`, `chi = chi0`). The propeller torque makes
//!    the lateral trim non-trivial (small bank, sideslip and aileron). The FMU starts in this state, with
//!    its controllers initialised to reproduce exactly these actuator positions, so constant commands hold
//!    steady flight from t = 0.

use crate::dynamics::{Actuators, derivative};
use crate::forces::{Surfaces, aero_forces_moments, air_data};
use crate::kinematics::{
    NS, State, V3, attitude, ix, quat_from_euler, rot_body_to_ned, set_attitude,
};
use crate::params::Airframe;
use crate::propulsion::Propulsion;
use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// One level trim point.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TrimPoint {
    /// Angle of attack = pitch, rad.
    pub alpha: f64,
    /// Elevator, rad.
    pub de: f64,
    /// Thrust, N.
    pub thrust: f64,
    /// Induced drag `qbar S (C_L0 + C_La alpha)^2 / (pi e AR)`, N (for the turn compensation).
    pub d_ind: f64,
}

/// Level trim at airspeed `va`, or `None` if the wing cannot carry the weight below the stall blend.
pub fn level_trim(af: &Airframe, va: f64) -> Option<TrimPoint> {
    let mg = af.mass * af.g;
    let eval = |alpha: f64| {
        let de = -(af.c_m_0 + af.c_m_alpha * alpha) / af.c_m_delta_e;
        let ad = air_data(va * alpha.cos(), 0.0, va * alpha.sin());
        let s = Surfaces {
            de,
            da: 0.0,
            dr: 0.0,
        };
        let (f, _) = aero_forces_moments(af, &ad, 0.0, 0.0, 0.0, &s);
        // Level: theta = alpha, gravity in body (-mg sin theta, 0, mg cos theta).
        (f[2] + mg * alpha.cos(), f[0] - mg * alpha.sin(), de)
    };
    let (mut lo, mut hi) = (-0.25, 0.42);
    if eval(lo).0 < 0.0 || eval(hi).0 > 0.0 {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if eval(mid).0 > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let alpha = 0.5 * (lo + hi);
    let (_, fx, de) = eval(alpha);
    let cl = af.c_l_0 + af.c_l_alpha * alpha;
    Some(TrimPoint {
        alpha,
        de,
        thrust: -fx,
        d_ind: 0.5 * af.rho * va * va * af.s * af.k_induced * cl * cl,
    })
}

/// Level trim tabulated over airspeed (module docs).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrimTable {
    v0: f64,
    inv_dv: f64,
    pts: Vec<TrimPoint>,
}

impl TrimTable {
    pub const V_LO: f64 = 10.0;
    pub const V_HI: f64 = 50.0;
    pub const DV: f64 = 0.25;

    pub fn new(af: &Airframe) -> Result<Self, String> {
        let n = ((Self::V_HI - Self::V_LO) / Self::DV).round() as usize + 1;
        let mut pts: Vec<Option<TrimPoint>> = (0..n)
            .map(|i| level_trim(af, Self::V_LO + Self::DV * i as f64))
            .collect();
        // Below the least trimmable speed hold the first valid point.
        let first = pts
            .iter()
            .position(|p| p.is_some())
            .ok_or("no level trim exists between 10 and 50 m/s (check mass, S_wing, rho)")?;
        let fill = pts[first];
        for p in pts.iter_mut().take(first) {
            *p = fill;
        }
        let mut last = fill;
        for p in pts.iter_mut() {
            match p {
                Some(v) => last = Some(*v),
                None => *p = last,
            }
        }
        Ok(TrimTable {
            v0: Self::V_LO,
            inv_dv: 1.0 / Self::DV,
            pts: pts.into_iter().map(|p| p.unwrap_or_default()).collect(),
        })
    }

    /// Linear interpolation, held constant beyond the ends.
    #[inline]
    pub fn lookup(&self, va: f64) -> TrimPoint {
        let n = self.pts.len();
        if n == 0 {
            return TrimPoint::default();
        }
        let s = ((va - self.v0) * self.inv_dv).clamp_or_nan(0.0, (n - 1) as f64);
        let i = (s as usize).min(n.saturating_sub(2));
        let f = s - i as f64;
        let (a, b) = (self.pts[i], self.pts[(i + 1).min(n - 1)]);
        TrimPoint {
            alpha: a.alpha + f * (b.alpha - a.alpha),
            de: a.de + f * (b.de - a.de),
            thrust: a.thrust + f * (b.thrust - a.thrust),
            d_ind: a.d_ind + f * (b.d_ind - a.d_ind),
        }
    }
}

/// The solution of [`full_trim`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullTrim {
    pub alpha: f64,
    pub beta: f64,
    pub phi: f64,
    pub theta: f64,
    pub psi: f64,
    pub va: f64,
    pub act: Actuators,
    /// Thrust at the trim throttle, N.
    pub thrust: f64,
    /// The trimmed state at the origin (position to be set by the caller).
    pub x: State,
    /// Largest residual at convergence (accelerations m/s^2, rad/s^2, speeds m/s, angles rad).
    pub residual: f64,
}

fn wrap_pi(a: f64) -> f64 {
    let r = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    if r <= -std::f64::consts::PI {
        r + std::f64::consts::TAU
    } else {
        r
    }
}

fn build(z: &[f64; 9], wind_ned: V3) -> (State, Actuators) {
    let (alpha, beta, phi, theta, psi, va) = (z[0], z[1], z[2], z[3], z[4], z[5]);
    let mut x = [0.0; NS];
    set_attitude(&mut x, &quat_from_euler(phi, theta, psi));
    let wb = rot_body_to_ned(&attitude(&x)).tr_mul(&wind_ned);
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    x[ix::U] = va * ca * cb + wb[0];
    x[ix::V] = va * sb + wb[1];
    x[ix::W] = va * sa * cb + wb[2];
    let act = Actuators {
        surfaces: Surfaces {
            de: z[6],
            da: z[7],
            dr: 0.0,
        },
        delta_t: z[8],
    };
    (x, act)
}

fn residual(
    af: &Airframe,
    prop: &Propulsion,
    z: &[f64; 9],
    v_k0: f64,
    chi0: f64,
    wind_ned: V3,
) -> [f64; 9] {
    let (x, act) = build(z, wind_ned);
    let mut dx = [0.0; NS];
    derivative(af, prop, &x, &act, wind_ned, V3::zeros(), &mut dx);
    let (vn, ve, vd) = (dx[ix::PN], dx[ix::PE], dx[ix::PD]);
    [
        dx[ix::U],
        dx[ix::V],
        dx[ix::W],
        dx[ix::P],
        dx[ix::Q],
        dx[ix::R],
        vd,
        (vn * vn + ve * ve).sqrt() - v_k0,
        wrap_pi(ve.atan2(vn) - chi0),
    ]
}

/// Solve `a x = b` (9x9) by Gaussian elimination with partial pivoting.
fn solve9(mut a: [[f64; 9]; 9], mut b: [f64; 9]) -> Option<[f64; 9]> {
    for c in 0..9 {
        let p = (c..9).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        let pivot = a[c];
        for r in (c + 1)..9 {
            let f = a[r][c] / pivot[c];
            for (ark, pk) in a[r].iter_mut().zip(pivot.iter()).skip(c) {
                *ark -= f * pk;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 9];
    for c in (0..9).rev() {
        let mut s = b[c];
        for k in (c + 1)..9 {
            s -= a[c][k] * x[k];
        }
        x[c] = s / a[c][c];
    }
    Some(x)
}

/// Steady straight level flight at ground speed `v_k0` (m/s) and course `chi0` (rad) in the steady wind
/// `wind_ned` (air velocity, NED, m/s). Newton's method with a central-difference Jacobian and step
/// halving. The error says what failed.
pub fn full_trim(
    af: &Airframe,
    prop: &Propulsion,
    table: &TrimTable,
    v_k0: f64,
    chi0: f64,
    wind_ned: V3,
) -> Result<FullTrim, String> {
    // Initial guess: the air velocity is the ground velocity minus the horizontal wind.
    let ax = v_k0 * chi0.cos() - wind_ned[0];
    let ay = v_k0 * chi0.sin() - wind_ned[1];
    let va0 = (ax * ax + ay * ay + wind_ned[2] * wind_ned[2])
        .sqrt()
        .max(5.0);
    let tp = table.lookup(va0);
    let mut z = [
        tp.alpha,
        0.0,
        0.0,
        tp.alpha,
        ay.atan2(ax),
        va0,
        tp.de,
        0.0,
        prop.throttle_for_thrust(tp.thrust, va0),
    ];
    let norm = |r: &[f64; 9]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut r = residual(af, prop, &z, v_k0, chi0, wind_ned);
    let mut res = norm(&r);
    for _ in 0..60 {
        if res < 1e-11 {
            break;
        }
        let mut jac = [[0.0; 9]; 9];
        for j in 0..9 {
            let h = 1e-6 * z[j].abs().max(1.0);
            let mut zp = z;
            let mut zm = z;
            zp[j] += h;
            zm[j] -= h;
            let rp = residual(af, prop, &zp, v_k0, chi0, wind_ned);
            let rm = residual(af, prop, &zm, v_k0, chi0, wind_ned);
            for i in 0..9 {
                jac[i][j] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let neg: [f64; 9] = std::array::from_fn(|i| -r[i]);
        let dz = solve9(jac, neg).ok_or("trim Jacobian is singular")?;
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            let zt: [f64; 9] = std::array::from_fn(|i| z[i] + lambda * dz[i]);
            let rt = residual(af, prop, &zt, v_k0, chi0, wind_ned);
            let nt = norm(&rt);
            if nt.is_finite() && nt < res {
                z = zt;
                r = rt;
                res = nt;
                accepted = true;
                break;
            }
            lambda *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if res.is_nan() || res >= 1e-8 {
        return Err(format!(
            "no steady level trim found (largest residual {res:.3e}); the requested flight condition is outside the airframe's capability"
        ));
    }
    let (x, act) = build(&z, wind_ned);
    Ok(FullTrim {
        alpha: z[0],
        beta: z[1],
        phi: z[2],
        theta: z[3],
        psi: z[4],
        va: z[5],
        act,
        thrust: prop.forward(z[8], z[5]).thrust,
        x,
        residual: res,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_trim_at_20_m_s() {
        let af = Airframe::aerosonde();
        let t = level_trim(&af, 20.0).unwrap();
        // Lift ~ weight: C_L ~ 2 m g / (rho V^2 S) = 0.7735.
        let cl = 0.23 + 5.61 * t.alpha + 0.13 * t.de;
        assert!((cl - 0.7735).abs() < 0.01, "C_L {cl}");
        assert!(t.alpha > 0.08 && t.alpha < 0.11, "alpha {}", t.alpha);
        // Polar drag at 20 m/s with C_D_p = 0.043 is about 7.6 N: `docs/aircraft-model.md` (section
        // 3): T = 0 gives a 1.4 m/s sink at 20 m/s, i.e. D V / (m g) = 1.4 m/s.
        let sink = t.thrust * 20.0 / (af.mass * af.g);
        assert!((sink - 1.4).abs() < 0.05, "T {} sink {sink}", t.thrust);
        // Elevator from zero moment.
        assert!((0.0135 - 2.74 * t.alpha - 0.99 * t.de).abs() < 1e-12);
        // Too slow to carry the weight below the blend.
        assert!(level_trim(&af, 8.0).is_none());
    }

    #[test]
    fn table_interpolates_the_direct_trim() {
        let af = Airframe::aerosonde();
        let tab = TrimTable::new(&af).unwrap();
        for &v in &[15.3, 17.0, 20.0, 22.77, 26.1] {
            let d = level_trim(&af, v).unwrap();
            let l = tab.lookup(v);
            assert!((d.thrust - l.thrust).abs() < 2e-3, "{v}");
            assert!((d.alpha - l.alpha).abs() < 2e-4, "{v}");
            assert!((d.de - l.de).abs() < 2e-4, "{v}");
        }
    }

    #[test]
    fn full_trim_converges_and_is_an_equilibrium() {
        let af = Airframe::aerosonde();
        let prop = Propulsion::new(&af);
        let tab = TrimTable::new(&af).unwrap();
        for &(vk, chi, wind) in &[
            (20.0, 0.0, V3::new(0.0, 0.0, 0.0)),
            (22.0, 0.7, V3::new(-3.0, 2.0, 0.0)),
            (18.0, -2.0, V3::new(1.0, -1.0, 0.0)),
        ] {
            let ft = full_trim(&af, &prop, &tab, vk, chi, wind).unwrap();
            assert!(ft.residual < 1e-10, "{}", ft.residual);
            let mut dx = [0.0; NS];
            derivative(&af, &prop, &ft.x, &ft.act, wind, V3::zeros(), &mut dx);
            let v = (dx[ix::PN].powi(2) + dx[ix::PE].powi(2)).sqrt();
            assert!((v - vk).abs() < 1e-9);
            assert!(dx[ix::PD].abs() < 1e-9);
            // Small lateral trim from the propeller torque.
            assert!(ft.phi.abs() < 0.05 && ft.beta.abs() < 0.05 && ft.act.surfaces.da.abs() < 0.05);
            assert!((0.0..=1.0).contains(&ft.act.delta_t));
        }
    }
}
