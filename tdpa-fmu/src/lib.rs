//! TDPA FMU: cooperative position synchronisation with a passivity observer / passivity controller,
//! one instance per vehicle (paper sections III, IV; `docs/tdpa-design.md`, corrected by
//! `docs/tdpa-reduced-study.md`).
//!
//! The fixed parameter `side` selects the role: 0 = aircraft (eq. 18, 20; feed-forward `v_land`),
//! 1 = ground vehicle (eq. 19, 21; feed-forward the delayed aircraft x-velocity). The aircraft-side
//! instance also runs the landing state machine ([`landing`]).
//!
//! One PO/PC update per `fmi2DoStep` (`max_step` is infinite), with ΔT = the communication step. Order
//! inside a step (see [`Tdpa::step`]): accept the partner's packet, epoch handshake ([`epoch`]),
//! passivity margin from the vehicle's applied effort of the previous command, input energy of the own
//! port, cooperative controller ([`coop`]), observer and exact PC ([`popc`], [`port`]), outputs.

#![deny(unsafe_code)]

pub mod coop;
pub mod epoch;
pub mod landing;
pub mod model_error;
pub mod popc;
pub mod port;
pub mod sensor;
mod variables;

use coop::{Envelope, Pid, PidGains};
use epoch::{Epoch, epoch_from_lane};
use fmi2_export::{Model, ModelError, ModelInfo, StepOutcome, VarTable};
use landing::{LandingParams, LandingSm};
use model_error::{EffortError, EffortErrorParams};
use popc::{Accounts, PcInput, PcPath, PcSettings, Unseen, pc_step};
use port::{Effort, EffortModel, PortKind, held_effort_gap, power_in, power_of};
use sensor::{SensorError, SensorParams};
use serde::{Deserialize, Serialize};

/// Parameters (fixed at initialization). Units in the variable table; the defaults (the FMU's start
/// values) in `Default`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub side: i32,
    pub port: i32,
    pub effort_mode: i32,
    pub v_land: f64,
    pub pid_x: PidGains,
    pub pid_y: PidGains,
    pub z_sat_min_a: f64,
    pub z_sat_max_a: f64,
    pub z_sat_min_g: f64,
    pub z_sat_max_g: f64,
    pub chi_max: f64,
    pub eps: f64,
    pub f_eps: f64,
    /// Relative effort uncertainty the PC allows for (see [`popc::PcSettings::safety`]).
    pub pc_safety: f64,
    /// Floor of the observer the PC keeps, out of the initial storage ([`popc::PcSettings::floor`]), J.
    /// The default is about three times the largest one-step misprediction of the applied effort's
    /// energy measured in any study (0.0035 J: a gust within the step before a slower autopilot's tick
    /// in a Jacobi master), and a few millionths of the aircraft's E0 in the default landing.
    pub w_floor: f64,
    /// Path of a modified command: 0 = admittance (towards the centre of the feasible set), 1 = flow
    /// scaling (towards the neutral command); see [`popc::PcPath`].
    pub pc_path: i32,
    /// Energy accounting: 0 = paper-literal (eqs. 12, 13 with no initial storage), 1 = initial storage
    /// E0 from the initial offset ([`popc::initial_budget`]).
    pub budget: i32,
    /// Scale of the initial storage (1 = the rule as stated), for studies.
    pub e0_scale: f64,
    pub inputs_at_step_end: bool,
    pub landing: LandingParams,
    /// Perturbation of the effort model the PC sees (studies; zero = exact).
    pub model_err: EffortErrorParams,
    /// Relative-navigation sensor error (off by default).
    pub sensor: SensorParams,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            side: 0,
            port: 1,
            effort_mode: 0,
            v_land: 20.0,
            pid_x: PidGains::ALONG_TRACK,
            pid_y: PidGains::LATERAL,
            z_sat_min_a: 15.0,
            z_sat_max_a: 25.0,
            z_sat_min_g: 12.0,
            z_sat_max_g: 28.0,
            chi_max: 30f64.to_radians(),
            eps: 1e-6,
            f_eps: 1e-3,
            pc_safety: 0.2,
            w_floor: 0.01,
            pc_path: PcPath::default().code(),
            budget: 1,
            e0_scale: 1.0,
            inputs_at_step_end: false,
            landing: LandingParams::default(),
            model_err: EffortErrorParams {
                seed: 1,
                ..EffortErrorParams::default()
            },
            sensor: SensorParams::default(),
        }
    }
}

