//! Energy port of one vehicle: flow, effort and power at the two ports of the TDPNs (paper Figs. 5-8,
//! eqs. 4-7; `docs/tdpa-design.md` sections 1 and 3; `docs/tdpa-reduced-study.md` findings 3 and 5).
//!
//! Conventions used throughout this crate (README, "energy port"):
//! - effort f = the *total* thrust command (aircraft, T_a^cmd) or total drive-force estimate (ground,
//!   T_g^cmd): the force the vehicle's controller applies to the vehicle (paper section IV-B;
//!   `docs/tdpa-design.md` pitfall a). Option: its deviation from trim (`effort_mode = 1`), documented
//!   as freezing (`docs/tdpa-reduced-study.md` finding 2).
//! - flow at the *output* port (the vehicle that consumes the TDPN): the velocity command minus the
//!   constant current source v_land, v = V_k^des - v_land (scalar) or v = u^des - v_land e_x (2-D).
//! - flow at the *input* port (the vehicle that produces the TDPN): its measured velocity minus v_land.
//! - power at the output port P_out = f . v > 0: the network delivers energy to the vehicle (eq. 7's
//!   E_out); power at the input port P_in = f_partner(t - T) . (v_own - v_land) > 0: energy enters the
//!   network (eq. 6's E_in). This is the paper's eqs. 4-5 with f_2 v_2 counted positive when leaving
//!   the network; the paper's own sign (f as force *on* the network) is the negative thrust
//!   (`docs/tdpa-reduced-study.md` finding 7).

use serde::{Deserialize, Serialize};

/// Which power-conjugated pair a PO/PC pair watches.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PortKind {
    /// The paper's port <V_k - v_land, f> (scalar ground speed and longitudinal effort).
    Scalar,
    /// The 2-D port <v - v_land e_x, f_vec> (`docs/tdpa-reduced-study.md` finding 5): the course term
    /// of the kinetic energy in the frame moving with v_land becomes visible to the observer.
    #[default]
    Vector,
}

impl PortKind {
    /// From the FMU's Integer parameter `port`.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(PortKind::Scalar),
            1 => Some(PortKind::Vector),
            _ => None,
        }
    }
}

/// Wrap an angle difference to (-pi, pi], rad.
pub fn wrap_pi(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a % two_pi;
    if r > std::f64::consts::PI {
        r -= two_pi;
    } else if r <= -std::f64::consts::PI {
        r += two_pi;
    }
    r
}

/// The vehicle's effort model for the present step, as published by the vehicle FMU
/// (`docs/tdpa-reduced-study.md` finding 3): the effort that a command (V', chi') will produce at the
/// present state is
///   f(V')       = clamp(f + df_dV (V' - V_held), f_min, f_max)   (a clamped line; affine for the ground
///                 vehicle, whose bounds are absent; TECS's thrust for the aircraft),
///   f_lat(chi') = f_lat + df_lat_dchi (chi' - chi_held),
/// with (V_held, chi_held) the command this FMU sent at the previous step (the one the vehicle holds).
/// The 2-D effort vector is f e_t(chi_act) + f_lat e_n(chi_act), with chi_act the vehicle's actual
/// course: the thrust acts along the velocity, the lateral (centripetal) force across it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EffortModel {
    /// Effort at the held command (already reduced by the trim effort in deviation mode), N.
    pub f: f64,
    /// Bounds of the effort over all ground-speed commands, N: the effort of command v is the line
    /// f + df_dv (v - v_held) clamped to [f_min, f_max] (a vehicle whose limits are increasing affine
    /// maps followed by clamps, like TECS's speed path, has exactly this form).
    pub f_min: f64,
    pub f_max: f64,
    /// Slope of the line with respect to the ground-speed command, N/(m/s).
    pub df_dv: f64,
    /// Held ground-speed command, m/s.
    pub v_held: f64,
    /// Lateral effort at the held command, N.
    pub f_lat: f64,
    /// Slope with respect to the course command, N/rad.
    pub df_lat_dchi: f64,
    /// Held course command, rad.
    pub chi_held: f64,
    /// Actual course of the vehicle, rad.
    pub chi_act: f64,
}

impl EffortModel {
    /// Longitudinal effort of ground-speed command `v`, N.
    pub fn long(&self, v: f64) -> f64 {
        // max/min, not clamp: inconsistent bounds are refused before they get here, and must never panic.
        (self.f + self.df_dv * (v - self.v_held))
            .max(self.f_min)
            .min(self.f_max)
    }

