//! Aerosonde airframe of Beard & McLain, the parameter set of `randybeard/mavsim_public`
//! (`mavsim_python/parameters/aerosonde_parameters.py`; Beard & McLain 2012, Appendix E), with the two
//! choices recorded in `docs/aircraft-model.md`, section 1:
//!
//! - drag from the polar `C_D = C_D_p + (C_L0 + C_La alpha)^2 / (pi e AR)` with `C_D_p = 0.043`
//!   (choice A; the file's `C_D_p = 0` gives almost no drag);
//! - `C_n_p = -0.069` (choice B; the `.py` file has `+0.069`, the MATLAB/Simulink files and physics
//!   say `< 0`).
//!
//! The propulsion numbers are the McLain electric motor and propeller addendum (12S, KV 145, 20" prop).
//! The constants below are the single source of the start values in the FMU variable table.

use serde::{Deserialize, Serialize};

// ---- physical and geometry (SI)
/// Mass, kg.
pub const MASS: f64 = 11.0;
/// Roll inertia, kg m^2.
pub const JX: f64 = 0.8244;
/// Pitch inertia, kg m^2.
pub const JY: f64 = 1.135;
/// Yaw inertia, kg m^2.
pub const JZ: f64 = 1.759;
/// Product of inertia, kg m^2.
pub const JXZ: f64 = 0.1204;
/// Wing area, m^2.
pub const S_WING: f64 = 0.55;
/// Span, m.
pub const B_SPAN: f64 = 2.8956;
/// Mean chord, m.
pub const C_CHORD: f64 = 0.18994;
/// Air density, kg/m^3.
pub const RHO: f64 = 1.2682;
/// Oswald efficiency, 1.
pub const E_OSWALD: f64 = 0.9;
/// Gravity, m/s^2.
pub const GRAVITY: f64 = 9.81;

// ---- longitudinal coefficients
pub const C_L_0: f64 = 0.23;
pub const C_D_0: f64 = 0.043;
pub const C_M_0: f64 = 0.0135;
pub const C_L_ALPHA: f64 = 5.61;
pub const C_D_ALPHA: f64 = 0.03;
pub const C_M_ALPHA: f64 = -2.74;
pub const C_L_Q: f64 = 7.95;
pub const C_D_Q: f64 = 0.0;
pub const C_M_Q: f64 = -38.21;
pub const C_L_DELTA_E: f64 = 0.13;
pub const C_D_DELTA_E: f64 = 0.0135;
pub const C_M_DELTA_E: f64 = -0.99;
/// Stall-blend sharpness, 1.
pub const M_BLEND: f64 = 50.0;
/// Stall-blend centre, rad (about 27 deg).
pub const ALPHA0: f64 = 0.47;
/// Parasitic drag of the polar (`docs/aircraft-model.md`, choice A: `C_D_p := C_D_0`).
pub const C_D_P: f64 = 0.043;

// ---- lateral coefficients
pub const C_Y_0: f64 = 0.0;
pub const C_ELL_0: f64 = 0.0;
pub const C_N_0: f64 = 0.0;
pub const C_Y_BETA: f64 = -0.98;
pub const C_ELL_BETA: f64 = -0.13;
pub const C_N_BETA: f64 = 0.073;
pub const C_Y_P: f64 = 0.0;
pub const C_ELL_P: f64 = -0.51;
/// `docs/aircraft-model.md`, choice B: the sign of the MATLAB files (conventional aircraft have
/// `C_n_p < 0`).
pub const C_N_P: f64 = -0.069;
pub const C_Y_R: f64 = 0.0;
pub const C_ELL_R: f64 = 0.25;
pub const C_N_R: f64 = -0.095;
pub const C_Y_DELTA_A: f64 = 0.075;
pub const C_ELL_DELTA_A: f64 = 0.17;
pub const C_N_DELTA_A: f64 = -0.011;
pub const C_Y_DELTA_R: f64 = 0.19;
pub const C_ELL_DELTA_R: f64 = 0.0024;
pub const C_N_DELTA_R: f64 = -0.069;

// ---- propulsion (McLain addendum)
/// Propeller diameter, m (20 in).
pub const D_PROP: f64 = 0.508;
/// Motor speed constant KV, RPM/V.
pub const KV_RPM_PER_VOLT: f64 = 145.0;
/// Motor resistance, ohm.
pub const R_MOTOR: f64 = 0.042;
/// No-load current, A.
pub const I0: f64 = 1.5;
/// Battery cells (3.7 V each): `V_max = 44.4 V`.
pub const NCELLS: f64 = 12.0;
pub const C_Q2: f64 = -0.01664;
pub const C_Q1: f64 = 0.004970;
pub const C_Q0: f64 = 0.005230;
pub const C_T2: f64 = -0.1079;
pub const C_T1: f64 = -0.06044;
pub const C_T0: f64 = 0.09357;

