//! Passivity observer and exact series passivity controller (paper eqs. 6-17; `docs/tdpa-design.md`
//! sections 2-3; `docs/tdpa-reduced-study.md` finding 3).
//!
//! One PO/PC pair per vehicle. Each vehicle plays two roles (Figs. 7, 8):
//! - *producer* of the TDPN that carries its velocity to the partner: it accumulates the input energy
//!   of that TDPN, E_in += ΔT max(P_in, 0) with P_in = f_partner(t - T) . (v_own - v_land) (eq. 6), and
//!   sends the cumulative value in every packet;
//! - *consumer* of the TDPN that carries the partner's velocity to it: it observes
//!   W(k) = E_in,received(k) - E_out(k) + E_PC(k - 1)          (eqs. 12, 13)
//!   with E_out on the unmodified command (eq. 7) and, when W < -eps, modifies its own command so that
//!   the energy that actually leaves the network (computed with the effort the modified command will
//!   produce) never exceeds the energy that entered it.
//!
//! The PC is "exact" (`docs/tdpa-reduced-study.md` finding 3): it does not use the effort of the
//! unmodified command nor last step's effort, but the vehicle's effort model (a clamped line), so the
//! effort it assumes for its modified command is the effort the vehicle will apply. It moves the
//! command along a path ([`PcPath`]): by default from û towards the neutral command v_land e_x (flow
//! scaling: zero power at the end whatever the effort); with the admittance path, from the
//! unmodified command û towards the centre m of the feasible set {P <= c} (see
//! [`choose_path`]): m is the midpoint between the command of zero modelled effort u_0 and the command
//! of zero flow v_land e_x. On the scalar port this ends exactly where the paper's admittance PC v =
//! v̂ - β f (eqs. 14-16) ends when f is the effort of the modified command: f = λ f̂, v = λ v̂ + (1 -
//! λ) v_0, β = (1 - λ)/(b λ), λ the largest root of the quadratic of finding 3 (while the modified
//! command stays on the unclamped part of the line). Without a zero-effort command strictly inside the
//! effort bounds (a zero slope, or a bound above zero, e.g. a minimum thrust) the path goes to the
//! zero flow, v = λ v̂: with a constant effort that is eq. 16 literally, β = -W/(ΔT f^2).
//!
//! Along the path it takes the point nearest û whose pessimistic power
//! P + sigma (|P| + |f(u) - f(u_held)| |v|) + (e + d(u)) |v| (see [`power_pessimistic`],
//! [`PcSettings::safety`], [`PcInput::f_err`]; d one step of the effort model's change, counted
//! while the vehicle holds its commands, [`PcInput::model_prev`], 0 when it reads every command)
//! satisfies ΔT_hold max(P, 0) <= max(W_avail, 0),
//! W_avail = E_in,received + E0 - max(E_out,sent, E_out,applied + E_unseen)(k - 1), with ΔT_hold the
//! vehicle's command hold ([`PcInput::dt_hold`], ΔT when it reads every command) and E_unseen the
//! unseen step of a held command ([`Unseen`], 0 then): a scan from û brackets the crossing, a safeguarded
//! regula falsi refines it keeping P(lo) <= target, so the inequality holds as evaluated in floating
//! point. No cap is applied to the correction; the only steps where the target can be missed are those
//! where even the path's end has a positive pessimistic power (on the admittance path: rounding, or the
//! slope and effort-error terms at its end, which has a nonzero flow): the flow-scaling path (exactly
//! zero power at its end) is then used, and a step that still misses is counted in `n_incomplete`.
//!
//! The dissipated energy is accounted as E_PC(k) = E_out(k) - E_out,sent(k) with E_out,sent summed over
//! the power of the command actually sent: with an effort that depends on the command, this is what keeps
//! eq. 12 exact; eq. 17's literal ΔT Σ β f^2 is the special case of a constant effort.

use crate::port::{EffortModel, PortKind, flow_out, power_out, power_pessimistic, wrap_pi};
use serde::{Deserialize, Serialize};

/// Where the PC moves a command that would let out more energy than is available.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PcPath {
    /// Towards the centre of the feasible set, midway between the command of zero modelled effort and
    /// the neutral command (see [`choose_path`]): on the scalar port the end of the admittance PC
    /// v = v̂ - β f (eqs. 14-16) with the effort of the modified command.
    Admittance,
    /// Towards the neutral command v_land e_x (zero flow), v - v_land e_x = λ (v̂ - v_land e_x): the flow
    /// scaled down, which is where eq. 16's v = v̂ - β f ends on the scalar port with a constant effort.
    /// Its end has zero power whatever the effort, and it does not pull the speed towards the command of
    /// zero effort, which lies below v_land while the vehicles thrust forward.
    #[default]
    FlowScaling,
}

impl PcPath {
    /// The FMU's Integer parameter `pc_path` of this path.
    pub fn code(self) -> i32 {
        match self {
            PcPath::Admittance => 0,
            PcPath::FlowScaling => 1,
        }
    }

    /// From the FMU's Integer parameter `pc_path`.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(PcPath::Admittance),
            1 => Some(PcPath::FlowScaling),
            _ => None,
        }
    }
}

/// Energy accounts of one vehicle for the present epoch, J.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Accounts {
    /// E_in of the TDPN this vehicle produces (eq. 6); goes out in every packet.
    pub e_in_own: f64,
    /// Largest E_in received from the partner in this epoch (the TDPN this vehicle consumes; held
    /// through loss, never lowered by stale or reordered packets).
    pub e_in_r: f64,
    /// E_out of the consumed TDPN on the unmodified command (eq. 7).
    pub e_out: f64,
    /// E_out of the consumed TDPN on the command actually sent, with its predicted effort.
    pub e_out_sent: f64,
    /// E_out from the vehicle's *applied* effort and the command sent (for the passivity margin).
    pub e_out_applied: f64,
    /// e_in_r at the previous step (pairs with the applied effort of the previous step's command).
    pub e_in_r_prev: f64,
    /// Initial storage E0 of the consumed TDPN in this epoch (energy-tank reading of passivity,
    /// E_out - E_in <= E0; 0 in the paper-literal accounting), J. See [`initial_budget`].
    pub e0: f64,
    /// E0 has been fixed for this epoch (at the first step with the partner's data).
    pub e0_set: bool,
}

impl Accounts {
    /// Dissipated energy E_PC (eq. 17, see the module documentation), J.
    pub fn e_pc(&self) -> f64 {
        self.e_out - self.e_out_sent
    }

    /// Input energy of the own port (eq. 6), accumulated from this step's power.
    pub fn accumulate_input(&mut self, p_in: f64, dt: f64) {
        if p_in > 0.0 {
            self.e_in_own += dt * p_in;
        }
    }

    /// Take a received E_in of the same epoch: keep the largest (E_in is monotone, so an older value is
    /// a lower bound and may be ignored; `docs/tdpa-design.md` pitfall c).
    pub fn receive_e_in(&mut self, e_in_r: f64) {
        if e_in_r > self.e_in_r {
            self.e_in_r = e_in_r;
        }
    }

    /// Passivity margin from applied quantities: received input energy minus the energy delivered at
    /// the output port computed with the effort the vehicle actually applied, J.
    pub fn margin_applied(&self) -> f64 {
        self.e_in_r_prev + self.e0 - self.e_out_applied
    }

    /// Energy credited to the consumed TDPN: received input energy plus the initial storage, J.
    pub fn credit(&self) -> f64 {
        self.e_in_r + self.e0
    }
}

/// Initial storage E0 of a vehicle's consumed TDPN (energy-tank reading of passivity, J).
///
/// A network that starts charged is passive when the energy it delivers never exceeds what entered it
/// *plus its initial storage*: E_out(k) - E_in(k - T) <= E0 (passivity with bounded initial storage;
/// energy tanks of the two-layer teleoperation approach, Franken et al., IEEE T-RO 27(4), 2011). In the
/// landing the charged element is the cooperative controller, which starts with the initial offset
/// d0 = |p_rel(0)| between the vehicles. The rule: E0 is the work that the vehicle's own effort at the
/// start, f(0), would do if the vehicle alone closed the whole initial offset,
///   E0 = d0 max(0, f(0) . e),   e the unit vector from the vehicle towards its partner,
/// i.e. an upper bound on the output energy the *delay-free* synchronisation needs at this port. For
/// the aircraft behind the platform, f(0) (thrust) points towards the partner: E0 = T_cmd(0) d0. For the
/// ground vehicle ahead, its drive force points away from the partner: E0 = 0 (slowing down with a
/// positive drive force is negative output power, no energy is needed). E0 depends only on the state at
/// the start of the epoch, never on the delay. `effort` is the effort that acts through the port
/// ([`EffortModel::port_vector`]): for the paper's scalar port the longitudinal effort along the course
/// only, since that port's power has no lateral term.
pub fn initial_budget(rel: [f64; 2], effort: [f64; 2]) -> f64 {
    let d0 = rel[0].hypot(rel[1]);
    if !(d0.is_finite() && d0 > 0.0) {
        return 0.0;
    }
    let along = (effort[0] * rel[0] + effort[1] * rel[1]) / d0;
    if along.is_finite() {
        d0 * along.max(0.0)
    } else {
        0.0
    }
}

