//! Total Energy Control System for the longitudinal axis, PX4 `TECSControl` rate form (PX4
//! `src/lib/tecs`; settings in `docs/aircraft-model.md`, section 5), run on **ground speed**, in
//! thrust units, with a pitch loop to the elevator.
//!
//! Names follow PX4 (`FW_T_*` parameters; `STE`, `SPE`, `SKE`, `SEB` = specific total, potential,
//! kinetic energy and energy balance; rates in m^2/s^3). One evaluation per internal step; the law
//! ([`evaluate`]) is a pure function of the measurements, the controller state and the inputs, and the
//! state update ([`update`]) follows it. That split gives the effort model of the aircraft's energy port
//! (`docs/tdpa-reduced-study.md`, finding 3): evaluated at the present state, the thrust command is
//! affine in the ground-speed command `V_k_des` until a limit acts, and `dT_cmd_dV` is its exact
//! slope.
//!
//! ## Law (each line says where the limits act)
//! 1. Speed setpoint: `V_sp = clamp(V_k_des, FW_AIRSPD_MIN + dV_w, FW_AIRSPD_MAX + dV_w)`, `dV_w = V_k - V_a`
//!    (the airspeed envelope mapped to ground speed); under-speed pulls it to the lower bound:
//!    `V_sp <- r V_lo + (1 - r) V_sp`.
//! 2. `V_dot_sp = clamp((V_sp - V_k)/FW_T_TAS_TC, 0.5 STE_min/V_k, 0.5 STE_max/V_k)` (PX4's split of the
//!    energy-rate capability), `STE_max = g FW_T_CLMB_MAX`, `STE_min = -g FW_T_SINK_MIN`.
//! 3. Altitude reference `h_ref_dot = clamp(h_dot_des + (h_des - h_ref)/FW_T_ALT_TC, -FW_T_SINK_R_SP,
//!    FW_T_CLMB_R_SP)` (a smooth stand-in for PX4's jerk-limited trajectory, with the commanded
//!    trajectory's own rate `h_dot_des` fed forward, as PX4's height-rate setpoint), then
//!    `h_dot_sp = clamp((h_ref - h)/FW_T_ALT_TC + FW_T_HRATE_FF h_ref_dot + (1 - FW_T_HRATE_FF) h_dot_des,
//!    -FW_T_SINK_MAX, FW_T_CLMB_MAX)`: the commanded rate enters with gain 1, so a height ramp is
//!    followed without a steady lag (with `h_dot_des = 0` this is PX4's law unchanged).
//! 4. `SPE_dot_sp = g h_dot_sp`, `SKE_dot_sp = V_k V_dot_sp`, `STE_dot_sp = clamp(SPE + SKE, STE_min, STE_max)`;
//!    estimates `SPE_dot = g h_dot`, `SKE_dot = V_k V_dot_f` (`V_dot_f` low-pass `FW_T_SPD_R_TC`, standing in
//!    for PX4's airspeed filter), `STE_dot_est` low-pass `FW_T_STE_R_TC` of `SPE_dot + SKE_dot`.
//! 5. **Thrust** (the PX4 throttle law scaled to newtons: PX4's `thr / (STE_max - STE_min)` normalisation
//!    becomes `m / V_k`, the thrust that produces one unit of specific energy rate):
//!    `T_unc = T_trim(V_a) + D_i(V_a) tan^2(phi) + (m/V_k)[STE_dot_sp + FW_T_THR_DAMP (STE_dot_sp - STE_dot_est)] + I_thr`
//!    (the feed-forward is the model's level trim thrust plus the induced drag of the load factor, instead
//!    of PX4's `thr_trim` and `FW_T_RLL2THR`), under-speed blend `T = r T_max + (1 - r) T_unc`, then
//!    `T_cmd = clamp(T, T_min(V_a), T_max(V_a))` (what the propeller can give at this airspeed).
//!    `I_thr' = FW_T_I_GAIN_THR (m/V_k)(STE_dot_sp - STE_dot_est)(1 - r)`, frozen when `T_cmd` sits on
//!    a limit and the error pushes further (PX4: the integrator only moves in the unsaturating direction),
//!    and bounded by `|I_thr| <= FW_T_I_THR_MAX`.
//!    The throttle is `T_cmd` through the closed-form inverse propeller model at `V_a`.
//! 6. **Effort slope**: before any limit acts,
//!    `dT_cmd/dV_k_des = (1 - r)^2 (m/V_k)(1 + FW_T_THR_DAMP) V_k / FW_T_TAS_TC`; zero when the speed
//!    envelope, the `V_dot_sp` or `STE_dot_sp` clamp or the thrust limits are active.
//! 7. **Pitch** (in flare, `flare = true`, the speed weight is FL_SPDWEIGHT (default 0: the pitch loop
//!    tracks the height rate only, the thrust keeps holding the total energy) and the damping gain
//!    FL_PTCH_DAMP replaces FW_T_PTCH_DAMP: the climb-rate loop of PX4's flare, fast enough to reject
//!    low-altitude gusts; the thrust law and hence the effort model do not change at the switch): weights `w_ske = clamp(SPDWEIGHT, 0, 1)`, `w_spe = clamp(2 - SPDWEIGHT, 0, 1)` with
//!    `SPDWEIGHT <- 2r + (1 - r) SPDWEIGHT` in under-speed; `SEB = w_spe SPE - w_ske SKE` (setpoint and
//!    estimate).
//!    `theta_sp = alpha_trim cos(phi) + gamma_ff + FW_T_PTCH_DAMP (SEB_sp - SEB_est)/(g V_k) + I_pitch`.
//!    PX4 feeds `FW_T_SEB_R_FF SEB_dot_sp / (g V)` forward, which assumes the throttle adds no energy rate
//!    in the short term. Our thrust law is model-based and does deliver `STE_dot_sp`, so the consistent
//!    feed-forward is the flight-path angle that splits the achievable total rate `STE_ach` as the balance
//!    setpoint asks: `gamma_ff = FW_T_SEB_R_FF (SEB_sp + w_ske STE_ach)/((w_spe + w_ske) g V_k)` (with unit
//!    weights: `h_dot_sp / V_k`). `alpha_trim` is the level-trim angle of attack at `V_a sqrt(cos phi)`
//!    (same lift coefficient as the turn needs); the integrator therefore only carries model error.
//!    `I_pitch' = FW_T_I_GAIN_PIT (SEB_sp - SEB_est)/(g V_k)`, frozen when `theta_sp` is beyond a pitch
//!    limit in the direction of the error. Then `theta_sp` is clamped to `[FW_P_LIM_MIN, FW_P_LIM_MAX]`
//!    and rate-limited by `dt FW_T_VERT_ACC / V_k` (PX4).
//! 8. **Elevator**: `delta_e = delta_e_trim(V_a sqrt(cos phi)) + kp_theta (theta_sp - theta) - kd_theta q`,
//!    clamped to `+-delta_e_max` (Beard & McLain 6.3 with the trim feed-forward of
//!    `docs/aircraft-model.md`, section 4; `kp_theta < 0` because positive elevator pitches the nose
//!    down).

