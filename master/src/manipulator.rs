//! Manipulators (libcosim's `manipulator` interface): they act on the instances before each step.
//! The built-in ones play an input file ([`crate::input_file`]) and a timed scenario
//! ([`crate::scenario`]).

use crate::error::Result;
use crate::exchange::Modifier;
use crate::instances::Instances;
use crate::scenario::{Action, Scenario};
use crate::summary::Summary;
use crate::system::VarRef;
use crate::value::{Value, VarType};

/// Acts on the instances when a step begins.
pub trait Manipulator {
    /// Called in Initialization Mode at the start time `t0`, after the start values are set and
    /// before the algorithm's initial exchange.
    fn initializing(&mut self, _x: &mut Instances, _t0: f64) -> Result<()> {
        Ok(())
    }

    /// Called before the step that begins at `t`.
    fn step_commencing(&mut self, x: &mut Instances, t: f64) -> Result<()>;

    /// Add what it did to the summary.
    fn contribute(&self, _summary: &mut Summary) {}
}

/// A scenario target: a connected input is modified in the exchange; another variable is set
/// directly, from its value before the first event.
struct Target {
    var: VarRef,
    ty: VarType,
    /// The exchange's modifier slot of a connected input.
    slot: Option<usize>,
    /// Value of an unconnected variable before its first event (restored by `reset`).
    base: Option<Value>,
    modifier: Modifier,
}

/// Plays the scenario's events: each event at or before the step's start time replaces the
/// previous modifier of its variable (override, bias, reset), as libcosim's scenario manager does.
pub struct ScenarioManipulator {
    scenario: Scenario,
    targets: Vec<Target>,
    next_event: usize,
    events_applied: usize,
    verbose: bool,
}

impl ScenarioManipulator {
    pub(crate) fn new(scenario: Scenario, x: &mut Instances, verbose: bool) -> ScenarioManipulator {
        let mut targets: Vec<Target> = Vec::new();
        for ev in &scenario.events {
            if targets.iter().any(|m| m.var == ev.target) {
                continue;
            }
            let slot = x.exchange.attach_modifier(x.sys, ev.target);
            targets.push(Target {
                var: ev.target,
                ty: x.sys.var(ev.target).ty,
                slot,
                base: None,
                modifier: Modifier::None,
            });
        }
        ScenarioManipulator {
            scenario,
            targets,
            next_event: 0,
            events_applied: 0,
            verbose,
        }
    }
}

impl Manipulator for ScenarioManipulator {
    fn step_commencing(&mut self, x: &mut Instances, t: f64) -> Result<()> {
        let tol = 1e-9 * t.abs().max(1.0);
        while let Some(ev) = self.scenario.events.get(self.next_event) {
            if ev.time > t + tol {
                break;
            }
            let ev = ev.clone();
            self.next_event += 1;
            self.events_applied += 1;
            let mi = self
                .targets
                .iter()
                .position(|m| m.var == ev.target)
                .unwrap_or(0);
            let modifier = match &ev.action {
                Action::Override(v) => Modifier::Override(v.clone()),
                Action::Bias(b) => Modifier::Bias(*b),
                Action::Reset => Modifier::None,
            };
            self.targets[mi].modifier = modifier.clone();
            if let Some(slot) = self.targets[mi].slot {
                x.exchange.set_modifier(slot, modifier);
            }
            if self.verbose {
                say!(
                    "landing-master: t = {t} s: scenario event {} (time {}): {} {}",
                    ev.index + 1,
                    ev.time,
                    x.sys.name_of(ev.target),
                    match &ev.action {
                        Action::Override(v) => format!("override {v}"),
                        Action::Bias(b) => format!("bias {b}"),
                        Action::Reset => "reset".to_string(),
                    }
                );
            }
            if self.targets[mi].slot.is_none() {
                let target = self.targets[mi].var;
                if self.targets[mi].base.is_none() {
                    let b = x.get_value(target)?;
                    self.targets[mi].base = Some(b);
                }
                let m = &self.targets[mi];
                let base = m.base.clone().unwrap_or(Value::Real(0.0));
                let v = m
                    .modifier
                    .apply(base)
                    .coerce(m.ty, "scenario value")
                    .unwrap_or_else(|_| m.base.clone().unwrap_or(Value::Real(0.0)));
                let detail = format!(
                    "({} = {v}, scenario {} event {})",
                    x.sys.var(target).name,
                    self.scenario.label,
                    ev.index + 1
                );
                x.set_value(target, &v, &detail)?;
            }
        }
        Ok(())
    }

    fn contribute(&self, summary: &mut Summary) {
        summary.events_applied = self.events_applied;
    }
}
