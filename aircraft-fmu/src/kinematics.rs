//! Rigid-body kinematics and dynamics of Beard & McLain chapter 3 (`docs/aircraft-model.md`, section
//! 2): NED position, body velocity, unit quaternion attitude, body rates, integrated with classical
//! RK4.
//!
//! Frame: the runway frame is NED with north = runway axis (`x`), east = right of the runway (`y`),
//! down = `-h`. Body axes: x forward, y right wing, z down. Vectors, matrices and quaternions are
//! `nalgebra`'s fixed-size types; the state is a plain array (RK4 works on it component-wise).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Number of integrated states: 13 rigid-body states plus two specific-work integrals (J/kg) used to
/// account for the energy put in by thrust and taken out by the aerodynamic force.
pub const NS: usize = 15;

/// Indices into the state vector.
pub mod ix {
    pub const PN: usize = 0;
    pub const PE: usize = 1;
    pub const PD: usize = 2;
    pub const U: usize = 3;
    pub const V: usize = 4;
    pub const W: usize = 5;
    pub const E0: usize = 6;
    pub const E1: usize = 7;
    pub const E2: usize = 8;
    pub const E3: usize = 9;
    pub const P: usize = 10;
    pub const Q: usize = 11;
    pub const R: usize = 12;
    /// Specific work of the thrust, `int T u_r dt / m`, J/kg.
    pub const W_THRUST: usize = 13;
    /// Specific work of the aerodynamic force, `int F_aero . v_air dt / m`, J/kg (negative: drag).
    pub const W_AERO: usize = 14;
}

pub type State = [f64; NS];
/// A 3-vector (NED or body axes), `nalgebra`'s fixed-size type.
pub type V3 = Vector3<f64>;
/// A 3x3 matrix (rotations), `nalgebra`'s fixed-size type.
pub type M3 = Matrix3<f64>;

/// The attitude quaternion `e = (e0, e1, e2, e3)` of the state (Beard & McLain's `e0` is the scalar
/// part), as integrated: not necessarily of unit norm within an RK4 step.
#[inline(always)]
pub fn attitude(x: &State) -> Quaternion<f64> {
    Quaternion::new(x[ix::E0], x[ix::E1], x[ix::E2], x[ix::E3])
}

/// Write a unit attitude quaternion into the state.
#[inline]
pub fn set_attitude(x: &mut State, e: &UnitQuaternion<f64>) {
    x[ix::E0] = e.w;
    x[ix::E1] = e.i;
    x[ix::E2] = e.j;
    x[ix::E3] = e.k;
}

/// Rotation body -> NED from a (not necessarily unit) quaternion (Beard & McLain eq. B.3). Within an
/// RK4 stage the quaternion is used as integrated (the book's form, whose rows are the rotation scaled
/// by `|e|^2`, not `nalgebra`'s unit-quaternion form); it is renormalised after each step.
#[inline(always)]
pub fn rot_body_to_ned(e: &Quaternion<f64>) -> M3 {
    let (e0, e1, e2, e3) = (e.w, e.i, e.j, e.k);
    let (e00, e11, e22, e33) = (e0 * e0, e1 * e1, e2 * e2, e3 * e3);
    M3::new(
        e11 + e00 - e22 - e33,
        2.0 * (e1 * e2 - e3 * e0),
        2.0 * (e1 * e3 + e2 * e0),
        2.0 * (e1 * e2 + e3 * e0),
        e22 + e00 - e11 - e33,
        2.0 * (e2 * e3 - e1 * e0),
        2.0 * (e1 * e3 - e2 * e0),
        2.0 * (e2 * e3 + e1 * e0),
        e33 + e00 - e11 - e22,
    )
}

/// Attitude from 3-2-1 Euler angles (roll `phi`, pitch `theta`, yaw `psi`), rad.
pub fn quat_from_euler(phi: f64, theta: f64, psi: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(phi, theta, psi)
}

/// Roll, pitch and yaw (3-2-1 Euler angles, rad; yaw is the heading from the runway axis towards `y`,
/// in (-pi, pi]) of the attitude of the state.
#[inline]
pub fn euler_of(x: &State) -> (f64, f64, f64) {
    UnitQuaternion::new_unchecked(attitude(x)).euler_angles()
}

