//! The landing summary: active when the system has instances named `ugv`, `tdpa_a` and `tdpa_g`.
//!
//! Every variable name it reads is a constant in [`names`], so that a renamed FMU variable is a
//! one-line change. A variable that the FMUs do not expose makes its line disappear from the
//! summary; it is never an error.

use crate::domain::{DomainObserver, DomainReport, ReportValue};
use crate::system::{System, VarRef};

/// Instance and variable names read by the landing summary.
pub mod names {
    /// Ground vehicle instance (judges the touchdown).
    pub const UGV: &str = "ugv";
    /// Aircraft-side TDPA / cooperative controller instance (landing state machine).
    pub const TDPA_A: &str = "tdpa_a";
    /// Ground-side TDPA instance.
    pub const TDPA_G: &str = "tdpa_g";
    /// ugv: touchdown inside the landing limits (latched Boolean).
    pub const LANDED: &str = "landed";
    /// ugv: hard impact, side or ground strike (latched Boolean).
    pub const CRASHED: &str = "crashed";
    /// ugv: time of the touchdown or crash event, s (-1 while pending).
    pub const T_TD: &str = "t_td";
    /// ugv: touchdown errors (latched) and their units.
    pub const TOUCHDOWN_ERRORS: [(&str, &str); 4] = [
        ("dx_td", "m"),
        ("dy_td", "m"),
        ("dvz_td", "m/s"),
        ("dvxy_td", "m/s"),
    ];
    /// tdpa_a: number of go-arounds (Integer).
    pub const N_RETRY: &str = "n_retry";
    /// tdpa_a / tdpa_g: the PO/PC switch; margins are judged only while it is on.
    pub const TDPA_ON: &str = "tdpa_on";
    /// tdpa_a / tdpa_g: the passivity controller acts in this step (Boolean).
    pub const PC_ACTIVE: &str = "pc_active";
    /// tdpa_a / tdpa_g: passivity margin from applied quantities, J (preferred source).
    pub const MARGIN: &str = "margin";
    /// Otherwise the margin is E_IN_REMOTE - E_OUT: the received input energy of the other side
    /// minus the energy this side delivered (docs/tdpa-reduced-study.md; target R8 of
    /// docs/reproduction-targets.md).
    pub const E_IN_REMOTE: &str = "e_in_r";
    pub const E_OUT: &str = "E_out";
    /// Last resort: the passivity observer W (eqs. 12, 13).
    pub const OBSERVER_W: &str = "W";
}

/// Add the landing report to `sim` when its system is the landing (instances named `ugv`, `tdpa_a`
/// and `tdpa_g`); the CLI does this for every run.
pub fn attach(sim: &mut crate::Simulation<'_>) {
    if let Some(l) = LandingObserver::detect(sim.system()) {
        sim.add_observer(Box::new(l));
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    Landed,
    Crashed,
    TTd,
    TdErr(usize),
    Retries,
    PcActive(usize),
    Margin(usize),
    EIn(usize),
    EOut(usize),
    W(usize),
    TdpaOn(usize),
}

/// Where the margin of one side comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum MarginSource {
    Direct,
    Difference,
    Observer,
    None,
}

impl Role {
    /// A value of which only the end of the run matters: the ground vehicle's latched verdict and
    /// touchdown errors, and the retry counter (see [`LandingObserver::report`]). They are read
    /// once at the end, not after every step ([`DomainObserver::final_variables`]).
    fn is_final(self) -> bool {
        matches!(
            self,
            Role::Landed | Role::Crashed | Role::TTd | Role::TdErr(_) | Role::Retries
        )
    }
}

/// The landing observer.
#[derive(Debug, Clone)]
pub struct LandingObserver {
    watch: Vec<(Role, VarRef)>,
    /// The newest value of every watched variable (NaN before the first observation).
    last: Vec<f64>,
    /// Indices into `watch` of the variables read after every step, and of those read at the end.
    per_step: Vec<usize>,
    at_end: Vec<usize>,
    steps: u64,
    pc_steps: [u64; 2],
    has_pc: [bool; 2],
    margin_source: [MarginSource; 2],
    min_margin: [Option<(f64, f64)>; 2],
    /// The PO/PC was on at the previous observation (true if the FMU has no `tdpa_on`).
    was_on: [bool; 2],
}

const SIDES: [&str; 2] = [names::TDPA_A, names::TDPA_G];
const SIDE_KEYS: [&str; 2] = ["a", "g"];