/// Inputs. Own vehicle state and effort model, the partner's held packet, the switch (defaults: the
/// FMU's start values).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub x: f64,
    pub y: f64,
    pub h: f64,
    pub h_dot: f64,
    pub vx: f64,
    pub vy: f64,
    pub v_k: f64,
    pub chi: f64,
    pub phi: f64,
    pub f: f64,
    pub df_dv: f64,
    /// Slope of the effort line with respect to the height command (aircraft: dT_line_dh), N/m.
    pub df_dh: f64,
    /// Bounds of the effort over all speed commands (aircraft: T_cmd_lo, T_cmd_hi), N.
    pub f_min: f64,
    pub f_max: f64,
    /// Slopes of the bounds with respect to the height command (aircraft: dT_cmd_lo_dh, dT_cmd_hi_dh), N/m.
    pub df_min_dh: f64,
    pub df_max_dh: f64,
    /// Slopes of the effort line and of its bounds with respect to the height-rate command
    /// (aircraft: dT_line_dhdot, dT_cmd_lo_dhdot, dT_cmd_hi_dhdot), N.s/m.
    pub df_dhdot: f64,
    pub df_min_dhdot: f64,
    pub df_max_dhdot: f64,
    pub f_lat: f64,
    pub df_lat_dchi: f64,
    pub f_trim: f64,
    pub f_applied: f64,
    pub f_lat_applied: f64,
    /// The speed and course commands the applied effort belongs to (the vehicle's echo); a negative
    /// speed: not connected, the command this FMU sent at the previous step is taken.
    pub v_applied: f64,
    pub chi_applied: f64,
    /// The longest time the vehicle keeps a command it read in effect (aircraft: `t_cmd_hold`, its
    /// autopilot period), s; the PC reserves the command's energy over it, rounded up to whole
    /// communication steps. 0 (not connected): the vehicle reads every command, one step.
    pub t_cmd_hold: f64,
    pub x_r: f64,
    pub y_r: f64,
    pub vx_r: f64,
    pub vy_r: f64,
    pub v_r: f64,
    pub f_r: f64,
    pub f_lat_r: f64,
    pub fx_r: f64,
    pub fy_r: f64,
    pub e_in_r: f64,
    pub epoch_r: f64,
    pub t_sent_r: f64,
    pub valid_r: bool,
    pub tdpa_on: bool,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            vx: 20.0,
            v_k: 20.0,
            // Unbounded effort until the vehicle publishes its bounds.
            f_min: -1e12,
            f_max: 1e12,
            tdpa_on: true,
            ..Inputs::zero()
        }
    }
}

impl Inputs {
    /// Every input zero (false), the base of the defaults.
    fn zero() -> Self {
        Inputs {
            x: 0.0,
            y: 0.0,
            h: 0.0,
            h_dot: 0.0,
            vx: 0.0,
            vy: 0.0,
            v_k: 0.0,
            chi: 0.0,
            phi: 0.0,
            f: 0.0,
            df_dv: 0.0,
            df_dh: 0.0,
            f_min: 0.0,
            f_max: 0.0,
            df_min_dh: 0.0,
            df_max_dh: 0.0,
            df_dhdot: 0.0,
            df_min_dhdot: 0.0,
            df_max_dhdot: 0.0,
            f_lat: 0.0,
            df_lat_dchi: 0.0,
            f_trim: 0.0,
            f_applied: 0.0,
            f_lat_applied: 0.0,
            v_applied: -1.0,
            chi_applied: 0.0,
            t_cmd_hold: 0.0,
            x_r: 0.0,
            y_r: 0.0,
            vx_r: 0.0,
            vy_r: 0.0,
            v_r: 0.0,
            f_r: 0.0,
            f_lat_r: 0.0,
            fx_r: 0.0,
            fy_r: 0.0,
            e_in_r: 0.0,
            epoch_r: 0.0,
            t_sent_r: 0.0,
            valid_r: false,
            tdpa_on: false,
        }
    }
}

/// The newest accepted packet of the partner (held through loss; older packets are ignored).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Held {
    pub valid: bool,
    pub t_sent: f64,
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub effort: Effort,
    pub e_in: f64,
    pub epoch: Option<i64>,
}

/// A command this FMU sent, with the effort its model predicted for it and the trim of its step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SentCmd {
    pub v: f64,
    pub chi: f64,
    pub f_pred: f64,
    pub f_lat_pred: f64,
    pub trim: f64,
}