/// The yaw of [`euler_of`] from the rotation matrix alone: `psi = atan2(R_10, R_00)` (Beard & McLain
/// eq. B.2 with the common factor `cos(theta) > 0` of `R_10 = cos(theta) sin(psi)` and `R_00 = cos(theta)
/// cos(psi)` left in, which `atan2` ignores), one `atan2` of the fdlibm port instead of nalgebra's
/// `asin`, `cos` and `atan2`: the heading output, read after every communication step.
#[inline]
pub fn yaw_of(x: &State) -> f64 {
    let r = rot_body_to_ned(&attitude(x));
    if r[(2, 0)].abs() < 1.0 {
        crate::fastmath::atan2(r[(1, 0)], r[(0, 0)])
    } else {
        // Gimbal lock (and NaN): euler_of's yaw is zero there.
        0.0
    }
}

/// Derivative of the 13 rigid-body states (Beard & McLain eqs. 3.14-3.17 with the quaternion form B.1),
/// in two parts. This first part needs only the state and its rotation: position and attitude rates,
/// and the accelerations without the applied loads (`-omega x v` plus gravity `R^T (0, 0, g)`, and the
/// gyroscopic terms of book p. 36 with the precomputed Gamma constants). [`add_applied_loads`] then adds
/// the specific force and the angular acceleration of the applied moment. Writes `dx[0..13]`; the work
/// integrals are filled by the caller.
#[inline(always)]
pub fn rigid_body_kinematics(af: &crate::params::Airframe, x: &State, rot: &M3, dx: &mut State) {
    let (u, v, w) = (x[ix::U], x[ix::V], x[ix::W]);
    let (e0, e1, e2, e3) = (x[ix::E0], x[ix::E1], x[ix::E2], x[ix::E3]);
    let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
    // Position: p_dot = R_b^i v_b.
    let pd = rot * V3::new(u, v, w);
    dx[ix::PN] = pd[0];
    dx[ix::PE] = pd[1];
    dx[ix::PD] = pd[2];
    // Translation: v_dot = -omega x v + R^T (0, 0, g) + f/m (f added later).
    let g = af.g;
    dx[ix::U] = r * v - q * w + g * rot[(2, 0)];
    dx[ix::V] = p * w - r * u + g * rot[(2, 1)];
    dx[ix::W] = q * u - p * v + g * rot[(2, 2)];
    // Attitude: e_dot = 1/2 Omega(p, q, r) e.
    dx[ix::E0] = 0.5 * (-p * e1 - q * e2 - r * e3);
    dx[ix::E1] = 0.5 * (p * e0 + r * e2 - q * e3);
    dx[ix::E2] = 0.5 * (q * e0 - r * e1 + p * e3);
    dx[ix::E3] = 0.5 * (r * e0 + q * e1 - p * e2);
    // Rotation: gyroscopic terms (the applied moment is added later).
    dx[ix::P] = af.g1 * p * q - af.g2 * q * r;
    dx[ix::Q] = af.g5 * p * r - af.g6 * (p * p - r * r);
    dx[ix::R] = af.g7 * p * q - af.g1 * q * r;
}

/// Second part of the rigid-body derivative (see [`rigid_body_kinematics`]): add the specific applied
/// force (aerodynamics and thrust, body axes), N/kg, given as `f0 + f1` (`f1` is added last: the caller
/// puts the end of its longest dependency chain there), and the angular acceleration of the applied
/// moment, rad/s^2 (the moment premultiplied by the inverse inertia: `Gamma_3 l + Gamma_4 n`, `m / Jy`,
/// `Gamma_4 l + Gamma_8 n`, book p. 36).
#[inline(always)]
pub fn add_applied_loads(f0: V3, f1: V3, w: V3, dx: &mut State) {
    dx[ix::U] = (dx[ix::U] + f0[0]) + f1[0];
    dx[ix::V] = (dx[ix::V] + f0[1]) + f1[1];
    dx[ix::W] = (dx[ix::W] + f0[2]) + f1[2];
    dx[ix::P] += w[0];
    dx[ix::Q] += w[1];
    dx[ix::R] += w[2];
}

/// Renormalise the quaternion part of the state (after each RK4 step, `docs/aircraft-model.md`, section 2).
#[inline]
pub fn normalize_quaternion(x: &mut State) {
    let e = attitude(x);
    let n = e.norm();
    if n > 0.0 && n.is_finite() {
        let e = e * (1.0 / n);
        x[ix::E0] = e.w;
        x[ix::E1] = e.i;
        x[ix::E2] = e.j;
        x[ix::E3] = e.k;
    }
}