impl LandingObserver {
    /// The observer, if the system has the three landing instances.
    pub fn detect(sys: &System) -> Option<LandingObserver> {
        let ugv = sys.component_index(names::UGV)?;
        let sides = [
            sys.component_index(names::TDPA_A)?,
            sys.component_index(names::TDPA_G)?,
        ];
        let find =
            |comp: usize, var: &str| sys.model_of(comp).var(var).map(|v| VarRef { comp, var: v });
        let mut watch = Vec::new();
        let mut add = |role, r: Option<VarRef>| {
            if let Some(r) = r {
                watch.push((role, r));
                true
            } else {
                false
            }
        };
        add(Role::Landed, find(ugv, names::LANDED));
        add(Role::Crashed, find(ugv, names::CRASHED));
        add(Role::TTd, find(ugv, names::T_TD));
        for (i, (n, _)) in names::TOUCHDOWN_ERRORS.iter().enumerate() {
            add(Role::TdErr(i), find(ugv, n));
        }
        add(Role::Retries, find(sides[0], names::N_RETRY));
        let mut has_pc = [false; 2];
        let mut margin_source = [MarginSource::None; 2];
        for (s, &comp) in sides.iter().enumerate() {
            has_pc[s] = add(Role::PcActive(s), find(comp, names::PC_ACTIVE));
            add(Role::TdpaOn(s), find(comp, names::TDPA_ON));
            margin_source[s] = if add(Role::Margin(s), find(comp, names::MARGIN)) {
                MarginSource::Direct
            } else if let (Some(a), Some(b)) =
                (find(comp, names::E_IN_REMOTE), find(comp, names::E_OUT))
            {
                add(Role::EIn(s), Some(a));
                add(Role::EOut(s), Some(b));
                MarginSource::Difference
            } else if add(Role::W(s), find(comp, names::OBSERVER_W)) {
                MarginSource::Observer
            } else {
                MarginSource::None
            };
        }
        Some(LandingObserver::new(watch, has_pc, margin_source))
    }

    fn new(
        watch: Vec<(Role, VarRef)>,
        has_pc: [bool; 2],
        margin_source: [MarginSource; 2],
    ) -> LandingObserver {
        let n = watch.len();
        let (at_end, per_step): (Vec<usize>, Vec<usize>) =
            (0..n).partition(|&i| watch[i].0.is_final());
        LandingObserver {
            last: vec![f64::NAN; n],
            per_step,
            at_end,
            steps: 0,
            pc_steps: [0; 2],
            has_pc,
            margin_source,
            min_margin: [None; 2],
            was_on: [0, 1].map(|s| !watch.iter().any(|(r, _)| *r == Role::TdpaOn(s))),
            watch,
        }
    }

    fn value(&self, role: Role) -> Option<f64> {
        self.watch
            .iter()
            .position(|(r, _)| *r == role)
            .map(|i| self.last[i])
            .filter(|x| !x.is_nan())
    }
}

impl DomainObserver for LandingObserver {
    fn name(&self) -> &str {
        "landing"
    }

    fn variables(&self) -> Vec<VarRef> {
        self.per_step.iter().map(|&i| self.watch[i].1).collect()
    }

    fn final_variables(&self) -> Vec<VarRef> {
        self.at_end.iter().map(|&i| self.watch[i].1).collect()
    }

    fn observe_final(&mut self, values: &[f64]) {
        // As before these values were read at the end: nothing when no step was taken.
        if self.steps == 0 {
            return;
        }
        for (&i, &v) in self.at_end.iter().zip(values) {
            self.last[i] = v;
        }
    }

    fn observe(&mut self, t: f64, values: &[f64]) {
        self.steps += 1;
        let mut ein = [None; 2];
        let mut eout = [None; 2];
        let mut margin = [None; 2];
        let mut on = [true; 2];
        for (&i, &v) in self.per_step.iter().zip(values) {
            self.last[i] = v;
            match self.watch[i].0 {
                Role::TdpaOn(s) => on[s] = v != 0.0,
                Role::PcActive(s) if v != 0.0 => self.pc_steps[s] += 1,
                Role::Margin(s) | Role::W(s) => margin[s] = Some(v),
                Role::EIn(s) => ein[s] = Some(v),
                Role::EOut(s) => eout[s] = Some(v),
                _ => {}
            }
        }
        for s in 0..2 {
            // The margin means something only in an epoch in which the PC acts: while it is off the
            // observer's accounts run free, and the row of the switch-on instant still holds them.
            let judged = on[s] && self.was_on[s];
            self.was_on[s] = on[s];
            if !judged {
                continue;
            }
            let m = match (margin[s], ein[s], eout[s]) {
                (Some(m), _, _) => Some(m),
                (None, Some(a), Some(b)) => Some(a - b),
                _ => None,
            };
            if let Some(m) = m
                && self.min_margin[s].is_none_or(|(best, _)| m < best)
            {
                self.min_margin[s] = Some((m, t));
            }
        }
    }