/// Internal state.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub pid_x: Pid,
    pub pid_y: Pid,
    pub acc: Accounts,
    pub epoch: Epoch,
    pub held: Held,
    /// Command sent at the previous step (the one the vehicle holds), m/s and rad.
    pub v_sent: f64,
    pub chi_sent: f64,
    /// Height command sent at the previous step (the one the aircraft holds), m.
    pub h_sent: f64,
    /// Height-rate command sent at the previous step, m/s.
    pub h_dot_sent: f64,
    /// Along-track clip of the previous command (anti-windup of C_X).
    pub x_clip: i8,
    /// The previous step sent a command whose applied effort arrives now: (dt, course of the vehicle at
    /// its start, rad).
    pub pending_applied: Option<(f64, f64)>,
    /// The commands of this epoch sent at the previous step and at the one before, with their
    /// predictions and trims: the applied effort that arrives belongs to the first in the SSD's stepping
    /// order and to the second in a Jacobi master (the vehicle's echo says which). It is reduced by the
    /// trim of the command's own step, so that prediction and measurement share one reference.
    pub sent: [Option<SentCmd>; 2],
    /// The command the vehicle holds, from its echo (None: the command sent at the previous step).
    pub held_cmd: Option<(f64, f64)>,
    /// Measured effort-model error: the largest |applied - predicted| effort of the recent commands,
    /// fading with [`F_ERR_MEMORY`], N.
    pub f_err: f64,
    /// The effort model the PC used at the previous step (one step of its change is counted while the
    /// vehicle holds its commands, [`PcInput::model_prev`]).
    pub model_prev: Option<EffortModel>,
    /// The warning about a command hold that does not fit the communication step has been given
    /// (once per instance state: a restored earlier state warns again).
    pub hold_warned: bool,
    /// A warning of the step just completed, for [`Model::take_warning`] (not part of the state).
    #[serde(skip)]
    pub warning: Option<String>,
    pub landing: LandingSm,
    pub model_err: EffortError,
    pub sensor: SensorError,
    /// The sensor errors of the present step (relative position m, relative velocity m/s).
    pub sensor_err: [f64; 4],
}

/// Outputs.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub v_k_des: f64,
    pub chi_des: f64,
    pub e_in: f64,
    pub epoch: f64,
    pub f_pred: f64,
    pub f_lat_pred: f64,
    pub fx_pred: f64,
    pub fy_pred: f64,
    /// Packet: the effort the vehicle applied over the previous step (scalar, lateral, vector), N.
    pub f_sent: f64,
    pub f_lat_sent: f64,
    pub fx_sent: f64,
    pub fy_sent: f64,
    /// Effort error e the PC allowed for at this step, N.
    pub e_err: f64,
    /// Effort drift d the PC allowed for at this step at the unmodified command, N.
    pub e_drift: f64,
    pub x_rel_hat: f64,
    pub y_rel_hat: f64,
    pub age: f64,
    pub v_hat: f64,
    pub chi_hat: f64,
    pub w: f64,
    pub beta: f64,
    pub lambda: f64,
    pub e_in_obs: f64,
    pub e_out: f64,
    pub e_out_sent: f64,
    pub e_pc: f64,
    pub e0: f64,
    pub pc_active: bool,
    pub margin: f64,
    pub margin_pred: f64,
    pub n_pc: i32,
    pub n_incomplete: i32,
    pub n_guard: i32,
    pub n_resets: i32,
    pub h_des: f64,
    pub h_dot_des: f64,
    pub flare: bool,
    pub phase: i32,
    pub n_retry: i32,
    pub landed: bool,
}

/// The TDPA / cooperative-controller FMU model.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Tdpa {
    pub p: Params,
    pub u: Inputs,
    pub s: State,
    pub y: Outputs,
}

/// Memory of the measured effort-model error (its fading time constant), s.
pub const F_ERR_MEMORY: f64 = 1.0;

fn count(n: i32) -> i32 {
    n.saturating_add(1)
}

impl Tdpa {
    /// +1 on the aircraft, -1 on the ground vehicle (see [`coop`]).
    fn side_sign(&self) -> f64 {
        if self.p.side == 0 { 1.0 } else { -1.0 }
    }

    fn port_kind(&self) -> PortKind {
        PortKind::from_code(self.p.port).unwrap_or_default()
    }

    fn envelope(&self) -> Envelope {
        let (v_min, v_max) = if self.p.side == 0 {
            (self.p.z_sat_min_a, self.p.z_sat_max_a)
        } else {
            (self.p.z_sat_min_g, self.p.z_sat_max_g)
        };
        Envelope {
            v_min,
            v_max,
            chi_max: self.p.chi_max,
        }
    }

    fn settings(&self) -> PcSettings {
        PcSettings {
            eps: self.p.eps,
            f_eps: self.p.f_eps,
            safety: self.p.pc_safety,
            floor: self.p.w_floor,
            path: PcPath::from_code(self.p.pc_path).unwrap_or_default(),
            ..PcSettings::default()
        }
    }

    /// Trim effort subtracted in deviation mode (0 in total mode), N.
    fn trim(&self) -> f64 {
        if self.p.effort_mode == 1 {
            self.u.f_trim
        } else {
            0.0
        }
    }

