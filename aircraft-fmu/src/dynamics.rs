//! The full state derivative: wind -> air data -> aerodynamic forces and moments ([`crate::forces`]) +
//! propeller ([`crate::propulsion`]) + gravity -> rigid body ([`crate::kinematics`]).
//!
//! Hot path: the derivative is evaluated four times per internal step (RK4), so whatever is constant
//! over the step (the held actuators folded into the coefficients, [`Held`]) is computed once per step,
//! and the stages obtain their flow angles and stall-blend exponential from a nearby reference flow
//! state by short series ([`StageRef`]) instead of `atan2`, `asin` and `exp`.

use crate::forces::{
    AeroHeld, AeroModel, AirData, AirRef, SIGMA_SERIES_MAX, SigmaSeries, Surfaces, air_data_near,
    air_data_series,
};
use crate::ground_effect::GroundEffect;
use crate::kinematics::{
    M3, State, V3, add_applied_loads, attitude, ix, rigid_body_kinematics, rot_body_to_ned,
};
use crate::params::Airframe;
use crate::propulsion::Propulsion;

/// Actuator positions held over an internal step.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Actuators {
    pub surfaces: Surfaces,
    /// Throttle, 0..1.
    pub delta_t: f64,
}

/// Air-relative body velocity `v_b - R^T w_ned - turbulence_body` (Beard & McLain section 4.4).
#[inline]
pub fn air_relative_velocity(x: &State, rot: &M3, wind_ned: V3, turb_body: V3) -> V3 {
    let wb = rot.tr_mul(&wind_ned);
    V3::new(
        x[ix::U] - wb[0] - turb_body[0],
        x[ix::V] - wb[1] - turb_body[1],
        x[ix::W] - wb[2] - turb_body[2],
    )
}

/// Everything the derivative needs that is constant over one internal step (the actuators are held):
/// the aerodynamic model with the control-surface terms folded in ([`AeroHeld`]) and the motor term of
/// the rotor-speed equation at the held throttle ([`Propulsion::motor_term`]). Built once per step, so
/// the four RK4 stages evaluate only what depends on the state.
#[derive(Debug, Clone, Copy)]
pub struct Held<'a> {
    pub aero: AeroHeld<'a>,
    pub prop_c0: f64,
}

impl<'a> Held<'a> {
    pub fn new(aero: &'a AeroModel, prop: &Propulsion, act: &Actuators) -> Self {
        Self::with_ground_effect(aero, prop, act, &GroundEffect::FREE_AIR)
    }

    /// [`Held::new`] with the step's ground-effect factors.
    pub fn with_ground_effect(
        aero: &'a AeroModel,
        prop: &Propulsion,
        act: &Actuators,
        ge: &GroundEffect,
    ) -> Self {
        Held {
            aero: aero.hold_ge(&act.surfaces, ge),
            prop_c0: prop.motor_term(act.delta_t),
        }
    }
}

/// Flow reference for the series of [`derivative_held`]: an exactly evaluated nearby flow state and the
/// stall blend's Taylor polynomial about it.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StageRef {
    pub air: AirRef,
    pub sigma: SigmaSeries,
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
    let aero = AeroModel::new(af);
    let held = Held::new(&aero, prop, act);
    let wind = (wind_ned != V3::zeros()).then_some(wind_ned);
    derivative_held(
        af,
        prop,
        &held,
        x,
        wind,
        turb_body,
        V3::zeros(),
        dx,
        &mut None,
    );
}