    /// Lateral effort of course command `chi`, N.
    pub fn lat(&self, chi: f64) -> f64 {
        self.f_lat + self.df_lat_dchi * wrap_pi(chi - self.chi_held)
    }

    /// Effort vector in runway axes of command (v, chi), N.
    pub fn vector(&self, v: f64, chi: f64) -> [f64; 2] {
        let (s, c) = self.chi_act.sin_cos();
        let fl = self.long(v);
        let fn_ = self.lat(chi);
        [fl * c - fn_ * s, fl * s + fn_ * c]
    }

    /// The effort vector that acts through the port of `kind` at command (v, chi), runway axes, N: the
    /// 2-D port's full vector; the scalar port's longitudinal effort along the actual course only (its
    /// power `f (V - v_land)` has no lateral term, so neither has the energy it can store or deliver).
    pub fn port_vector(&self, kind: PortKind, v: f64, chi: f64) -> [f64; 2] {
        match kind {
            PortKind::Scalar => {
                let (s, c) = self.chi_act.sin_cos();
                let fl = self.long(v);
                [fl * c, fl * s]
            }
            PortKind::Vector => self.vector(v, chi),
        }
    }

    /// The effort through the port at the held command, runway axes, N.
    pub fn held_vector(&self, kind: PortKind) -> [f64; 2] {
        self.port_vector(kind, self.v_held, self.chi_held)
    }

    /// The command at which the modelled effort vanishes (the admittance PC's end point), if the slopes
    /// allow one: V0 = V_held - f / df_dV (and chi0 = chi_held - f_lat / df_lat_dchi for the 2-D port).
    /// `slope_min` rejects slopes so small that V0 would be meaningless.
    /// The line's zero is the clamped effort's zero only when zero lies strictly inside the bounds.
    pub fn zero_effort_speed(&self, slope_min: f64) -> Option<f64> {
        (self.df_dv > slope_min && self.f_min < 0.0 && self.f_max > 0.0)
            .then(|| self.v_held - self.f / self.df_dv)
    }

    /// See [`EffortModel::zero_effort_speed`]; the course of zero lateral effort, rad.
    pub fn zero_effort_course(&self, slope_min: f64) -> Option<f64> {
        (self.df_lat_dchi > slope_min).then(|| self.chi_held - self.f_lat / self.df_lat_dchi)
    }

    /// Bound on how far the effort through the port of `kind` at the fixed command (v, chi) moved from
    /// model `prev` (one step earlier) to this one, N. The clamp is 1-Lipschitz in its argument and
    /// in each bound, |clamp(a, lo, hi) - clamp(a', lo', hi')| <= max(|a - a'|, |lo - lo'|, |hi - hi'|),
    /// so the unclamped line's change and the bounds' changes bound the clamped effort's change
    /// wherever the command lies, a kink that moves across it included (the effort at a command on the
    /// clamped side just short of the kink changes by the bound's small change, then jumps with the
    /// line's once the kink has passed). The 2-D port adds the rotation of the effort vector with the
    /// actual course, |f| |chi_act - chi_act,prev|. An absent bound (infinite) has no change to
    /// count; the change of the clamped effort at the command itself is counted as well, which covers
    /// a bound that appears or vanishes between the two models, so the result stays finite.
    pub fn drift_from(&self, prev: &EffortModel, kind: PortKind, v: f64, chi: f64) -> f64 {
        let line = |m: &EffortModel| m.f + m.df_dv * (v - m.v_held);
        let change = |a: f64, b: f64| {
            if a.is_finite() && b.is_finite() {
                (a - b).abs()
            } else {
                0.0
            }
        };
        let dl = change(line(self), line(prev))
            .max(change(self.f_min, prev.f_min))
            .max(change(self.f_max, prev.f_max))
            .max(change(self.long(v), prev.long(v)));
        match kind {
            PortKind::Scalar => dl,
            PortKind::Vector => {
                let dn = (self.lat(chi) - prev.lat(chi)).abs();
                let turn = wrap_pi(self.chi_act - prev.chi_act).abs();
                dl.hypot(dn) + self.long(v).hypot(self.lat(chi)) * turn
            }
        }
    }
}

/// Effort of a command as it crosses the channel: scalar value, lateral value and runway-axis vector.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Effort {
    /// Longitudinal effort (the paper's f_a or f_g), N.
    pub f: f64,
    /// Lateral effort, N.
    pub f_lat: f64,
    /// Effort vector in runway axes, N.
    pub vec: [f64; 2],
}