use crate::trim::TrimPoint;
use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// Gains and limits (PX4 names in the FMU table; the defaults, the FMU's start values, in `Default`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TecsParams {
    /// FW_T_CLMB_MAX, m/s.
    pub clmb_max: f64,
    /// FW_T_SINK_MIN, m/s.
    pub sink_min: f64,
    /// FW_T_SINK_MAX, m/s.
    pub sink_max: f64,
    /// FW_T_ALT_TC, s.
    pub alt_tc: f64,
    /// FW_T_TAS_TC (here on ground speed), s.
    pub tas_tc: f64,
    /// FW_T_HRATE_FF, 1.
    pub hrate_ff: f64,
    /// FW_T_STE_R_TC, s.
    pub ste_r_tc: f64,
    /// FW_T_SPD_R_TC (speed-rate filter; not a PX4 parameter), s.
    pub spd_r_tc: f64,
    /// FW_T_THR_DAMP, 1.
    pub thr_damp: f64,
    /// FW_T_I_GAIN_THR, 1/s.
    pub i_gain_thr: f64,
    /// FW_T_I_GAIN_PIT, 1/s.
    pub i_gain_pit: f64,
    /// FW_T_PTCH_DAMP, 1.
    pub ptch_damp: f64,
    /// FW_T_SPDWEIGHT, 1.
    pub spdweight: f64,
    /// Flare: pitch damping gain on the height-rate error (replaces FW_T_PTCH_DAMP), 1.
    pub fl_ptch_damp: f64,
    /// Flare: speed weight (replaces FW_T_SPDWEIGHT), 1.
    pub fl_spdweight: f64,
    /// Flare: pitch setpoint per unit of vertical acceleration error (g), rad.
    pub fl_acc_k: f64,
    /// Flare: pitch-setpoint rate limit as a vertical acceleration (replaces FW_T_VERT_ACC), m/s^2.
    pub fl_vert_acc: f64,
    /// FW_T_SEB_R_FF, 1.
    pub seb_r_ff: f64,
    /// FW_T_VERT_ACC, m/s^2.
    pub vert_acc: f64,
    /// FW_T_CLMB_R_SP, m/s.
    pub clmb_r_sp: f64,
    /// FW_T_SINK_R_SP, m/s.
    pub sink_r_sp: f64,
    /// FW_P_LIM_MIN, FW_P_LIM_MAX, rad.
    pub p_lim_min: f64,
    pub p_lim_max: f64,
    /// FW_AIRSPD_MIN, FW_AIRSPD_MAX, FW_AIRSPD_TRIM, m/s.
    pub airspd_min: f64,
    pub airspd_max: f64,
    pub airspd_trim: f64,
    /// FW_T_I_THR_MAX: bound of the thrust integrator, N.
    pub i_thr_max: f64,
    /// Pitch loop gains, rad/rad and rad/(rad/s), and elevator limit, rad.
    pub kp_theta: f64,
    pub kd_theta: f64,
    pub de_max: f64,
    /// Derived reciprocals (set by [`TecsParams::derive`] at initialization).
    pub inv_tas_tc: f64,
    pub inv_alt_tc: f64,
    pub inv_us_bound: f64,
}

impl Default for TecsParams {
    /// PX4's fixed-wing defaults where the Aerosonde allows them, and the flare gains of
    /// `docs/aircraft-model.md`; the reciprocals are derived at initialization.
    fn default() -> Self {
        let deg = crate::DEG;
        TecsParams {
            clmb_max: 5.0,
            sink_min: 4.0,
            sink_max: 5.0,
            alt_tc: 3.0,
            tas_tc: 2.0,
            hrate_ff: 0.8,
            ste_r_tc: 0.4,
            spd_r_tc: 0.05,
            thr_damp: 0.5,
            i_gain_thr: 0.3,
            i_gain_pit: 0.3,
            ptch_damp: 0.3,
            spdweight: 1.0,
            fl_ptch_damp: 4.0,
            fl_spdweight: 0.0,
            fl_acc_k: 0.2,
            fl_vert_acc: 100.0,
            seb_r_ff: 1.0,
            vert_acc: 7.0,
            clmb_r_sp: 3.0,
            sink_r_sp: 2.0,
            p_lim_min: -20.0 * deg,
            p_lim_max: 20.0 * deg,
            airspd_min: 17.0,
            airspd_max: 26.0,
            airspd_trim: 20.0,
            i_thr_max: 20.0,
            kp_theta: -3.0,
            kd_theta: -0.52,
            de_max: 30.0 * deg,
            inv_tas_tc: 0.0,
            inv_alt_tc: 0.0,
            inv_us_bound: 0.0,
        }
    }
}