/// Numerical settings of the PC.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PcSettings {
    /// The PC acts when the predicted W < min(floor, E0) - eps, J (`docs/tdpa-design.md`, pitfalls e
    /// and h).
    pub eps: f64,
    /// Efforts with |f| <= f_eps count as vanishing: β is then not reported (0), N.
    pub f_eps: f64,
    /// Smallest effort slope for the admittance path, N/(m/s) (below: flow-scaling path).
    pub slope_min: f64,
    /// Largest |V_0 - V_held| for the admittance path, m/s (beyond: flow-scaling path).
    pub dv_path_max: f64,
    /// Relative effort uncertainty sigma the PC allows for when it sizes a modified command: the
    /// energy it lets out is computed with the pessimistic power P + sigma (|P| + |f(u) - f(u_held)|
    /// |v|) of [`power_pessimistic`] (a gain and a slope error of the effort model within 1 +- sigma, the
    /// true effort's factors on the model's).
    pub safety: f64,
    /// The path of a modified command.
    pub path: PcPath,
    /// Floor of the observer the PC keeps, out of the initial storage, J: it acts when the predicted W
    /// would fall below `min(floor, E0)`, so that a one-step misprediction of the applied effort's
    /// energy smaller than that is paid from the floor, not from passivity (the lower threshold of an
    /// energy tank, Franken et al. 2011). Zero with the paper-literal accounting (E0 = 0).
    pub floor: f64,
}

impl Default for PcSettings {
    fn default() -> Self {
        PcSettings {
            eps: 1e-6,
            f_eps: 1e-3,
            slope_min: 1e-9,
            dv_path_max: 50.0,
            safety: 0.0,
            path: PcPath::default(),
            floor: 0.0,
        }
    }
}

/// What one PO/PC step decided.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PcOut {
    /// Ground-speed command sent, m/s.
    pub v: f64,
    /// Course command sent, rad.
    pub chi: f64,
    /// Observer value W(k) of eq. 12 (before this step's dissipation), J.
    pub w: f64,
    /// Admittance coefficient, (m/s)/N: v = v̂ - β f with f the effort of the modified command.
    pub beta: f64,
    /// The PC modified the command.
    pub active: bool,
    /// The target could not be met (counted; see module docs).
    pub incomplete: bool,
    /// The PC acted with a vanishing effort (|f| <= f_eps), so β is not reported.
    pub guarded: bool,
    /// Effort ratio λ = f / f̂ of `docs/tdpa-reduced-study.md` finding 3 (1 = unmodified).
    pub lambda: f64,
    /// Power of the unmodified command, W.
    pub p_hat: f64,
    /// Power of the command sent, W.
    pub p_sent: f64,
}

/// The path of the PC from the unmodified command (λ = 1) to a command of non-positive power (λ = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Path {
    /// Scalar port: V(λ) = V_end + λ (V̂ - V_end), course unchanged.
    Speed { end: f64, v_hat: f64, chi: f64 },
    /// 2-D port: u(λ) = u_end + λ (û - u_end) in runway axes.
    Vector { end: [f64; 2], u_hat: [f64; 2] },
}

impl Path {
    fn at(&self, lambda: f64) -> (f64, f64) {
        match *self {
            Path::Speed { end, v_hat, chi } => (end + lambda * (v_hat - end), chi),
            Path::Vector { end, u_hat } => {
                let ux = end[0] + lambda * (u_hat[0] - end[0]);
                let uy = end[1] + lambda * (u_hat[1] - end[1]);
                (ux.hypot(uy), uy.atan2(ux))
            }
        }
    }
}

/// The PC's path: towards the neutral command w = v_land e_x ([`PcPath::FlowScaling`], see
/// [`scaling_path`]) or towards the centre of the feasible set ([`PcPath::Admittance`], below).
///
/// With an effort affine in the command, f = B (u - u_0) (u_0 the command of zero effort, B positive
/// definite), the output power is P(u) = (u - u_0)^T B (u - w) with w = v_land e_x the command of zero
/// flow. Its sublevel set {P <= c}, c >= 0, is an ellipse (a disk for B = b I; an interval on the scalar
/// port) centred at m = (u_0 + w)/2, where P(m) = -(u_0 - w)^T B (u_0 - w)/4 <= 0. Moving from û
/// towards m is therefore the smallest modification that reaches the boundary P = c for a disk, and on
/// the scalar port it ends at exactly the command of the admittance PC v = v̂ - β f with the effort of
/// the modified command (`docs/tdpa-reduced-study.md` finding 3: f = λ f̂, v = λ v̂ + (1 - λ) v_0),
/// since both hit the same end of the feasible interval. With the effort clamped to [f_min, f_max] the
/// sign argument still holds: f(m) has the sign of m - u_0 and the flow at m the opposite one, so P(m)
/// <= 0. Without a zero-effort command strictly inside the bounds (slope 0, or a bound above zero) the
/// path goes to w, i.e. v = λ v̂: with a constant effort that is eq. 16 literally.
fn choose_path(
    kind: PortKind,
    m: &EffortModel,
    v_hat: f64,
    chi_hat: f64,
    v_land: f64,
    s: &PcSettings,
) -> Path {
    if s.path == PcPath::FlowScaling {
        return scaling_path(kind, v_hat, chi_hat, v_land);
    }
    let v0 = m
        .zero_effort_speed(s.slope_min)
        .filter(|v0| (v0 - m.v_held).abs() <= s.dv_path_max);
    match kind {
        PortKind::Scalar => match v0 {
            Some(v0) => Path::Speed {
                end: 0.5 * (v0 + v_land),
                v_hat,
                chi: chi_hat,
            },
            None => scaling_path(kind, v_hat, chi_hat, v_land),
        },
        PortKind::Vector => {
            let u_hat = [v_hat * chi_hat.cos(), v_hat * chi_hat.sin()];
            let chi0 = m
                .zero_effort_course(s.slope_min)
                .filter(|c0| wrap_pi(c0 - m.chi_held).abs() <= std::f64::consts::FRAC_PI_2);
            match (v0, chi0) {
                (Some(v0), Some(c0)) if v0 > 0.0 => Path::Vector {
                    end: [0.5 * (v0 * c0.cos() + v_land), 0.5 * v0 * c0.sin()],
                    u_hat,
                },
                _ => scaling_path(kind, v_hat, chi_hat, v_land),
            }
        }
    }
}

/// The flow-scaling path v(λ) = λ v̂: its end point is the neutral command (v_land, 0), zero power.
fn scaling_path(kind: PortKind, v_hat: f64, chi_hat: f64, v_land: f64) -> Path {
    match kind {
        PortKind::Scalar => Path::Speed {
            end: v_land,
            v_hat,
            chi: chi_hat,
        },
        PortKind::Vector => Path::Vector {
            end: [v_land, 0.0],
            u_hat: [v_hat * chi_hat.cos(), v_hat * chi_hat.sin()],
        },
    }
}

/// Number of samples of the coarse scan that brackets the crossing nearest λ = 1.
const SCAN: usize = 16;