impl EffortModel {
    /// The effort of command (v, chi) in all forms.
    pub fn effort(&self, v: f64, chi: f64) -> Effort {
        Effort {
            f: self.long(v),
            f_lat: self.lat(chi),
            vec: self.vector(v, chi),
        }
    }
}

/// Output-port flow of command (v, chi), m/s: scalar V - v_land; vector (V cos chi - v_land, V sin chi).
pub fn flow_out(kind: PortKind, v: f64, chi: f64, v_land: f64) -> [f64; 2] {
    match kind {
        PortKind::Scalar => [v - v_land, 0.0],
        PortKind::Vector => [v * chi.cos() - v_land, v * chi.sin()],
    }
}

/// Output-port power of command (v, chi) with the effort the vehicle's model predicts for it, W.
/// Positive: the network delivers energy to the vehicle.
pub fn power_out(kind: PortKind, m: &EffortModel, v: f64, chi: f64, v_land: f64) -> f64 {
    let fl = flow_out(kind, v, chi, v_land);
    match kind {
        PortKind::Scalar => m.long(v) * fl[0],
        PortKind::Vector => {
            let f = m.vector(v, chi);
            f[0] * fl[0] + f[1] * fl[1]
        }
    }
}

/// Pessimistic output-port power of command u = (v, chi), W: the largest power the command can have
/// when the effort the vehicle applies is
///   f_a(u) = s_1 f(u) + (s_2 - 1) (f(u) - f(u_held)),   s_1, s_2 in [1 - sigma, 1 + sigma],
/// with f the model's effort through the port ([`EffortModel::port_vector`]) and u_held the held
/// command: a gain error of the whole effort (s_1) and an error of its slopes, the change of effort with
/// the command (s_2). With the flow y(u), P_a = s_1 P + (s_2 - 1) (f(u) - f(u_held)) . y, so
///   P_a <= P + sigma |P| + sigma |f(u) - f(u_held)| |y|.
/// A gain error alone is the term sigma |P| (it keeps the sign of P); a slope error alone vanishes at
/// the held command and grows with the command's change, which is where a modified command that
/// leaves the held one by a large step is exposed (on the 2-D port the lateral effort changes by
/// hundreds of newtons for a few centiradians of course). A model whose slopes are 20 % low has
/// s_2 = 1.25, outside 1 +- 0.2: the bound then holds only by its slack. Where the held effort lies
/// beyond a bound of the clamped line, a slope error is not of this form either. Zero flow gives zero,
/// so the flow-scaling path's end meets every target >= 0. sigma = 0 is [`power_out`]. An error of the
/// effort at the held command itself (an offset, a lag) is not covered here: the PC adds it as e |y|
/// ([`crate::popc`]). `f_h` is the effort at the held command, [`EffortModel::held_vector`] (the same
/// for every command a solve tries, so computed once).
pub fn power_pessimistic(
    kind: PortKind,
    m: &EffortModel,
    f_h: [f64; 2],
    v: f64,
    chi: f64,
    v_land: f64,
    sigma: f64,
) -> f64 {
    let p = power_out(kind, m, v, chi, v_land);
    if sigma == 0.0 {
        return p;
    }
    let f = m.port_vector(kind, v, chi);
    let fl = flow_out(kind, v, chi, v_land);
    p + sigma * (p.abs() + (f[0] - f_h[0]).hypot(f[1] - f_h[1]) * fl[0].hypot(fl[1]))
}

/// Gap between the model's effort at the held command and the effort the vehicle applied with that
/// command over the last step (longitudinal `f_applied`, lateral `f_lat_applied`, on the model's trim
/// reference), N. With an exact model it is what changes the effort at a fixed speed command from one
/// step to the next (the vehicle's own drift and, on the aircraft, the thrust change a new height
/// command causes: the safe side); an error of the model at the held command (an offset, a lag, noise)
/// adds to it at once, a step before the comparison of the applied effort with the prediction can show
/// it. The scalar port compares the longitudinal effort only.
pub fn held_effort_gap(kind: PortKind, m: &EffortModel, f_applied: f64, f_lat_applied: f64) -> f64 {
    let dl = m.long(m.v_held) - f_applied;
    match kind {
        PortKind::Scalar => dl.abs(),
        PortKind::Vector => dl.hypot(m.f_lat - f_lat_applied),
    }
}