/// Every number of the airframe model, with the inertia constants of Beard & McLain p. 36 precomputed
/// (`Gamma`, `G1`..`G8`) so the equations of motion never recompute them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Airframe {
    pub mass: f64,
    pub jx: f64,
    pub jy: f64,
    pub jz: f64,
    pub jxz: f64,
    pub s: f64,
    pub b: f64,
    pub c: f64,
    pub rho: f64,
    pub e: f64,
    pub g: f64,

    pub c_l_0: f64,
    pub c_m_0: f64,
    pub c_l_alpha: f64,
    pub c_m_alpha: f64,
    pub c_l_q: f64,
    pub c_d_q: f64,
    pub c_m_q: f64,
    pub c_l_delta_e: f64,
    pub c_d_delta_e: f64,
    pub c_m_delta_e: f64,
    pub m_blend: f64,
    pub alpha0: f64,
    pub c_d_p: f64,

    pub c_y_0: f64,
    pub c_ell_0: f64,
    pub c_n_0: f64,
    pub c_y_beta: f64,
    pub c_ell_beta: f64,
    pub c_n_beta: f64,
    pub c_y_p: f64,
    pub c_ell_p: f64,
    pub c_n_p: f64,
    pub c_y_r: f64,
    pub c_ell_r: f64,
    pub c_n_r: f64,
    pub c_y_delta_a: f64,
    pub c_ell_delta_a: f64,
    pub c_n_delta_a: f64,
    pub c_y_delta_r: f64,
    pub c_ell_delta_r: f64,
    pub c_n_delta_r: f64,

    pub d_prop: f64,
    /// Motor torque constant `K_Q = K_V = 60 / (2 pi KV)`, N m/A (= V s/rad).
    pub k_q: f64,
    pub r_motor: f64,
    pub i0: f64,
    /// Battery voltage at full throttle, V.
    pub v_max: f64,
    pub c_q2: f64,
    pub c_q1: f64,
    pub c_q0: f64,
    pub c_t2: f64,
    pub c_t1: f64,
    pub c_t0: f64,

    // ---- derived (see `derive`)
    /// `1 / (pi e AR)`, the induced-drag factor of the polar.
    pub k_induced: f64,
    pub gamma: f64,
    pub g1: f64,
    pub g2: f64,
    pub g3: f64,
    pub g4: f64,
    pub g5: f64,
    pub g6: f64,
    pub g7: f64,
    pub g8: f64,
    /// `e^{M alpha0}`: the stall blend then needs one exponential per evaluation.
    pub exp_m_alpha0: f64,
    /// `1/m`, `1/Jy`.
    pub inv_mass: f64,
    pub inv_jy: f64,
}

impl Default for Airframe {
    /// The Aerosonde: the FMU's start values.
    fn default() -> Self {
        Self::aerosonde()
    }
}