/// One classical RK4 step of `x_dot = f(t, x)`. The closure writes the derivative into its last
/// argument; it is called with stage times `t`, `t + dt/2`, `t + dt/2`, `t + dt`. Returns the first
/// stage's derivative (the "measurement" at the start of the step). No allocation.
#[inline(always)]
pub fn rk4<F: FnMut(f64, &State, &mut State)>(t: f64, x: &mut State, dt: f64, f: F) -> State {
    rk4_reading::<0, NS, F>(t, x, dt, f)
}

/// [`rk4`] for a derivative that reads only the components `LO..HI` of its state argument: the
/// intermediate stage states are formed only there (the other components of the stage state hold `x`).
/// For the aircraft, whose derivative does not depend on the position or the work integrals, that is
/// `U..=R`. The result is the same as [`rk4`]'s.
///
/// Always inlined, with the derivative closure inlined into it by the caller (`#[inline(always)]`): the
/// stage states and derivatives then stay in registers instead of going through memory, where the
/// mixed widths of the vectorised stage arithmetic and the scalar derivative code defeat the CPU's
/// store-to-load forwarding (measured: about a third of the step time was such stalls).
#[inline(always)]
pub fn rk4_reading<const LO: usize, const HI: usize, F: FnMut(f64, &State, &mut State)>(
    t: f64,
    x: &mut State,
    dt: f64,
    mut f: F,
) -> State {
    let mut k1 = [0.0; NS];
    let mut k2 = [0.0; NS];
    let mut k3 = [0.0; NS];
    let mut k4 = [0.0; NS];
    let mut xs = *x;
    f(t, x, &mut k1);
    for i in LO..HI {
        xs[i] = x[i] + 0.5 * dt * k1[i];
    }
    f(t + 0.5 * dt, &xs, &mut k2);
    for i in LO..HI {
        xs[i] = x[i] + 0.5 * dt * k2[i];
    }
    f(t + 0.5 * dt, &xs, &mut k3);
    for i in LO..HI {
        xs[i] = x[i] + dt * k3[i];
    }
    f(t + dt, &xs, &mut k4);
    let h6 = dt / 6.0;
    for i in 0..NS {
        x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
    k1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_quaternion_round_trip_and_orthonormal_rotation() {
        for &(phi, theta, psi) in &[
            (0.1, -0.2, 0.3),
            (-1.0, 0.5, 3.0),
            (0.0, 0.0, -2.5),
            (0.7, 1.2, 1.0),
        ] {
            let e = quat_from_euler(phi, theta, psi);
            assert!((e.norm() - 1.0).abs() < 1e-14);
            let mut x = [0.0; NS];
            set_attitude(&mut x, &e);
            let (phi_, theta_, psi_) = euler_of(&x);
            assert!((phi_ - phi).abs() < 1e-12);
            assert!((theta_ - theta).abs() < 1e-12);
            assert!((psi_ - psi).abs() < 1e-12);
            assert!((yaw_of(&x) - psi).abs() < 1e-12);
            // The same angle as nalgebra's Euler yaw, to rounding.
            assert!((yaw_of(&x) - psi_).abs() < 4.0 * f64::EPSILON * psi.abs().max(1.0));
            let r = rot_body_to_ned(&attitude(&x));
            // Orthonormal, and the book's form equals nalgebra's rotation of the unit quaternion.
            assert!((r * r.transpose() - M3::identity()).norm() < 1e-14);
            assert!((r - *e.to_rotation_matrix().matrix()).norm() < 1e-14);
            // Body x axis points along the heading and pitch: R [1 0 0] = (ct cs, ct ss, -st).
            let xb = r * V3::x();
            assert!((xb[0] - theta.cos() * psi.cos()).abs() < 1e-12);
            assert!((xb[1] - theta.cos() * psi.sin()).abs() < 1e-12);
            assert!((xb[2] + theta.sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn rk4_is_fourth_order_on_a_linear_oscillator() {
        // x'' = -x on states 0, 1; exact solution cos t.
        let run = |dt: f64| {
            let mut x = [0.0; NS];
            x[0] = 1.0;
            let n = (1.0 / dt).round() as usize;
            for k in 0..n {
                rk4(k as f64 * dt, &mut x, dt, |_, s, d| {
                    *d = [0.0; NS];
                    d[0] = s[1];
                    d[1] = -s[0];
                });
            }
            (x[0] - 1f64.cos()).abs()
        };
        let (e1, e2) = (run(0.1), run(0.05));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.1, "order {order}");
    }
}