    fn report(&self) -> DomainReport {
        let mut r = DomainReport {
            name: "landing".to_string(),
            entries: Vec::new(),
        };
        let ugv = |v: &str| format!("{}.{v}", names::UGV);
        let landed = self.value(Role::Landed).map(|x| x != 0.0);
        if let Some(l) = landed {
            r.push("landed", ReportValue::Bool(l), "", &ugv(names::LANDED));
        }
        if let Some(c) = self.value(Role::Crashed) {
            r.push(
                "crashed",
                ReportValue::Bool(c != 0.0),
                "",
                &ugv(names::CRASHED),
            );
        }
        let t_td = self.value(Role::TTd).filter(|t| *t >= 0.0);
        if let Some(t) = t_td {
            let key = if landed == Some(true) {
                "landing_time"
            } else {
                "touchdown_time"
            };
            r.push(key, ReportValue::Real(t), "s", &ugv(names::T_TD));
        }
        if let Some(n) = self.value(Role::Retries) {
            r.push(
                "retries",
                ReportValue::Int(n as i64),
                "",
                &format!("{}.{}", names::TDPA_A, names::N_RETRY),
            );
        }
        // Touchdown errors are latched at the event and 0 while pending: only shown after one.
        let touched = t_td.is_some() || (self.value(Role::TTd).is_none() && landed == Some(true));
        if touched {
            for (i, (n, unit)) in names::TOUCHDOWN_ERRORS.iter().enumerate() {
                if let Some(v) = self.value(Role::TdErr(i)) {
                    r.push(n, ReportValue::Real(v), unit, &ugv(n));
                }
            }
        }
        for s in 0..2 {
            if self.has_pc[s] && self.steps > 0 {
                r.push(
                    &format!("pc_active_fraction_{}", SIDE_KEYS[s]),
                    ReportValue::Real(self.pc_steps[s] as f64 / self.steps as f64),
                    "",
                    &format!("{}.{}", SIDES[s], names::PC_ACTIVE),
                );
            }
        }
        for s in 0..2 {
            let source = match self.margin_source[s] {
                MarginSource::Direct => format!("{}.{}", SIDES[s], names::MARGIN),
                MarginSource::Difference => format!(
                    "{0}.{1} - {0}.{2}",
                    SIDES[s],
                    names::E_IN_REMOTE,
                    names::E_OUT
                ),
                MarginSource::Observer => format!("{}.{}", SIDES[s], names::OBSERVER_W),
                MarginSource::None => continue,
            };
            if let Some((m, t)) = self.min_margin[s] {
                r.push(
                    &format!("min_margin_{}", SIDE_KEYS[s]),
                    ReportValue::Real(m),
                    "J",
                    &source,
                );
                r.push(
                    &format!("min_margin_time_{}", SIDE_KEYS[s]),
                    ReportValue::Real(t),
                    "s",
                    &source,
                );
            }
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn observer(roles: &[Role], margin_source: [MarginSource; 2]) -> LandingObserver {
        let watch: Vec<(Role, VarRef)> = roles
            .iter()
            .enumerate()
            .map(|(i, r)| (*r, VarRef { comp: 0, var: i }))
            .collect();
        let has_pc = [
            roles.contains(&Role::PcActive(0)),
            roles.contains(&Role::PcActive(1)),
        ];
        let mut o = LandingObserver::new(watch, has_pc, margin_source);
        o.was_on = [true; 2];
        o
    }

    /// One step's values of every role in `watch` order, as the engine hands them over: the
    /// per-step ones to `observe` and, as if this were the last step, the final ones to
    /// `observe_final`.
    fn feed(o: &mut LandingObserver, t: f64, all: &[f64]) {
        let step: Vec<f64> = o.per_step.iter().map(|&i| all[i]).collect();
        let end: Vec<f64> = o.at_end.iter().map(|&i| all[i]).collect();
        o.observe(t, &step);
        o.observe_final(&end);
    }

    #[test]
    fn report_counts_pc_duty_and_tracks_the_smallest_margin() {
        let roles = [
            Role::Landed,
            Role::TTd,
            Role::TdErr(0),
            Role::Retries,
            Role::PcActive(0),
            Role::PcActive(1),
            Role::Margin(0),
            Role::EIn(1),
            Role::EOut(1),
        ];
        let mut o = observer(&roles, [MarginSource::Direct, MarginSource::Difference]);
        // t, landed, t_td, dx_td, n_retry, pc_a, pc_g, margin_a, e_in_r_g, E_out_g
        feed(&mut o, 0.1, &[0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 2.0, 5.0, 1.0]);
        feed(
            &mut o,
            0.2,
            &[0.0, -1.0, 0.0, 1.0, 1.0, 1.0, -0.5, 5.0, 6.0],
        );
        feed(&mut o, 0.3, &[1.0, 0.25, 0.3, 1.0, 0.0, 0.0, 1.0, 9.0, 6.0]);
        feed(&mut o, 0.4, &[1.0, 0.25, 0.3, 1.0, 0.0, 0.0, 1.0, 9.0, 6.0]);
        let r = o.report();
        assert_eq!(r.get("landed"), Some(&ReportValue::Bool(true)));
        assert_eq!(r.get("landing_time"), Some(&ReportValue::Real(0.25)));
        assert_eq!(r.get("dx_td"), Some(&ReportValue::Real(0.3)));
        assert_eq!(r.get("retries"), Some(&ReportValue::Int(1)));
        assert_eq!(r.get("pc_active_fraction_a"), Some(&ReportValue::Real(0.5)));
        assert_eq!(
            r.get("pc_active_fraction_g"),
            Some(&ReportValue::Real(0.25))
        );
        assert_eq!(r.get("min_margin_a"), Some(&ReportValue::Real(-0.5)));
        assert_eq!(r.get("min_margin_time_a"), Some(&ReportValue::Real(0.2)));
        assert_eq!(r.get("min_margin_g"), Some(&ReportValue::Real(-1.0)));
        assert_eq!(r.get("min_margin_time_g"), Some(&ReportValue::Real(0.2)));
        // Absent variables: no line.
        assert_eq!(r.get("crashed"), None);
        assert_eq!(r.get("dy_td"), None);
    }

    #[test]
    fn touchdown_errors_wait_for_the_event() {
        let mut o = observer(
            &[Role::Landed, Role::TTd, Role::TdErr(0)],
            [MarginSource::None; 2],
        );
        feed(&mut o, 0.1, &[0.0, -1.0, 0.0]);
        let r = o.report();
        assert_eq!(r.get("landed"), Some(&ReportValue::Bool(false)));
        assert_eq!(r.get("landing_time"), None);
        assert_eq!(r.get("touchdown_time"), None);
        assert_eq!(r.get("dx_td"), None);
        // A crash: touchdown time, no landing time.
        feed(&mut o, 0.2, &[0.0, 0.2, 1.5]);
        let r = o.report();
        assert_eq!(r.get("touchdown_time"), Some(&ReportValue::Real(0.2)));
        assert_eq!(r.get("dx_td"), Some(&ReportValue::Real(1.5)));
        assert_eq!(r.get("landing_time"), None);
    }

    #[test]
    fn margins_count_only_while_the_pc_is_on_and_not_at_the_switch_on_row() {
        let roles = [Role::TdpaOn(0), Role::Margin(0)];
        let mut o = observer(&roles, [MarginSource::Direct, MarginSource::None]);
        o.was_on = [false, true];
        // t, tdpa_on_a, margin_a: off with a free-running deficit, the switch-on row, then on.
        feed(&mut o, 0.1, &[0.0, -500.0]);
        feed(&mut o, 0.2, &[1.0, -700.0]);
        feed(&mut o, 0.3, &[1.0, -1e-12]);
        feed(&mut o, 0.4, &[1.0, 0.5]);
        let r = o.report();
        assert_eq!(r.get("min_margin_a"), Some(&ReportValue::Real(-1e-12)));
        assert_eq!(r.get("min_margin_time_a"), Some(&ReportValue::Real(0.3)));
    }
}
