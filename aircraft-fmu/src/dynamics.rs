//! The full state derivative: wind -> air data -> aerodynamic forces and moments ([`crate::forces`]) +
//! propeller ([`crate::propulsion`]) + gravity -> rigid body ([`crate::kinematics`]).

use crate::forces::{AirRef, Surfaces, aero_forces_moments, air_data_near};
use crate::kinematics::{M3, State, V3, ix, mul, mul_t, rigid_body_derivative, rot_body_to_ned};
use crate::params::Airframe;
use crate::propulsion::Propulsion;

/// Actuator positions held over an internal step.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Actuators {
    pub surfaces: Surfaces,
    /// Throttle, 0..1.
    pub delta_t: f64,
}

/// Air-relative body velocity `v_b - R^T w_ned - turbulence_body` (reference 1.3).
#[inline]
pub fn air_relative_velocity(x: &State, rot: &M3, wind_ned: V3, turb_body: V3) -> V3 {
    let wb = mul_t(rot, wind_ned);
    [
        x[ix::U] - wb[0] - turb_body[0],
        x[ix::V] - wb[1] - turb_body[1],
        x[ix::W] - wb[2] - turb_body[2],
    ]
}

/// `dx = f(x, actuators, wind)`. `wind_ned` is the steady wind plus the discrete gust (air velocity in
/// NED), `turb_body` the Dryden turbulence in body axes. The two work integrals get the specific power of
/// the thrust (`T u_r / m`) and of the aerodynamic force (`F_aero . v_air / m`); in still air their sum is
/// the rate of the specific total energy `g h + |v|^2 / 2`.
#[inline]
pub fn derivative(
    af: &Airframe,
    prop: &Propulsion,
    x: &State,
    act: &Actuators,
    wind_ned: V3,
    turb_body: V3,
    dx: &mut State,
) {
    derivative_near(af, prop, x, act, wind_ned, turb_body, dx, &mut None);
}

/// [`derivative`] for the stages of one RK4 step: the first call stores its air data in `air_ref`, the
/// later stages take their angle of attack from it (see [`air_data_near`]). Same result to 1e-19 rad.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn derivative_near(
    af: &Airframe,
    prop: &Propulsion,
    x: &State,
    act: &Actuators,
    wind_ned: V3,
    turb_body: V3,
    dx: &mut State,
    air_ref: &mut Option<AirRef>,
) {
    let rot = rot_body_to_ned(x[ix::E0], x[ix::E1], x[ix::E2], x[ix::E3]);
    let vr = air_relative_velocity(x, &rot, wind_ned, turb_body);
    let (ad, sb) = air_data_near(vr[0], vr[1], vr[2], air_ref.as_ref());
    if air_ref.is_none() {
        *air_ref = Some(AirRef::new(ad, sb));
    }
    let (fa, ma) = aero_forces_moments(af, &ad, x[ix::P], x[ix::Q], x[ix::R], &act.surfaces);
    let pr = prop.forward(act.delta_t, ad.va);
    // Gravity in body axes: R^T (0, 0, m g) is m g times the third row of R.
    let mg = af.mass * af.g;
    let f = [
        fa[0] + pr.thrust + mg * rot[2][0],
        fa[1] + mg * rot[2][1],
        fa[2] + mg * rot[2][2],
    ];
    // The propeller torque reacts on the airframe about body x (l - Q_p, reference 1.3).
    let m = [ma[0] - pr.torque, ma[1], ma[2]];
    rigid_body_derivative(af, x, &rot, f, m, dx);
    let inv_m = af.inv_mass;
    dx[ix::W_THRUST] = pr.thrust * vr[0] * inv_m;
    dx[ix::W_AERO] = (fa[0] * vr[0] + fa[1] * vr[1] + fa[2] * vr[2]) * inv_m;
}

/// Inertial (NED) acceleration at the state `x` from its derivative `dx`: `R (v_dot_b + omega x v_b)`.
#[inline]
pub fn inertial_acceleration(x: &State, dx: &State) -> V3 {
    let rot = rot_body_to_ned(x[ix::E0], x[ix::E1], x[ix::E2], x[ix::E3]);
    let (u, v, w) = (x[ix::U], x[ix::V], x[ix::W]);
    let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
    mul(
        &rot,
        [
            dx[ix::U] + q * w - r * v,
            dx[ix::V] + r * u - p * w,
            dx[ix::W] + p * v - q * u,
        ],
    )
}
