//! Lateral-directional autopilot: course -> lateral acceleration -> bank -> aileron, cascaded SISO loops
//! (Beard & McLain 6.2; gains in `docs/aircraft-model.md`, section 4). No rudder control, as in the
//! paper; an optional yaw damper (washed-out yaw rate to rudder) is available and off by default
//! (`k_yaw_damper = 0`).
//!
//! Course loop: `e_chi = wrap(chi_des - chi)`,
//! `a_lat = a_lat_trim + g (kp_chi e_chi + ki_chi I_chi)`, limited to `+-g tan(phi_max)` (the roll limit),
//! `phi_c = atan(a_lat / g)` (coordinated turn). For small angles this is the book's
//! `phi_c = kp_chi e + ki_chi I`; writing it as a lateral acceleration makes the commanded lateral force
//! `F_lat_cmd = m a_lat` exactly affine in `chi_des` before the limit, with slope
//! `dF_lat_dchi = m g kp_chi` (0 while the roll limit acts): the lateral effort of the 2-D energy port
//! (`docs/tdpa-reduced-study.md`, finding 5). `I_chi` is frozen while the limit is active in the
//! direction of the error (anti-windup). `a_lat_trim` is set at initialization so the trimmed bank
//! (propeller torque) holds.
//!
//! Bank command shaping: `phi_c` is rate-limited by `roll_rate_max`; beyond the roll limit a bank-angle
//! protection stiffens the roll loop, `phi_c <- phi_c - k_bank_prot (|phi| - phi_max) sign(phi)`. Why: this
//! airframe has weak weathercock stability (`C_n_beta = 0.073`) and strong adverse yaw, so without rudder
//! the bank overshoots its command by up to 2 deg at turn entry (Dutch roll excited by the sideslip of the
//! entry, then `C_ell_r r` rolls it further in); with `k_bank_prot = 10` the actual bank stays within
//! 0.3 deg of `phi_max`.
//!
//! Roll loop: `delta_a = delta_a_trim + kp_phi (phi_c - phi) + ki_phi I_phi - kd_phi p`, clamped to
//! `+-delta_a_max`; `I_phi` integrates only within 2 deg of the command and not while the aileron
//! saturates in the direction of the error (anti-windup; `ki_phi = 0` by default).
//! Yaw damper: `delta_r = k_yaw_damper (r - r_lp)`, `r_lp` = low-pass of `r` with `tau_yaw_washout`
//! (positive rudder gives a negative yaw moment, `C_n_delta_r < 0`), clamped to `+-delta_r_max`.

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// The roll integrator runs only while `|phi_c - phi|` is below this band, rad (2 deg).
pub const PHI_INT_BAND: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// Gains and limits of the lateral autopilot (the defaults, the FMU's start values, in `Default`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateralParams {
    /// Course gains, rad/rad and rad/(rad s).
    pub kp_chi: f64,
    pub ki_chi: f64,
    /// Roll limit, rad.
    pub phi_max: f64,
    /// Roll gains: rad/rad, rad/(rad s), rad/(rad/s).
    pub kp_phi: f64,
    pub ki_phi: f64,
    pub kd_phi: f64,
    /// Aileron limit, rad.
    pub da_max: f64,
    /// Rate limit of the bank command, rad/s (PX4's FW_R_RMAX plays this role).
    pub roll_rate_max: f64,
    /// Bank-angle protection gain beyond `phi_max`, 1.
    pub k_bank_prot: f64,
    /// Yaw damper gain, rad/(rad/s), washout time constant, s, rudder limit, rad.
    pub k_yd: f64,
    pub tau_yd: f64,
    pub dr_max: f64,
}