/// The λ in [0, 1] nearest to 1 with p(λ) <= target (the smallest modification), given p(1) > target.
/// Returns (λ, met).
///
/// On the scalar port p is the quadratic of `docs/tdpa-reduced-study.md` finding 3 (one crossing); on
/// the 2-D port the lateral effort makes it non-monotone along the path, so a coarse scan from λ = 1
/// downwards first brackets the crossing nearest the unmodified command, then a bracketed root finder
/// (Illinois variant of regula falsi) refines it with the invariant p(lo) <= target < p(hi): the
/// returned `lo` satisfies the energy inequality as evaluated in floating point, whatever the
/// convergence.
fn largest_feasible(p: impl Fn(f64) -> f64, target: f64) -> (f64, bool) {
    let mut hi = 1.0f64;
    let mut g_hi = p(1.0) - target;
    if g_hi <= 0.0 {
        return (1.0, true);
    }
    // Samples k/SCAN for k = SCAN-1 .. 1, then geometrically towards 0 (λ = 2^-j / SCAN down to about
    // 1e-13): λ = 0 itself is the path's zero-power end, where the computed power is zero only up to
    // rounding, so a root finder started there can latch onto a rounding-noise crossing at λ ~ 1e-16.
    let samples = (1..SCAN)
        .rev()
        .map(|k| k as f64 / SCAN as f64)
        .chain((1..=40).map(|j| (0.5f64).powi(j) / SCAN as f64));
    let mut bracket = None;
    for x in samples {
        let gx = p(x) - target;
        if gx <= 0.0 {
            bracket = Some((x, gx));
            break;
        }
        hi = x;
        g_hi = gx;
    }
    let Some((mut lo, mut g_lo)) = bracket else {
        // Only the end point itself: the zero-power command (exactly zero on the flow-scaling path).
        return if p(0.0) <= target {
            (0.0, true)
        } else {
            (0.0, false)
        };
    };
    let mut side = 0i8;
    // Widths of the bracket one and two iterations ago: a bisection step is forced whenever the bracket
    // has not halved within two iterations (regula falsi can creep from one end, e.g. when p(lo) is a
    // rounding-level negative number and the root is close to lo), so at most ~3 x 53 iterations.
    let mut w_hist = [hi - lo; 2];
    for _ in 0..200 {
        let w = hi - lo;
        if w <= 4.0 * f64::EPSILON {
            break;
        }
        let mut x = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if !(x > lo && x < hi) || w > 0.5 * w_hist[1] {
            x = 0.5 * (lo + hi);
        }
        w_hist = [w, w_hist[0]];
        let gx = p(x) - target;
        if gx <= 0.0 {
            lo = x;
            g_lo = gx;
            if side == -1 {
                g_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            g_hi = gx;
            if side == 1 {
                g_lo *= 0.5;
            }
            side = 1;
        }
        if gx == 0.0 {
            break;
        }
    }
    (lo, true)
}

/// The λ of [`largest_feasible`] in closed form on the scalar port, where the path stays on the
/// unclamped effort line (`docs/tdpa-reduced-study.md` finding 3: the quadratic in λ). None where the
/// closed form does not apply (2-D port, a clamp reached in the bracket, a crossing where the output
/// power is negative, more than one crossing possible in the bracket); the caller then solves
/// iteratively.
///
/// Along the path V(λ) = e + λ Δ (Δ = V̂ - e) the flow is y(λ) = y_0 + λ Δ (y_0 = e - v_land) and the
/// effort on the line F(λ) = F_0 + λ b Δ (F_0 = f + b (e - V_held)), so P(λ) = F(λ) y(λ) is the
/// quadratic A λ² + B λ + C with A = b Δ², B = b Δ y_0 + Δ F_0, C = F_0 y_0. The slope term of
/// [`power_pessimistic`] is σ |F(λ) - f_h| |y| with f_h the effort at the held command; F(λ) - f_h =
/// G_0 + λ b Δ (G_0 = F_0 - f_h) keeps the sign s_2 of its value at λ = 1 over the bracket where
/// checked below. Where P >= 0 and y keeps the sign s of y(1), the pessimistic power is then
/// (1 + σ) P + σ s s_2 (G_0 + λ b Δ)(y_0 + λ Δ) + e_f s y, a quadratic g(λ) + target; its
/// largest root λ* < 1 is the crossing nearest the unmodified command, and the one the bracketed
/// solver finds, when the pessimistic power increases over the solver's bracket (below). The
/// root is taken with the cancellation-free form of the quadratic formula (Press et al., Numerical
/// Recipes, 3rd ed., eq. 5.6.4) and then lowered by ulps until `p(λ) <= target` holds as evaluated, the
/// invariant of the iterative solver.
fn closed_form_scalar(
    model: &EffortModel,
    path: &Path,
    v_land: f64,
    sigma: f64,
    f_err: f64,
    target: f64,
    p: impl Fn(f64) -> f64,
) -> Option<f64> {
    let Path::Speed { end: e, v_hat, .. } = *path else {
        return None;
    };
    let b = model.df_dv;
    let line = |v: f64| model.f + b * (v - model.v_held);
    let on_line = |v: f64| {
        let f = line(v);
        f > model.f_min && f < model.f_max
    };
    let usable = b > 0.0 && on_line(v_hat);
    if !usable {
        return None;
    }
    let d = v_hat - e;
    let y0 = e - v_land;
    let f0 = line(e);
    let s = if v_hat - v_land >= 0.0 { 1.0 } else { -1.0 };
    let g0 = f0 - model.long(model.v_held);
    let s2 = if g0 + b * d >= 0.0 { 1.0 } else { -1.0 };
    let (a_, b_, c_) = (b * d * d, b * d * y0 + d * f0, f0 * y0);
    let k = 1.0 + sigma;
    let ks = sigma * s * s2;
    let (a2, a1, a0) = (
        k * a_ + ks * b * d * d,
        k * b_ + ks * (g0 * d + b * d * y0) + f_err * s * d,
        k * c_ + ks * g0 * y0 + f_err * s * y0 - target,
    );
    let disc = a1 * a1 - 4.0 * a2 * a0;
    // g(1) <= 0: the unmodified command fits (the trigger allows for eps); the solver says so exactly.
    let real_roots = a2 > 0.0 && disc >= 0.0 && a2 + a1 + a0 > 0.0;
    if !real_roots {
        return None;
    }
    let q = -0.5 * (a1 + a1.signum() * disc.sqrt());
    let (r1, r2) = (q / a2, if q != 0.0 { a0 / q } else { f64::NAN });
    let mut lambda = match (r1 < 1.0, r2 < 1.0) {
        (true, true) => r1.max(r2),
        (true, false) => r1,
        (false, true) => r2,
        (false, false) => return None,
    };
    if !(0.0..1.0).contains(&lambda) {
        return None;
    }
    // The scan sample of `largest_feasible` just below λ* (its bracket's lower end). On [lo, 1] the
    // line is unclamped, P increases (its vertex at or below lo), s y does not decrease and stays
    // >= 0, and so does s_2 (F - f_h), so the pessimistic power increases (P + σ|P| increases with P
    // for σ < 1; the slope term is a product of two non-negative non-decreasing factors): λ* is the
    // only crossing in the bracket, the one the bracketed solver converges to.
    let lo = if lambda >= 1.0 / SCAN as f64 {
        (lambda * SCAN as f64).floor() / SCAN as f64
    } else {
        let j = (-(lambda * SCAN as f64).log2()).ceil();
        let sampled = j <= 40.0;
        if !sampled {
            return None;
        }
        (0.5f64).powi(j as i32) / SCAN as f64
    };
    let vertex = -b_ / (2.0 * a_);
    let pl = (a_ * lambda + b_) * lambda + c_;
    let sigma_ok = sigma < 1.0;
    if !sigma_ok
        || !on_line(e + lo * d)
        || vertex > lo
        || pl < 0.0
        || s * (y0 + lo * d) < 0.0
        || ((f_err > 0.0 || sigma > 0.0) && s * d < 0.0)
        || (sigma > 0.0 && (s2 * b * d < 0.0 || s2 * (g0 + lo * b * d) < 0.0))
        || p(lo) > target
    {
        return None;
    }
    // The inequality as evaluated: a rounding-level excess costs a few ulps of λ.
    for _ in 0..8 {
        if p(lambda) <= target {
            return Some(lambda);
        }
        lambda -= 2.0 * f64::EPSILON * lambda.max(f64::MIN_POSITIVE);
    }
    None
}

/// Everything one PO/PC step needs besides the accounts.
#[derive(Debug, Clone, Copy)]
pub struct PcInput<'a> {
    pub kind: PortKind,
    pub model: &'a EffortModel,
    /// Unmodified ground-speed command after Z_sat, m/s.
    pub v_hat: f64,
    /// Unmodified course command, rad.
    pub chi_hat: f64,
    pub v_land: f64,
    /// Real step ΔT, s.
    pub dt: f64,
    /// Reserve horizon, s (>= `dt`): the longest time the vehicle may keep this command in effect. A
    /// vehicle whose controller reads its commands only at its own ticks (the aircraft's sampled
    /// autopilot, `dt_autopilot` longer than the communication step) holds the command read at a tick
    /// over several steps, and each of them draws the command's power again; the PC therefore sizes
    /// the command so that `dt_hold` times its power fits. `dt` when the vehicle reads every command.
    pub dt_hold: f64,
    /// With a vehicle that holds its commands (`dt_hold` > `dt`): the step it takes while this
    /// command is sized, whose draw the PC has not seen yet (in a Jacobi master the vehicle steps at
    /// the same time as this FMU). See [`Unseen`]; `None` when the vehicle reads every command. The
    /// FMU passes it in every master while the hold is longer than a step (it cannot tell the masters
    /// apart): in the SSD's order it then counts the step the new command acts in twice at a tick,
    /// the safe side.
    pub unseen: Option<Unseen>,
    /// With a vehicle that holds its commands (`dt_hold` > `dt`): the effort model of the previous
    /// step. The vehicle computes a command's effort once, at the tick that reads it, and holds it
    /// over the hold; in a Jacobi master that tick's state is one step later than the model the
    /// command is sized with (in the SSD's order the tick's state is the model's own). Over that step
    /// the effort at a fixed command moves with the state (on the aircraft, TECS's thrust at a fixed speed command while the
    /// airspeed changes), and where the command sits near a kink of the clamped line that the line's
    /// drift moves across it, by more than the measured error `f_err` of recent commands shows (their
    /// predictions and efforts may both have been on the clamp). The PC adds one step of the model's
    /// change, [`EffortModel::drift_from`] |y|, to the pessimistic power: `dt_hold` already counts it
    /// over the whole hold, which is what a misprediction costs before the measured error can act.
    /// With every command read (`None`) a misprediction costs one step and `f_err` catches it at the
    /// next. Also `None` at an instance's first step. The model-error study's noise enters as drift too
    /// (the safe side).
    pub model_prev: Option<&'a EffortModel>,
    /// The PC may act (`tdpa_on`); the observer runs either way.
    pub enabled: bool,
    pub settings: &'a PcSettings,
    /// Effort error the PC allows for on top of the relative one, N: the pessimistic power adds
    /// f_err |v|. The FMU passes the larger of the model error measured on the recent commands and
    /// the gap between the model's effort at the held command and the effort applied with it
    /// ([`crate::port::held_effort_gap`]): an error at the held command (offset, lag, noise).
    pub f_err: f64,
}