    fn validate(&self) -> Result<(), ModelError> {
        let p = &self.p;
        let fail = |m: String| Err(ModelError::new(m));
        if !(0..=1).contains(&p.side) {
            return fail(format!(
                "parameter side = {} must be 0 (aircraft) or 1 (ground)",
                p.side
            ));
        }
        if PortKind::from_code(p.port).is_none() {
            return fail(format!(
                "parameter port = {} must be 0 (scalar) or 1 (2-D)",
                p.port
            ));
        }
        if PcPath::from_code(p.pc_path).is_none() {
            return fail(format!(
                "parameter pc_path = {} must be 0 (admittance) or 1 (flow scaling)",
                p.pc_path
            ));
        }
        if !(0..=1).contains(&p.budget) {
            return fail(format!(
                "parameter budget = {} must be 0 (paper-literal) or 1 (initial storage E0)",
                p.budget
            ));
        }
        if !(0..=1).contains(&p.effort_mode) {
            return fail(format!(
                "parameter effort_mode = {} must be 0 (total) or 1 (deviation from trim)",
                p.effort_mode
            ));
        }
        for (axis, g) in [("x", &p.pid_x), ("y", &p.pid_y)] {
            for (name, v) in [("kp", g.kp), ("ki", g.ki), ("kd", g.kd)] {
                if !(v.is_finite() && v >= 0.0) {
                    return fail(format!(
                        "parameter {name}_{axis} = {v} must be finite and >= 0"
                    ));
                }
            }
        }
        if !(p.pid_x.t_f.is_finite() && p.pid_x.t_f >= 0.0) {
            return fail(format!(
                "parameter T_f = {} s must be finite and >= 0",
                p.pid_x.t_f
            ));
        }
        // dv_x_max and dv_y_max are declared positive and v_land has a positive range
        // (`src/variables.rs`): the layer refuses a value <= 0 when it is set.
        for (lo_n, lo, hi_n, hi) in [
            ("Z_sat_min_a", p.z_sat_min_a, "Z_sat_max_a", p.z_sat_max_a),
            ("Z_sat_min_g", p.z_sat_min_g, "Z_sat_max_g", p.z_sat_max_g),
        ] {
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi) {
                return fail(format!(
                    "parameters {lo_n} = {lo} m/s and {hi_n} = {hi} m/s must satisfy 0 < {lo_n} < {hi_n} (inverted or empty saturation bounds)"
                ));
            }
            if !(lo <= p.v_land && p.v_land <= hi) {
                return fail(format!(
                    "parameter v_land = {} m/s must lie within [{lo_n}, {hi_n}] = [{lo}, {hi}] m/s (the PC's neutral command)",
                    p.v_land
                ));
            }
        }
        if !(p.chi_max.is_finite() && p.chi_max > 0.0 && p.chi_max < std::f64::consts::FRAC_PI_2) {
            return fail(format!(
                "parameter chi_max = {} rad must be in (0, pi/2)",
                p.chi_max
            ));
        }
        if !(p.eps.is_finite() && p.eps >= 0.0) {
            return fail(format!(
                "parameter eps = {} J must be finite and >= 0",
                p.eps
            ));
        }
        if !(p.f_eps.is_finite() && p.f_eps >= 0.0) {
            return fail(format!(
                "parameter f_eps = {} N must be finite and >= 0",
                p.f_eps
            ));
        }
        p.landing.validate().map_err(ModelError::new)
    }

    /// Accept the partner's packet if it is valid and not older than the one held.
    fn accept_packet(&mut self) {
        let u = &self.u;
        if !(u.valid_r && u.t_sent_r.is_finite()) {
            return;
        }
        if self.s.held.valid && u.t_sent_r < self.s.held.t_sent {
            return; // reordered: an older packet never replaces a newer one
        }
        self.s.held = Held {
            valid: true,
            t_sent: u.t_sent_r,
            x: u.x_r,
            y: u.y_r,
            vx: u.vx_r,
            vy: u.vy_r,
            effort: Effort {
                f: u.f_r,
                f_lat: u.f_lat_r,
                vec: [u.fx_r, u.fy_r],
            },
            e_in: u.e_in_r,
            epoch: epoch_from_lane(u.epoch_r),
        };
    }

    fn effort_model(&self) -> EffortModel {
        // The bounds move with h_des by their own slopes (exact while no limit changes in the step); two
        // different slopes can cross them over a height step, and then the effort is the one value left.
        let dh = self.y.h_des - self.s.h_sent;
        let dhd = self.y.h_dot_des - self.s.h_dot_sent;
        let f_min = self.u.f_min - self.trim() + self.u.df_min_dh * dh + self.u.df_min_dhdot * dhd;
        let f_max =
            (self.u.f_max - self.trim() + self.u.df_max_dh * dh + self.u.df_max_dhdot * dhd)
                .max(f_min);
        EffortModel {
            // The effort at the held speed command and at the height command about to be sent: the
            // state machine has already moved h_des in this step (exact for an effort affine in h_des).
            f: self.u.f - self.trim() + self.u.df_dh * dh + self.u.df_dhdot * dhd,
            f_min,
            f_max,
            df_dv: self.u.df_dv,
            v_held: self.s.held_cmd.map_or(self.s.v_sent, |c| c.0),
            f_lat: self.u.f_lat,
            df_lat_dchi: self.u.df_lat_dchi,
            chi_held: self.s.held_cmd.map_or(self.s.chi_sent, |c| c.1),
            chi_act: self.u.chi,
        }
    }

    fn set_effort_outputs(&mut self, m: &EffortModel) {
        let e = m.effort(self.y.v_k_des, self.y.chi_des);
        self.y.f_pred = e.f;
        self.y.f_lat_pred = e.f_lat;
        self.y.fx_pred = e.vec[0];
        self.y.fy_pred = e.vec[1];
    }

    /// Once per instance state: a vehicle whose command hold neither fills whole steps nor divides one
    /// reads its commands inside a step, which the passivity accounting does not cover.
    fn warn_if_the_hold_misfits(&mut self, dt: f64) {
        if !self.s.hold_warned && !hold_fits_steps(self.u.t_cmd_hold, dt) {
            self.s.hold_warned = true;
            self.s.warning = Some(format!(
                "input t_cmd_hold = {} s is neither a whole number of communication steps ({dt} s) \
                 nor divides one: the vehicle reads commands inside a step, whose applied effort then \
                 mixes two commands; the passivity accounting assumes a command changes only at a \
                 communication point, so the margin may fall below -eps",
                self.u.t_cmd_hold
            ));
        }
    }

    /// The packet's effort: the one applied over the previous step, or none.
    fn set_sent_effort(&mut self, e: Option<&Effort>) {
        let (f, f_lat, vec) = e.map_or((0.0, 0.0, [0.0; 2]), |e| (e.f, e.f_lat, e.vec));
        self.y.f_sent = f;
        self.y.f_lat_sent = f_lat;
        self.y.fx_sent = vec[0];
        self.y.fy_sent = vec[1];
    }

    fn set_account_outputs(&mut self) {
        let a = &self.s.acc;
        self.y.e_in = a.e_in_own;
        self.y.epoch = self.s.epoch.epoch as f64;
        self.y.e_in_obs = a.e_in_r;
        self.y.e_out = a.e_out;
        self.y.e_out_sent = a.e_out_sent;
        self.y.e_pc = a.e_pc();
        self.y.margin = a.margin_applied();
        self.y.margin_pred = a.credit() - a.e_out_sent;
        self.y.e0 = a.e0;
        self.y.n_resets = i32::try_from(self.s.epoch.n_resets).unwrap_or(i32::MAX);
    }

    /// Landing state machine outputs (aircraft side only; the ground side holds h_des at its start).
    fn landing_step(&mut self, dt: f64) {
        if self.p.side != 0 {
            return;
        }
        let v_rel = if self.s.held.valid {
            let e = &self.s.sensor_err;
            [
                self.s.held.vx - self.u.vx + e[2],
                self.s.held.vy - self.u.vy + e[3],
            ]
        } else {
            [f64::INFINITY, f64::INFINITY]
        };
        let rel = if self.s.held.valid {
            [self.y.x_rel_hat, self.y.y_rel_hat]
        } else {
            [f64::INFINITY, f64::INFINITY]
        };
        let obs = landing::Observation {
            x_rel: rel[0],
            y_rel: rel[1],
            v_rel,
            h: self.u.h,
            h_dot: self.u.h_dot,
            phi: self.u.phi,
        };
        self.s.landing.step(&self.p.landing, &obs, dt);
        self.set_landing_outputs();
    }

    fn set_landing_outputs(&mut self) {
        let l = &self.s.landing;
        self.y.h_des = l.h_des;
        self.y.h_dot_des = l.h_dot_des;
        self.y.flare = l.flare();
        self.y.phase = l.phase as i32;
        self.y.n_retry = i32::try_from(l.n_retry).unwrap_or(i32::MAX);
        self.y.landed = l.phase == landing::Phase::Landed;
    }
}