impl Default for LateralParams {
    /// Beard & McLain's successive-loop structure with the gains of `docs/aircraft-model.md`.
    fn default() -> Self {
        let deg = crate::DEG;
        LateralParams {
            kp_chi: 2.0,
            ki_chi: 0.5,
            phi_max: 30.0 * deg,
            kp_phi: 1.5,
            ki_phi: 0.0,
            kd_phi: 0.05,
            da_max: 45.0 * deg,
            roll_rate_max: 45.0 * deg,
            k_bank_prot: 10.0,
            k_yd: 0.0,
            tau_yd: 1.0,
            dr_max: 30.0 * deg,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LateralState {
    /// Course integrator, rad s.
    pub i_chi: f64,
    /// Roll integrator, rad s.
    pub i_phi: f64,
    /// Low-passed yaw rate (washout), rad/s.
    pub r_lp: f64,
    /// Last (rate-limited) bank command, rad.
    pub phi_c_prev: f64,
    /// `tan(phi_max)`, precomputed at initialization.
    pub tan_phi_max: f64,
    /// Lateral acceleration and aileron of the initial trim, m/s^2 and rad.
    pub a_lat_trim: f64,
    pub da_trim: f64,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LateralOut {
    pub e_chi: f64,
    pub a_lin: f64,
    pub a_lat: f64,
    pub a_max: f64,
    /// Bank command from the course loop and after the rate limit, rad.
    pub phi_c_unl: f64,
    pub phi_c_rl: f64,
    pub phi_c: f64,
    pub da_unc: f64,
    pub da: f64,
    pub dr: f64,
    /// Commanded lateral force, N, and its slope with respect to `chi_des`, N/rad.
    pub f_lat_cmd: f64,
    pub df_lat_dchi: f64,
}

/// Wrap an angle to (-pi, pi].
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if a > -PI && a <= PI {
        return a;
    }
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI { r + TAU } else { r }
}

/// The lateral autopilot as a controller object: its gains and limits, its state, the airframe numbers
/// the course loop needs (the lateral force is `m a_lat`), and the washout gain of the present step.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Lateral {
    /// Gains and limits, fixed after initialization.
    pub p: LateralParams,
    /// The controller state.
    pub s: LateralState,
    /// Aircraft mass, kg, and gravity, m/s^2.
    mass: f64,
    g: f64,
    /// Washout gain `1 - e^{-dt/tau_yaw_washout}` for the step `gains_dt`.
    k_wash: f64,
    gains_dt: f64,
}

impl Lateral {
    /// A controller with gains `p` and state `s` for an aircraft of mass `mass` (kg) under gravity `g`
    /// (m/s^2).
    pub fn new(p: LateralParams, s: LateralState, mass: f64, g: f64) -> Self {
        Lateral {
            p,
            s,
            mass,
            g,
            k_wash: 0.0,
            gains_dt: f64::NAN,
        }
    }

    /// The law for the course command `chi_des` at course `chi`, bank `phi` (rad), roll and yaw rates
    /// (rad/s), over the coming internal step `dt` (s).
    #[inline]
    pub fn evaluate(
        &self,
        chi_des: f64,
        chi: f64,
        phi: f64,
        roll_rate: f64,
        yaw_rate: f64,
        dt: f64,
    ) -> LateralOut {
        let (p, s) = (&self.p, &self.s);
        evaluate(
            p, s, chi_des, chi, phi, roll_rate, yaw_rate, self.mass, self.g, dt,
        )
    }

    /// Advance the state by `dt` (s) after the law `o` was held over the step; `phi` (rad) and
    /// `yaw_rate` (rad/s) are the measurements at its start.
    #[inline]
    pub fn update(&mut self, o: &LateralOut, phi: f64, yaw_rate: f64, dt: f64) {
        if dt != self.gains_dt {
            self.gains_dt = dt;
            self.k_wash = crate::tecs::lp_gain(dt, self.p.tau_yd);
        }
        update(
            &self.p,
            &mut self.s,
            o,
            phi,
            yaw_rate,
            self.g,
            self.k_wash,
            dt,
        );
    }
}

#[allow(clippy::too_many_arguments)]
#[inline]
fn evaluate(
    p: &LateralParams,
    s: &LateralState,
    chi_des: f64,
    chi: f64,
    phi: f64,
    roll_rate: f64,
    yaw_rate: f64,
    mass: f64,
    g: f64,
    dt: f64,
) -> LateralOut {
    let e_chi = wrap_pi(chi_des - chi);
    let a_lin = s.a_lat_trim + g * (p.kp_chi * e_chi + p.ki_chi * s.i_chi);
    let a_max = g * s.tan_phi_max;
    let a_lat = a_lin.clamp_or_nan(-a_max, a_max);
    let sat = a_lat != a_lin;
    let phi_c_unl = crate::fastmath::atan(a_lat / g);
    let rate = p.roll_rate_max * dt;
    let phi_c_rl = phi_c_unl.clamp_or_nan(s.phi_c_prev - rate, s.phi_c_prev + rate);
    // Bank-angle protection: beyond the roll limit the roll loop is stiffened by k_bank_prot.
    let excess = phi.abs() - p.phi_max;
    let phi_c = if excess > 0.0 {
        phi_c_rl - p.k_bank_prot * excess * phi.signum()
    } else {
        phi_c_rl
    };
    let da_unc = s.da_trim + p.kp_phi * (phi_c - phi) + p.ki_phi * s.i_phi - p.kd_phi * roll_rate;
    let da = da_unc.clamp_or_nan(-p.da_max, p.da_max);
    let dr = (p.k_yd * (yaw_rate - s.r_lp)).clamp_or_nan(-p.dr_max, p.dr_max);
    LateralOut {
        e_chi,
        a_lin,
        a_lat,
        a_max,
        phi_c_unl,
        phi_c_rl,
        phi_c,
        da_unc,
        da,
        dr,
        f_lat_cmd: mass * a_lat,
        df_lat_dchi: if sat { 0.0 } else { mass * g * p.kp_chi },
    }
}

/// Advance the lateral controller state; `k_wash` is the washout filter gain for `dt`.
#[allow(clippy::too_many_arguments)]
#[inline]
fn update(
    p: &LateralParams,
    s: &mut LateralState,
    o: &LateralOut,
    phi: f64,
    yaw_rate: f64,
    g: f64,
    k_wash: f64,
    dt: f64,
) {
    let winds_up = (o.a_lin >= o.a_max && o.e_chi > 0.0) || (o.a_lin <= -o.a_max && o.e_chi < 0.0);
    if !winds_up && p.ki_chi > 0.0 {
        // |g ki_chi I_chi| <= a_max: the integrator alone never asks for more than the roll limit.
        let lim = o.a_max / (g * p.ki_chi);
        s.i_chi = (s.i_chi + dt * o.e_chi).clamp_or_nan(-lim, lim);
    }
    if p.ki_phi > 0.0 {
        let e_phi = o.phi_c - phi;
        let sat = (o.da_unc >= p.da_max && e_phi > 0.0) || (o.da_unc <= -p.da_max && e_phi < 0.0);
        // Conditional integration: only near the command, so a bank transient cannot wind it up.
        if !sat && e_phi.abs() < PHI_INT_BAND {
            s.i_phi += dt * e_phi;
        }
    }
    s.r_lp += k_wash * (yaw_rate - s.r_lp);
    s.phi_c_prev = o.phi_c_rl;
}

/// The lateral autopilot's parameters in the Aircraft FMU's variable table (`src/variables.rs` calls this at their place, so the
/// value references are unchanged).
pub(crate) fn declare(t: &mut fmi2_export::VarTable<crate::Aircraft>) {
    t.parameter(
        "kp_chi",
        "Course loop proportional gain",
        fmi2_export::field!(p.lat.kp_chi),
    )
    .unit("1")
    .positive()
    .max(100.0);
    t.parameter(
        "ki_chi",
        "Course loop integral gain",
        fmi2_export::field!(p.lat.ki_chi),
    )
    .unit("1/s")
    .range(0.0, 100.0);
    t.parameter("phi_max", "Roll limit", fmi2_export::field!(p.lat.phi_max))
        .unit("rad")
        .positive()
        .max(80.0 * std::f64::consts::PI / 180.0);
    t.parameter(
        "kp_phi",
        "Roll loop proportional gain",
        fmi2_export::field!(p.lat.kp_phi),
    )
    .unit("1")
    .positive()
    .max(100.0);
    t.parameter(
        "ki_phi",
        "Roll loop integral gain",
        fmi2_export::field!(p.lat.ki_phi),
    )
    .unit("1/s")
    .range(0.0, 100.0);
    t.parameter(
        "kd_phi",
        "Roll loop rate gain",
        fmi2_export::field!(p.lat.kd_phi),
    )
    .unit("s")
    .range(0.0, 100.0);
    t.parameter(
        "delta_a_max",
        "Aileron limit",
        fmi2_export::field!(p.lat.da_max),
    )
    .unit("rad")
    .positive()
    .max(1.0);
    t.parameter(
        "k_bank_prot",
        "Bank-angle protection: extra roll-loop stiffness beyond phi_max",
        fmi2_export::field!(p.lat.k_bank_prot),
    )
    .unit("1")
    .range(0.0, 1000.0);
    t.parameter(
        "roll_rate_max",
        "Rate limit of the bank command",
        fmi2_export::field!(p.lat.roll_rate_max),
    )
    .unit("rad/s")
    .positive()
    .max(10.0);
    t.parameter(
        "k_yaw_damper",
        "Yaw damper gain (washed-out yaw rate to rudder; 0 = no rudder, as in the paper)",
        fmi2_export::field!(p.lat.k_yd),
    )
    .unit("s")
    .range(0.0, 100.0);
    t.parameter(
        "tau_yaw_washout",
        "Yaw damper washout time constant",
        fmi2_export::field!(p.lat.tau_yd),
    )
    .unit("s")
    .positive()
    .max(100.0);
    t.parameter(
        "delta_r_max",
        "Rudder limit",
        fmi2_export::field!(p.lat.dr_max),
    )
    .unit("rad")
    .positive()
    .max(1.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_into_minus_pi_pi() {
        use std::f64::consts::PI;
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_pi(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_pi(0.3), 0.3);
        assert!((wrap_pi(-PI) - PI).abs() < 1e-12);
    }

    #[test]
    fn lateral_force_is_affine_in_the_course_command_until_the_roll_limit() {
        let p = LateralParams {
            kp_chi: 2.0,
            ki_chi: 0.5,
            phi_max: 0.5,
            kp_phi: 1.5,
            kd_phi: 0.05,
            da_max: 0.7,
            roll_rate_max: 1.0,
            tau_yd: 1.0,
            dr_max: 0.5,
            ..Default::default()
        };
        let s = LateralState {
            i_chi: 0.01,
            tan_phi_max: 0.5f64.tan(),
            ..Default::default()
        };
        let o = evaluate(&p, &s, 0.05, 0.0, 0.0, 0.0, 0.0, 11.0, 9.81, 1.0);
        assert!((o.df_lat_dchi - 11.0 * 9.81 * 2.0).abs() < 1e-12);
        let o2 = evaluate(&p, &s, 0.08, 0.0, 0.0, 0.0, 0.0, 11.0, 9.81, 1.0);
        assert!((o2.f_lat_cmd - (o.f_lat_cmd + o.df_lat_dchi * 0.03)).abs() < 1e-10);
        // Beyond the roll limit the slope is zero and the bank command is the limit.
        let o3 = evaluate(&p, &s, 1.5, 0.0, 0.0, 0.0, 0.0, 11.0, 9.81, 1.0);
        assert_eq!(o3.df_lat_dchi, 0.0);
        assert!((o3.phi_c - 0.5).abs() < 1e-12);
    }
}