/// The vehicle's step that runs while a command is sized and whose applied effort is not known yet,
/// for a vehicle that holds its commands over several steps. In the SSD's stepping order that step is
/// the one the new command acts in at a tick (its draw is already in the command's own reserve, so
/// counting it again is conservative) and the held command's next step between ticks; in a Jacobi
/// master it is one step earlier, and the vehicle draws there either the power of the command in
/// effect (held since its tick: `p_held`, the power of the last applied effort with its command) or,
/// when a tick falls at that step, the power of the command sent at the previous step (`v_prev`,
/// `chi_prev`). Without this,
/// a command read at the next tick was sized with the draw of an unread command in that step's place:
/// measured -0.146 J in a Jacobi master at `dt_autopilot` = 0.03 s, 0.5 s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unseen {
    /// Power of the last applied effort with the command it belongs to, W.
    pub p_held: f64,
    /// The command sent at the previous step, m/s and rad.
    pub v_prev: f64,
    pub chi_prev: f64,
}

/// One observer + controller step on the consumed TDPN. Updates E_out and E_out,sent.
pub fn pc_step(acc: &mut Accounts, inp: &PcInput) -> PcOut {
    let PcInput {
        kind,
        model,
        v_hat,
        chi_hat,
        v_land,
        dt,
        dt_hold,
        unseen,
        model_prev,
        enabled,
        settings,
        f_err,
    } = *inp;
    // Never less than one step: the command is in effect for at least the next one.
    let dt_hold = dt_hold.max(dt);
    // Finite whenever both models are (the FMU refuses non-finite inputs).
    let drift = |v: f64, c: f64| model_prev.map_or(0.0, |prev| model.drift_from(prev, kind, v, c));
    let p_hat = power_out(kind, model, v_hat, chi_hat, v_land);
    let e_pc_prev = acc.e_pc();
    acc.e_out += dt * p_hat.max(0.0);
    // Eq. 12: W(k) = E_in(k - T) - E_out(k) + E_PC(k - 1) (+ E0 in the tank reading).
    let w = acc.credit() - acc.e_out + e_pc_prev;
    let mut out = PcOut {
        v: v_hat,
        chi: chi_hat,
        w,
        beta: 0.0,
        active: false,
        incomplete: false,
        guarded: false,
        lambda: 1.0,
        p_hat,
        p_sent: p_hat,
    };
    // Sized with the pessimistic power, a command's energy fits even when the applied effort is its
    // model's gain and slopes are off by up to sigma. The trigger fires whenever W < -eps does: W(k) =
    // credit - E_out,sent(k - 1) - ΔT max(P̂, 0), and pess(û) >= P̂.
    let f_h = model.held_vector(kind);
    let pess = |v: f64, c: f64| {
        let fl = flow_out(kind, v, c, v_land);
        power_pessimistic(kind, model, f_h, v, c, v_land, settings.safety)
            + (f_err + drift(v, c)) * fl[0].hypot(fl[1])
    };
    // The energy already out: the larger of the predicted and the applied count (the vehicle's applied
    // effort with the commands sent, known up to k - 1), so a model error costs one step, not the sum.
    // A held command's unseen step draws one of two known powers; the larger counts.
    let e_unseen = unseen.map_or(0.0, |u| {
        let p = u.p_held.max(pess(u.v_prev, u.chi_prev));
        if p.is_finite() { dt * p.max(0.0) } else { 0.0 }
    });
    let spent = acc.e_out_sent.max(acc.e_out_applied + e_unseen);
    // The part of the initial storage kept back against a misprediction (none without E0).
    let floor = settings.floor.min(acc.e0).max(0.0);
    let trigger =
        acc.credit() - spent - dt_hold * pess(v_hat, chi_hat).max(0.0) < floor - settings.eps;
    if enabled && trigger {
        // Energy available for this command's output: what entered minus what has left so far, less
        // the floor. A deficit (only possible within eps, after an incomplete step, or after a
        // misprediction paid from the floor) cannot be paid back with
        // negative power under eq. 7's positive-part bookkeeping, so the target is at least "no output
        // power". Spread over the reserve horizon: the command may draw it for dt_hold.
        let avail = (acc.credit() - spent - floor).max(0.0);
        let target = avail / dt_hold;
        let mut path = choose_path(kind, model, v_hat, chi_hat, v_land, settings);
        let power = |path: &Path, l: f64| {
            let (v, c) = path.at(l);
            pess(v, c)
        };
        // The scalar port's quadratic in closed form where it applies; the bracketed solver elsewhere.
        // The closed form takes the effort error as a constant; the drift varies with the command.
        let closed = (kind == PortKind::Scalar && model_prev.is_none())
            .then(|| {
                closed_form_scalar(model, &path, v_land, settings.safety, f_err, target, |l| {
                    power(&path, l)
                })
            })
            .flatten();
        let (mut lambda, mut met) = match closed {
            Some(l) => (l, true),
            None => largest_feasible(|l| power(&path, l), target),
        };
        if !met {
            // The admittance path's end point has zero effort only up to rounding; the flow-scaling
            // path ends at exactly zero flow (zero power), so it always meets a target >= 0.
            path = scaling_path(kind, v_hat, chi_hat, v_land);
            (lambda, met) = largest_feasible(|l| power(&path, l), target);
        }
        let (v, chi) = path.at(lambda);
        out.v = v;
        out.chi = chi;
        out.active = true;
        out.incomplete = !met;
        out.p_sent = power_out(kind, model, v, chi, v_land);
        // β of v = v̂ - β f (eqs. 14, 15) with f the effort of the modified command; on the 2-D port the
        // projection of the correction on the effort vector.
        let dv = {
            let a = flow_out(kind, v_hat, chi_hat, v_land);
            let b = flow_out(kind, v, chi, v_land);
            [a[0] - b[0], a[1] - b[1]]
        };
        let f = match kind {
            PortKind::Scalar => [model.long(v), 0.0],
            PortKind::Vector => model.vector(v, chi),
        };
        let f2 = f[0] * f[0] + f[1] * f[1];
        // λ of docs/tdpa-reduced-study.md (finding 3): the effort ratio f / f̂ (projection on the
        // unmodified effort on the 2-D port).
        let f_hat = match kind {
            PortKind::Scalar => [model.long(v_hat), 0.0],
            PortKind::Vector => model.vector(v_hat, chi_hat),
        };
        let fh2 = f_hat[0] * f_hat[0] + f_hat[1] * f_hat[1];
        out.lambda = if fh2 > 0.0 {
            (f[0] * f_hat[0] + f[1] * f_hat[1]) / fh2
        } else {
            1.0
        };
        if f2.sqrt() > settings.f_eps {
            out.beta = (dv[0] * f[0] + dv[1] * f[1]) / f2;
        } else {
            out.guarded = true;
        }
    }
    acc.e_out_sent += dt * out.p_sent.max(0.0);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Accounts with `e` J of received input energy and nothing spent.
    fn credited(e: f64) -> Accounts {
        stored(e, 0.0)
    }

    /// Accounts with `e_in` J of received input energy, an initial storage of `e0` J, nothing spent.
    fn stored(e_in: f64, e0: f64) -> Accounts {
        Accounts {
            e_in_r: e_in,
            e0,
            ..Default::default()
        }
    }

    fn model(f: f64, b: f64) -> EffortModel {
        EffortModel {
            f,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: b,
            v_held: 20.0,
            f_lat: 0.0,
            df_lat_dchi: 0.0,
            chi_held: 0.0,
            chi_act: 0.0,
        }
    }

    fn input<'a>(m: &'a EffortModel, v_hat: f64, s: &'a PcSettings) -> PcInput<'a> {
        PcInput {
            kind: PortKind::Scalar,
            model: m,
            v_hat,
            chi_hat: 0.0,
            v_land: 20.0,
            dt: 0.01,
            dt_hold: 0.01,
            unseen: None,
            model_prev: None,
            enabled: true,
            settings: s,
            f_err: 0.0,
        }
    }

    /// Both paths, for tests that must hold on either.
    const BOTH_PATHS: [PcPath; 2] = [PcPath::Admittance, PcPath::FlowScaling];

    /// Default settings on the given path.
    fn on_path(path: PcPath) -> PcSettings {
        PcSettings {
            path,
            ..Default::default()
        }
    }

    #[test]
    fn pc_path_codes() {
        assert_eq!(PcPath::from_code(0), Some(PcPath::Admittance));
        assert_eq!(PcPath::from_code(1), Some(PcPath::FlowScaling));
        assert_eq!(PcPath::from_code(2), None);
        for p in BOTH_PATHS {
            assert_eq!(PcPath::from_code(p.code()), Some(p));
        }
        assert_eq!(PcSettings::default().path, PcPath::FlowScaling);
    }

    #[test]
    fn eqs_6_7_12_hand_computed() {
        let s = PcSettings::default();
        let mut a = Accounts::default();
        // Eq. 6: only positive input power counts.
        a.accumulate_input(50.0, 0.01);
        a.accumulate_input(-30.0, 0.01);
        assert!((a.e_in_own - 0.5).abs() < 1e-15);
        // Received E_in 2.0 J; monotone hold.
        a.receive_e_in(2.0);
        a.receive_e_in(1.0);
        assert_eq!(a.e_in_r, 2.0);
        // f(22) = 12 + 5.5 * 2 = 23 N, flow 2 m/s -> 46 W -> 0.46 J per step: passive, no PC.
        let m = model(12.0, 5.5);
        let o = pc_step(&mut a, &input(&m, 22.0, &s));
        assert!((o.p_hat - 46.0).abs() < 1e-12);
        assert!((o.w - (2.0 - 0.46)).abs() < 1e-12);
        assert!(!o.active);
        assert_eq!(o.beta, 0.0);
        assert!((a.e_out - 0.46).abs() < 1e-15);
        assert_eq!(a.e_pc(), 0.0);
        // Negative output power (command below v_land with positive effort): E_out unchanged (eq. 7).
        let o = pc_step(&mut a, &input(&m, 19.0, &s));
        assert!(o.p_hat < 0.0 && !o.active);
        assert!((a.e_out - 0.46).abs() < 1e-15);
    }

    #[test]
    fn the_pc_meets_the_energy_target_with_a_clamped_effort() {
        // W_prev = 0.2 J available, unmodified command 25 m/s (flow 5 m/s), on both paths.
        let dt = 0.01;
        let cases = [
            // A minimum effort above zero: no zero-effort command, the path scales the flow.
            (8.0, 1e12, "bounded below by 8 N"),
            // The line is clamped between the unmodified command and the path's end.
            (-1e12, 30.0, "bounded above by 30 N"),
            (5.0, 25.0, "both bounds"),
        ];
        for (path, (f_min, f_max, label)) in
            BOTH_PATHS.into_iter().flat_map(|p| cases.map(|c| (p, c)))
        {
            let s = on_path(path);
            let m = EffortModel {
                f_min,
                f_max,
                ..model(12.0, 5.5)
            };
            let mut a = credited(0.2);
            let o = pc_step(&mut a, &input(&m, 25.0, &s));
            let label = format!("{path:?}, {label}");
            assert!(o.active && !o.incomplete, "{label}: {o:?}");
            // The effort the modified command produces is the clamped one, and its energy fits.
            assert!(dt * o.p_sent.max(0.0) <= 0.2, "{label}: {}", dt * o.p_sent);
            assert!(
                (o.p_sent - m.long(o.v) * (o.v - 20.0)).abs() < 1e-9,
                "{label}: p_sent {} vs f v {}",
                o.p_sent,
                m.long(o.v) * (o.v - 20.0)
            );
            // The smallest modification: it uses the energy that is there (not stopping far short).
            assert!(dt * o.p_sent > 0.2 - 1e-9, "{label}: {}", dt * o.p_sent);
        }
    }

    #[test]
    fn exact_series_pc_matches_the_closed_form_of_5_8() {
        // On the scalar port both paths end at the admittance PC's command (the feasible set is an
        // interval, and both move towards it from the same side).
        for path in BOTH_PATHS {
            closed_form_of_5_8(path);
        }
    }

    fn closed_form_of_5_8(path: PcPath) {
        // W_prev = 0.2 J available, unmodified command 25 m/s: f̂ = 12 + 5.5*5 = 39.5 N, v̂ = 5,
        // P̂ ΔT = 1.975 J > 0.2 J. docs/tdpa-reduced-study.md (finding 3): λ is the largest root of ΔT
        // [λ f̂ v̂ - λ (1 - λ) f̂^2 / b] = W_prev.
        let s = on_path(path);
        let m = model(12.0, 5.5);
        let mut a = credited(0.2);
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        let (fh, vh, b, dt, w) = (39.5f64, 5.0f64, 5.5f64, 0.01f64, 0.2f64);
        // dt f̂²/b λ² + dt (f̂ v̂ - f̂²/b) λ - w = 0
        let (qa, qb, qc) = (dt * fh * fh / b, dt * (fh * vh - fh * fh / b), -w);
        let lam = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert!(o.active && !o.incomplete);
        assert!((o.lambda - lam).abs() < 1e-12, "{} vs {lam}", o.lambda);
        // v = λ v̂ + (1 - λ)(V - F0/b - v_land) with V = V_held here.
        let v = lam * vh + (1.0 - lam) * (20.0 - 12.0 / 5.5 - 20.0);
        assert!((o.v - 20.0 - v).abs() < 1e-10);
        // β = (1 - λ)/(b λ) and the effort of the modified command is λ f̂.
        assert!((o.beta - (1.0 - lam) / (b * lam)).abs() < 1e-9);
        assert!((m.long(o.v) - lam * fh).abs() < 1e-10);
        // The power sent uses exactly the available energy, never more.
        assert!(dt * o.p_sent <= w);
        assert!((dt * o.p_sent - w).abs() < 1e-12);
        // W (eq. 12) before dissipation, and E_PC (eq. 17 analogue) = E_out - E_out,sent.
        assert!((o.w - (0.2 - 1.975)).abs() < 1e-12);
        assert!((a.e_pc() - (1.975 - 0.2)).abs() < 1e-12);
        // Margin after the step: E_in - E_out_sent = 0 (to rounding).
        assert!((a.e_in_r - a.e_out_sent).abs() < 1e-12);
        // Next step with no new energy: the observer is at zero, W(k) = -P̂ ΔT again.
        let o2 = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!((o2.w + 1.975).abs() < 1e-9);
        // Nothing available: the power sent is zero up to the rounding of the previous step's balance.
        assert!(o2.p_sent * 0.01 < 1e-12);
        assert!(a.e_out_sent <= a.e_in_r);
    }

    #[test]
    fn initial_budget_is_the_own_effort_s_work_over_the_offset_towards_the_partner() {
        // Aircraft 200 m behind and 10 m beside the partner, 7.6 N of thrust along x: E0 = d0 f.e.
        let rel = [200.0, 10.0];
        let e0 = initial_budget(rel, [7.6, 0.0]);
        assert!((e0 - 7.6 * 200.0).abs() < 1e-9, "{e0}");
        assert!((initial_budget(rel, [7.6, 1.0]) - (7.6 * 200.0 + 10.0)).abs() < 1e-9);
        // Ground vehicle ahead, drive force pointing away from the partner: nothing is needed.
        assert_eq!(initial_budget([-200.0, -10.0], [488.0, 0.0]), 0.0);
        // No offset or no data: no storage.
        assert_eq!(initial_budget([0.0, 0.0], [7.6, 0.0]), 0.0);
        assert_eq!(initial_budget([f64::NAN, 0.0], [7.6, 0.0]), 0.0);
    }

    #[test]
    fn initial_storage_is_credited_and_spent_once() {
        let s = PcSettings::default();
        let m = model(12.0, 5.5);
        let mut a = stored(0.0, 1.0);
        // 25 m/s: P = 39.5 * 5 = 197.5 W, 1.975 J a step: the first 1 J passes through the storage.
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!(o.active);
        assert!((0.01 * o.p_sent - 1.0).abs() < 1e-12, "{}", o.p_sent);
        assert!((a.credit() - a.e_out_sent).abs() < 1e-12);
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!(o.active && 0.01 * o.p_sent < 1e-12);
    }

    #[test]
    fn the_floor_keeps_back_part_of_the_initial_storage_and_nothing_without_it() {
        let s = PcSettings {
            floor: 0.05,
            ..Default::default()
        };
        let m = model(12.0, 5.5);
        // E0 = 0.2 J: the PC lets out 0.15 J and keeps 0.05 J, so an effort that turns out 10 %
        // above the model's (0.015 J more) is paid from the floor, W stays >= 0.
        let mut a = stored(0.0, 0.2);
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!(o.active && !o.incomplete);
        assert!(
            (a.credit() - a.e_out_sent - 0.05).abs() < 1e-12,
            "{}",
            a.e_out_sent
        );
        let applied = 0.01 * 1.1 * m.long(o.v) * (o.v - 20.0);
        assert!(a.credit() - applied >= 0.0, "{applied}");
        // A command that leaves more than the floor passes unmodified.
        let mut b = stored(0.0, 3.0);
        assert!(!pc_step(&mut b, &input(&m, 25.0, &s)).active);
        // One that fits W >= 0 but leaves less than the floor (1.975 J of 2 J) is modified to leave
        // the floor; without the floor it passes.
        let mut b = stored(0.0, 2.0);
        let o = pc_step(&mut b, &input(&m, 25.0, &s));
        assert!(o.active && !o.incomplete);
        assert!((b.e_out_sent - 1.95).abs() < 1e-12, "{}", b.e_out_sent);
        let mut b = stored(0.0, 2.0);
        assert!(!pc_step(&mut b, &input(&m, 25.0, &PcSettings::default())).active);
        // The floor is at most E0: with the paper-literal accounting (E0 = 0) the PC acts exactly as
        // without it, at W = 0.
        for e_in in [0.0, 0.2] {
            let (mut c, mut d) = (credited(e_in), credited(e_in));
            let oc = pc_step(&mut c, &input(&m, 25.0, &s));
            let od = pc_step(&mut d, &input(&m, 25.0, &PcSettings::default()));
            assert_eq!((oc.v, oc.active), (od.v, od.active));
        }
        // A floor above E0 keeps back all of E0, never more: with 0.2 J received and E0 = 0.02 J the
        // command may take the 0.2 J.
        let mut e = stored(0.2, 0.02);
        let o = pc_step(&mut e, &input(&m, 25.0, &s));
        assert!(o.active);
        assert!((e.e_out_sent - 0.2).abs() < 1e-12, "{}", e.e_out_sent);
    }

    #[test]
    fn the_safety_term_keeps_the_margin_when_the_effort_is_off_by_sigma() {
        // The vehicle applies an effort 20 % above the model's; with sigma = 0.2 the energy it really
        // takes still fits what is available.
        let s = PcSettings {
            safety: 0.2,
            ..Default::default()
        };
        let m = model(12.0, 5.5);
        let mut a = credited(0.2);
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!(o.active && !o.incomplete);
        let applied = 1.2 * m.long(o.v) * (o.v - 20.0);
        assert!(0.01 * applied <= 0.2 + 1e-12, "{}", 0.01 * applied);
        // Without it the same error overdraws.
        let mut b = credited(0.2);
        let o = pc_step(&mut b, &input(&m, 25.0, &PcSettings::default()));
        assert!(0.01 * 1.2 * m.long(o.v) * (o.v - 20.0) > 0.2);
    }

    #[test]
    fn a_command_held_over_several_steps_is_sized_for_the_whole_hold() {
        // A vehicle that keeps the command in effect for two steps (an autopilot ticking every second
        // communication point) draws its power twice: with dt_hold = 2 dt both steps fit what is
        // available; sized for one step, the second overdraws.
        let m = model(12.0, 5.5);
        for path in BOTH_PATHS {
            let s = on_path(path);
            let mut a = credited(0.2);
            let o = pc_step(
                &mut a,
                &PcInput {
                    dt_hold: 0.02,
                    ..input(&m, 25.0, &s)
                },
            );
            let held = 0.02 * m.long(o.v) * (o.v - 20.0);
            assert!(o.active && held <= 0.2 + 1e-12, "{path:?}: {held}");
            let mut b = credited(0.2);
            let o = pc_step(&mut b, &input(&m, 25.0, &s));
            assert!(0.02 * m.long(o.v) * (o.v - 20.0) > 0.2 + 1e-6, "{path:?}");
            // A hold shorter than the step is one step.
            let mut c = credited(0.2);
            let short = pc_step(
                &mut c,
                &PcInput {
                    dt_hold: 0.001,
                    ..input(&m, 25.0, &s)
                },
            );
            assert_eq!(short.v, o.v, "{path:?}");
        }
    }

    #[test]
    fn the_hold_alone_can_trigger_the_pc() {
        // One step of the command's (pessimistic) power fits what is available, two do not: sized for
        // one step the PC leaves the command alone, sized for the hold it acts.
        let m = model(12.0, 5.5);
        for path in BOTH_PATHS {
            let s = on_path(path);
            let p = power_pessimistic(
                PortKind::Scalar,
                &m,
                m.held_vector(PortKind::Scalar),
                21.0,
                0.0,
                20.0,
                s.safety,
            );
            let credit = 1.5 * 0.01 * p;
            let one = pc_step(&mut credited(credit), &input(&m, 21.0, &s));
            assert!(!one.active && one.v == 21.0, "{path:?}");
            let two = pc_step(
                &mut credited(credit),
                &PcInput {
                    dt_hold: 0.02,
                    ..input(&m, 21.0, &s)
                },
            );
            let held = 0.02 * m.long(two.v) * (two.v - 20.0);
            assert!(
                two.active && held <= credit + 1e-12,
                "{path:?}: {held} > {credit}"
            );
        }
    }

    #[test]
    fn a_held_commands_effort_drift_is_counted_over_the_hold() {
        // TECS's thrust at a fixed speed command rises by 0.2 N per step while the airspeed falls;
        // below the kink at 20.45 m/s the effort sits at its lower bound, -0.05 N. A command read at
        // the tick one step after the model it was sized with (a Jacobi master) acts with the line
        // moved by 0.2 N, and the autopilot holds that effort for the three steps of its period.
        let rate = 0.2;
        let line = |f: f64| EffortModel {
            f_min: -0.05,
            ..model(f, 1.0)
        };
        let (prev, now, tick) = (line(-0.5 - rate), line(-0.5), line(-0.5 + rate));
        let credit = 0.001;
        for path in BOTH_PATHS {
            let s = on_path(path);
            let held = |mp: Option<&EffortModel>| {
                let mut a = credited(credit);
                let o = pc_step(
                    &mut a,
                    &PcInput {
                        dt_hold: 0.03,
                        model_prev: mp,
                        ..input(&now, 20.44, &s)
                    },
                );
                (o.v, 0.03 * tick.long(o.v) * (o.v - 20.0))
            };
            // With the drift counted the hold fits, and the command still moves off v_land.
            let (v, draw) = held(Some(&prev));
            assert!(draw <= credit + 1e-12, "{path:?}: {draw} J at {v} m/s");
            assert!(v > 20.1 && v < 20.44, "{path:?}: {v}");
            // Without it the command the model puts on the clamped side is sent as it is, and overdraws.
            let (v, draw) = held(None);
            assert_eq!(v, 20.44);
            assert!(draw > credit + 5e-4, "{path:?}: {draw}");
        }
    }

    #[test]
    fn the_unseen_step_of_a_held_command_is_counted_as_spent() {
        // In a Jacobi master the vehicle's step that runs while the command is sized draws the held
        // command's power (here 8 W) or the previous command's, whichever is larger: with it counted,
        // that step and the new command's hold together fit what is available.
        let m = model(12.0, 5.5);
        let credit = 0.2;
        let cases = [(8.0, 20.0), (0.0, 20.7), (8.0, 20.7)];
        for (path, (p_held, v_prev)) in BOTH_PATHS
            .iter()
            .flat_map(|&p| cases.iter().map(move |&c| (p, c)))
        {
            let s = on_path(path);
            let unseen = Unseen {
                p_held,
                v_prev,
                chi_prev: 0.0,
            };
            let draw = 0.01
                * p_held.max(power_pessimistic(
                    PortKind::Scalar,
                    &m,
                    m.held_vector(PortKind::Scalar),
                    v_prev,
                    0.0,
                    20.0,
                    s.safety,
                ));
            assert!(draw > 0.05, "{draw}");
            let mut a = credited(credit);
            let o = pc_step(
                &mut a,
                &PcInput {
                    dt_hold: 0.02,
                    unseen: Some(unseen),
                    ..input(&m, 25.0, &s)
                },
            );
            let held = 0.02 * m.long(o.v) * (o.v - 20.0);
            // One step of the larger power (not the sum, not over the hold), and the rest of the
            // credit goes to the new command's hold.
            assert!(o.active && !o.incomplete, "{path:?} {p_held}");
            assert!(
                (draw + held - credit).abs() < 1e-9,
                "{path:?} {p_held}: {draw} + {held} != {credit}"
            );
            // Without it the hold alone is sized against the whole credit and overdraws with the draw.
            let mut b = credited(credit);
            let o = pc_step(
                &mut b,
                &PcInput {
                    dt_hold: 0.02,
                    ..input(&m, 25.0, &s)
                },
            );
            assert!(draw + 0.02 * m.long(o.v) * (o.v - 20.0) > credit + 1e-6);
        }
    }

    #[test]
    fn a_measured_absolute_effort_error_is_allowed_for() {
        // The vehicle applies 3 N more than its model says (an offset); with f_err = 3 N the energy
        // it really takes fits what is available, without it the same error overdraws.
        let s = PcSettings::default();
        let m = model(12.0, 5.5);
        let applied = |o: &PcOut| 0.01 * (m.long(o.v) + 3.0) * (o.v - 20.0);
        let mut a = credited(0.2);
        let o = pc_step(
            &mut a,
            &PcInput {
                f_err: 3.0,
                ..input(&m, 25.0, &s)
            },
        );
        assert!(o.active && applied(&o) <= 0.2 + 1e-12, "{}", applied(&o));
        let mut b = credited(0.2);
        let o = pc_step(&mut b, &input(&m, 25.0, &s));
        assert!(applied(&o) > 0.2);
    }

    #[test]
    fn the_count_of_spent_energy_is_the_applied_one_when_larger() {
        // The previous command took more than predicted (applied 0.5 J, predicted 0.3 J): only
        // E_in - 0.5 J remains for this step.
        let s = PcSettings::default();
        let m = model(12.0, 5.5);
        let mut a = Accounts {
            e_in_r: 0.6,
            e_out: 0.3,
            e_out_sent: 0.3,
            e_out_applied: 0.5,
            ..Default::default()
        };
        let o = pc_step(&mut a, &input(&m, 25.0, &s));
        assert!(o.active);
        assert!((0.01 * o.p_sent - 0.1).abs() < 1e-12, "{}", 0.01 * o.p_sent);
    }

    #[test]
    fn zero_slope_is_eq_16_literally() {
        // The admittance path falls back to flow scaling without a zero-effort command (slope 0).
        for path in BOTH_PATHS {
            zero_slope_case(path);
        }
    }

    #[test]
    fn the_paths_end_at_the_centre_of_the_feasible_set_or_at_v_land() {
        // f = 12 + 5.5 (v - 20): zero effort at v0 = 20 - 12/5.5; the admittance path ends midway
        // between v0 and v_land, flow scaling at v_land; without a zero-effort command strictly inside
        // the bounds (f_min above zero: a minimum thrust) the admittance path is flow scaling.
        let m = model(12.0, 5.5);
        let v0 = 20.0 - 12.0 / 5.5;
        let end = |m: &EffortModel, path| {
            choose_path(PortKind::Scalar, m, 25.0, 0.0, 20.0, &on_path(path))
                .at(0.0)
                .0
        };
        assert!((end(&m, PcPath::Admittance) - 0.5 * (v0 + 20.0)).abs() < 1e-12);
        assert_eq!(end(&m, PcPath::FlowScaling), 20.0);
        let min_thrust = EffortModel { f_min: 1.0, ..m };
        assert_eq!(end(&min_thrust, PcPath::Admittance), 20.0);
    }

    fn zero_slope_case(path: PcPath) {
        // Limit active: constant effort 30 N, flow scaling gives β = -W/(ΔT f²) exactly.
        let s = on_path(path);
        let m = model(30.0, 0.0);
        let mut a = credited(0.5);
        let o = pc_step(&mut a, &input(&m, 24.0, &s));
        // P̂ = 30 * 4 = 120 W, ΔT P̂ = 1.2 J, W = 0.5 - 1.2 = -0.7 J.
        assert!((o.w + 0.7).abs() < 1e-12);
        let beta16 = -o.w / (0.01 * 30.0 * 30.0);
        assert!((o.beta - beta16).abs() < 1e-12, "{} vs {beta16}", o.beta);
        assert!((o.v - (24.0 - beta16 * 30.0)).abs() < 1e-12);
        // E_PC = ΔT β f² (eq. 17) when the effort does not depend on the command.
        assert!((a.e_pc() - 0.01 * o.beta * 900.0).abs() < 1e-12);
    }

    #[test]
    fn eps_trigger_and_disabled_pc() {
        let s = PcSettings {
            eps: 0.01,
            ..Default::default()
        };
        let m = model(10.0, 0.0);
        let mut a = Accounts::default();
        // P̂ ΔT = 10 * 0.05 * 0.01 = 0.005 J: W = -0.005 > -eps, no action.
        let o = pc_step(&mut a, &input(&m, 20.05, &s));
        assert!(!o.active && (o.w + 0.005).abs() < 1e-15);
        // Disabled: observer only.
        let mut inp = input(&m, 25.0, &s);
        inp.enabled = false;
        let o = pc_step(&mut a, &inp);
        assert!(!o.active && o.w < -0.01);
        assert_eq!(o.v, 25.0);
    }

    #[test]
    fn vector_port_pc_is_exact_and_feasible() {
        for path in BOTH_PATHS {
            vector_port_case(path);
        }
    }

    fn vector_port_case(path: PcPath) {
        let s = on_path(path);
        let m = EffortModel {
            f: 12.0,
            f_min: f64::NEG_INFINITY,
            f_max: f64::INFINITY,
            df_dv: 5.5,
            v_held: 21.0,
            f_lat: 2.0,
            df_lat_dchi: 110.0,
            chi_held: 0.05,
            chi_act: 0.02,
        };
        let mut a = credited(0.05);
        let inp = PcInput {
            kind: PortKind::Vector,
            model: &m,
            v_hat: 24.0,
            chi_hat: 0.3,
            v_land: 20.0,
            dt: 0.01,
            dt_hold: 0.01,
            unseen: None,
            model_prev: None,
            enabled: true,
            settings: &s,
            f_err: 0.0,
        };
        let o = pc_step(&mut a, &inp);
        assert!(o.active && !o.incomplete, "{path:?}");
        assert!(o.p_hat * 0.01 > 0.05);
        assert!(
            o.p_sent * 0.01 <= 0.05 && o.p_sent * 0.01 > 0.05 - 1e-12,
            "{path:?}"
        );
        assert!(a.e_out_sent <= a.e_in_r);
        assert!(o.lambda > 0.0 && o.lambda < 1.0, "{path:?}");
        // The path's direction: flow scaling keeps the command on the line from v_land e_x through
        // the unmodified command; the admittance path leaves it (its end is not v_land e_x).
        let (ux, uy) = (o.v * o.chi.cos() - 20.0, o.v * o.chi.sin());
        let (hx, hy) = (24.0 * 0.3f64.cos() - 20.0, 24.0 * 0.3f64.sin());
        let cross = (ux * hy - uy * hx).abs();
        match path {
            PcPath::FlowScaling => assert!(cross < 1e-9, "off the scaling line: {cross}"),
            PcPath::Admittance => assert!(cross > 1e-3, "on the scaling line: {cross}"),
        }
    }
}

