//! # Aircraft FMU
//!
//! A 6-DOF fixed-wing UAV (the Aerosonde of Beard & McLain, `mavsim_public` parameter set,
//! `docs/aircraft-model.md`) with a PX4-style TECS on ground speed ([`tecs`]), a cascaded lateral
//! autopilot ([`lateral`]), steady wind, Dryden turbulence and a 1-cosine gust ([`wind`]), exported as
//! an FMI 2.0 Co-Simulation FMU with model identifier `Aircraft`.
//!
//! Frame and units: runway-fixed, `x` along the runway, `y` to its right, `h` up (NED with north = runway
//! axis, east = `y`, down = `-h`); course and heading from the runway axis towards `y`; SI units, angles
//! in rad.
//!
//! ## One internal step (`dt_internal`, default 5 ms)
//! 1. At a tick of the autopilot (`dt_autopilot`, default 5 ms: every internal step by default) the
//!    control law is evaluated at the present state and inputs (cached from the end of the previous
//!    step unless an input was written or the step size changed): TECS thrust command and elevator,
//!    course/roll loops, throttle from the inverse propeller model. Its actuators are held until the
//!    next tick (a sampled autopilot); the elevator passes the optional servo model ([`servo`]) first.
//! 2. A new turbulence sample is drawn (held over the step).
//! 3. RK4 advances the airframe with the actuators held; the gust is evaluated at the stage times. Hot
//!    path (see [`dynamics`]): the held actuators are folded into the model once per step
//!    ([`dynamics::Held`]), the stages take their flow angles and stall blend from short series about a
//!    nearby reference flow state ([`dynamics::StageRef`], saved with the state), and the whole step is
//!    inlined so the stage states stay in registers; the result equals the plain evaluation to rounding.
//! 4. At a tick, the controller states advance (integrators, filters) over the autopilot period with
//!    the measurements of the tick (the accelerations come from RK4's first stage).
//! 5. At the end of each communication step the law is evaluated at the new state: every output,
//!    including the effort model, describes the present instant (and is the next tick's law).
//!
//! ## Effort model of the energy port (`docs/tdpa-reduced-study.md`, finding 3)
//! `T_cmd` is the thrust that TECS commands at the present state for the currently held `V_k_des`, and
//! `dT_cmd_dV` its exact slope with respect to `V_k_des` (zero while a limit acts). A master that writes a
//! new command `V'` can therefore predict the thrust command of the first internal step of the next
//! `fmi2DoStep` as `T_cmd + dT_cmd_dV (V' - V_k_des)` as long as no limit changes between the two commands,
//! and over the whole range as `clamp(T_line + dT_line_dV (V' - V_k_des), T_cmd_lo, T_cmd_hi)` (the speed
//! path's limits compose to one clamped line, [`tecs::EffortLine`]); `T_cmd_applied` reports the thrust command actually
//! used in the first internal step of the last `fmi2DoStep` (or after the last input write). Likewise `F_lat_cmd` (commanded
//! lateral force `m a_lat`) and `dF_lat_dchi` for the course command.
//!
//! ## Ground contact
//! When `h` drops below `h_crash` (default -1 m, well below any platform), the step ends with
//! [`StepOutcome::Terminate`]: the FMU answers `fmi2Discard`, `fmi2Terminated = true`.

#![deny(unsafe_code)]

pub mod dynamics;
pub mod fastmath;
pub mod forces;
pub mod ground_effect;
pub mod kinematics;
pub mod lateral;
pub mod params;
pub mod propulsion;
pub mod servo;
pub mod tecs;
pub mod trim;
mod variables;
pub mod wind;

