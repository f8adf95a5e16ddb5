//! The landing verdict: the one place that decides touchdown, landing and crash, so that every master
//! reports the same outcome. Criteria from `docs/landing-criteria.md` (touchdown criteria).
//!
//! Geometry. The platform is a horizontal rectangle of 2 half_length x 2 half_width centred on the car's
//! centre of gravity, aligned with the car heading psi, at height h_platform above the runway. The
//! aircraft is a point (its reference point, as published by the aircraft FMU). Relative quantities
//! are *platform minus aircraft* (the paper's x_rel = x_g - x_a), horizontal ones in platform axes
//! (along the car, to its right; identical to runway axes when the car is aligned with the runway):
//!
//! ```text
//! dx, dy = R(-psi) (p_g - p_a),  h_rel = h_a - h_platform (aircraft height above the surface)
//! dvz    = 0 - h_dot_a            (relative sink speed: > 0 when the aircraft descends)
//! dvxy   = |v_g - v_a|            (relative horizontal speed)
//! ```
//!
//! Events, checked at every internal sub-step while no verdict exists (the verdict is terminal):
//! 1. **Touchdown**: the aircraft crosses the surface plane downwards (h_rel from > 0 to <= 0) at a point
//!    inside the footprint. The crossing is interpolated within the sub-step; the errors are latched
//!    there. Verdict: `HardImpact` if dvz > dvz_crash, else `Landed` if |dx| <= dx_td_max,
//!    |dy| <= dy_td_max, dvz <= dvz_td_max and dvxy <= dvxy_td_max, else `OutOfLimits` (touched the
//!    net outside the landing window: not landed, not crashed).
//! 2. **Side strike**: the aircraft, already below the surface height, enters the footprint from the side
//!    (it flew into the platform edge or the car below it): crash.
//! 3. **Ground strike**: the aircraft reaches the runway (h_a <= 0) outside the footprint: crash.
//!
//! Being below the surface height outside the footprint is not an event: the aircraft missed the
//! platform but may still climb away (go-around). An aircraft that starts inside the platform volume
//! (h_rel <= 0 over the footprint at initialization) is judged as a touchdown at the start time.

use fmi2_export::ClampOrNan;
use serde::{Deserialize, Serialize};

/// Outcome of the landing, latched once decided. The integer codes are the FMU output `td_outcome`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Outcome {
    /// No event yet.
    #[default]
    Pending = 0,
    /// Touchdown inside the landing window with relative speeds within limits.
    Landed = 1,
    /// Touchdown on the platform outside the landing window (position or speed), not hard enough to
    /// be a crash.
    OutOfLimits = 2,
    /// Touchdown with a sink speed above dvz_crash.
    HardImpact = 3,
    /// Flew into the platform (or the car below it) from the side, below the surface height.
    SideStrike = 4,
    /// Hit the runway outside the platform.
    GroundStrike = 5,
}

impl Outcome {
    pub fn code(self) -> i32 {
        self as i32
    }
    /// The aircraft reached the platform surface from above.
    pub fn touchdown(self) -> bool {
        matches!(
            self,
            Outcome::Landed | Outcome::OutOfLimits | Outcome::HardImpact
        )
    }
    pub fn landed(self) -> bool {
        self == Outcome::Landed
    }
    pub fn crashed(self) -> bool {
        matches!(
            self,
            Outcome::HardImpact | Outcome::SideStrike | Outcome::GroundStrike
        )
    }
}

/// Footprint and landing-window limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    pub half_length: f64,
    pub half_width: f64,
    pub dx_max: f64,
    pub dy_max: f64,
    pub dvz_max: f64,
    pub dvz_crash: f64,
    pub dvxy_max: f64,
}

/// Platform pose and velocity (runway frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Platform {
    pub x: f64,
    pub y: f64,
    pub psi: f64,
    pub vx: f64,
    pub vy: f64,
    /// Surface height above the runway, m.
    pub h: f64,
}

/// Aircraft reference point and velocity (runway frame, true state).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Aircraft {
    pub x: f64,
    pub y: f64,
    pub h: f64,
    pub h_dot: f64,
    pub vx: f64,
    pub vy: f64,
}