#[cfg(test)]
mod solver_tests {
    use super::*;
    use fmi2_export::rng::Rng;

    /// Reference: the same scan, then plain bisection in the bracket.
    fn reference(p: impl Fn(f64) -> f64, target: f64) -> f64 {
        let mut hi = 1.0;
        let mut lo = 0.0;
        let samples = (1..SCAN)
            .rev()
            .map(|k| k as f64 / SCAN as f64)
            .chain((1..=40).map(|j| (0.5f64).powi(j) / SCAN as f64));
        for x in samples {
            if p(x) <= target {
                lo = x;
                break;
            }
            hi = x;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if p(mid) <= target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    #[test]
    fn closed_form_equals_the_bracketed_solver_on_the_unclamped_line() {
        // Random scalar-port cases with effort bounds, the safety term and a measured effort error, on
        // both paths: where the closed form applies it meets the target as evaluated and agrees with
        // the bracketed solver to rounding. It applies in a good share of these cases (31 %; the random
        // bounds put a clamp on many paths, and the sign cases of the effort-error and slope terms fall
        // back).
        let mut r = Rng::new(11);
        let u = |r: &mut Rng, a: f64, b: f64| a + (b - a) * r.uniform();
        let (mut n, mut closed, mut worst) = (0, 0, 0.0f64);
        for _ in 0..50_000 {
            let f = u(&mut r, -60.0, 60.0);
            let m = EffortModel {
                f,
                f_min: f - u(&mut r, 0.0, 200.0),
                f_max: f + u(&mut r, 0.0, 200.0),
                df_dv: u(&mut r, 0.0, 20.0),
                v_held: u(&mut r, 15.0, 25.0),
                ..Default::default()
            };
            let s = PcSettings {
                safety: if r.uniform() < 0.5 {
                    0.0
                } else {
                    u(&mut r, 0.0, 0.3)
                },
                path: PcPath::Admittance,
                ..Default::default()
            };
            let f_err = if r.uniform() < 0.5 {
                0.0
            } else {
                u(&mut r, 0.0, 5.0)
            };
            let (vh, v_land) = (u(&mut r, 10.0, 30.0), u(&mut r, 14.0, 22.0));
            let path = if r.uniform() < 0.8 {
                choose_path(PortKind::Scalar, &m, vh, 0.0, v_land, &s)
            } else {
                scaling_path(PortKind::Scalar, vh, 0.0, v_land)
            };
            let p = |l: f64| {
                let (v, c) = path.at(l);
                let fl = flow_out(PortKind::Scalar, v, c, v_land);
                power_pessimistic(
                    PortKind::Scalar,
                    &m,
                    m.held_vector(PortKind::Scalar),
                    v,
                    c,
                    v_land,
                    s.safety,
                ) + f_err * fl[0].abs()
            };
            let target = if r.uniform() < 0.5 {
                0.0
            } else {
                u(&mut r, 0.0, 1.0) * p(1.0).max(0.0)
            };
            if p(1.0) <= target {
                continue;
            }
            n += 1;
            let Some(lc) = closed_form_scalar(&m, &path, v_land, s.safety, f_err, target, p) else {
                continue;
            };
            closed += 1;
            let (li, met) = largest_feasible(p, target);
            assert!(met && p(lc) <= target, "closed form infeasible: {lc}");
            worst = worst.max((lc - li).abs());
        }
        eprintln!(
            "{n} cases, closed form in {closed}, largest |λ_closed - λ_bracketed| = {worst:e}"
        );
        assert!(closed * 4 > n, "closed form applied in {closed} of {n}");
        assert!(worst < 1e-12, "{worst}");
    }

    #[test]
    fn root_finder_does_not_creep_from_a_rounding_level_end() {
        // The pattern seen in the reduced loop (ground vehicle, 2-D port, nothing available): p(0) is
        // -1e-12 (rounding) and the crossing lies at λ = 1e-3.
        let p =
            |l: f64| -1e-12 + 8e5 * l * (l + 0.001) - 8e2 * (l + 0.001) * 0.001 + 8e-4 - 8e5 * 1e-6;
        let (l, met) = largest_feasible(p, 0.0);
        assert!(met && p(l) <= 0.0);
        let root = {
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if p(m) <= 0.0 { lo = m } else { hi = m }
            }
            lo
        };
        assert!(root > 1e-4, "{root}");
        assert!((l - root).abs() < 1e-12, "{l} vs {root}");
    }

    #[test]
    fn root_finder_finds_the_crossing_nearest_the_command() {
        let mut r = Rng::new(5);
        let mut worst = 0.0f64;
        let mut n = 0;
        for _ in 0..20000 {
            let u = |r: &mut Rng, a: f64, b: f64| a + (b - a) * r.uniform();
            let m = EffortModel {
                f: u(&mut r, -500.0, 1000.0),
                f_min: f64::NEG_INFINITY,
                f_max: f64::INFINITY,
                df_dv: u(&mut r, 0.0, 2000.0),
                v_held: u(&mut r, 15.0, 25.0),
                f_lat: u(&mut r, -300.0, 300.0),
                df_lat_dchi: u(&mut r, 0.0, 40000.0),
                chi_held: u(&mut r, -0.5, 0.5),
                chi_act: u(&mut r, -0.5, 0.5),
            };
            let kind = if r.uniform() < 0.5 {
                PortKind::Vector
            } else {
                PortKind::Scalar
            };
            let (vh, ch) = (u(&mut r, 12.0, 28.0), u(&mut r, -0.5, 0.5));
            // Both paths: the admittance path's power is not monotone on the 2-D port.
            let s = PcSettings {
                path: if r.uniform() < 0.5 {
                    PcPath::Admittance
                } else {
                    PcPath::FlowScaling
                },
                ..Default::default()
            };
            let path = choose_path(kind, &m, vh, ch, 20.0, &s);
            let p = |l: f64| {
                let (v, c) = path.at(l);
                power_out(kind, &m, v, c, 20.0)
            };
            // Half the cases with a zero target (the usual one: no energy available).
            let target = if r.uniform() < 0.5 {
                0.0
            } else {
                u(&mut r, 0.0, 1.0) * p(1.0).max(0.0)
            };
            if p(1.0) <= target || p(0.0) > target {
                continue;
            }
            n += 1;
            let (l1, met) = largest_feasible(p, target);
            // Feasible as evaluated, and a boundary: just above it the power exceeds the target.
            assert!(met && p(l1) <= target);
            let above = (l1 + 1e-9).min(1.0);
            assert!(
                p(above) > target - 1e-6 * target.abs().max(1.0),
                "{kind:?}: not a crossing: l={l1} p(l)-t={:e} p(l+)-t={:e} path={path:?} m={m:?} vh={vh} ch={ch}",
                p(l1) - target,
                p(above) - target
            );
            // No coarse-scan sample above λ is feasible: it is the crossing nearest the command.
            for k in 1..=SCAN {
                let x = k as f64 / SCAN as f64;
                if x > l1 + 1e-12 {
                    assert!(p(x) > target, "{kind:?}: sample {x} feasible above {l1}");
                }
            }
            // Scalar port: one crossing, so the reference bisection must agree.
            if kind == PortKind::Scalar {
                let l2 = reference(p, target);
                worst = worst.max((l1 - l2).abs());
            }
        }
        assert!(n > 5000, "{n}");
        assert!(worst < 1e-9, "scalar: largest |λ - λ_bisection| = {worst}");
        eprintln!("{n} cases, scalar: largest |λ - λ_bisection| = {worst:e}");
    }
}