use dynamics::{
    Actuators, Held, StageRef, air_relative_velocity, derivative_held, inertial_acceleration,
};
use fmi2_export::{Model, ModelError, ModelInfo, StepOutcome, VarTable};
use forces::AeroModel;
use kinematics::{State, V3, attitude, ix, normalize_quaternion, rk4_reading, rot_body_to_ned};
use lateral::{Lateral, LateralOut, LateralParams, LateralState};
use params::Airframe;
use propulsion::Propulsion;
use serde::{Deserialize, Serialize};
use tecs::{HeightCmd, Tecs, TecsMeas, TecsOut, TecsParams, TecsState};
use trim::TrimTable;
use wind::{Dryden, Gust, MeanWind, RotationalGusts};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// FMU parameters; the defaults (the FMU's start values) in `Default`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Params {
    pub dt_internal: f64,
    /// Period of the autopilot (TECS, lateral loops, flare), s: the control law is sampled every
    /// `ceil(dt_autopilot / sub-step)` internal sub-steps and its actuators are held in between
    /// (flight stacks run TECS at 50-100 Hz; PX4 runs its fixed-wing position control at 50 Hz).
    /// A value at or below the sub-step samples it every internal step.
    pub dt_autopilot: f64,
    /// Elevator servo ([`servo`]) lag time constant, s; 0: no lag (the default).
    pub servo_tc: f64,
    /// Elevator servo rate limit, rad/s; 0: none (the default). With both 0 the elevator follows the
    /// command at every tick.
    pub servo_rate: f64,
    pub x0: f64,
    pub y0: f64,
    pub h0: f64,
    pub v_k0: f64,
    pub chi0: f64,
    pub h_crash: f64,
    /// The airframe's numbers (Beard & McLain's Aerosonde by default); its derived constants are
    /// recomputed at initialization.
    pub airframe: Airframe,
    // wind
    pub wind_x: f64,
    pub wind_y: f64,
    pub wind_h: f64,
    /// Mean wind with MIL-F-8785C's shear profile ([`wind::MeanWind`]).
    pub mean_wind: MeanWind,
    pub turbulence: i32,
    pub turb_seed: i32,
    /// Height at which the Dryden scales are evaluated, m; 0: the current height.
    pub turb_h_ref: f64,
    /// The Dryden p-gust and the span-wise q-/r-gust filters (the span is filled in at initialization).
    pub turb_rot: RotationalGusts,
    pub gust: Gust,
    /// Ground effect on lift and induced drag ([`ground_effect`]).
    pub ground_effect: bool,
    // controllers
    pub tecs: TecsParams,
    pub thrust_hold: bool,
    pub lat: LateralParams,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            // 5 ms: the longest step that divides the 5, 10 and 20 ms communication steps into
            // equal sub-steps. RK4 there is far inside its stability and accuracy limits (the fastest
            // closed-loop modes are a few tens of rad/s, |lambda dt| < 0.2 against RK4's 2.78); the
            // default landing touches down within 1 ms and 0.1 mm of the 1 ms reference
            // (tests/tests/internal_step.rs).
            dt_internal: 0.005,
            // 200 Hz, a tick at every internal step and at every communication point of 5, 10 and 20
            // ms steps, so that the effort model (T_cmd, dT_cmd_dV) predicts the thrust of the next
            // step exactly.
            dt_autopilot: 0.005,
            servo_tc: 0.0,
            servo_rate: 0.0,
            x0: 0.0,
            y0: 0.0,
            h0: 15.0,
            v_k0: 20.0,
            chi0: 0.0,
            h_crash: -1.0,
            airframe: Airframe::default(),
            wind_x: 0.0,
            wind_y: 0.0,
            wind_h: 0.0,
            mean_wind: MeanWind::default(),
            turbulence: 0,
            turb_seed: 1,
            turb_h_ref: 0.0,
            turb_rot: RotationalGusts::default(),
            gust: Gust::default(),
            ground_effect: true,
            tecs: TecsParams::default(),
            thrust_hold: false,
            lat: LateralParams::default(),
        }
    }
}

/// FMU inputs; the defaults (the FMU's start values) in `Default`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Inputs {
    /// Desired ground speed, m/s.
    pub v_k_des: f64,
    /// Desired course, rad.
    pub chi_des: f64,
    /// Desired height above the runway, m.
    pub h_des: f64,
    /// Rate of the commanded height trajectory (TECS feed-forward), m/s.
    pub h_dot_des: f64,
    /// Flare mode (the pitch loop's flare gains).
    pub flare: bool,
    /// The ground vehicle: platform surface height above the runway (m), signed horizontal distance of
    /// the aircraft to the platform footprint's edge (m, > 0 over it), position (m), velocity (m/s),
    /// heading (rad), and whether the aircraft has touched down on it (then it is carried).
    pub h_platform_g: f64,
    pub d_edge_g: f64,
    pub x_g: f64,
    pub y_g: f64,
    pub vx_g: f64,
    pub vy_g: f64,
    pub psi_g: f64,
    pub captured: bool,
    /// The car's flow field at the aircraft (runway axes x, y, up), m/s.
    pub wind_car: [f64; 3],
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            v_k_des: 20.0,
            chi_des: 0.0,
            h_des: 15.0,
            h_dot_des: 0.0,
            flare: false,
            h_platform_g: 0.0,
            // No platform below until the ground vehicle says so.
            d_edge_g: -1000.0,
            x_g: 0.0,
            y_g: 0.0,
            vx_g: 0.0,
            vy_g: 0.0,
            psi_g: 0.0,
            captured: false,
            wind_car: [0.0; 3],
        }
    }
}

/// The control law evaluated at the present instant (see the crate docs).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Law {
    pub meas: TecsMeas,
    pub tecs: TecsOut,
    pub lat: LateralOut,
    pub act: Actuators,
    /// Ground velocity in the runway frame (NED), m/s.
    pub v_ned: V3,
    /// Course and roll, rad.
    pub chi: f64,
    pub phi: f64,
    /// Air-relative body velocity, m/s.
    pub v_rel: V3,
    /// Wind (steady + gust) in NED at this instant, m/s.
    pub wind_ned: V3,
    /// Body yaw rate at this instant, rad/s (for the yaw-damper washout update).
    pub r: f64,
}