impl Model for Tdpa {
    const INFO: ModelInfo = ModelInfo {
        name: "Tdpa",
        description: "Cooperative position synchronisation with TDPA passivity observer/controller and landing state machine (one instance per vehicle)",
        start_time: 0.0,
        stop_time: 120.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        variables::declare(t);
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        self.validate()?;
        let on = self.u.tdpa_on;
        self.s = State {
            epoch: Epoch::new(on),
            // The neutral command: zero flow on both ports, so nothing is sent before it is passivated.
            v_sent: self.p.v_land,
            chi_sent: 0.0,
            landing: LandingSm::new(&self.p.landing, self.p.side == 0),
            model_err: EffortError::new(&self.p.model_err),
            sensor: SensorError::new(&self.p.sensor),
            ..State::default()
        };
        self.y = Outputs {
            v_k_des: self.p.v_land,
            chi_des: 0.0,
            v_hat: self.p.v_land,
            lambda: 1.0,
            ..Outputs::default()
        };
        self.set_landing_outputs();
        self.s.h_sent = self.y.h_des;
        self.s.h_dot_sent = self.y.h_dot_des;
        let m = self.effort_model();
        self.set_effort_outputs(&m);
        self.set_account_outputs();
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        self.validate().map_err(|e| e.to_string())
    }