impl TecsParams {
    /// Precompute the reciprocals of the time constants and of the under-speed band.
    pub fn derive(&mut self) {
        self.inv_tas_tc = 1.0 / self.tas_tc;
        self.inv_alt_tc = 1.0 / self.alt_tc;
        self.inv_us_bound = 1.0 / (0.15 * self.airspd_trim);
    }
}

/// Controller state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TecsState {
    /// Altitude reference, m.
    pub h_ref: f64,
    /// Filtered STE rate, m^2/s^3.
    pub ste_dot_f: f64,
    /// Filtered ground-speed rate, m/s^2.
    pub v_dot_f: f64,
    /// Thrust integrator, N.
    pub i_thr: f64,
    /// Pitch integrator, rad.
    pub i_pitch: f64,
    /// Last (rate-limited) pitch setpoint, rad.
    pub theta_sp_prev: f64,
    /// Vertical (upward) inertial acceleration measured at the last step start, m/s^2.
    pub h_ddot: f64,
}

/// The height command: target height, the rate of the commanded trajectory (fed forward) and the flare
/// switch, as the landing logic sends them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct HeightCmd {
    /// Desired height, m.
    pub h_des: f64,
    /// Rate of the commanded height trajectory, m/s.
    pub h_dot_des: f64,
    /// Flare mode: the pitch loop's flare gains.
    pub flare: bool,
}

/// Measurements (ideal, from the state) and model data at the present instant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TecsMeas {
    pub h: f64,
    pub h_dot: f64,
    /// Horizontal ground speed, m/s.
    pub v_k: f64,
    /// Airspeed, m/s.
    pub v_a: f64,
    pub theta: f64,
    pub q: f64,
    pub cos_phi: f64,
    pub mass: f64,
    pub g: f64,
    /// `1/m`, `1/g`.
    pub inv_mass: f64,
    pub inv_g: f64,
    /// Thrust limits of the propeller at `v_a`, N.
    pub t_min: f64,
    pub t_max: f64,
    /// Level trim at `v_a` and at `v_a sqrt(cos phi)`.
    pub trim: TrimPoint,
    pub trim_turn: TrimPoint,
}

/// Everything the law computes (outputs and what the update needs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TecsOut {
    pub h_ref_dot: f64,
    pub v_sp: f64,
    pub v_dot_sp: f64,
    pub h_dot_sp: f64,
    pub spe_dot_sp: f64,
    pub ske_dot_sp: f64,
    pub ste_dot_sp: f64,
    pub ste_dot_est: f64,
    pub seb_dot_sp: f64,
    pub seb_dot_est: f64,
    /// Under-speed ratio r, 0..1.
    pub underspeed: f64,
    /// Thrust feed-forward `T_trim + D_i tan^2 phi`, N.
    pub t_ff: f64,
    /// Thrust before and after the under-speed blend and the limits, N.
    pub t_unc: f64,
    pub t_blend: f64,
    pub t_cmd: f64,
    /// Exact slope of `t_cmd` with respect to `V_k_des` (0 when a limit acts), N/(m/s).
    pub dt_cmd_dv: f64,
    /// Exact slope of `t_cmd` with respect to `h_des` (0 when a limit acts), N/m: the landing state
    /// machine moves `h_des` in the same step as the speed command, and the passivity controller must
    /// know the effort of both changes.
    pub dt_cmd_dh: f64,
    /// Exact slope of `t_cmd` with respect to `h_dot_des` (0 when a limit acts), N.s/m.
    pub dt_cmd_dhdot: f64,
    /// A height-rate limit acts (h_ref_dot or h_dot_sp clamped): the thrust does not move with h_des.
    pub h_active: bool,
    /// Slopes of `h_dot_sp` with respect to `h_des` (1/s) and `h_dot_des` (1), 0 where a limit acts.
    pub dhsp_dh: f64,
    pub dhsp_dhdot: f64,
    pub theta_sp_unc: f64,
    pub theta_sp: f64,
    pub delta_e: f64,
}

#[inline]
fn v_floor(v: f64) -> f64 {
    v.max(5.0)
}