/// The Aircraft model: parameters, inputs, airframe, state, controllers and the cached law.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Aircraft {
    pub p: Params,
    pub u: Inputs,
    af: Airframe,
    aero: AeroModel,
    prop: Propulsion,
    table: TrimTable,
    /// Flow reference of the RK4 stages' series (see [`dynamics::derivative_held`]); part of the saved
    /// state so that a restored run repeats bit for bit.
    flow_ref: Option<StageRef>,
    x: State,
    t: f64,
    tecs: Tecs,
    lat: Lateral,
    dryden: Dryden,
    wind_steady: V3,
    law: Law,
    law_dt: f64,
    law_stale: bool,
    /// `law` was evaluated at the present state (no internal step since).
    law_now: bool,
    /// The autopilot's sample and hold: the actuators of the last tick, its thrust and lateral force
    /// commands, the airspeed and height it measured (the turbulence filter's scales use them over
    /// the hold), the time since the tick and the length of the hold, s.
    act_held: Actuators,
    /// The elevator servo's position at the last tick's end, rad (the held deflection is the tick's
    /// mean, [`servo::held`]).
    servo_de: f64,
    t_cmd_held: f64,
    f_lat_held: f64,
    /// The speed and course commands (V_k_des, chi_des) the last tick's law was evaluated with, m/s, rad.
    cmd_held: (f64, f64),
    va_h_held: (f64, f64),
    ap_phase: f64,
    ap_period: f64,
    /// The speed and course commands the present law was evaluated with, m/s, rad: the effort line's
    /// reference.
    law_cmd: (f64, f64),
    /// The effort line of the present law, computed on the first read after the law changed (the layer
    /// reads every output after each communication step; the internal steps never need it).
    #[serde(skip)]
    line_cache: std::cell::Cell<Option<tecs::EffortLine>>,
    inputs_written: bool,
    initialized: bool,
    t_cmd_applied: f64,
    f_lat_cmd_applied: f64,
    /// The speed and course commands `T_cmd_applied` and `F_lat_cmd_applied` belong to, m/s, rad.
    cmd_applied: (f64, f64),
    /// Trim at initialization (for outputs and tests).
    trim_thrust: f64,
    trim_residual: f64,
    /// Ground-effect factors of the last step.
    ge: ground_effect::GroundEffect,
    /// Carried by the ground vehicle since the touchdown: the aircraft's position in the platform's
    /// axes (along, across), m, and its height above the runway, m.
    carried: Option<[f64; 3]>,
    /// Time at which the ground vehicle's position inputs hold, s (the input `t_g` when written in
    /// the communication step, else the model time of their last write): the car's position at an
    /// internal step is extrapolated from it with the car's velocity.
    t_g_in: f64,
    /// The input `t_g`, the car's `t_state` (fmi2_export::stamp).
    t_g: fmi2_export::stamp::InputStamp,
}

/// What the four RK4 stages of one internal step share: the airframe, the propeller, the held
/// actuator terms, the wind at the stage times (None in still air) and the turbulence sample.
struct Stages<'a> {
    af: &'a Airframe,
    prop: &'a Propulsion,
    held: Held<'a>,
    winds: [Option<V3>; 4],
    turb: V3,
    turb_rates: V3,
}

impl Stages<'_> {
    /// One RK4 step of the rigid body from `x` at `t` over `dt`, then the quaternion renormalised.
    /// Returns the inertial acceleration at the step start (RK4's first stage = accelerometer).
    ///
    /// Not inlined into [`Model::step`] (measured with callgrind: inlined there, next to the
    /// controller updates, the four stages took about 50 more instructions per internal step).
    #[inline(never)]
    fn integrate(&self, t: f64, x: &mut State, dt: f64, flow_ref: &mut Option<StageRef>) -> V3 {
        let mut a = V3::zeros();
        let mut stage = 0;
        // The derivative reads the velocities, attitude and rates only (not position, not work).
        rk4_reading::<{ ix::U }, { ix::R + 1 }, _>(
            t,
            x,
            dt,
            #[inline(always)]
            |_, xs, dx| {
                let rot = derivative_held(
                    self.af,
                    self.prop,
                    &self.held,
                    xs,
                    self.winds[stage],
                    self.turb,
                    self.turb_rates,
                    dx,
                    flow_ref,
                );
                if stage == 0 {
                    a = inertial_acceleration(xs, &rot, dx);
                }
                stage += 1;
            },
        );
        normalize_quaternion(x);
        a
    }
}

impl Aircraft {
    /// The relations among the parameters (each parameter's own range is checked by the layer
    /// when it is set).
    fn check_parameters(&self) -> Result<(), ModelError> {
        let p = &self.p;
        if p.h0 <= p.h_crash {
            return Err(ModelError::new(format!(
                "parameter h0 = {} m must be above h_crash = {} m",
                p.h0, p.h_crash
            )));
        }
        if !(p.turb_h_ref.is_finite() && p.turb_h_ref >= 0.0) {
            return Err(ModelError::new(format!(
                "parameter turb_h_ref = {} m must be finite and >= 0 (0: the current height)",
                p.turb_h_ref
            )));
        }
        if !(0..=wind::INTENSITY_FROM_WIND).contains(&p.turbulence) {
            return Err(ModelError::new(format!(
                "parameter turbulence = {} must be 0 (none), 1 (light), 2 (moderate), 3 (severe) or 4 (from the mean wind wind_w20)",
                p.turbulence
            )));
        }
        if p.turbulence == wind::INTENSITY_FROM_WIND && p.mean_wind.w20 <= 0.0 {
            return Err(ModelError::new(format!(
                "parameter turbulence = 4 derives the intensity from the mean wind, but wind_w20 = {} m/s is not > 0",
                p.mean_wind.w20
            )));
        }
        Ok(())
    }

