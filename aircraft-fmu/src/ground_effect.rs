//! Ground effect on lift and induced drag, and the surface below the aircraft.
//!
//! Induced drag: McCormick's factor (B. W. McCormick, *Aerodynamics, Aeronautics, and Flight
//! Mechanics*, 2nd ed., Wiley 1995, section 4.10 "ground effect"):
//!   `phi(h/b) = (16 h/b)^2 / (1 + (16 h/b)^2)`,   `C_D_i,ge = phi C_D_i`,
//! with `h` the height of the wing above the surface and `b` the span (phi = 0.719 at h/b = 0.1,
//! 0.911 at 0.2, 0.996 at 1: the effect fades within about one span; the last 0.4 % is faded out
//! smoothly between one and two spans, see [`phi_used`]).
//! Lift: the reduced downwash acts as a larger effective aspect ratio `AR / phi`; the lift-curve slope
//! follows Helmbold's finite-wing formula `a(AR) = 2 pi AR / (2 + sqrt(AR^2 + 4))` (Anderson,
//! *Fundamentals of Aerodynamics*, eq. 5.81 for low aspect ratio; it tends to the lifting-line value at
//! large AR), so the linear lift `C_L0 + C_La alpha` is scaled by `a(AR/phi) / a(AR)`. Both factors act
//! on the free-air coefficients of Beard & McLain's model (eqs. 4.9-4.11).
//!
//! The surface below: the platform (height `h_platform` above the runway) or the road (0). Near the
//! platform's edge the two are blended linearly over one span, centred on the edge, from the signed
//! horizontal distance `d_edge` of the aircraft to the footprint boundary (positive over the
//! platform, published by the ground vehicle): no step in lift when the wing crosses the edge.

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// Factors on the free-air lift (`k_lift`) and induced drag (`k_induced`), 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GroundEffect {
    pub k_lift: f64,
    pub k_induced: f64,
}

impl Default for GroundEffect {
    fn default() -> Self {
        GroundEffect::FREE_AIR
    }
}

impl GroundEffect {
    pub const FREE_AIR: GroundEffect = GroundEffect {
        k_lift: 1.0,
        k_induced: 1.0,
    };
}

/// Lowest height ratio used (a wing at or below the surface is at the contact limit, not beyond it).
const H_OVER_B_MIN: f64 = 0.02;

/// McCormick's induced-drag factor at height ratio `h_over_b`.
pub fn mccormick_phi(h_over_b: f64) -> f64 {
    let x = 16.0 * h_over_b.max(H_OVER_B_MIN);
    let x2 = x * x;
    x2 / (1.0 + x2)
}

/// The factor used: McCormick's up to one span, its remaining deficit `1 - phi` (0.4 % at one span)
/// faded out smoothly (C1 smoothstep) between one and two spans, so that the aircraft is in free air,
/// exactly, from two spans up (where it is trimmed and where every other test of it flies).
pub fn phi_used(h_over_b: f64) -> f64 {
    let phi = mccormick_phi(h_over_b);
    let s = ((2.0 - h_over_b).clamp_or_nan(0.0, 1.0)).powi(2)
        * (3.0 - 2.0 * (2.0 - h_over_b).clamp_or_nan(0.0, 1.0));
    1.0 - (1.0 - phi) * s
}

/// Helmbold's lift-curve slope of a wing of aspect ratio `ar`, 1/rad.
pub fn helmbold_slope(ar: f64) -> f64 {
    2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt())
}

/// Factors at height `h` above the surface for span `b` and aspect ratio `ar` (m, m, 1).
pub fn factors(h: f64, b: f64, ar: f64) -> GroundEffect {
    if !(h.is_finite() && b > 0.0 && ar > 0.0) {
        return GroundEffect::FREE_AIR;
    }
    let phi = phi_used(h / b);
    if phi == 1.0 {
        return GroundEffect::FREE_AIR;
    }
    GroundEffect {
        k_lift: helmbold_slope(ar / phi) / helmbold_slope(ar),
        k_induced: phi,
    }
}

/// Height of the surface below the aircraft above the runway, m: the platform's height blended with
/// the road's over one span `b` centred on the footprint edge (`d_edge` > 0 over the platform).
pub fn surface_height(h_platform: f64, d_edge: f64, b: f64) -> f64 {
    let w = if b > 0.0 {
        (0.5 + d_edge / b).clamp_or_nan(0.0, 1.0)
    } else if d_edge >= 0.0 {
        1.0
    } else {
        0.0
    };
    if w.is_finite() { w * h_platform } else { 0.0 }
}

/// The ground-effect switch in the Aircraft FMU's variable table (`src/variables.rs` calls this at their place, so the
/// value references are unchanged).
pub(crate) fn declare(t: &mut fmi2_export::VarTable<crate::Aircraft>) {
    t.parameter(
        "ground_effect",
        "Ground effect on lift and induced drag within about one span of the surface below \
        (McCormick 1995; platform or road, blended over the span at the platform edge)",
        fmi2_export::field!(p.ground_effect),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_mccormicks_factor() {
        // McCormick (1995), section 4.10: at h/b = 0.1 the induced drag is reduced to about 72 %.
        assert!(
            (mccormick_phi(0.1) - 0.7191).abs() < 1e-4,
            "{}",
            mccormick_phi(0.1)
        );
        assert!((mccormick_phi(1.0) - 256.0 / 257.0).abs() < 1e-12);
        // Monotone, towards free air with height.
        let mut prev = 0.0;
        for k in 2..200 {
            let p = mccormick_phi(k as f64 * 0.01);
            assert!(p > prev && p < 1.0);
            prev = p;
        }
    }

    #[test]
    fn lift_rises_and_induced_drag_falls_near_the_surface_only() {
        let (b, ar) = (2.8956, 2.8956_f64.powi(2) / 0.55);
        let low = factors(0.3, b, ar);
        assert!(low.k_lift > 1.01 && low.k_induced < 0.75, "{low:?}");
        assert_eq!(factors(2.0 * b, b, ar), GroundEffect::FREE_AIR);
        assert_eq!(phi_used(0.5), mccormick_phi(0.5));
        assert_eq!(phi_used(1.0), mccormick_phi(1.0));
        assert!(phi_used(1.5) > mccormick_phi(1.5) && phi_used(1.5) < 1.0);
        assert_eq!(factors(f64::NAN, b, ar), GroundEffect::FREE_AIR);
        // Helmbold: 2 pi AR / (2 + sqrt(AR^2 + 4)) -> 2 pi at infinite aspect ratio, pi AR / 2 at small.
        assert!((helmbold_slope(1e9) - 2.0 * std::f64::consts::PI).abs() < 1e-6);
    }

    #[test]
    fn the_surface_blends_over_one_span_at_the_platform_edge() {
        let b = 3.0;
        assert_eq!(surface_height(1.75, 10.0, b), 1.75);
        assert_eq!(surface_height(1.75, -10.0, b), 0.0);
        assert_eq!(surface_height(1.75, 0.0, b), 0.875);
        assert!((surface_height(1.75, 0.75, b) - 1.3125).abs() < 1e-12);
        // Continuous across the edge.
        let (a, c) = (
            surface_height(1.75, -1e-9, b),
            surface_height(1.75, 1e-9, b),
        );
        assert!((a - c).abs() < 1e-8);
    }
}