/// [`derivative`] with the step's [`Held`] constants, for the RK4 stages (`wind_ned = None`: no wind;
/// `turb_rates`: the Dryden rotational gusts `(p_g, q_g, r_g)`, rad/s). The flow angles and the stall
/// blend come from the reference `stage_ref` by series when the flow is close to it
/// ([`air_data_series`], [`SigmaSeries`]); otherwise (or without a reference) they are evaluated with
/// `atan2`, `asin` and `exp`, and that stage becomes the new reference.
/// The angles change by about 1e-4 rad per internal step, so a reference serves many stages. Same result
/// to rounding. Returns the rotation body -> NED of `x`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn derivative_held(
    af: &Airframe,
    prop: &Propulsion,
    held: &Held<'_>,
    x: &State,
    wind_ned: Option<V3>,
    turb_body: V3,
    turb_rates: V3,
    dx: &mut State,
    stage_ref: &mut Option<StageRef>,
) -> M3 {
    let rot = rot_body_to_ned(&attitude(x));
    rigid_body_kinematics(af, x, &rot, dx);
    let vr = match wind_ned {
        Some(w) => air_relative_velocity(x, &rot, w, turb_body),
        // No wind: nothing to rotate.
        None => V3::new(
            x[ix::U] - turb_body[0],
            x[ix::V] - turb_body[1],
            x[ix::W] - turb_body[2],
        ),
    };
    let mut near = None;
    if let Some(s) = stage_ref.as_ref()
        && let Some((ad, d)) = air_data_series(vr[0], vr[1], vr[2], &s.air)
        && (af.m_blend * d).abs() <= SIGMA_SERIES_MAX
    {
        near = Some((ad, s.sigma.eval(d)));
    }
    let (ad, sigma) = match near {
        Some(v) => v,
        None => new_reference(af, vr, stage_ref),
    };
    // The aerodynamic rates are the body rates relative to the rotating air of the p-, q- and r-gusts
    // (zero unless those options are on).
    let a = held.aero.eval(
        &ad,
        x[ix::P] - turb_rates[0],
        x[ix::Q] - turb_rates[1],
        x[ix::R] - turb_rates[2],
    );
    let pr = prop.forward_held(held.prop_c0, ad.va, ad.v2);
    let thrust_m = pr.thrust * af.inv_mass;
    // The propeller torque reacts on the airframe about body x (l - Q_p, Beard & McLain eq. 4.20 with
    // McLain's propeller addendum), through the inverse inertia into roll and yaw. The stall-blend
    // part of the force is added last (it is the end of the longest dependency chain).
    add_applied_loads(
        V3::new(a.f0[0] + thrust_m, a.f0[1], a.f0[2]),
        V3::new(sigma * a.fs[0], 0.0, sigma * a.fs[2]),
        V3::new(
            a.w[0] - af.g3 * pr.torque,
            a.w[1],
            a.w[2] - af.g4 * pr.torque,
        ),
        dx,
    );
    let fa = V3::new(
        a.f0[0] + sigma * a.fs[0],
        a.f0[1],
        a.f0[2] + sigma * a.fs[2],
    );
    dx[ix::W_THRUST] = thrust_m * vr[0];
    dx[ix::W_AERO] = fa[0] * vr[0] + fa[1] * vr[1] + fa[2] * vr[2];
    rot
}

/// The flow state of `vr` with the full functions, stored as the new reference (cold path of
/// [`derivative_held`]). Returns the air data and the stall blend.
#[cold]
#[inline(never)]
fn new_reference(af: &Airframe, vr: V3, stage_ref: &mut Option<StageRef>) -> (AirData, f64) {
    let (ad, sb) = air_data_near(vr[0], vr[1], vr[2], None);
    let sigma = SigmaSeries::new(af, ad.alpha);
    *stage_ref = Some(StageRef {
        air: AirRef::new(ad, sb),
        sigma,
    });
    (ad, sigma.c[0])
}

/// Inertial (NED) acceleration at the state `x` from its derivative `dx` and its rotation body -> NED:
/// `R (v_dot_b + omega x v_b)`.
#[inline]
pub fn inertial_acceleration(x: &State, rot: &M3, dx: &State) -> V3 {
    let (u, v, w) = (x[ix::U], x[ix::V], x[ix::W]);
    let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
    rot * V3::new(
        dx[ix::U] + q * w - r * v,
        dx[ix::V] + r * u - p * w,
        dx[ix::W] + p * v - q * u,
    )
}