/// Same as [`power_out`] for an effort that is already known (e.g. the vehicle's applied effort), W.
pub fn power_of(kind: PortKind, e: &Effort, v: f64, chi: f64, v_land: f64) -> f64 {
    let fl = flow_out(kind, v, chi, v_land);
    match kind {
        PortKind::Scalar => e.f * fl[0],
        PortKind::Vector => e.vec[0] * fl[0] + e.vec[1] * fl[1],
    }
}

/// Input-port power of the TDPN this vehicle produces, W: the partner's delayed effort times this
/// vehicle's measured flow (speed or velocity minus v_land). Positive: energy enters the network.
pub fn power_in(kind: PortKind, partner: &Effort, v_k: f64, vx: f64, vy: f64, v_land: f64) -> f64 {
    match kind {
        PortKind::Scalar => partner.f * (v_k - v_land),
        PortKind::Vector => partner.vec[0] * (vx - v_land) + partner.vec[1] * vy,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A vehicle with a strong lateral effort (the ground vehicle's course loop: hundreds of newtons
    /// for a few centiradians) whose applied effort is s_1 f(u) + (s_2 - 1)(f(u) - f(u_held)): the
    /// pessimistic power bounds the applied power for every gain and slope factor within 1 +- sigma;
    /// without its slope term a command near zero modelled power is exposed to the slope error.
    #[test]
    fn the_pessimistic_power_bounds_gain_and_slope_errors() {
        let m = EffortModel {
            f: 488.0,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: 660.0,
            v_held: 20.0,
            f_lat: 0.0,
            df_lat_dchi: 26000.0,
            chi_held: 0.0,
            chi_act: 0.0,
        };
        let (sigma, v_land) = (0.2, 20.0);
        let applied_power = |v: f64, chi: f64, s1: f64, s2: f64| {
            let (f, f_h) = (m.vector(v, chi), m.vector(m.v_held, m.chi_held));
            let fl = flow_out(PortKind::Vector, v, chi, v_land);
            (0..2)
                .map(|i| (s1 * f[i] + (s2 - 1.0) * (f[i] - f_h[i])) * fl[i])
                .sum::<f64>()
        };
        let mut r = fmi2_export::rng::Rng::new(7);
        let mut worst_without = f64::INFINITY;
        for _ in 0..2000 {
            let v = 18.0 + 4.0 * r.uniform();
            let chi = 0.03 * (2.0 * r.uniform() - 1.0);
            let f_h = m.held_vector(PortKind::Vector);
            let pess = power_pessimistic(PortKind::Vector, &m, f_h, v, chi, v_land, sigma);
            let p = power_out(PortKind::Vector, &m, v, chi, v_land);
            for (s1, s2) in [
                (0.8, 0.8),
                (0.8, 1.2),
                (1.2, 0.8),
                (1.2, 1.2),
                (1.0, 1.2),
                (1.0, 0.8),
            ] {
                let pa = applied_power(v, chi, s1, s2);
                assert!(
                    pa <= pess + 1e-9 * pess.abs().max(1.0),
                    "{v} {chi}: {pa} > {pess}"
                );
                worst_without = worst_without.min(p + sigma * p.abs() - pa);
            }
        }
        assert!(worst_without < -10.0, "{worst_without}");
        // Zero flow: zero, whatever sigma (the flow-scaling path's end).
        assert_eq!(
            power_pessimistic(
                PortKind::Vector,
                &m,
                m.held_vector(PortKind::Vector),
                v_land,
                0.0,
                v_land,
                sigma
            ),
            0.0
        );
    }

    #[test]
    fn the_drift_bound_covers_every_command_and_a_moving_kink() {
        // Random pairs of models a step apart (line, bounds, lateral line and course all moved): the
        // effort through either port at any command moves by at most the bound.
        let mut rng = fmi2_export::rng::Rng::new(7);
        let mut u = |a: f64, b: f64| a + (b - a) * rng.uniform();
        for _ in 0..2000 {
            let f_min = u(-5.0, 0.0);
            let prev = EffortModel {
                f: u(-10.0, 10.0),
                f_min,
                f_max: f_min + u(0.0, 10.0),
                df_dv: u(0.0, 20.0),
                v_held: u(18.0, 25.0),
                f_lat: u(-50.0, 50.0),
                df_lat_dchi: u(0.0, 500.0),
                chi_held: u(-0.3, 0.3),
                chi_act: u(-0.3, 0.3),
            };
            let f_min = prev.f_min + u(-0.2, 0.2);
            let now = EffortModel {
                f: prev.f + u(-0.5, 0.5),
                f_min,
                f_max: (prev.f_max + u(-0.2, 0.2)).max(f_min),
                df_dv: prev.df_dv * u(0.9, 1.1),
                v_held: prev.v_held + u(-0.5, 0.5),
                f_lat: prev.f_lat + u(-2.0, 2.0),
                df_lat_dchi: prev.df_lat_dchi * u(0.9, 1.1),
                chi_held: prev.chi_held + u(-0.02, 0.02),
                chi_act: prev.chi_act + u(-0.02, 0.02),
            };
            let (v, chi) = (u(15.0, 28.0), u(-0.5, 0.5));
            for kind in [PortKind::Scalar, PortKind::Vector] {
                let a = now.port_vector(kind, v, chi);
                let b = prev.port_vector(kind, v, chi);
                let moved = match kind {
                    // The scalar port's power is the longitudinal effort times V - v_land.
                    PortKind::Scalar => (now.long(v) - prev.long(v)).abs(),
                    PortKind::Vector => (a[0] - b[0]).hypot(a[1] - b[1]),
                };
                let bound = now.drift_from(&prev, kind, v, chi);
                assert!(
                    moved <= bound * (1.0 + 1e-12) + 1e-12,
                    "{kind:?}: {moved} > {bound}"
                );
            }
        }
        // A kink moving across the command: on the clamped side the effort moved by the bound's
        // 0.001 N only, but the bound is the line's 0.067 N.
        let line = |f: f64, f_min: f64| EffortModel {
            f,
            f_min,
            f_max: f64::INFINITY,
            df_dv: 1.0,
            v_held: 20.0,
            ..Default::default()
        };
        let (prev, now) = (line(-0.567, -0.049), line(-0.5, -0.05));
        assert!((now.long(20.4) - prev.long(20.4)).abs() < 0.0011);
        assert!((now.drift_from(&prev, PortKind::Scalar, 20.4, 0.0) - 0.067).abs() < 1e-12);
        // Absent bounds (the ground vehicle's) and a bound that appears: finite, at least the change.
        let (free, bounded) = (line(-0.5, f64::NEG_INFINITY), line(-0.5, 0.2));
        assert_eq!(free.drift_from(&free, PortKind::Scalar, 20.4, 0.0), 0.0);
        let d = bounded.drift_from(&free, PortKind::Scalar, 20.4, 0.0);
        assert!(d.is_finite() && (d - 0.3).abs() < 1e-12, "{d}");
    }

    #[test]
    fn the_held_effort_gap_shows_an_error_at_the_held_command() {
        let m = EffortModel {
            f: 300.0,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: 600.0,
            v_held: 19.5,
            f_lat: -120.0,
            df_lat_dchi: 20000.0,
            chi_held: -0.01,
            chi_act: 0.05,
        };
        // An exact model continues the applied effort: no gap.
        assert_eq!(held_effort_gap(PortKind::Vector, &m, 300.0, -120.0), 0.0);
        // A model 40 N high and 30 N to the side of what was applied.
        let g = held_effort_gap(PortKind::Vector, &m, 260.0, -150.0);
        assert!((g - 50.0).abs() < 1e-12, "{g}");
        // The scalar port compares the longitudinal effort only.
        assert!((held_effort_gap(PortKind::Scalar, &m, 260.0, -150.0) - 40.0).abs() < 1e-12);
        // A held effort beyond a bound is the clamped one.
        let c = EffortModel { f_max: 280.0, ..m };
        assert!((held_effort_gap(PortKind::Scalar, &c, 260.0, 0.0) - 20.0).abs() < 1e-12);
    }

    #[test]
    fn wrap_pi_range() {
        assert!((wrap_pi(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_pi(-0.1) + 0.1).abs() < 1e-15);
        assert!((wrap_pi(2.0 * std::f64::consts::PI + 0.2) - 0.2).abs() < 1e-12);
        assert!(wrap_pi(-std::f64::consts::PI) > 0.0);
    }

    #[test]
    fn the_scalar_ports_effort_vector_has_no_lateral_part() {
        let m = EffortModel {
            f: 40.0,
            f_min: -100.0,
            f_max: 100.0,
            df_dv: 10.0,
            v_held: 20.0,
            f_lat: 30.0,
            df_lat_dchi: 50.0,
            chi_held: 0.0,
            chi_act: 0.3,
        };
        let s = m.port_vector(PortKind::Scalar, 21.0, 0.1);
        let (sn, cs) = 0.3f64.sin_cos();
        assert!(
            (s[0] - 50.0 * cs).abs() < 1e-12 && (s[1] - 50.0 * sn).abs() < 1e-12,
            "{s:?}"
        );
        assert_eq!(
            m.port_vector(PortKind::Vector, 21.0, 0.1),
            m.vector(21.0, 0.1)
        );
        // The lateral effort is what the 2-D port adds.
        assert!((m.vector(21.0, 0.1)[1] - s[1]).abs() > 1.0);
    }

    #[test]
    fn effort_model_affine_and_vector_composition() {
        let m = EffortModel {
            f: 12.0,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: 5.5,
            v_held: 20.0,
            f_lat: 1.0,
            df_lat_dchi: 110.0,
            chi_held: 0.0,
            chi_act: 0.1,
        };
        assert!((m.long(22.0) - 23.0).abs() < 1e-12);
        assert!((m.lat(0.05) - 6.5).abs() < 1e-12);
        let f = m.vector(22.0, 0.05);
        // Magnitude is the hypot of the two components, direction rotated by chi_act.
        assert!((f[0].hypot(f[1]) - 23.0f64.hypot(6.5)).abs() < 1e-12);
        assert!((f[1].atan2(f[0]) - (0.1 + 6.5f64.atan2(23.0))).abs() < 1e-12);
        let v0 = m.zero_effort_speed(1e-9).unwrap();
        assert!(m.long(v0).abs() < 1e-12);
        let c0 = m.zero_effort_course(1e-9).unwrap();
        assert!(m.lat(c0).abs() < 1e-12);
        assert!(
            EffortModel { df_dv: 0.0, ..m }
                .zero_effort_speed(1e-9)
                .is_none()
        );
    }

    #[test]
    fn bounded_effort_is_the_clamped_line_and_has_a_zero_only_inside_its_bounds() {
        let m = EffortModel {
            f: 12.0,
            f_min: 4.0,
            f_max: 20.0,
            df_dv: 5.5,
            v_held: 20.0,
            f_lat: 0.0,
            df_lat_dchi: 0.0,
            chi_held: 0.0,
            chi_act: 0.0,
        };
        assert_eq!(m.long(20.0), 12.0);
        assert!((m.long(21.0) - 17.5).abs() < 1e-12);
        assert_eq!(m.long(30.0), 20.0);
        assert_eq!(m.long(10.0), 4.0);
        // The line's zero (17.8 m/s) is not a zero of the bounded effort (>= 4 N everywhere).
        assert!(m.zero_effort_speed(1e-9).is_none());
        let m = EffortModel { f_min: -3.0, ..m };
        let v0 = m.zero_effort_speed(1e-9).expect("zero inside the bounds");
        assert!(m.long(v0).abs() < 1e-12);
    }

    #[test]
    fn powers_of_both_ports() {
        let m = EffortModel {
            f: 10.0,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: 2.0,
            v_held: 20.0,
            f_lat: 0.0,
            df_lat_dchi: 40.0,
            chi_held: 0.0,
            chi_act: 0.0,
        };
        // Scalar: f(23) = 16, flow 3 -> 48 W.
        assert!((power_out(PortKind::Scalar, &m, 23.0, 0.3, 20.0) - 48.0).abs() < 1e-12);
        // Vector, chi = 0: the same as scalar.
        assert!((power_out(PortKind::Vector, &m, 23.0, 0.0, 20.0) - 48.0).abs() < 1e-12);
        // Vector with a course: f_vec = (16, 40 chi), flow = (23 cos chi - 20, 23 sin chi).
        let chi: f64 = 0.2;
        let p = 16.0 * (23.0 * chi.cos() - 20.0) + 40.0 * chi * 23.0 * chi.sin();
        assert!((power_out(PortKind::Vector, &m, 23.0, chi, 20.0) - p).abs() < 1e-12);
        let e = m.effort(23.0, chi);
        assert!((power_of(PortKind::Vector, &e, 23.0, chi, 20.0) - p).abs() < 1e-12);
        let pin = power_in(PortKind::Scalar, &e, 21.0, 0.0, 0.0, 20.0);
        assert!((pin - 16.0).abs() < 1e-12);
        let pin = power_in(PortKind::Vector, &e, 0.0, 21.0, 1.0, 20.0);
        assert!((pin - (e.vec[0] + e.vec[1])).abs() < 1e-12);
    }
}