    fn validate_controllers(&self) -> Result<(), ModelError> {
        let t = &self.p.tecs;
        let l = &self.p.lat;
        // Every controller parameter has its declared range (`src/variables.rs`; positivity where
        // a value must be > 0): the layer refuses a bad value, NaN and infinity when it is set. What
        // is left are the strict and the relational bounds.
        if t.kp_theta.is_nan() || t.kp_theta >= 0.0 {
            return Err(ModelError::new(format!(
                "parameter kp_theta = {} must be < 0 (positive elevator pitches the nose down)",
                t.kp_theta
            )));
        }
        if !(t.p_lim_min < 0.0 && t.p_lim_max > 0.0) {
            return Err(ModelError::new(format!(
                "parameters FW_P_LIM_MIN = {} rad and FW_P_LIM_MAX = {} rad must satisfy FW_P_LIM_MIN < 0 < FW_P_LIM_MAX",
                t.p_lim_min, t.p_lim_max
            )));
        }
        if !(t.airspd_min < t.airspd_trim && t.airspd_trim < t.airspd_max) {
            return Err(ModelError::new(format!(
                "parameters FW_AIRSPD_MIN = {} < FW_AIRSPD_TRIM = {} < FW_AIRSPD_MAX = {} m/s must hold",
                t.airspd_min, t.airspd_trim, t.airspd_max
            )));
        }
        if l.phi_max >= 80.0 * DEG {
            return Err(ModelError::new(format!(
                "parameter phi_max = {} rad must be below 80 deg",
                l.phi_max
            )));
        }
        Ok(())
    }

    /// The steady wind plus the mean wind at the present height (held over a step), air velocity in
    /// NED, m/s.
    fn steady_wind(&self) -> V3 {
        let wm = self.p.mean_wind.ned(-self.x[ix::PD]);
        self.wind_steady + wm
    }

