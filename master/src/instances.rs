//! The FMU instances of one run and every FMI call made on them: their lifecycle states, the
//! connection values ([`Exchange`]) and the error messages that say which instance, which function,
//! with which values and when (libcosim's `slave` layer). Algorithms, manipulators and observers reach
//! the instances only through [`Instances`].

use std::ffi::CString;

use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

use crate::error::{Error, Result};
use crate::exchange::{Exchange, Probe, Typed, ok};
use crate::profile::{CallKind, FmiProfile};
use crate::system::{System, VarRef};
use crate::time_grid::TimeGrid;
use crate::value::Value;

/// An instance's place in the FMI 2.0 Co-Simulation state machine (standard section 4.2.4), as far
/// as the master needs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum InstState {
    Instantiated,
    Initializing,
    Running,
    Terminated,
    Failed,
}

/// The run's phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Phase {
    New,
    Running,
    Done,
    Finished,
    Failed,
}

/// Where the run is, for error messages.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Clock {
    pub(crate) grid: TimeGrid,
    pub(crate) phase: Phase,
    /// Steps completed.
    pub(crate) step: u64,
    /// The first step has begun.
    pub(crate) stepping: bool,
}

/// The instances of a run.
pub struct Instances<'a> {
    pub(crate) sys: &'a System,
    fmus: Vec<InstanceCS>,
    states: Vec<InstState>,
    pub(crate) exchange: Exchange,
    pub(crate) clock: Clock,
    /// The first instance that ended the simulation (`fmi2Discard` with `fmi2Terminated`).
    pub(crate) ended: Option<crate::summary::Ended>,
    /// The time inside the FMI calls of the steps, with `--profile` only ([`crate::profile`]).
    pub(crate) profile: Option<Box<FmiProfile>>,
}

impl<'a> Instances<'a> {
    pub(crate) fn new(sys: &'a System, grid: TimeGrid) -> Instances<'a> {
        Instances {
            sys,
            fmus: Vec::new(),
            states: Vec::new(),
            exchange: Exchange::new(sys),
            clock: Clock {
                grid,
                phase: Phase::New,
                step: 0,
                stepping: false,
            },
            ended: None,
            profile: None,
        }
    }

    /// Time the FMI calls of the steps from now on ([`crate::profile`]).
    pub(crate) fn enable_profile(&mut self) {
        let names = self.sys.components.iter().map(|c| c.name.clone()).collect();
        self.profile = Some(Box::new(FmiProfile::new(names)));
    }

    /// The profile to add to, when profiling and the steps have begun (the initialization's calls
    /// are not counted: the summary's wall time is that of the steps). A free function over the
    /// two fields, so that the caller can still borrow the FMUs and the exchange.
    #[inline]
    fn timing(profile: &mut Option<Box<FmiProfile>>, clock: Clock) -> Option<&mut FmiProfile> {
        match profile {
            Some(p) if clock.stepping => Some(p),
            _ => None,
        }
    }

    /// The system.
    pub fn system(&self) -> &'a System {
        self.sys
    }

    /// Number of instances (0 before instantiation).
    pub fn len(&self) -> usize {
        self.fmus.len()
    }

    pub fn is_empty(&self) -> bool {
        self.fmus.is_empty()
    }

    pub(crate) fn failed(&self, c: usize) -> bool {
        self.states[c] == InstState::Failed
    }

    /// Describe the current phase for error messages.
    pub(crate) fn when(&self) -> String {
        let k = &self.clock;
        match k.phase {
            Phase::New if self.states.iter().all(|s| *s == InstState::Instantiated) => {
                "before initialization".to_string()
            }
            Phase::New => format!("during initialization (t = {} s)", k.grid.t0),
            Phase::Running if !k.stepping => {
                format!("after initialization (t = {} s)", k.grid.t0)
            }
            Phase::Running | Phase::Failed => format!(
                "at t = {} s (step {} of {})",
                k.grid.time_at(k.step),
                k.step + 1,
                k.grid.n_steps
            ),
            Phase::Done | Phase::Finished => {
                format!("at the end of the run (t = {} s)", k.grid.time_at(k.step))
            }
        }
    }