/// Relative state, platform minus aircraft (see the module documentation).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Relative {
    /// Along the platform, m.
    pub dx: f64,
    /// Across the platform (to the car's right), m.
    pub dy: f64,
    /// Aircraft height above the platform surface, m.
    pub h_rel: f64,
    /// Aircraft height above the runway, m.
    pub h_a: f64,
    /// Relative sink speed, m/s.
    pub dvz: f64,
    /// Relative horizontal speed, m/s.
    pub dvxy: f64,
}

impl Relative {
    pub fn of(pl: &Platform, ac: &Aircraft) -> Self {
        let (s, c) = pl.psi.sin_cos();
        let (ex, ey) = (pl.x - ac.x, pl.y - ac.y);
        Relative {
            dx: c * ex + s * ey,
            dy: -s * ex + c * ey,
            h_rel: ac.h - pl.h,
            h_a: ac.h,
            dvz: -ac.h_dot,
            dvxy: (pl.vx - ac.vx).hypot(pl.vy - ac.vy),
        }
    }

    fn lerp(a: &Relative, b: &Relative, s: f64) -> Relative {
        let l = |x: f64, y: f64| x + s * (y - x);
        Relative {
            dx: l(a.dx, b.dx),
            dy: l(a.dy, b.dy),
            h_rel: l(a.h_rel, b.h_rel),
            h_a: l(a.h_a, b.h_a),
            dvz: l(a.dvz, b.dvz),
            dvxy: l(a.dvxy, b.dvxy),
        }
    }
}

impl Limits {
    /// Is the aircraft's horizontal position over the footprint (edges included)?
    pub fn over_footprint(&self, r: &Relative) -> bool {
        r.dx.abs() <= self.half_length && r.dy.abs() <= self.half_width
    }

    /// Verdict of a touchdown with relative state `r` at the surface.
    pub fn verdict(&self, r: &Relative) -> Outcome {
        if r.dvz > self.dvz_crash {
            Outcome::HardImpact
        } else if r.dx.abs() <= self.dx_max
            && r.dy.abs() <= self.dy_max
            && r.dvz <= self.dvz_max
            && r.dvxy <= self.dvxy_max
        {
            Outcome::Landed
        } else {
            Outcome::OutOfLimits
        }
    }
}

/// The judge: previous sample, latched verdict and touchdown errors.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Judge {
    pub outcome: Outcome,
    /// Relative state at the event (meaningful once `outcome != Pending`).
    pub at_event: Relative,
    /// Time of the event, s (-1 while pending).
    pub t_event: f64,
    /// Previous sample, for crossing detection.
    prev: Relative,
    /// The aircraft has been seen above the runway.
    armed: bool,
}

impl Judge {
    /// Start judging at time t0 with the first sample. An aircraft already inside the platform volume
    /// is judged as a touchdown at t0.
    /// A judge that is armed only once it has seen the aircraft above the runway (h_a > 0): the aircraft
    /// inputs may still hold their start values (zeros) at initialization and in the first step of a
    /// master that does not propagate initial values (FMPy's `simulate_ssp`), and a verdict on those
    /// would be about no aircraft at all. An aircraft that really starts resting on the platform is
    /// judged at once.
    pub fn start(limits: &Limits, t0: f64, r: Relative) -> Self {
        let mut j = Judge {
            outcome: Outcome::Pending,
            at_event: Relative::default(),
            t_event: -1.0,
            prev: r,
            armed: r.h_a > 0.0,
        };
        if j.armed && r.h_rel <= 0.0 && limits.over_footprint(&r) {
            j.latch(limits.verdict(&r), t0, r);
        }
        j
    }

    fn latch(&mut self, outcome: Outcome, t: f64, r: Relative) {
        self.outcome = outcome;
        self.at_event = r;
        self.t_event = t;
    }