    /// Evaluate the control law at the present state, time `self.t`, for the coming step `dt`.
    fn evaluate_law(&mut self, dt: f64, v_k_des: f64, chi_des: f64, hc: HeightCmd) {
        let x = &self.x;
        let rot = rot_body_to_ned(&attitude(x));
        let v_ned = rot * V3::new(x[ix::U], x[ix::V], x[ix::W]);
        let gn = self.p.gust.ned(self.t);
        let wc = self.u.wind_car;
        let ws = self.steady_wind();
        let wind_ned = V3::new(
            ws[0] + gn[0] + wc[0],
            ws[1] + gn[1] + wc[1],
            ws[2] + gn[2] - wc[2],
        );
        let turb = self.dryden.gust;
        let vr = if wind_ned == V3::zeros() {
            // No wind: nothing to rotate.
            V3::new(x[ix::U] - turb[0], x[ix::V] - turb[1], x[ix::W] - turb[2])
        } else {
            air_relative_velocity(x, &rot, wind_ned, turb)
        };
        let va = (vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]).sqrt();
        let v_k = (v_ned[0] * v_ned[0] + v_ned[1] * v_ned[1]).sqrt();
        let chi = fastmath::atan2(v_ned[1], v_ned[0]);
        let phi = fastmath::atan2(rot[(2, 1)], rot[(2, 2)]);
        let theta = fastmath::asin(-rot[(2, 0)]);
        // cos(phi) from the rotation; floored at 60 deg bank for the turn compensation.
        let c_ = (rot[(2, 1)] * rot[(2, 1)] + rot[(2, 2)] * rot[(2, 2)]).sqrt();
        let cos_phi = if c_ > 0.0 { rot[(2, 2)] / c_ } else { 1.0 }.max(0.5);
        let (t_min, t_max) = self.prop.thrust_limits(va);
        // Written into the law in place, field by field: the law is large, and this is the hot path
        // (measured: a temporary measurement and TECS output cost two memcpy calls, about 70
        // instructions, per evaluation).
        let law = &mut self.law;
        law.meas = TecsMeas {
            h: -x[ix::PD],
            h_dot: -v_ned[2],
            v_k,
            v_a: va,
            theta,
            q: x[ix::Q],
            cos_phi,
            mass: self.af.mass,
            g: self.af.g,
            inv_mass: self.af.inv_mass,
            inv_g: 1.0 / self.af.g,
            t_min,
            t_max,
            trim: self.table.lookup(va),
            trim_turn: self.table.lookup(va * cos_phi.sqrt()),
        };
        law.tecs = self.tecs.evaluate(v_k_des, &hc, &law.meas, dt);
        law.lat = self.lat.evaluate(chi_des, chi, phi, x[ix::P], x[ix::R], dt);
        law.act = Actuators {
            surfaces: forces::Surfaces {
                de: law.tecs.delta_e,
                da: law.lat.da,
                dr: law.lat.dr,
            },
            delta_t: self.prop.throttle_for_thrust(law.tecs.t_cmd, va),
        };
        law.v_ned = v_ned;
        law.chi = chi;
        law.phi = phi;
        law.v_rel = vr;
        law.wind_ned = wind_ned;
        law.r = x[ix::R];
        self.law_dt = dt;
        self.law_cmd = (v_k_des, chi_des);
        self.law_stale = false;
        self.law_now = true;
        self.line_cache.set(None);
    }

    /// The autopilot's hold for sub-steps of `dt`: the whole number of sub-steps that covers
    /// `dt_autopilot` (at least one), s.
    fn autopilot_period(&self, dt: f64) -> f64 {
        ((self.p.dt_autopilot / dt) * (1.0 - 1e-12)).ceil().max(1.0) * dt
    }

    /// One step on the platform after the touchdown: the aircraft moves with the car (its position in
    /// the platform's axes and its height are those of the first carried step), at the car's velocity,
    /// with no rotation; the controllers stop and its efforts are zero (no energy crosses its port).
    fn step_carried(&mut self, t: f64, dt: f64) -> StepOutcome {
        let u = self.u;
        let (sn, cs) = u.psi_g.sin_cos();
        let x = &mut self.x;
        // Negative when the car's inputs hold at the end of the step (a Gauss-Seidel master that
        // steps the car first): its position is then taken back to t.
        let age0 = t - self.t_g_in;
        let off = *self.carried.get_or_insert_with(|| {
            let (ex, ey) = (
                x[ix::PN] - (u.x_g + u.vx_g * age0),
                x[ix::PE] - (u.y_g + u.vy_g * age0),
            );
            [cs * ex + sn * ey, -sn * ex + cs * ey, u.h_platform_g]
        });
        // The car's position inputs hold at t_g_in: carry the aircraft to the end of this internal
        // step with the car's velocity.
        let age = t + dt - self.t_g_in;
        let (xg, yg) = (u.x_g + u.vx_g * age, u.y_g + u.vy_g * age);
        x[ix::PN] = xg + cs * off[0] - sn * off[1];
        x[ix::PE] = yg + sn * off[0] + cs * off[1];
        x[ix::PD] = -off[2];
        let v_ned = V3::new(u.vx_g, u.vy_g, 0.0);
        let v_b = rot_body_to_ned(&attitude(x)).tr_mul(&v_ned);
        (x[ix::U], x[ix::V], x[ix::W]) = (v_b[0], v_b[1], v_b[2]);
        for k in [ix::P, ix::Q, ix::R] {
            x[k] = 0.0;
        }
        let law = &mut self.law;
        law.v_ned = v_ned;
        law.meas.h = off[2];
        law.meas.h_dot = 0.0;
        law.meas.v_k = u.vx_g.hypot(u.vy_g);
        law.tecs.t_cmd = 0.0;
        law.tecs.dt_cmd_dv = 0.0;
        law.tecs.dt_cmd_dh = 0.0;
        law.tecs.dt_cmd_dhdot = 0.0;
        law.lat.f_lat_cmd = 0.0;
        law.lat.df_lat_dchi = 0.0;
        law.act.delta_t = 0.0;
        self.t_cmd_applied = 0.0;
        self.f_lat_cmd_applied = 0.0;
        // Carried: no command is in effect; a negative speed reads as "no echo" at a TDPA.
        self.cmd_applied = (-1.0, 0.0);
        self.ge = ground_effect::GroundEffect::FREE_AIR;
        self.line_cache.set(None);
        self.law_stale = false;
        self.law_now = true;
        self.inputs_written = false;
        self.t = t + dt;
        StepOutcome::Continue
    }

    fn refresh_law(&mut self, dt: f64) {
        self.refresh_law_with(dt, self.u.v_k_des, self.u.chi_des);
    }

    /// The law at the present state for the speed and course commands in effect, the ones read at the
    /// last tick (`cmd_held`), and the present height command: what the outputs describe at a
    /// communication point. Between ticks of a slower autopilot the inputs may already hold a command
    /// that the autopilot has not read (and may never read); the effort line is referenced to the
    /// command in effect. When the ticks fall on communication points that is also the command
    /// `V_k_des_applied` echoes (the echo is taken at a step's first sub-step, so a tick inside a step
    /// makes them differ), and a TDPA can take the echo as the line's held command in any master that
    /// reads the outputs before it writes the inputs.
    fn refresh_law_held(&mut self, dt: f64) {
        let (v, chi) = self.cmd_held;
        self.refresh_law_with(dt, v, chi);
    }

    fn refresh_law_with(&mut self, dt: f64, v_k_des: f64, chi_des: f64) {
        let hc = HeightCmd {
            h_des: self.u.h_des,
            h_dot_des: self.u.h_dot_des,
            flare: self.u.flare,
        };
        self.evaluate_law(dt, v_k_des, chi_des, hc);
    }

    /// The thrust command over the whole range of speed commands (effort-model outputs, computed on read).
    fn effort_line(&self) -> tecs::EffortLine {
        if let Some(l) = self.line_cache.get() {
            return l;
        }
        if self.carried.is_some() {
            return tecs::EffortLine::default();
        }
        let l = self
            .tecs
            .effort_line(&self.law.tecs, &self.law.meas, self.law_cmd.0);
        self.line_cache.set(Some(l));
        l
    }

    fn mark_inputs(&mut self) {
        self.law_stale = true;
        self.inputs_written = true;
    }

    // ---- derived outputs (computed on read)

    /// Angle of attack, rad.
    pub fn alpha(&self) -> f64 {
        fastmath::atan2(self.law.v_rel[2], self.law.v_rel[0])
    }
    /// Sideslip, rad.
    pub fn beta(&self) -> f64 {
        let va = self.law.meas.v_a.max(forces::VA_MIN);
        fastmath::asin(self.law.v_rel[1] / va)
    }
    /// Heading, rad.
    pub fn psi(&self) -> f64 {
        kinematics::yaw_of(&self.x)
    }
    /// Thrust at the present throttle and airspeed, N.
    pub fn thrust(&self) -> f64 {
        self.prop
            .forward(self.law.act.delta_t, self.law.meas.v_a)
            .thrust
    }
    /// Rotor speed, rad/s.
    pub fn omega(&self) -> f64 {
        self.prop.omega(self.law.act.delta_t, self.law.meas.v_a)
    }
    /// Specific total energy `g h + |v|^2 / 2` with the inertial (ground) velocity, J/kg.
    pub fn e_spec(&self) -> f64 {
        let v = &self.law.v_ned;
        self.af.g * (-self.x[ix::PD]) + 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    }
    /// The integrated state (for white-box tests).
    pub fn state(&self) -> &State {
        &self.x
    }
    /// The present control law (for white-box tests).
    pub fn law(&self) -> &Law {
        &self.law
    }
    /// Largest residual of the initial trim.
    pub fn trim_residual(&self) -> f64 {
        self.trim_residual
    }
}