    /// The error of an FMI call; marks the instance (all of them, for Fatal) as failed.
    pub(crate) fn fmi_error(
        &mut self,
        comp: usize,
        (function, e): (&'static str, Fmi2Error),
        detail: &str,
    ) -> Error {
        let status = match e {
            Fmi2Error::Discard => "Discard",
            Fmi2Error::Error => "Error",
            Fmi2Error::Fatal => "Fatal",
            Fmi2Error::TypesPlatformMismatch(_) => "a types-platform mismatch",
        };
        let when = self.when();
        match e {
            // Fatal: "the model computations are irreparably corrupted for all FMU instances".
            Fmi2Error::Fatal => self.states.iter_mut().for_each(|s| *s = InstState::Failed),
            Fmi2Error::Discard => {}
            _ => self.states[comp] = InstState::Failed,
        }
        let c = &self.sys.components[comp];
        Error::fmu(format!(
            "instance '{}' ({}): {function}{detail} returned {status} {when}{}",
            c.name,
            self.sys.models[c.model].model_name,
            crate::fmu_log::suffix(&c.name),
        ))
    }

    /// `fmi2Instantiate` every component, in SSD order.
    pub(crate) fn instantiate_all(&mut self) -> Result<()> {
        for c in &self.sys.components {
            let m = &self.sys.models[c.model];
            let fmu = m
                .import
                .instantiate_cs(&c.name, false, false)
                .map_err(|e| {
                    Error::fmu(format!(
                        "instance '{}' ({}): fmi2Instantiate failed: {e}{}",
                        c.name,
                        m.label,
                        crate::fmu_log::suffix(&c.name)
                    ))
                })?;
            self.fmus.push(fmu);
            self.states.push(InstState::Instantiated);
        }
        Ok(())
    }

    /// `fmi2SetupExperiment(t0, t_end)` for every instance.
    pub(crate) fn setup_experiment_all(&mut self) -> Result<()> {
        let (t0, t_end) = (self.clock.grid.t0, self.clock.grid.t_end);
        for c in 0..self.fmus.len() {
            let r = ok(
                self.fmus[c].setup_experiment(None, t0, Some(t_end)),
                "fmi2SetupExperiment",
            );
            r.map_err(|e| self.fmi_error(c, e, ""))?;
        }
        Ok(())
    }

    /// `fmi2EnterInitializationMode` for every instance.
    pub(crate) fn enter_initialization_all(&mut self) -> Result<()> {
        for c in 0..self.fmus.len() {
            let r = ok(
                Common::enter_initialization_mode(&mut self.fmus[c]),
                "fmi2EnterInitializationMode",
            );
            self.states[c] = InstState::Initializing;
            r.map_err(|e| self.fmi_error(c, e, ""))?;
        }
        Ok(())
    }

    /// `fmi2ExitInitializationMode` for `c`.
    pub(crate) fn exit_initialization(&mut self, c: usize) -> Result<()> {
        let r = ok(
            Common::exit_initialization_mode(&mut self.fmus[c]),
            "fmi2ExitInitializationMode",
        );
        r.map_err(|e| self.fmi_error(c, e, ""))?;
        self.states[c] = InstState::Running;
        Ok(())
    }

    /// Read the connected outputs of `c` into the exchange.
    pub fn get_outputs(&mut self, c: usize) -> Result<()> {
        let r = match Self::timing(&mut self.profile, self.clock) {
            None => self.exchange.get_outputs(c, &mut self.fmus[c]),
            Some(p) => {
                let (ex, fmu) = (&mut self.exchange, &mut self.fmus[c]);
                p.time(c, CallKind::Get, || ex.get_outputs(c, fmu))
            }
        };
        if let Err(e) = r {
            return Err(self.fmi_error(c, e, ""));
        }
        Ok(())
    }

    /// Set the connected inputs of `c` from the exchange's newest outputs.
    pub fn set_inputs(&mut self, c: usize) -> Result<()> {
        if !self.exchange.has_inputs(c) {
            return Ok(());
        }
        self.exchange.compute_inputs(c);
        let r = match Self::timing(&mut self.profile, self.clock) {
            None => self.exchange.put_inputs(c, &mut self.fmus[c]),
            Some(p) => {
                let (ex, fmu) = (&self.exchange, &mut self.fmus[c]);
                p.time(c, CallKind::Set, || ex.put_inputs(c, fmu))
            }
        };
        if let Err(e) = r {
            return Err(self.fmi_error(c, e, " (connected inputs)"));
        }
        Ok(())
    }

    /// `fmi2DoStep(t, dt)` of `c`.
    ///
    /// `fmi2Discard` with `fmi2Terminated = true` is the FMU's request to end the run, not an error:
    /// it is kept in [`Instances::ended`] (with `fmi2LastSuccessfulTime` and what the FMU logged),
    /// the step goes on with the other instances, and the run ends after it.
    pub fn do_step(&mut self, c: usize, t: f64, dt: f64) -> Result<()> {
        let r = match Self::timing(&mut self.profile, self.clock) {
            None => self.fmus[c].do_step(t, dt, true),
            Some(p) => {
                let fmu = &mut self.fmus[c];
                p.time(c, CallKind::DoStep, || fmu.do_step(t, dt, true))
            }
        };
        let r = ok(r, "fmi2DoStep");
        if let Err((_, Fmi2Error::Discard)) = r
            && matches!(self.fmus[c].terminated(), Ok(true))
        {
            let time = self.fmus[c].last_successful_time().unwrap_or(t + dt);
            let name = self.sys.components[c].name.clone();
            let why = crate::fmu_log::take(&name)
                .into_iter()
                .map(|l| l.message)
                .collect::<Vec<_>>()
                .join("; ");
            if self.ended.is_none() {
                self.ended = Some(crate::summary::Ended {
                    instance: name,
                    time,
                    why,
                });
            }
            return Ok(());
        }
        r.map_err(|e| self.fmi_error(c, e, &format!("(t = {t}, h = {dt})")))
    }

    /// Set one value on one variable.
    pub(crate) fn set_value(&mut self, r: VarRef, value: &Value, detail: &str) -> Result<()> {
        let vr = [self.sys.var(r).vr];
        let fmu = &mut self.fmus[r.comp];
        let res = match value {
            Value::Real(x) => ok(fmu.set_real(&vr, &[*x]), "fmi2SetReal"),
            Value::Integer(i) => ok(fmu.set_integer(&vr, &[*i]), "fmi2SetInteger"),
            Value::Boolean(b) => ok(fmu.set_boolean(&vr, &[i32::from(*b)]), "fmi2SetBoolean"),
            Value::String(s) => fmu
                .set_string(
                    &vr,
                    &[CString::new(s.replace('\0', "")).unwrap_or_default()],
                )
                .map_err(|e| ("fmi2SetString", e)),
        };
        res.map_err(|e| self.fmi_error(r.comp, e, detail))
    }

    /// Read one variable's current value.
    pub(crate) fn get_value(&mut self, r: VarRef) -> Result<Value> {
        let v = self.sys.var(r);
        let mut t = Typed::default();
        let slot = t.push(v.ty, v.vr);
        let name = format!("({})", v.name);
        if let Err(e) = t.get(&mut self.fmus[r.comp]) {
            return Err(self.fmi_error(r.comp, e, &name));
        }
        Ok(t.value(v.ty, slot))
    }

    /// Read a probe's variables (numeric values, Boolean as 0/1) into its `values`.
    pub(crate) fn read(&mut self, p: &mut Probe) -> Result<()> {
        let mut failure = None;
        for (c, t) in p.per.iter_mut() {
            let fmu = &mut self.fmus[*c];
            let r = match Self::timing(&mut self.profile, self.clock) {
                None => t.get(fmu),
                Some(prof) => prof.time(*c, CallKind::Observe, || t.get(fmu)),
            };
            if let Err(e) = r {
                failure = Some((*c, e));
                break;
            }
        }
        if let Some((c, e)) = failure {
            return Err(self.fmi_error(c, e, ""));
        }
        for (i, &(k, ty, slot)) in p.map.iter().enumerate() {
            p.values[i] = p.per[k].1.num(ty, slot);
        }
        Ok(())
    }

    /// `fmi2Terminate` every running instance, ignoring errors (after a failure, and on drop).
    pub(crate) fn terminate_quietly(&mut self) {
        for (fmu, st) in self.fmus.iter_mut().zip(self.states.iter_mut()) {
            if *st == InstState::Running {
                let _ = Common::terminate(fmu);
                *st = InstState::Terminated;
            }
        }
    }

    /// `fmi2Terminate` every running instance; the first error is returned.
    pub(crate) fn terminate_all(&mut self) -> Result<()> {
        for c in 0..self.fmus.len() {
            if self.states[c] == InstState::Running {
                let r = ok(Common::terminate(&mut self.fmus[c]), "fmi2Terminate");
                self.states[c] = InstState::Terminated;
                r.map_err(|e| self.fmi_error(c, e, ""))?;
            }
        }
        Ok(())
    }
}

impl Drop for Instances<'_> {
    fn drop(&mut self) {
        // fmi2Terminate where it is allowed; the `fmi` crate's Drop then calls fmi2FreeInstance.
        for (fmu, st) in self.fmus.iter_mut().zip(self.states.iter()) {
            if *st == InstState::Running {
                let _ = Common::terminate(fmu);
            }
        }
    }
}