    fn take_warning(&mut self) -> Option<String> {
        self.s.warning.take()
    }

    fn max_step(&self) -> f64 {
        // One PO/PC update per communication step: ΔT is the real step.
        f64::INFINITY
    }

    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        if self.u.f_min > self.u.f_max {
            return Err(ModelError::new(format!(
                "inputs f_min = {} N and f_max = {} N: the effort bounds must satisfy f_min <= f_max",
                self.u.f_min, self.u.f_max
            )));
        }
        let kind = self.port_kind();
        let v_land = self.p.v_land;
        let t_now = if self.p.inputs_at_step_end { t + dt } else { t };

        // 1. Partner packet and 2. epoch handshake.
        self.accept_packet();
        let held = self.s.held;
        let pkt_epoch = if held.valid { held.epoch } else { None };
        if self.s.epoch.update(self.u.tdpa_on, pkt_epoch) {
            self.s.acc = Accounts::default();
            self.s.pending_applied = None;
            self.s.sent = [None; 2];
        }
        if let Some(e) = pkt_epoch
            && self.s.epoch.accepts(e)
        {
            self.s.acc.receive_e_in(held.e_in);
        }

        // 3. Passivity margin: the previous command's power with the effort the vehicle applied. That
        //    applied effort is also what the packet carries to the partner for its input energy (eq. 6
        //    with the paper's f = T_cmd): the partner's credit then rests on applied quantities only,
        //    whatever the error of the effort model this PC sizes its command with. Before the first
        //    applied effort of an epoch the packet carries none (no input energy: the safe side).
        //    The applied effort belongs to the command the vehicle echoes (`v_applied`, `chi_applied`):
        //    in the SSD's stepping order the one sent at the previous step, in a Jacobi master the one
        //    before it. Without an echo, the previous step's command.
        self.set_sent_effort(None);
        let mut applied_prev = None;
        // The power of that applied effort with its command, W: what a vehicle holding the command
        // draws again at its next step.
        let mut p_held = 0.0;
        let echo = (self.u.v_applied >= 0.0
            && self.u.v_applied.is_finite()
            && self.u.chi_applied.is_finite())
        .then_some((self.u.v_applied, self.u.chi_applied));
        self.s.held_cmd = echo;
        if let (Some((dt_prev, chi_act_prev)), [Some(latest), prev]) =
            (self.s.pending_applied.take(), self.s.sent)
        {
            // The command it belongs to, and whether this FMU predicted its effort (an echo of a
            // command it did not send, e.g. the vehicle's initial one, has no prediction to measure).
            let (cmd, predicted) = match (echo, prev) {
                (Some(e), _) if e == (latest.v, latest.chi) => (latest, true),
                (Some(e), Some(p)) if e == (p.v, p.chi) => (p, true),
                (Some((v, c)), _) => (
                    SentCmd {
                        v,
                        chi: c,
                        ..latest
                    },
                    false,
                ),
                (None, _) => (latest, true),
            };
            let fl = self.u.f_applied - cmd.trim;
            let fn_ = self.u.f_lat_applied;
            let (s, c) = chi_act_prev.sin_cos();
            let e = Effort {
                f: fl,
                f_lat: fn_,
                vec: [fl * c - fn_ * s, fl * s + fn_ * c],
            };
            let p = power_of(kind, &e, cmd.v, cmd.chi, v_land);
            p_held = p;
            self.s.acc.e_out_applied += dt_prev * p.max(0.0);
            self.set_sent_effort(Some(&e));
            // For the held-effort gap: the same effort on the trim reference of this step's model.
            applied_prev = Some((self.u.f_applied - self.trim(), fn_));
            // The model's error on that command, measured: it bounds the next command's error when the
            // error varies slowly (offset, slope, lag), and fades so that a past transient is forgotten.
            let err = match kind {
                PortKind::Scalar => (fl - cmd.f_pred).abs(),
                PortKind::Vector => (fl - cmd.f_pred).hypot(fn_ - cmd.f_lat_pred),
            };
            let fade = (-dt_prev / F_ERR_MEMORY).exp();
            self.s.f_err = if !predicted {
                fade * self.s.f_err
            } else if err.is_finite() {
                err.max(fade * self.s.f_err)
            } else {
                self.s.f_err
            };
        }