impl Model for Aircraft {
    const INFO: ModelInfo = ModelInfo {
        name: "Aircraft",
        description: "6-DOF Aerosonde fixed-wing UAV (Beard & McLain) with TECS on ground speed, lateral autopilot, steady wind, Dryden turbulence and 1-cosine gust",
        start_time: 0.0,
        stop_time: 60.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        variables::declare(t);
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.check_parameters()?;
        let p = self.p.clone();
        let mut af = p.airframe.clone();
        af.derive();
        af.validate().map_err(ModelError::new)?;
        self.validate_controllers()?;
        let prop = Propulsion::new(&af);
        let table = TrimTable::new(&af).map_err(ModelError::new)?;

        // ---- trim at the initial speed, course and wind
        let wind_steady = V3::new(p.wind_x, p.wind_y, -p.wind_h);
        let wm = p.mean_wind.ned(p.h0);
        let gn = p.gust.ned(start_time);
        let wind0 = wind_steady + wm + gn;
        let ft = trim::full_trim(&af, &prop, &table, p.v_k0, p.chi0, wind0).map_err(|e| {
            ModelError::new(format!(
                "parameter V_k0 = {} m/s (with wind {:?} m/s): {e}",
                p.v_k0, wind0
            ))
        })?;
        let tp = &p.tecs;
        if ft.va < tp.airspd_min || ft.va > tp.airspd_max {
            return Err(ModelError::new(format!(
                "parameter V_k0 = {} m/s gives an initial airspeed of {:.2} m/s, outside the envelope [{}, {}] m/s (FW_AIRSPD_MIN, FW_AIRSPD_MAX)",
                p.v_k0, ft.va, tp.airspd_min, tp.airspd_max
            )));
        }
        if ft.act.surfaces.de.abs() > tp.de_max || ft.act.surfaces.da.abs() > p.lat.da_max {
            return Err(ModelError::new(format!(
                "parameter V_k0 = {} m/s: the trim needs elevator {:.3} rad and aileron {:.3} rad, beyond delta_e_max / delta_a_max",
                p.v_k0, ft.act.surfaces.de, ft.act.surfaces.da
            )));
        }
        if !(0.0..=1.0).contains(&ft.act.delta_t) {
            return Err(ModelError::new(format!(
                "parameter V_k0 = {} m/s: the trim needs throttle {:.3}, outside 0..1",
                p.v_k0, ft.act.delta_t
            )));
        }

        // ---- state
        let mut x = ft.x;
        x[ix::PN] = p.x0;
        x[ix::PE] = p.y0;
        x[ix::PD] = -p.h0;
        self.aero = AeroModel::new(&af);
        self.flow_ref = None;
        self.af = af;
        self.prop = prop;
        self.table = table;
        self.x = x;
        self.t = start_time;
        self.wind_steady = wind_steady;
        let w20 = if p.turbulence == wind::INTENSITY_FROM_WIND {
            p.mean_wind.w20
        } else {
            wind::w20(p.turbulence)
        };
        let rot = RotationalGusts {
            b: self.af.b,
            ..p.turb_rot
        };
        self.dryden = Dryden::new(
            p.turb_seed as i64 as u64,
            p.turbulence,
            w20,
            p.h0,
            p.turb_h_ref,
            rot,
        );
        // Trim is solved in the mean wind; the turbulence sample at t0 is not part of it.
        let (turb0, rates0) = (self.dryden.gust, self.dryden.rates);
        self.dryden.gust = V3::zeros();
        self.dryden.rates = V3::zeros();

        // ---- controllers: initial states that reproduce the trim actuators exactly
        let state0 = TecsState {
            h_ref: p.h0,
            theta_sp_prev: ft.theta,
            ..Default::default()
        };
        let hold = p.thrust_hold.then_some(ft.thrust);
        self.tecs = Tecs::new(p.tecs.clone(), state0, hold);
        let lat0 = LateralState {
            a_lat_trim: self.af.g * ft.phi.tan(),
            phi_c_prev: ft.phi,
            tan_phi_max: p.lat.phi_max.tan(),
            da_trim: ft.act.surfaces.da,
            ..Default::default()
        };
        self.lat = Lateral::new(p.lat.clone(), lat0, self.af.mass, self.af.g);
        // The first tick's hold for sub-steps of dt_internal (the communication step is not known yet).
        let dt = self.autopilot_period(p.dt_internal);
        let hc0 = HeightCmd {
            h_des: p.h0,
            ..Default::default()
        };
        // Evaluate with the trim's own speed and course as commands (V_dot_sp = 0, e_chi = 0).
        self.evaluate_law(dt, p.v_k0, p.chi0, hc0);
        let (vk0, chi_0) = (self.law.meas.v_k, self.law.chi);
        self.evaluate_law(dt, vk0, chi_0, hc0);
        // Thrust: the integrator takes the difference between the full and the level-table trim.
        self.tecs.s.i_thr = ft.thrust - self.law.tecs.t_cmd;
        // Pitch: the setpoint that gives the trim elevator through the pitch loop.
        let theta_needed =
            ft.theta + (ft.act.surfaces.de - self.law.meas.trim_turn.de) / tp.kp_theta;
        self.tecs.s.i_pitch = theta_needed - self.law.tecs.theta_sp_unc;
        self.tecs.s.theta_sp_prev = theta_needed;
        self.evaluate_law(dt, vk0, chi_0, hc0);
        let (de_err, t_err, da_err) = (
            (self.law.act.surfaces.de - ft.act.surfaces.de).abs(),
            (self.law.tecs.t_cmd - ft.thrust).abs(),
            (self.law.act.surfaces.da - ft.act.surfaces.da).abs(),
        );
        if de_err > 1e-9 || t_err > 1e-7 || da_err > 1e-9 {
            return Err(ModelError::new(format!(
                "controllers cannot hold the initial trim (elevator error {de_err:.2e} rad, thrust error {t_err:.2e} N, aileron error {da_err:.2e} rad); check the TECS limits"
            )));
        }
        self.trim_thrust = ft.thrust;
        self.trim_residual = ft.residual;
        // The servo starts at the trim deflection.
        self.act_held = ft.act;
        self.servo_de = ft.act.surfaces.de;
        self.dryden.gust = turb0;
        self.dryden.rates = rates0;

        // ---- present law for the actual inputs
        self.refresh_law(dt);
        self.t_cmd_applied = self.law.tecs.t_cmd;
        self.f_lat_cmd_applied = self.law.lat.f_lat_cmd;
        self.cmd_held = (self.u.v_k_des, self.u.chi_des);
        self.cmd_applied = self.cmd_held;
        self.inputs_written = true;
        // The first internal step is a tick.
        self.ap_period = dt;
        self.ap_phase = dt;
        self.initialized = true;
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        self.check_parameters().map_err(|e| e.to_string())?;
        let mut af = self.p.airframe.clone();
        af.derive();
        af.validate()?;
        self.validate_controllers().map_err(|e| e.to_string())?;
        if let Some(k) = self.x.iter().position(|v| !v.is_finite()) {
            return Err(format!("rigid-body state component {k} is not finite"));
        }
        Ok(())
    }