impl Airframe {
    /// The `mavsim_public` parameter set with `C_D_p = 0.043` and `C_n_p = -0.069`
    /// (`docs/aircraft-model.md`).
    pub fn aerosonde() -> Self {
        let mut a = Airframe {
            mass: MASS,
            jx: JX,
            jy: JY,
            jz: JZ,
            jxz: JXZ,
            s: S_WING,
            b: B_SPAN,
            c: C_CHORD,
            rho: RHO,
            e: E_OSWALD,
            g: GRAVITY,
            c_l_0: C_L_0,
            c_m_0: C_M_0,
            c_l_alpha: C_L_ALPHA,
            c_m_alpha: C_M_ALPHA,
            c_l_q: C_L_Q,
            c_d_q: C_D_Q,
            c_m_q: C_M_Q,
            c_l_delta_e: C_L_DELTA_E,
            c_d_delta_e: C_D_DELTA_E,
            c_m_delta_e: C_M_DELTA_E,
            m_blend: M_BLEND,
            alpha0: ALPHA0,
            c_d_p: C_D_P,
            c_y_0: C_Y_0,
            c_ell_0: C_ELL_0,
            c_n_0: C_N_0,
            c_y_beta: C_Y_BETA,
            c_ell_beta: C_ELL_BETA,
            c_n_beta: C_N_BETA,
            c_y_p: C_Y_P,
            c_ell_p: C_ELL_P,
            c_n_p: C_N_P,
            c_y_r: C_Y_R,
            c_ell_r: C_ELL_R,
            c_n_r: C_N_R,
            c_y_delta_a: C_Y_DELTA_A,
            c_ell_delta_a: C_ELL_DELTA_A,
            c_n_delta_a: C_N_DELTA_A,
            c_y_delta_r: C_Y_DELTA_R,
            c_ell_delta_r: C_ELL_DELTA_R,
            c_n_delta_r: C_N_DELTA_R,
            d_prop: D_PROP,
            k_q: 60.0 / (2.0 * std::f64::consts::PI * KV_RPM_PER_VOLT),
            r_motor: R_MOTOR,
            i0: I0,
            v_max: 3.7 * NCELLS,
            c_q2: C_Q2,
            c_q1: C_Q1,
            c_q0: C_Q0,
            c_t2: C_T2,
            c_t1: C_T1,
            c_t0: C_T0,
            // Derived below.
            k_induced: 0.0,
            gamma: 0.0,
            g1: 0.0,
            g2: 0.0,
            g3: 0.0,
            g4: 0.0,
            g5: 0.0,
            g6: 0.0,
            g7: 0.0,
            g8: 0.0,
            exp_m_alpha0: 0.0,
            inv_mass: 0.0,
            inv_jy: 0.0,
        };
        a.derive();
        a
    }

    /// Recompute the derived constants after a change of the primary numbers (Beard & McLain p. 36).
    pub fn derive(&mut self) {
        let ar = self.b * self.b / self.s;
        self.k_induced = 1.0 / (std::f64::consts::PI * self.e * ar);
        let (jx, jy, jz, jxz) = (self.jx, self.jy, self.jz, self.jxz);
        let gamma = jx * jz - jxz * jxz;
        self.gamma = gamma;
        self.g1 = jxz * (jx - jy + jz) / gamma;
        self.g2 = (jz * (jz - jy) + jxz * jxz) / gamma;
        self.g3 = jz / gamma;
        self.g4 = jxz / gamma;
        self.g5 = (jz - jx) / jy;
        self.g6 = jxz / jy;
        self.g7 = ((jx - jy) * jx + jxz * jxz) / gamma;
        self.g8 = jx / gamma;
        self.exp_m_alpha0 = (self.m_blend * self.alpha0).exp();
        self.inv_mass = 1.0 / self.mass;
        self.inv_jy = 1.0 / jy;
    }

    /// Check the primary numbers; the error names the FMU parameter.
    pub fn validate(&self) -> Result<(), String> {
        // mass, Jx, Jy, Jz, S_wing, b, c, rho and g are declared positive in the FMU's variable
        // table (`src/variables.rs`): the layer refuses a value <= 0 when it is set.
        let det = self.jx * self.jz - self.jxz * self.jxz;
        if det.is_nan() || det <= 0.0 {
            return Err(format!(
                "parameter Jxz = {} kg.m2 must satisfy Jxz^2 < Jx Jz = {} (inertia not positive definite)",
                self.jxz,
                self.jx * self.jz
            ));
        }
        if !self.c_d_p.is_finite() || self.c_d_p < 0.0 {
            return Err(format!("parameter C_D_p = {} must be >= 0", self.c_d_p));
        }
        if !self.c_n_p.is_finite() {
            return Err(format!("parameter C_n_p = {} must be finite", self.c_n_p));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_constants_match_the_book_formulas() {
        let a = Airframe::aerosonde();
        let gamma = JX * JZ - JXZ * JXZ;
        assert!((a.gamma - gamma).abs() < 1e-15);
        assert!((a.gamma - 1.4356).abs() < 1e-3);
        // AR = b^2 / S = 15.24 (`docs/aircraft-model.md`, section 1).
        assert!((B_SPAN * B_SPAN / S_WING - 15.24).abs() < 0.01);
        assert!((a.k_q - 0.06586).abs() < 1e-5);
        assert!((a.v_max - 44.4).abs() < 1e-12);
        assert!(a.validate().is_ok());
    }

    #[test]
    fn validation_names_the_parameter() {
        // (mass and S_wing <= 0 are refused when set: `tests/params.rs`.)
        let mut a = Airframe::aerosonde();
        a.jxz = 2.0;
        assert!(a.validate().unwrap_err().contains("Jxz"));
    }
}