        // 4. Input energy of the own port (eq. 6): partner's delayed effort times own measured flow.
        if held.valid {
            let p_in = power_in(kind, &held.effort, self.u.v_k, self.u.vx, self.u.vy, v_land);
            self.s.acc.accumulate_input(p_in, dt);
        }

        // 5. Cooperative controller (eqs. 18-21, 1) and Z_sat.
        let env = self.envelope();
        let (v_hat, chi_hat) = if held.valid {
            let sgn = self.side_sign();
            let age = (t_now - held.t_sent).max(0.0);
            // What the controller receives: the true relative position plus the sensor error.
            let e = self.s.sensor.step(&self.p.sensor, dt);
            self.s.sensor_err = [e.pos[0], e.pos[1], e.vel[0], e.vel[1]];
            let x_rel = coop::extrapolated_rel(sgn, self.u.x, held.x, held.vx, age) + e.pos[0];
            let y_rel = coop::extrapolated_rel(sgn, self.u.y, held.y, held.vy, age) + e.pos[1];
            let cx = self.s.pid_x.update(
                &self.p.pid_x,
                sgn * x_rel,
                dt,
                self.s.x_clip > 0,
                self.s.x_clip < 0,
            );
            let cy = self
                .s
                .pid_y
                .update(&self.p.pid_y, sgn * y_rel, dt, false, false);
            let ff_x = if self.p.side == 0 { v_land } else { held.vx };
            let cmd = coop::transform(ff_x, cx.u, cy.u, &env);
            self.s.x_clip = cmd.x_clip;
            self.y.x_rel_hat = x_rel;
            self.y.y_rel_hat = y_rel;
            self.y.age = age;
            (cmd.v, cmd.chi)
        } else {
            // No partner data yet: the neutral command (zero flow).
            self.s.pid_x.reset();
            self.s.pid_y.reset();
            (v_land, 0.0)
        };

        // 6. Landing state machine (aircraft side): h_des of this step, before the PC, so that the
        //    effort model includes the thrust change the new height command causes.
        self.landing_step(dt);

        // 7. Observer and exact PC (eqs. 12-17), with the initial storage fixed at the first step of the
        //    epoch that knows the partner's position.
        let model = self
            .s
            .model_err
            .perturb(&self.p.model_err, self.effort_model(), dt);
        // The model's effort at the held command should continue the effort the vehicle applied with
        // that command over the last step, up to what changes the effort at a fixed speed command (the
        // vehicle's own drift and, on the aircraft, the thrust change the new height command causes).
        // Their difference shows an error of the model at the held command (an offset, a lag, noise) at
        // this step, one step before the comparison of applied and predicted effort (`f_err`) can.
        // Both efforts are on this step's trim reference (deviation mode).
        let f_gap = applied_prev.map_or(0.0, |(fl, fn_)| held_effort_gap(kind, &model, fl, fn_));
        if !self.s.acc.e0_set && held.valid {
            self.s.acc.e0_set = true;
            if self.p.budget == 1 {
                let sgn = self.side_sign();
                let rel = [sgn * self.y.x_rel_hat, sgn * self.y.y_rel_hat];
                // The effort that acts through this port: the scalar port stores no lateral energy.
                let f = model.held_vector(kind);
                self.s.acc.e0 = self.p.e0_scale * popc::initial_budget(rel, f);
            }
        }
        let settings = self.settings();
        let e_err = if self.p.pc_safety > 0.0 {
            let e = self.s.f_err.max(f_gap);
            if e.is_finite() { e } else { self.s.f_err }
        } else {
            0.0
        };
        self.y.e_err = e_err;
        let dt_hold = hold_horizon(self.u.t_cmd_hold, dt);
        let holds = dt_hold > dt;
        self.warn_if_the_hold_misfits(dt);
        let unseen = holds.then(|| {
            let (v_prev, chi_prev) = self.s.sent[0].map_or((v_land, 0.0), |c| (c.v, c.chi));
            Unseen {
                p_held,
                v_prev,
                chi_prev,
            }
        });
        let model_prev = self.s.model_prev.replace(model).filter(|_| holds);
        self.y.e_drift = model_prev.map_or(0.0, |p| model.drift_from(&p, kind, v_hat, chi_hat));
        let out = pc_step(
            &mut self.s.acc,
            &PcInput {
                kind,
                model: &model,
                v_hat,
                chi_hat,
                v_land,
                dt,
                dt_hold,
                unseen,
                model_prev: model_prev.as_ref(),
                enabled: self.u.tdpa_on,
                settings: &settings,
                f_err: e_err,
            },
        );