    fn max_step(&self) -> f64 {
        self.p.dt_internal
    }

    fn begin_step(&mut self, t: f64, h: f64) {
        // The first internal step of every communication step records the applied effort.
        self.inputs_written = true;
        // The car's position holds at the car's own time when it is connected (`t_g`), else at the
        // time of its write.
        if let Some(t_g) = self.t_g.take("t_g", t, h) {
            self.t_g_in = t_g;
        }
    }

    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        if !self.initialized {
            return Err(ModelError::new("step before initialization"));
        }
        if self.u.captured || self.carried.is_some() {
            return Ok(self.step_carried(t, dt));
        }
        // A tick of the autopilot when its hold has run out (a relative tolerance against the rounding
        // of the sub-step sum): the law at the present state and inputs, its actuators held.
        let tick = self.ap_phase >= self.ap_period - 1e-6 * dt;
        if tick {
            let period = self.autopilot_period(dt);
            // (The law of the last communication point is for the commands in effect; a tick reads the
            // inputs.)
            let cmd_in = (self.u.v_k_des, self.u.chi_des);
            if self.law_stale || !self.law_now || period != self.law_dt || self.law_cmd != cmd_in {
                self.refresh_law(period);
            }
            let law = &self.law;
            // The elevator servo moves on from its position at the last tick; the airframe is held at
            // the tick's mean (the command itself when the servo is off).
            let (tau, rate) = (self.p.servo_tc, self.p.servo_rate);
            let start = self.servo_de;
            self.servo_de = servo::step(start, law.act.surfaces.de, period, tau, rate);
            self.act_held = law.act;
            self.act_held.surfaces.de = servo::held(start, self.servo_de, tau > 0.0 || rate > 0.0);
            self.t_cmd_held = law.tecs.t_cmd;
            self.f_lat_held = law.lat.f_lat_cmd;
            self.cmd_held = cmd_in;
            self.va_h_held = (law.meas.v_a, law.meas.h);
            self.ap_phase = 0.0;
            self.ap_period = period;
        }
        if self.inputs_written {
            self.t_cmd_applied = self.t_cmd_held;
            self.f_lat_cmd_applied = self.f_lat_held;
            self.cmd_applied = self.cmd_held;
            self.inputs_written = false;
        }
        // New turbulence sample for this step (zero-order hold over the RK4 stages); its scales use
        // the airspeed and height of the tick.
        let turb = if self.dryden.intensity > 0 {
            self.dryden.step(dt, self.va_h_held.0, self.va_h_held.1)
        } else {
            V3::zeros()
        };
        let turb_rates = self.dryden.rates;
        let w0 = self.steady_wind();
        let (af, prop) = (&self.af, &self.prop);
        // Ground effect at the step start, held over the step like the turbulence sample.
        self.ge = if self.p.ground_effect {
            let h_s = ground_effect::surface_height(self.u.h_platform_g, self.u.d_edge_g, af.b);
            ground_effect::factors(-self.x[ix::PD] - h_s, af.b, af.b * af.b / af.s)
        } else {
            ground_effect::GroundEffect::FREE_AIR
        };
        let held = Held::with_ground_effect(&self.aero, prop, &self.act_held, &self.ge);
        // Wind (steady + gust) at the stage times t, t + dt/2 (twice), t + dt; None in still air.
        // Steady wind plus the car's flow field (held over the step, like its input).
        let wc = self.u.wind_car;
        let ws = V3::new(w0[0] + wc[0], w0[1] + wc[1], w0[2] - wc[2]);
        let gust = &self.p.gust;
        let wind_at = |ts: f64| {
            let gn = gust.ned(ts);
            let w = ws + gn;
            (w != V3::zeros()).then_some(w)
        };
        let wind_mid = wind_at(t + 0.5 * dt);
        let stages = Stages {
            af,
            prop,
            held,
            winds: [wind_at(t), wind_mid, wind_mid, wind_at(t + dt)],
            turb,
            turb_rates,
        };
        let a = stages.integrate(t, &mut self.x, dt, &mut self.flow_ref);
        self.law_now = false;