/// The TECS law at the present state (module docs). `thrust_hold` replaces the thrust law by a constant
/// command (energy test mode). `dt` is the coming internal step (pitch-setpoint rate limit only).
fn evaluate(
    p: &TecsParams,
    s: &TecsState,
    v_k_des: f64,
    hc: &HeightCmd,
    m: &TecsMeas,
    thrust_hold: Option<f64>,
    dt: f64,
) -> TecsOut {
    let (h_des, h_dot_des) = (hc.h_des, hc.h_dot_des);
    let g = m.g;
    let vk = v_floor(m.v_k);
    let inv_vk = 1.0 / vk;
    let inv_gvk = inv_vk * m.inv_g;
    let ste_max = g * p.clmb_max;
    let ste_min = -g * p.sink_min;

    // Under-speed ratio: 0 at FW_AIRSPD_MIN, 1 at 15 % of the trim speed below it.
    let r = ((p.airspd_min - m.v_a) * p.inv_us_bound).clamp_or_nan(0.0, 1.0);

    // 1. Speed setpoint inside the airspeed envelope.
    let dv_w = m.v_k - m.v_a;
    let (v_lo, v_hi) = (p.airspd_min + dv_w, p.airspd_max + dv_w);
    let v_env = v_k_des.clamp_or_nan(v_lo, v_hi);
    let env_active = v_env != v_k_des;
    let v_sp = r * v_lo + (1.0 - r) * v_env;

    // 2. Speed-rate setpoint.
    let v_dot_unc = (v_sp - m.v_k) * p.inv_tas_tc;
    let v_dot_sp = v_dot_unc.clamp_or_nan(0.5 * ste_min * inv_vk, 0.5 * ste_max * inv_vk);
    let vdot_active = v_dot_sp != v_dot_unc;

    // 3. Height-rate setpoint.
    let inv_alt_tc = p.inv_alt_tc;
    let h_ref_dot_unc = h_dot_des + (h_des - s.h_ref) * inv_alt_tc;
    let h_ref_dot = h_ref_dot_unc.clamp_or_nan(-p.sink_r_sp, p.clmb_r_sp);
    let h_dot_unc =
        (s.h_ref - m.h) * inv_alt_tc + p.hrate_ff * h_ref_dot + (1.0 - p.hrate_ff) * h_dot_des;
    let h_dot_sp = h_dot_unc.clamp_or_nan(-p.sink_max, p.clmb_max);
    let (ref_free, sp_free) = (h_ref_dot == h_ref_dot_unc, h_dot_sp == h_dot_unc);
    let h_active = !(ref_free && sp_free);
    let dhsp_dh = if h_active {
        0.0
    } else {
        p.hrate_ff * inv_alt_tc
    };
    let dhsp_dhdot = match (ref_free, sp_free) {
        (_, false) => 0.0,
        (true, true) => 1.0,
        (false, true) => 1.0 - p.hrate_ff,
    };

    // 4. Specific energy rates.
    let spe_dot_sp = g * h_dot_sp;
    let ske_dot_sp = m.v_k * v_dot_sp;
    let ste_unc = spe_dot_sp + ske_dot_sp;
    let ste_dot_sp = ste_unc.clamp_or_nan(ste_min, ste_max);
    let ste_active = ste_dot_sp != ste_unc;
    let ste_dot_est = s.ste_dot_f;
    let spe_dot_est = g * m.h_dot;
    let ske_dot_est = m.v_k * s.v_dot_f;

    // 5. Thrust.
    let tan2 = (1.0 - m.cos_phi * m.cos_phi) / (m.cos_phi * m.cos_phi);
    let t_ff = m.trim.thrust + m.trim.d_ind * tan2;
    let k_e = m.mass * inv_vk; // N per (m^2/s^3)
    let inv_k_e = vk * m.inv_mass;
    let (t_unc, t_blend, t_cmd, dt_cmd_dv, dt_cmd_dh, dt_cmd_dhdot) = match thrust_hold {
        Some(th) => (th, th, th.clamp_or_nan(m.t_min, m.t_max), 0.0, 0.0, 0.0),
        None => {
            let t_unc =
                t_ff + k_e * (ste_dot_sp + p.thr_damp * (ste_dot_sp - ste_dot_est)) + s.i_thr;
            let t_blend = r * m.t_max + (1.0 - r) * t_unc;
            let t_cmd = t_blend.clamp_or_nan(m.t_min, m.t_max);
            let sat = t_cmd != t_blend;
            // 6. Effort slope: d t_cmd / d V_k_des through V_sp (1 - r), V_dot_sp (1/TAS_TC),
            //    SKE (V_k), the thrust law (m/V_k (1 + THR_DAMP)) and the blend (1 - r).
            let slope = if env_active || vdot_active || ste_active || sat {
                0.0
            } else {
                (1.0 - r) * (1.0 - r) * k_e * (1.0 + p.thr_damp) * m.v_k * p.inv_tas_tc
            };
            //    d t_cmd / d h_des and d h_dot_des through h_dot_sp (dhsp_dh, dhsp_dhdot), SPE (g),
            //    the thrust law and the blend.
            let per_hsp = if ste_active || sat {
                0.0
            } else {
                (1.0 - r) * k_e * (1.0 + p.thr_damp) * g
            };
            (
                t_unc,
                t_blend,
                t_cmd,
                slope,
                per_hsp * dhsp_dh,
                per_hsp * dhsp_dhdot,
            )
        }
    };

    // 7. Pitch.
    let (spdweight, ptch_damp) = if hc.flare {
        (p.fl_spdweight, p.fl_ptch_damp)
    } else {
        (p.spdweight, p.ptch_damp)
    };
    let spdw = 2.0 * r + (1.0 - r) * spdweight;
    let w_ske = spdw.clamp_or_nan(0.0, 1.0);
    let w_spe = (2.0 - spdw).clamp_or_nan(0.0, 1.0);
    let seb_dot_sp = w_spe * spe_dot_sp - w_ske * ske_dot_sp;
    let seb_dot_est = w_spe * spe_dot_est - w_ske * ske_dot_est;
    // Total rate the thrust can deliver (model-based), for the flight-path feed-forward.
    let ste_of = |t: f64| (t - t_ff - s.i_thr) * inv_k_e;
    let ste_ach = match thrust_hold {
        Some(_) => ste_of(t_cmd),
        None => (r * ste_of(m.t_max) + (1.0 - r) * ste_dot_sp)
            .clamp_or_nan(ste_of(m.t_min), ste_of(m.t_max)),
    };
    let wsum = (w_spe + w_ske).max(1e-6);
    let gamma_ff = p.seb_r_ff * (seb_dot_sp + w_ske * ste_ach) * inv_gvk / wsum;
    // Flare: the measured vertical acceleration against the one the height-rate error asks for (the
    // error over the height time constant FW_T_ALT_TC) damps the heave that gusts cause before it
    // shows in the climb rate.
    let acc_term = if hc.flare {
        let a_cmd = (h_dot_sp - m.h_dot) * inv_alt_tc;
        p.fl_acc_k * (a_cmd - s.h_ddot) * m.inv_g
    } else {
        0.0
    };
    let theta_sp_unc = m.trim_turn.alpha * m.cos_phi
        + gamma_ff
        + ptch_damp * (seb_dot_sp - seb_dot_est) * inv_gvk
        + acc_term
        + s.i_pitch;
    let theta_lim = theta_sp_unc.clamp_or_nan(p.p_lim_min, p.p_lim_max);
    let vert_acc = if hc.flare { p.fl_vert_acc } else { p.vert_acc };
    let rate = dt * vert_acc * inv_vk;
    let theta_sp = theta_lim.clamp_or_nan(s.theta_sp_prev - rate, s.theta_sp_prev + rate);

    // 8. Elevator.
    let delta_e = (m.trim_turn.de + p.kp_theta * (theta_sp - m.theta) - p.kd_theta * m.q)
        .clamp_or_nan(-p.de_max, p.de_max);

    TecsOut {
        h_ref_dot,
        v_sp,
        v_dot_sp,
        h_dot_sp,
        spe_dot_sp,
        ske_dot_sp,
        ste_dot_sp,
        ste_dot_est,
        seb_dot_sp,
        seb_dot_est,
        underspeed: r,
        t_ff,
        t_unc,
        t_blend,
        t_cmd,
        dt_cmd_dv,
        dt_cmd_dh,
        dt_cmd_dhdot,
        h_active,
        dhsp_dh,
        dhsp_dhdot,
        theta_sp_unc,
        theta_sp,
        delta_e,
    }
}