        // 8. Outputs.
        self.y.v_hat = v_hat;
        self.y.chi_hat = chi_hat;
        self.y.v_k_des = out.v;
        self.y.chi_des = out.chi;
        self.y.w = out.w;
        self.y.beta = out.beta;
        self.y.lambda = out.lambda;
        self.y.pc_active = out.active;
        if out.active {
            self.y.n_pc = count(self.y.n_pc);
        }
        if out.incomplete {
            self.y.n_incomplete = count(self.y.n_incomplete);
        }
        if out.guarded {
            self.y.n_guard = count(self.y.n_guard);
        }
        self.set_effort_outputs(&model);
        self.s.v_sent = out.v;
        self.s.chi_sent = out.chi;
        self.s.pending_applied = Some((dt, self.u.chi));
        self.s.sent = [
            Some(SentCmd {
                v: out.v,
                chi: out.chi,
                f_pred: self.y.f_pred,
                f_lat_pred: self.y.f_lat_pred,
                trim: self.trim(),
            }),
            self.s.sent[0],
        ];
        // The margin reported now pairs E_in of the previous step with the applied energy up to it;
        // the E_in used for this step's command pairs with its applied effort at the next step.
        self.set_account_outputs();
        self.s.acc.e_in_r_prev = self.s.acc.e_in_r;
        self.s.h_sent = self.y.h_des;
        self.s.h_dot_sent = self.y.h_dot_des;
        Ok(StepOutcome::Continue)
    }
}

/// Whether a vehicle reading its commands every `t_cmd_hold` reads them at communication points only:
/// the hold is a whole number of steps `dt`, or a whole number of holds make a step (0: every command).
fn hold_fits_steps(t_cmd_hold: f64, dt: f64) -> bool {
    let whole = |r: f64| (r - r.round()).abs() <= 1e-9 * r;
    !(t_cmd_hold > 0.0 && dt > 0.0)
        || if t_cmd_hold >= dt {
            whole(t_cmd_hold / dt)
        } else {
            whole(dt / t_cmd_hold)
        }
}

/// The PC's reserve horizon for a vehicle that keeps a command in effect for up to `t_cmd_hold` (s): whole
/// communication steps of length `dt`, at least one (a command is in effect for the next step). A
/// relative tolerance keeps an autopilot period of exactly n steps at n despite rounding.
fn hold_horizon(t_cmd_hold: f64, dt: f64) -> f64 {
    let n = (t_cmd_hold / dt * (1.0 - 1e-9)).ceil();
    if n.is_finite() && n > 1.0 { n * dt } else { dt }
}

fmi2_export::export_fmu!(Tdpa);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pc_path_parameter_selects_the_path() {
        let mut m = Tdpa::default();
        assert_eq!(m.settings().path, PcPath::FlowScaling);
        m.p.pc_path = 0;
        assert_eq!(m.settings().path, PcPath::Admittance);
        assert!(m.validate().is_ok());
        m.p.pc_path = 2;
        assert!(m.validate().is_err());
    }

    #[test]
    fn the_reserve_horizon_is_whole_steps_of_the_vehicles_hold() {
        let dt = 0.01;
        // A vehicle that reads every command (or no connection): one step.
        for t_cmd_hold in [0.0, 0.005, 0.01, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(hold_horizon(t_cmd_hold, dt), dt, "{t_cmd_hold}");
        }
        // An autopilot that ticks every second step holds a command for two; a period between whole
        // steps rounds up.
        assert_eq!(hold_horizon(0.02, dt), 2.0 * dt);
        assert_eq!(hold_horizon(0.015, dt), 2.0 * dt);
        assert_eq!(hold_horizon(0.03 + 1e-15, dt), 3.0 * dt);
    }

    #[test]
    fn a_hold_fits_the_steps_when_its_ticks_fall_on_communication_points() {
        let dt = 0.01;
        for t_cmd_hold in [0.0, 0.001, 0.005, 0.01, 0.02, 0.03 + 1e-15, 0.05] {
            assert!(hold_fits_steps(t_cmd_hold, dt), "{t_cmd_hold}");
        }
        for t_cmd_hold in [0.003, 0.015, 0.025, 0.035, f64::INFINITY] {
            assert!(!hold_fits_steps(t_cmd_hold, dt), "{t_cmd_hold}");
        }
    }
}