    /// Judge the sample `r` at time t (the previous sample was taken at t - dt).
    pub fn observe(&mut self, limits: &Limits, t: f64, dt: f64, r: Relative) {
        if self.outcome != Outcome::Pending {
            return;
        }
        if !self.armed {
            self.armed = r.h_a > 0.0;
            self.prev = r;
            return;
        }
        let prev = self.prev;
        self.prev = r;
        if prev.h_rel > 0.0 && r.h_rel <= 0.0 {
            // Crossed the surface plane downwards in this sub-step: find where (linear in between).
            let s = (prev.h_rel / (prev.h_rel - r.h_rel)).clamp_or_nan(0.0, 1.0);
            let cross = Relative::lerp(&prev, &r, s);
            if limits.over_footprint(&cross) {
                self.latch(limits.verdict(&cross), t - dt + s * dt, cross);
                return;
            }
        }
        if r.h_rel <= 0.0 && limits.over_footprint(&r) {
            // Below the surface and over the footprint without having crossed the surface there.
            self.latch(Outcome::SideStrike, t, r);
            return;
        }
        if r.h_a <= 0.0 {
            self.latch(Outcome::GroundStrike, t, r);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits() -> Limits {
        Limits {
            half_length: 2.0,
            half_width: 2.5,
            dx_max: 1.5,
            dy_max: 2.0,
            dvz_max: 0.5,
            dvz_crash: 1.0,
            dvxy_max: 1.0,
        }
    }

    fn rel(dx: f64, dy: f64, h_rel: f64, dvz: f64, dvxy: f64) -> Relative {
        Relative {
            dx,
            dy,
            h_rel,
            h_a: h_rel + 1.75,
            dvz,
            dvxy,
        }
    }

    #[test]
    fn relative_state_is_in_platform_axes() {
        let pl = Platform {
            x: 10.0,
            y: 0.0,
            psi: std::f64::consts::FRAC_PI_2,
            vx: 0.0,
            vy: 20.0,
            h: 1.75,
        };
        let ac = Aircraft {
            x: 10.0,
            y: -1.0,
            h: 2.75,
            h_dot: -0.3,
            vx: 0.0,
            vy: 19.0,
        };
        let r = Relative::of(&pl, &ac);
        // Car heading +y; the aircraft is 1 m behind it: platform minus aircraft = +1 m along the car.
        assert!((r.dx - 1.0).abs() < 1e-12 && r.dy.abs() < 1e-12);
        assert!((r.h_rel - 1.0).abs() < 1e-12);
        assert!((r.dvz - 0.3).abs() < 1e-12 && (r.dvxy - 1.0).abs() < 1e-12);
    }

    #[test]
    fn crossing_is_interpolated_and_judged() {
        let l = limits();
        let mut j = Judge::start(&l, 0.0, rel(0.5, 0.2, 0.01, 0.4, 0.2));
        j.observe(&l, 0.001, 0.001, rel(0.6, 0.2, -0.03, 0.4, 0.2));
        assert_eq!(j.outcome, Outcome::Landed);
        assert!((j.t_event - 0.00025).abs() < 1e-12);
        assert!((j.at_event.dx - 0.525).abs() < 1e-12);
        // Terminal: later samples change nothing.
        j.observe(&l, 0.002, 0.001, rel(0.0, 0.0, -5.0, 9.0, 9.0));
        assert_eq!(j.outcome, Outcome::Landed);
    }

    #[test]
    fn verdict_categories() {
        let l = limits();
        assert_eq!(l.verdict(&rel(1.5, -2.0, 0.0, 0.5, 1.0)), Outcome::Landed);
        assert_eq!(
            l.verdict(&rel(1.6, 0.0, 0.0, 0.2, 0.1)),
            Outcome::OutOfLimits
        );
        assert_eq!(
            l.verdict(&rel(0.0, 0.0, 0.0, 0.7, 0.1)),
            Outcome::OutOfLimits
        );
        assert_eq!(
            l.verdict(&rel(0.0, 0.0, 0.0, 0.2, 1.2)),
            Outcome::OutOfLimits
        );
        assert_eq!(
            l.verdict(&rel(0.0, 0.0, 0.0, 1.01, 0.0)),
            Outcome::HardImpact
        );
    }

    #[test]
    fn below_surface_outside_is_a_miss_until_it_hits_side_or_ground() {
        let l = limits();
        let mut j = Judge::start(&l, 0.0, rel(3.0, 0.0, 0.2, 0.5, 0.0));
        j.observe(&l, 0.1, 0.1, rel(3.0, 0.0, -0.2, 0.5, 0.0));
        assert_eq!(j.outcome, Outcome::Pending);
        j.observe(&l, 0.2, 0.1, rel(1.9, 0.0, -0.2, 0.0, 11.0));
        assert_eq!(j.outcome, Outcome::SideStrike);
        assert!(j.outcome.crashed() && !j.outcome.touchdown());
        let mut k = Judge::start(&l, 0.0, rel(30.0, 0.0, -1.0, 0.5, 0.0));
        k.observe(&l, 0.1, 0.1, rel(30.0, 0.0, -1.76, 0.5, 0.0));
        assert_eq!(k.outcome, Outcome::GroundStrike);
    }
}