/// Exact discrete low-pass gain `1 - e^{-dt/tau}`.
#[inline]
pub fn lp_gain(dt: f64, tau: f64) -> f64 {
    -(-dt / tau).exp_m1()
}

/// The Total Energy Control System as a controller object, in the manner of PX4's `TECS` class
/// (`src/lib/tecs`): its parameters, its state, and the exact filter gains of the present internal
/// step. The aircraft evaluates the law at the start of each internal step ([`Tecs::evaluate`]),
/// holds its commands over the step, and then advances the state ([`Tecs::update`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Tecs {
    /// The parameters (PX4 names), fixed after initialization, derived constants computed.
    pub p: TecsParams,
    /// The controller state.
    pub s: TecsState,
    /// The energy test mode: a constant thrust command, N, in place of the thrust law.
    pub thrust_hold: Option<f64>,
    /// Filter gains `1 - e^{-dt/tau}` of the STE-rate and speed-rate filters for the step `gains_dt`.
    k_ste: f64,
    k_v: f64,
    gains_dt: f64,
}

impl Tecs {
    /// A controller with parameters `p` (derived constants are computed here) and state `s`.
    pub fn new(mut p: TecsParams, s: TecsState, thrust_hold: Option<f64>) -> Self {
        p.derive();
        Tecs {
            p,
            s,
            thrust_hold,
            k_ste: 0.0,
            k_v: 0.0,
            gains_dt: f64::NAN,
        }
    }

    /// The law at the present state for the commands `v_k_des` (m/s) and `hc`, measurements `m`, over
    /// the coming internal step `dt` (s).
    #[inline]
    pub fn evaluate(&self, v_k_des: f64, hc: &HeightCmd, m: &TecsMeas, dt: f64) -> TecsOut {
        evaluate(&self.p, &self.s, v_k_des, hc, m, self.thrust_hold, dt)
    }

    /// Advance the state by `dt` (s) after the law `o` (evaluated with the measurements `m`) was held
    /// over the step. `v_dot_raw` (m/s^2) and `ste_dot_raw` (m^2/s^3) are the measured ground-speed
    /// and specific-total-energy rates at the start of the step.
    #[inline]
    pub fn update(&mut self, o: &TecsOut, m: &TecsMeas, v_dot_raw: f64, ste_dot_raw: f64, dt: f64) {
        if dt != self.gains_dt {
            self.gains_dt = dt;
            self.k_ste = lp_gain(dt, self.p.ste_r_tc);
            self.k_v = lp_gain(dt, self.p.spd_r_tc);
        }
        let gains = (self.k_ste, self.k_v);
        update(
            &self.p,
            &mut self.s,
            o,
            m,
            self.thrust_hold.is_some(),
            v_dot_raw,
            ste_dot_raw,
            gains,
            dt,
        );
    }

    /// The thrust command over the whole range of speed commands at the state the law `o` was
    /// evaluated at ([`EffortLine`]).
    pub fn effort_line(&self, o: &TecsOut, m: &TecsMeas, v_k_des: f64) -> EffortLine {
        effort_line(&self.p, &self.s, o, m, v_k_des, self.thrust_hold.is_some())
    }
}

/// Advance the controller state by `dt` after the law `o` was applied. `v_dot_raw` (m/s^2) and
/// `ste_dot_raw` (m^2/s^3) are the measurements at the start of the step; `(k_ste, k_v)` the filter
/// gains for `dt` ([`lp_gain`]).
#[allow(clippy::too_many_arguments)]
fn update(
    p: &TecsParams,
    s: &mut TecsState,
    o: &TecsOut,
    m: &TecsMeas,
    thrust_hold: bool,
    v_dot_raw: f64,
    ste_dot_raw: f64,
    (k_ste, k_v): (f64, f64),
    dt: f64,
) {
    let inv_vk = 1.0 / v_floor(m.v_k);
    s.h_ref += dt * o.h_ref_dot;
    // Thrust integrator with anti-windup at the thrust limits (acts where T_cmd is clamped).
    if !thrust_hold {
        let rate =
            p.i_gain_thr * m.mass * inv_vk * (o.ste_dot_sp - o.ste_dot_est) * (1.0 - o.underspeed);
        let pushes_up = o.t_blend >= m.t_max && rate > 0.0;
        let pushes_down = o.t_blend <= m.t_min && rate < 0.0;
        if !(pushes_up || pushes_down) {
            s.i_thr = (s.i_thr + dt * rate).clamp_or_nan(-p.i_thr_max, p.i_thr_max);
        }
    }
    // Pitch integrator with anti-windup at the pitch limits.
    let rate = p.i_gain_pit * (o.seb_dot_sp - o.seb_dot_est) * inv_vk * m.inv_g;
    let pushes_up = o.theta_sp_unc >= p.p_lim_max && rate > 0.0;
    let pushes_down = o.theta_sp_unc <= p.p_lim_min && rate < 0.0;
    if !(pushes_up || pushes_down) {
        let span = p.p_lim_max - p.p_lim_min;
        s.i_pitch = (s.i_pitch + dt * rate).clamp_or_nan(-span, span);
    }
    s.theta_sp_prev = o.theta_sp;
    s.ste_dot_f += k_ste * (ste_dot_raw - s.ste_dot_f);
    s.v_dot_f += k_v * (v_dot_raw - s.v_dot_f);
}