        if tick {
            // The controller states advance over the hold (forward Euler, as a sampled autopilot
            // does) with the measurements of the tick (accelerations from RK4's first stage).
            let law = &self.law;
            let period = self.ap_period;
            let m = &law.meas;
            let v_dot_raw = (law.v_ned[0] * a[0] + law.v_ned[1] * a[1]) / m.v_k.max(0.1);
            let ste_dot_raw = m.g * m.h_dot + m.v_k * v_dot_raw;
            self.tecs.s.h_ddot = -a[2];
            self.tecs
                .update(&law.tecs, m, v_dot_raw, ste_dot_raw, period);
            // The yaw rate at the step start is the law's (the law was evaluated at that state).
            self.lat.update(&law.lat, law.phi, law.r, period);
        }
        self.t = t + dt;
        self.ap_phase += dt;

        if let Some(i) = self.x.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::new(format!(
                "state {i} of the aircraft became non-finite at t = {}",
                self.t
            )));
        }
        let h = -self.x[ix::PD];
        if h < self.p.h_crash {
            // The outputs describe the end state.
            self.refresh_law_held(self.ap_period);
            return Ok(StepOutcome::Terminate(format!(
                "aircraft hit the ground at t = {:.3} s: h = {:.2} m below h_crash = {} m (x = {:.1} m, y = {:.1} m, V_k = {:.1} m/s)",
                self.t,
                h,
                self.p.h_crash,
                self.x[ix::PN],
                self.x[ix::PE],
                self.law.meas.v_k
            )));
        }
        Ok(StepOutcome::Continue)
    }

    fn take_warning(&mut self) -> Option<String> {
        self.t_g.take_warning()
    }

    fn end_step(&mut self, _t: f64) {
        // Every output describes the present instant: the law at the state reached, for the command in
        // effect. At a tick whose inputs equal that command (the default: the autopilot ticks at every
        // communication point and reads the command written there) the next step applies it as is.
        if self.initialized && !self.law_now && self.carried.is_none() {
            self.refresh_law_held(self.ap_period);
        }
    }

    fn calculate(&mut self, _t: f64) {
        // A write then a read (before fmi2DoStep) gives the law for the inputs just written, the
        // command the next tick reads (not the command in effect between ticks of a slower autopilot:
        // the SSD's master and Jacobi masters read the outputs before they write). While carried the
        // law stays the carried one (no effort).
        if self.initialized && self.law_stale && self.carried.is_none() {
            let dt = self.law_dt;
            self.refresh_law(dt);
        }
    }
}

fmi2_export::export_fmu!(Aircraft);