/// The thrust command as a function of the speed command over its whole range, at the state `o` was
/// evaluated at, exactly: `t_cmd(V') = clamp(t_line + dt_line_dv (V' - V_k_des), t_cmd_lo, t_cmd_hi)`.
/// Every limit on the speed path (envelope, `V_dot_sp`, `STE_dot_sp`, thrust) is an increasing affine
/// map followed by a clamp, and such a composition is one line clamped to its values at the two ends.
/// Only the effort-model outputs need it, so it is computed on read, not in every internal step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EffortLine {
    /// The law with the speed-path limits removed, at the held command, N; its slope, N/(m/s).
    pub t_line: f64,
    pub dt_line_dv: f64,
    /// The law at the lowest and the highest speed command, N.
    pub t_cmd_lo: f64,
    pub t_cmd_hi: f64,
    /// Slopes in `h_des`, N/m: the line's (0 while a height-rate limit acts), and the bounds' (a bound set
    /// by the envelope or the `V_dot_sp` limit moves like the line, one set by `STE_dot_sp` or thrust not).
    pub dt_line_dh: f64,
    pub dt_lo_dh: f64,
    pub dt_hi_dh: f64,
    /// Slopes in `h_dot_des`, N.s/m (same rule).
    pub dt_line_dhdot: f64,
    pub dt_lo_dhdot: f64,
    pub dt_hi_dhdot: f64,
}

/// [`EffortLine`] of the law `o` = [`evaluate`]`(p, s, v_k_des, _, m, thrust_hold, _)`.
fn effort_line(
    p: &TecsParams,
    s: &TecsState,
    o: &TecsOut,
    m: &TecsMeas,
    v_k_des: f64,
    thrust_hold: bool,
) -> EffortLine {
    if thrust_hold {
        return EffortLine {
            t_line: o.t_cmd,
            t_cmd_lo: o.t_cmd,
            t_cmd_hi: o.t_cmd,
            ..Default::default()
        };
    }
    let g = m.g;
    let inv_vk = 1.0 / v_floor(m.v_k);
    let k_e = m.mass * inv_vk;
    let (ste_min, ste_max) = (-g * p.sink_min, g * p.clmb_max);
    let r = o.underspeed;
    let dv_w = m.v_k - m.v_a;
    let (v_lo, v_hi) = (p.airspd_min + dv_w, p.airspd_max + dv_w);
    let per_hsp = (1.0 - r) * k_e * (1.0 + p.thr_damp) * g;
    let (dt_line_dh, dt_line_dhdot) = (per_hsp * o.dhsp_dh, per_hsp * o.dhsp_dhdot);
    // Steps 1-5 of the law at one end of the envelope (anything beyond it gives the same): the thrust
    // and its slope in h_des.
    let thrust_at = |v_env: f64| {
        let v_sp = r * v_lo + (1.0 - r) * v_env;
        let v_dot = ((v_sp - m.v_k) * p.inv_tas_tc)
            .clamp_or_nan(0.5 * ste_min * inv_vk, 0.5 * ste_max * inv_vk);
        let ste_u = o.spe_dot_sp + m.v_k * v_dot;
        let ste = ste_u.clamp_or_nan(ste_min, ste_max);
        let t_u = o.t_ff + k_e * (ste + p.thr_damp * (ste - o.ste_dot_est)) + s.i_thr;
        let t_b = r * m.t_max + (1.0 - r) * t_u;
        let t_c = t_b.clamp_or_nan(m.t_min, m.t_max);
        let fixed = ste != ste_u || t_c != t_b;
        if fixed {
            (t_c, 0.0, 0.0)
        } else {
            (t_c, dt_line_dh, dt_line_dhdot)
        }
    };
    let ste_line = o.spe_dot_sp + m.v_k * ((r * v_lo + (1.0 - r) * v_k_des - m.v_k) * p.inv_tas_tc);
    let (lo, hi) = (thrust_at(v_lo), thrust_at(v_hi));
    EffortLine {
        t_line: r * m.t_max
            + (1.0 - r)
                * (o.t_ff + k_e * (ste_line + p.thr_damp * (ste_line - o.ste_dot_est)) + s.i_thr),
        dt_line_dv: (1.0 - r) * (1.0 - r) * k_e * (1.0 + p.thr_damp) * m.v_k * p.inv_tas_tc,
        t_cmd_lo: lo.0,
        t_cmd_hi: hi.0,
        dt_line_dh,
        dt_lo_dh: lo.1,
        dt_hi_dh: hi.1,
        dt_line_dhdot,
        dt_lo_dhdot: lo.2,
        dt_hi_dhdot: hi.2,
    }
}

/// The TECS parameters (PX4 names) in the Aircraft FMU's variable table (`src/variables.rs` calls this at their place, so the
/// value references are unchanged).
pub(crate) fn declare(t: &mut fmi2_export::VarTable<crate::Aircraft>) {
    t.parameter(
        "FW_T_CLMB_MAX",
        "TECS maximum climb rate",
        fmi2_export::field!(p.tecs.clmb_max),
    )
    .unit("m/s")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_T_SINK_MIN",
        "TECS sink rate at least thrust (windmilling propeller, about 4 m/s at 20 m/s)",
        fmi2_export::field!(p.tecs.sink_min),
    )
    .unit("m/s")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_T_SINK_MAX",
        "TECS maximum sink rate",
        fmi2_export::field!(p.tecs.sink_max),
    )
    .unit("m/s")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_T_ALT_TC",
        "TECS altitude time constant",
        fmi2_export::field!(p.tecs.alt_tc),
    )
    .unit("s")
    .positive()
    .max(100.0);
    t.parameter(
        "FW_T_TAS_TC",
        "TECS speed time constant (applied to ground speed)",
        fmi2_export::field!(p.tecs.tas_tc),
    )
    .unit("s")
    .positive()
    .max(100.0);
    t.parameter(
        "FW_T_HRATE_FF",
        "TECS height-rate feed-forward",
        fmi2_export::field!(p.tecs.hrate_ff),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "FW_T_STE_R_TC",
        "TECS total energy rate estimate filter time constant",
        fmi2_export::field!(p.tecs.ste_r_tc),
    )
    .unit("s")
    .positive()
    .max(10.0);
    t.parameter(
        "FW_T_SPD_R_TC",
        "Speed-rate estimate filter time constant (stands in for PX4's airspeed filter)",
        fmi2_export::field!(p.tecs.spd_r_tc),
    )
    .unit("s")
    .positive()
    .max(10.0);
    t.parameter(
        "FW_T_THR_DAMP",
        "TECS thrust damping gain",
        fmi2_export::field!(p.tecs.thr_damp),
    )
    .unit("1")
    .range(0.0, 10.0);
    t.parameter(
        "FW_T_I_GAIN_THR",
        "TECS thrust integrator gain",
        fmi2_export::field!(p.tecs.i_gain_thr),
    )
    .unit("1/s")
    .range(0.0, 10.0);
    t.parameter(
        "FW_T_I_GAIN_PIT",
        "TECS pitch integrator gain",
        fmi2_export::field!(p.tecs.i_gain_pit),
    )
    .unit("1/s")
    .range(0.0, 10.0);
    t.parameter(
        "FW_T_PTCH_DAMP",
        "TECS pitch damping gain",
        fmi2_export::field!(p.tecs.ptch_damp),
    )
    .unit("1")
    .range(0.0, 10.0);
    t.parameter(
        "FW_T_SPDWEIGHT",
        "TECS speed weight (0 height only, 1 balanced, 2 speed only)",
        fmi2_export::field!(p.tecs.spdweight),
    )
    .unit("1")
    .range(0.0, 2.0);
    t.parameter(
        "FL_PTCH_DAMP",
        "Flare: pitch damping gain on the height-rate error (replaces FW_T_PTCH_DAMP while flare is \
        true)",
        fmi2_export::field!(p.tecs.fl_ptch_damp),
    )
    .unit("1")
    .range(0.0, 20.0);
    t.parameter(
        "FL_ACC_K",
        "Flare: pitch setpoint per unit (g) of vertical-acceleration error (acceleration feedback \
        against gust-induced heave)",
        fmi2_export::field!(p.tecs.fl_acc_k),
    )
    .unit("rad")
    .range(0.0, 10.0);
    t.parameter(
        "FL_VERT_ACC",
        "Flare: pitch-setpoint rate limit as a vertical acceleration (replaces FW_T_VERT_ACC while \
        flare is true)",
        fmi2_export::field!(p.tecs.fl_vert_acc),
    )
    .unit("m/s2")
    .range(0.1, 1000.0);
    t.parameter(
        "FL_SPDWEIGHT",
        "Flare: TECS speed weight (replaces FW_T_SPDWEIGHT while flare is true; 0 = pitch on height \
        rate only)",
        fmi2_export::field!(p.tecs.fl_spdweight),
    )
    .unit("1")
    .range(0.0, 2.0);
    t.parameter(
        "FW_T_SEB_R_FF",
        "TECS energy balance rate feed-forward gain",
        fmi2_export::field!(p.tecs.seb_r_ff),
    )
    .unit("1")
    .range(0.0, 10.0);
    t.parameter(
        "FW_T_VERT_ACC",
        "TECS vertical acceleration limit (pitch setpoint rate limit)",
        fmi2_export::field!(p.tecs.vert_acc),
    )
    .unit("m/s2")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_T_CLMB_R_SP",
        "Climb rate of the altitude reference",
        fmi2_export::field!(p.tecs.clmb_r_sp),
    )
    .unit("m/s")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_T_SINK_R_SP",
        "Sink rate of the altitude reference",
        fmi2_export::field!(p.tecs.sink_r_sp),
    )
    .unit("m/s")
    .positive()
    .max(50.0);
    t.parameter(
        "FW_P_LIM_MIN",
        "Minimum pitch setpoint",
        fmi2_export::field!(p.tecs.p_lim_min),
    )
    .unit("rad")
    .range(-std::f64::consts::FRAC_PI_2, 0.0);
    t.parameter(
        "FW_P_LIM_MAX",
        "Maximum pitch setpoint",
        fmi2_export::field!(p.tecs.p_lim_max),
    )
    .unit("rad")
    .range(0.0, std::f64::consts::FRAC_PI_2);
    t.parameter(
        "FW_AIRSPD_MIN",
        "Minimum airspeed",
        fmi2_export::field!(p.tecs.airspd_min),
    )
    .unit("m/s")
    .positive()
    .max(100.0);
    t.parameter(
        "FW_AIRSPD_MAX",
        "Maximum airspeed",
        fmi2_export::field!(p.tecs.airspd_max),
    )
    .unit("m/s")
    .positive()
    .max(100.0);
    t.parameter(
        "FW_AIRSPD_TRIM",
        "Trim airspeed (sets the under-speed band, 15 %)",
        fmi2_export::field!(p.tecs.airspd_trim),
    )
    .unit("m/s")
    .positive()
    .max(100.0);
    t.parameter(
        "FW_T_I_THR_MAX",
        "Bound of the TECS thrust integrator",
        fmi2_export::field!(p.tecs.i_thr_max),
    )
    .unit("N")
    .range(0.0, 1e3);
    t.parameter(
        "kp_theta",
        "Pitch loop proportional gain (negative: positive elevator pitches down)",
        fmi2_export::field!(p.tecs.kp_theta),
    )
    .unit("1")
    .range(-100.0, 0.0);
    t.parameter(
        "kd_theta",
        "Pitch loop rate gain",
        fmi2_export::field!(p.tecs.kd_theta),
    )
    .unit("s")
    .range(-100.0, 0.0);
    t.parameter(
        "delta_e_max",
        "Elevator limit",
        fmi2_export::field!(p.tecs.de_max),
    )
    .unit("rad")
    .positive()
    .max(1.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hc(h_des: f64) -> HeightCmd {
        HeightCmd {
            h_des,
            ..Default::default()
        }
    }

    fn params() -> TecsParams {
        let mut p = TecsParams::default();
        p.derive();
        p
    }

    fn meas(v_a: f64) -> TecsMeas {
        TecsMeas {
            h: 15.0,
            h_dot: 0.0,
            v_k: v_a,
            v_a,
            theta: 0.1,
            q: 0.0,
            cos_phi: 1.0,
            mass: 11.0,
            g: 9.81,
            inv_mass: 1.0 / 11.0,
            inv_g: 1.0 / 9.81,
            t_min: -15.0,
            t_max: 50.0,
            trim: TrimPoint {
                alpha: 0.1,
                de: -0.27,
                thrust: 7.6,
                d_ind: 2.0,
            },
            trim_turn: TrimPoint {
                alpha: 0.1,
                de: -0.27,
                thrust: 7.6,
                d_ind: 2.0,
            },
        }
    }

    #[test]
    fn thrust_is_affine_in_the_speed_command_with_the_stated_slope() {
        let p = params();
        let s = TecsState {
            h_ref: 15.0,
            theta_sp_prev: 0.1,
            ..Default::default()
        };
        // Above the under-speed band and in the under-speed band (r = 1/3).
        for &va in &[20.0, 16.0] {
            let m = meas(va);
            // A command inside the envelope (the envelope clamp would zero the slope).
            let v_des = va.max(17.0) + 1.5;
            let a = evaluate(&p, &s, v_des, &hc(15.0), &m, None, 1e-3);
            let b = evaluate(&p, &s, v_des + 0.1, &hc(15.0), &m, None, 1e-3);
            let r = ((17.0 - va) / 3.0).max(0.0);
            let want = (1.0 - r) * (1.0 - r) * 11.0 * 1.5 / 2.0;
            assert!((a.underspeed - r).abs() < 1e-12);
            assert!((a.dt_cmd_dv - want).abs() < 1e-12, "{va}: {}", a.dt_cmd_dv);
            assert!(((b.t_cmd - a.t_cmd) / 0.1 - want).abs() < 1e-9, "{va}");
        }
    }

    #[test]
    fn full_under_speed_commands_full_thrust_and_speed_priority() {
        let p = params();
        let s = TecsState {
            h_ref: 15.0,
            theta_sp_prev: 0.1,
            ..Default::default()
        };
        let mut m = meas(13.0);
        // Little thrust margin left: full thrust gives only 1.4 N more than the level trim.
        m.t_max = 9.0;
        let o = evaluate(&p, &s, 20.0, &hc(15.0), &m, None, 1e-3);
        assert_eq!(o.underspeed, 1.0);
        assert_eq!(o.t_cmd, m.t_max);
        assert_eq!(o.dt_cmd_dv, 0.0);
        // The speed setpoint is pulled to the minimum airspeed.
        assert!((o.v_sp - 17.0).abs() < 1e-12);
        // Speed weight 2: the balance ignores height, and with no thrust to spare the acceleration
        // must come from a descent: the pitch setpoint drops below the level value.
        let level = evaluate(&p, &s, 20.0, &hc(15.0), &meas(20.0), None, 1e-3);
        assert!(
            o.theta_sp_unc < level.theta_sp_unc - 0.1,
            "{} {}",
            o.theta_sp_unc,
            level.theta_sp_unc
        );
    }

    #[test]
    fn integrators_do_not_wind_up_on_the_limits() {
        let p = params();
        let mut s = TecsState {
            h_ref: 15.0,
            theta_sp_prev: 0.1,
            i_thr: 3.0,
            i_pitch: 0.2,
            ..Default::default()
        };
        let mut m = meas(20.0);
        m.t_max = 8.0; // the thrust sits on its upper limit for a climb command
        let o = evaluate(&p, &s, 22.0, &hc(40.0), &m, None, 1e-3);
        assert_eq!(o.t_cmd, 8.0);
        assert!(o.ste_dot_sp > o.ste_dot_est);
        let before = s;
        update(&p, &mut s, &o, &m, false, 0.0, 0.0, (0.0, 0.0), 1e-3);
        assert_eq!(
            s.i_thr, before.i_thr,
            "thrust integrator moved while saturated"
        );
        // Pitch setpoint beyond its upper limit with an error that would push it further.
        let mut s2 = before;
        s2.i_pitch = 1.0;
        let o2 = evaluate(&p, &s2, 20.0, &hc(40.0), &meas(20.0), None, 1e-3);
        assert!(o2.theta_sp_unc > p.p_lim_max && o2.seb_dot_sp > o2.seb_dot_est);
        let keep = s2.i_pitch;
        update(
            &p,
            &mut s2,
            &o2,
            &meas(20.0),
            false,
            0.0,
            0.0,
            (0.0, 0.0),
            1e-3,
        );
        assert_eq!(s2.i_pitch, keep);
        // The pitch setpoint is clamped and rate limited.
        assert!(o2.theta_sp <= p.p_lim_max);
        assert!((o2.theta_sp - 0.1).abs() <= 1e-3 * 7.0 / 20.0 + 1e-15);
    }
}
