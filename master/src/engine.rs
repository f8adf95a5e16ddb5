//! The fixed-step co-simulation engine.
//!
//! Calling sequence (FMI 2.0 CS, reference fmi2-conformance.md 2.5 and 4.4):
//! 1. `fmi2Instantiate` every component (SSD order);
//! 2. set the start values: SSD parameter bindings, then `--ssv` files, then `--set` (a later value
//!    for the same variable wins). They are set in the *instantiated* state, where FMI 2.0 allows
//!    every variable with initial exact or approx, and inputs (as FMPy, fmusim and libcosim do);
//! 3. `fmi2SetupExperiment(start, stop)` and `fmi2EnterInitializationMode` for all;
//! 4. propagate initial values through the connections, like libcosim: read every output, then N
//!    passes (N = number of components) of "set the component's inputs, read its outputs" in the
//!    Gauss-Seidel order, so that a chain of N components settles;
//! 5. `fmi2ExitInitializationMode` for all, then one more propagation (read all outputs, set all
//!    inputs) so that the first step sees the outputs as they are after initialization; the row
//!    at the start time is recorded;
//! 6. steps n = 0, 1, ... with communication points t_n = t0 + n h (computed, never accumulated;
//!    the last one is the stop time exactly, so a last step may be shorter). Before step n the
//!    scenario events with time <= t_n are applied. Gauss-Seidel: each component, in the order of
//!    [`crate::order`], gets its inputs from the newest outputs just before it steps, steps, and
//!    its outputs are read. Jacobi: every component gets its inputs from the outputs of the
//!    previous communication point and steps; then all outputs are read (libcosim and FMPy
//!    semantics: a one-step lag on every connection);
//! 7. after every step the stop conditions are checked and the domain observers fed; rows are
//!    recorded every `decimation` steps and at the last step;
//! 8. `fmi2Terminate` for every instance that did not fail; `fmi2FreeInstance` when the simulation
//!    is dropped (the `fmi` crate's Drop calls only fmi2FreeInstance).

use std::ffi::CString;
use std::path::PathBuf;
use std::time::Instant;

use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

use crate::condition::Condition;
use crate::domain::DomainObserver;
use crate::error::{Error, Result};
use crate::exchange::{Probe, Typed, ok};
use crate::landing::LandingObserver;
use crate::order::{self, Order};
use crate::record::{CsvWriter, Series};
use crate::scenario::{Action, Scenario};
use crate::summary::{Fired, StopReason, Summary};
use crate::system::{Assignment, Causality, System, VarRef};
use crate::value::{Value, VarType};

/// The co-simulation algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Sequential, in the order derived from the connections: no lag on forward connections.
    #[default]
    GaussSeidel,
    /// All components step from the previous outputs: a one-step lag on every connection.
    Jacobi,
}

impl Algorithm {
    pub fn as_str(self) -> &'static str {
        match self {
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Jacobi => "jacobi",
        }
    }

    pub fn parse(s: &str) -> Result<Algorithm> {
        match s {
            "gauss-seidel" | "gs" => Ok(Algorithm::GaussSeidel),
            "jacobi" => Ok(Algorithm::Jacobi),
            _ => Err(Error::usage(format!(
                "unknown algorithm '{s}' (known: gauss-seidel, jacobi)"
            ))),
        }
    }
}

/// Options of one run (the CLI flags).
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Default: the SSD's DefaultExperiment startTime, else 0.
    pub start_time: Option<f64>,
    /// Default: the SSD's DefaultExperiment stopTime (required somewhere).
    pub stop_time: Option<f64>,
    /// Default: the SSD's `osp:FixedStepAlgorithm baseStepSize`, else the smallest
    /// DefaultExperiment stepSize of the FMUs, else 0.01 s.
    pub step_size: Option<f64>,
    pub algorithm: Algorithm,
    /// Explicit Gauss-Seidel stepping order (every instance once); default: derived from the
    /// connections (see `order.rs`).
    pub order: Option<Vec<String>>,
    /// Further parameter sets, names `instance.variable`, applied after the SSD's bindings.
    pub ssv_files: Vec<PathBuf>,
    /// `instance.variable=value` overrides, applied last.
    pub sets: Vec<String>,
    /// Stop conditions; any true stops the run.
    pub stop_when: Vec<String>,
    pub scenario: Option<PathBuf>,
    /// Variables to record (`instance.variable`, or `instance.*` for all outputs of an instance).
    pub record: Vec<String>,
    /// Record every output of every instance (after `record`).
    pub record_all_outputs: bool,
    /// Record every Nth step (plus the first and the last row). At least 1.
    pub decimation: u64,
    pub output_file: Option<PathBuf>,
    /// Print the order, the lagged edges and every applied event to stderr.
    pub verbose: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            start_time: None,
            stop_time: None,
            step_size: None,
            algorithm: Algorithm::GaussSeidel,
            order: None,
            ssv_files: Vec::new(),
            sets: Vec::new(),
            stop_when: Vec::new(),
            scenario: None,
            record: Vec::new(),
            record_all_outputs: false,
            decimation: 1,
            output_file: None,
            verbose: false,
        }
    }
}

/// A connection at run time.
struct Link {
    src: usize,
    src_slot: usize,
    dst: usize,
    dst_slot: usize,
    ty: VarType,
    linear: Option<(f64, f64)>,
    manip: Option<usize>,
}

/// The scenario modifier of a variable (each event replaces the previous one, as in libcosim).
#[derive(Debug, Clone, PartialEq)]
enum Modifier {
    None,
    Override(Value),
    Bias(f64),
}

struct Manip {
    target: VarRef,
    ty: VarType,
    connected: bool,
    /// Value of an unconnected variable before its first event (restored by `reset`).
    base: Option<Value>,
    modifier: Modifier,
}

fn apply_modifier(m: &Modifier, v: Value) -> Value {
    match (m, v) {
        (Modifier::Override(o), _) => o.clone(),
        (Modifier::Bias(b), Value::Real(x)) => Value::Real(x + b),
        (Modifier::Bias(b), Value::Integer(i)) => {
            Value::Integer((f64::from(i) + b).round().clamp(-2.0e9, 2.0e9) as i32)
        }
        (_, v) => v,
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum InstState {
    Instantiated,
    Initializing,
    Running,
    Terminated,
    Failed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    New,
    Running,
    Done,
    Finished,
    Failed,
}

/// One co-simulation run of a [`System`].
pub struct Simulation<'a> {
    sys: &'a System,
    opts: Options,
    t0: f64,
    t_end: f64,
    h: f64,
    n_steps: u64,
    gs: Order,
    step_order: Vec<usize>,
    params: Vec<Assignment>,
    conditions: Vec<Condition>,
    scenario: Scenario,
    next_event: usize,
    events_applied: usize,
    fmus: Vec<InstanceCS>,
    states: Vec<InstState>,
    outs: Vec<Typed>,
    ins: Vec<Typed>,
    in_links: Vec<Vec<usize>>,
    links: Vec<Link>,
    manips: Vec<Manip>,
    record_vars: Vec<VarRef>,
    record: Probe,
    series: Series,
    csv: Option<CsvWriter>,
    rows_written: usize,
    watch: Probe,
    cond_idx: Vec<usize>,
    observers: Vec<(Box<dyn DomainObserver + 'a>, Vec<usize>)>,
    step: u64,
    /// The first step has begun (for error messages).
    stepping: bool,
    phase: Phase,
    stop_reason: StopReason,
    fired: Vec<Fired>,
    init_wall: f64,
    loop_wall: f64,
    /// Notes that do not stop the run (printed by the CLI).
    pub warnings: Vec<String>,
}

fn num_steps(t0: f64, t_end: f64, h: f64) -> u64 {
    let ratio = (t_end - t0) / h;
    let r = ratio.round();
    if (ratio - r).abs() <= 1e-9 * r.max(1.0) {
        r as u64
    } else {
        ratio.ceil() as u64
    }
}

impl<'a> Simulation<'a> {
    /// Prepare a run: resolve every name in the options against the system. No FMU is
    /// instantiated yet (that is [`Simulation::initialize`]).
    pub fn new(sys: &'a System, opts: Options) -> Result<Simulation<'a>> {
        let t0 = opts.start_time.or(sys.start_time).unwrap_or(0.0);
        let t_end = opts.stop_time.or(sys.stop_time).ok_or_else(|| {
            Error::usage(
                "no stop time: give --stop-time or a stopTime in the SSD's ssd:DefaultExperiment",
            )
        })?;
        let fmu_step = sys
            .models
            .iter()
            .filter_map(|m| m.default_step)
            .filter(|h| *h > 0.0)
            .reduce(f64::min);
        let h = opts
            .step_size
            .or(sys.base_step_size)
            .or(fmu_step)
            .unwrap_or(0.01);
        if !t0.is_finite() || !t_end.is_finite() {
            return Err(Error::usage("start and stop time must be finite"));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::usage(format!("step size {h} s must be > 0")));
        }
        if t_end <= t0 {
            return Err(Error::usage(format!(
                "stop time {t_end} s must be after the start time {t0} s"
            )));
        }
        if opts.decimation == 0 {
            return Err(Error::usage("--decimation must be at least 1"));
        }
        let n_steps = num_steps(t0, t_end, h);
        let mut warnings = Vec::new();
        let last = t_end - (t0 + (n_steps - 1) as f64 * h);
        if (last - h).abs() > 1e-9 * h {
            let rigid: Vec<&str> = sys
                .components
                .iter()
                .filter(|c| !sys.models[c.model].can_handle_variable_step)
                .map(|c| c.name.as_str())
                .collect();
            warnings.push(format!(
                "the stop time is not a whole number of steps: the last step is {last} s{}",
                if rigid.is_empty() {
                    String::new()
                } else {
                    format!(
                        " although {} declare canHandleVariableCommunicationStepSize=false",
                        rigid.join(", ")
                    )
                }
            ));
        }

        // Start values: SSD bindings, --ssv files, --set.
        let mut params = sys.parameters.clone();
        for f in &opts.ssv_files {
            params.extend(sys.load_ssv(f)?);
        }
        for s in &opts.sets {
            let ctx = format!("--set '{s}'");
            let Some((name, text)) = s.split_once('=') else {
                return Err(Error::usage(format!(
                    "{ctx}: expected instance.variable=value"
                )));
            };
            let target = sys.resolve(name).map_err(|e| e.context(&ctx))?;
            let v = sys.var(target);
            let value =
                Value::parse(v.ty, text, &sys.name_of(target)).map_err(|e| e.context(&ctx))?;
            params.push(sys.assignment(target, value, ctx)?);
        }

        let conditions = opts
            .stop_when
            .iter()
            .map(|c| Condition::parse(c, sys))
            .collect::<Result<Vec<_>>>()?;
        let scenario = match &opts.scenario {
            Some(p) => Scenario::load(p, sys)?,
            None => Scenario::default(),
        };

        // Recorded variables.
        let mut record_vars: Vec<VarRef> = Vec::new();
        let all_outputs = |comp: usize| {
            let m = sys.model_of(comp);
            (0..m.vars.len())
                .filter(move |&i| m.vars[i].causality == Causality::Output)
                .map(move |var| VarRef { comp, var })
        };
        for r in &opts.record {
            let ctx = format!("--record '{r}'");
            if let Some(inst) = r.trim().strip_suffix(".*") {
                let comp = sys.component_index(inst).ok_or_else(|| {
                    sys.resolve_parts(inst, "*")
                        .err()
                        .unwrap_or_else(|| Error::system("unknown instance"))
                        .context(&ctx)
                })?;
                record_vars.extend(all_outputs(comp).filter(|r| sys.var(*r).ty != VarType::String));
            } else {
                let v = sys.resolve(r).map_err(|e| e.context(&ctx))?;
                if sys.var(v).ty == VarType::String {
                    return Err(Error::system(format!(
                        "{ctx}: {} is a String; only Real, Integer and Boolean can be recorded",
                        sys.name_of(v)
                    )));
                }
                record_vars.push(v);
            }
        }
        if opts.record_all_outputs {
            for c in 0..sys.components.len() {
                record_vars.extend(all_outputs(c).filter(|r| sys.var(*r).ty != VarType::String));
            }
        }
        let mut seen = std::collections::HashSet::new();
        record_vars.retain(|r| seen.insert(*r));

        // Order, connections and buffers.
        let n = sys.components.len();
        let edges: Vec<(usize, usize)> = sys
            .connections
            .iter()
            .map(|c| (c.from.comp, c.to.comp))
            .collect();
        let gs = match &opts.order {
            None => order::gauss_seidel(n, &edges),
            Some(names) => {
                let mut idx = Vec::with_capacity(names.len());
                for name in names {
                    let i = sys.component_index(name).ok_or_else(|| {
                        Error::usage(format!(
                            "--order: unknown instance {name:?}; the system has {}",
                            sys.components
                                .iter()
                                .map(|c| c.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ))
                    })?;
                    if idx.contains(&i) {
                        return Err(Error::usage(format!("--order: {name:?} is listed twice")));
                    }
                    idx.push(i);
                }
                if idx.len() != n {
                    return Err(Error::usage(format!(
                        "--order must list every one of the {n} instances exactly once ({} given)",
                        idx.len()
                    )));
                }
                order::with_order(idx, &edges)
            }
        };
        let step_order = match opts.algorithm {
            Algorithm::GaussSeidel => gs.order.clone(),
            Algorithm::Jacobi => (0..n).collect(),
        };
        let mut outs: Vec<Typed> = (0..n).map(|_| Typed::default()).collect();
        let mut ins: Vec<Typed> = (0..n).map(|_| Typed::default()).collect();
        let mut in_links = vec![Vec::new(); n];
        let mut links = Vec::new();
        for c in &sys.connections {
            let (fv, tv) = (sys.var(c.from), sys.var(c.to));
            let o = &mut outs[c.from.comp];
            let src_slot = o.find(fv.ty, fv.vr).unwrap_or_else(|| o.push(fv.ty, fv.vr));
            let dst_slot = ins[c.to.comp].push(tv.ty, tv.vr);
            in_links[c.to.comp].push(links.len());
            links.push(Link {
                src: c.from.comp,
                src_slot,
                dst: c.to.comp,
                dst_slot,
                ty: c.ty,
                linear: c.linear,
                manip: None,
            });
        }
        let mut manips: Vec<Manip> = Vec::new();
        for ev in &scenario.events {
            if manips.iter().any(|m| m.target == ev.target) {
                continue;
            }
            let link = sys.connections.iter().position(|c| c.to == ev.target);
            if let Some(l) = link {
                links[l].manip = Some(manips.len());
            }
            manips.push(Manip {
                target: ev.target,
                ty: sys.var(ev.target).ty,
                connected: link.is_some(),
                base: None,
                modifier: Modifier::None,
            });
        }

        let mut sim = Simulation {
            sys,
            t0,
            t_end,
            h,
            n_steps,
            gs,
            step_order,
            params,
            conditions,
            scenario,
            next_event: 0,
            events_applied: 0,
            fmus: Vec::new(),
            states: Vec::new(),
            outs,
            ins,
            in_links,
            links,
            manips,
            series: Series::new(
                record_vars.iter().map(|r| sys.name_of(*r)).collect(),
                record_vars.iter().map(|r| sys.var(*r).ty).collect(),
            ),
            record: Probe::new(sys, &record_vars),
            record_vars,
            csv: None,
            rows_written: 0,
            watch: Probe::default(),
            cond_idx: Vec::new(),
            observers: Vec::new(),
            step: 0,
            stepping: false,
            phase: Phase::New,
            stop_reason: StopReason::StopTime,
            fired: Vec::new(),
            init_wall: 0.0,
            loop_wall: 0.0,
            warnings,
            opts,
        };
        if let Some(l) = LandingObserver::detect(sys) {
            sim.add_observer(Box::new(l));
        }
        Ok(sim)
    }

    /// Add a domain observer (before [`Simulation::initialize`]).
    pub fn add_observer(&mut self, obs: Box<dyn DomainObserver + 'a>) {
        self.observers.push((obs, Vec::new()));
    }

    pub fn system(&self) -> &System {
        self.sys
    }
    pub fn start_time(&self) -> f64 {
        self.t0
    }
    pub fn stop_time(&self) -> f64 {
        self.t_end
    }
    pub fn step_size(&self) -> f64 {
        self.h
    }
    /// Number of steps to the stop time.
    pub fn num_steps(&self) -> u64 {
        self.n_steps
    }
    /// Steps taken so far.
    pub fn steps_taken(&self) -> u64 {
        self.step
    }
    /// Current simulation time (the last communication point reached).
    pub fn time(&self) -> f64 {
        self.time_at(self.step)
    }
    /// The Gauss-Seidel order (component indices) and its lagged edges.
    pub fn gauss_seidel_order(&self) -> &Order {
        &self.gs
    }
    /// Names of the components in the order they step.
    pub fn step_order_names(&self) -> Vec<&str> {
        self.step_order
            .iter()
            .map(|&c| self.sys.components[c].name.as_str())
            .collect()
    }
    /// The recorded series (rows as written to the CSV).
    pub fn series(&self) -> &Series {
        &self.series
    }
    /// Take the recorded series out of the simulation.
    pub fn take_series(&mut self) -> Series {
        std::mem::take(&mut self.series)
    }
    /// The start values that will be (or were) set, in order.
    pub fn start_values(&self) -> &[Assignment] {
        &self.params
    }

    /// Communication point n.
    fn time_at(&self, n: u64) -> f64 {
        if n >= self.n_steps {
            self.t_end
        } else {
            self.t0 + n as f64 * self.h
        }
    }

    fn verbose(&self, msg: impl FnOnce() -> String) {
        if self.opts.verbose {
            eprintln!("landing-master: {}", msg());
        }
    }

    /// Describe the current phase for error messages.
    fn when(&self) -> String {
        match self.phase {
            Phase::New if self.states.iter().all(|s| *s == InstState::Instantiated) => {
                "before initialization".to_string()
            }
            Phase::New => format!("during initialization (t = {} s)", self.t0),
            Phase::Running if !self.stepping => {
                format!("after initialization (t = {} s)", self.t0)
            }
            Phase::Running | Phase::Failed => format!(
                "at t = {} s (step {} of {})",
                self.time_at(self.step),
                self.step + 1,
                self.n_steps
            ),
            Phase::Done | Phase::Finished => {
                format!("at the end of the run (t = {} s)", self.time_at(self.step))
            }
        }
    }

    fn fmi_error(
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

    fn get_outputs(&mut self, c: usize) -> Result<()> {
        if let Err(e) = self.outs[c].get(&mut self.fmus[c]) {
            return Err(self.fmi_error(c, e, ""));
        }
        Ok(())
    }

    /// Compute the inputs of `c` from the newest outputs (transformations and scenario modifiers
    /// applied) and set them.
    fn set_inputs(&mut self, c: usize) -> Result<()> {
        if self.in_links[c].is_empty() {
            return Ok(());
        }
        for &li in &self.in_links[c] {
            let l = &self.links[li];
            let src = &self.outs[l.src];
            let dst = &mut self.ins[l.dst];
            let m = l.manip.map(|m| &self.manips[m].modifier);
            match l.ty {
                VarType::Real => {
                    let mut x = src.real[l.src_slot];
                    if let Some((f, o)) = l.linear {
                        x = f * x + o;
                    }
                    if let Some(m) = m
                        && let Value::Real(y) = apply_modifier(m, Value::Real(x))
                    {
                        x = y;
                    }
                    dst.real[l.dst_slot] = x;
                }
                VarType::Integer => {
                    let mut x = src.int[l.src_slot];
                    if let Some(m) = m
                        && let Value::Integer(y) = apply_modifier(m, Value::Integer(x))
                    {
                        x = y;
                    }
                    dst.int[l.dst_slot] = x;
                }
                VarType::Boolean => {
                    let mut x = src.boolean[l.src_slot];
                    if let Some(Modifier::Override(Value::Boolean(b))) = m {
                        x = i32::from(*b);
                    }
                    dst.boolean[l.dst_slot] = x;
                }
                VarType::String => {
                    dst.string[l.dst_slot] = match m {
                        Some(Modifier::Override(Value::String(s))) => {
                            CString::new(s.replace('\0', "")).unwrap_or_default()
                        }
                        _ => src.string[l.src_slot].clone(),
                    };
                }
            }
        }
        if let Err(e) = self.ins[c].set(&mut self.fmus[c]) {
            return Err(self.fmi_error(c, e, " (connected inputs)"));
        }
        Ok(())
    }

    /// Set one value on one variable.
    fn set_value(&mut self, r: VarRef, value: &Value, detail: &str) -> Result<()> {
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
    fn get_value(&mut self, r: VarRef) -> Result<Value> {
        let v = self.sys.var(r);
        let mut t = Typed::default();
        let slot = t.push(v.ty, v.vr);
        let name = format!("({})", v.name);
        if let Err(e) = t.get(&mut self.fmus[r.comp]) {
            return Err(self.fmi_error(r.comp, e, &name));
        }
        Ok(t.value(v.ty, slot))
    }

    /// The current value of `instance.variable` (after [`Simulation::initialize`]).
    pub fn get(&mut self, name: &str) -> Result<Value> {
        let r = self.sys.resolve(name)?;
        if self.fmus.is_empty() {
            return Err(Error::usage(format!(
                "{name}: the simulation is not initialized yet"
            )));
        }
        if self.states[r.comp] == InstState::Failed {
            return Err(Error::fmu(format!(
                "{name}: instance '{}' has failed",
                self.sys.components[r.comp].name
            )));
        }
        self.get_value(r)
    }

    fn read_probe(&mut self, record: bool) -> Result<()> {
        let p = if record {
            &mut self.record
        } else {
            &mut self.watch
        };
        let mut failure = None;
        for (c, t) in p.per.iter_mut() {
            if let Err(e) = t.get(&mut self.fmus[*c]) {
                failure = Some((*c, e));
                break;
            }
        }
        if let Some((c, e)) = failure {
            return Err(self.fmi_error(c, e, ""));
        }
        let p = if record {
            &mut self.record
        } else {
            &mut self.watch
        };
        for (i, &(k, ty, slot)) in p.map.iter().enumerate() {
            p.values[i] = p.per[k].1.num(ty, slot);
        }
        Ok(())
    }

    fn write_row(&mut self, t: f64) -> Result<()> {
        self.read_probe(true)?;
        self.series.push(t, &self.record.values);
        if let Some(csv) = &mut self.csv {
            csv.row(t, &self.record.values)?;
        }
        self.rows_written += 1;
        Ok(())
    }

    /// Instantiate, set start values, initialize and propagate; records the row at the start time.
    pub fn initialize(&mut self) -> Result<()> {
        if self.phase != Phase::New || !self.fmus.is_empty() {
            return Err(Error::usage("the simulation is already initialized"));
        }
        let r = self.initialize_inner();
        if r.is_err() {
            self.abort();
        }
        r
    }

    fn initialize_inner(&mut self) -> Result<()> {
        crate::fmu_log::clear();
        let start = Instant::now();
        let sys = self.sys;
        if let Some(p) = self.opts.output_file.clone() {
            self.csv = Some(CsvWriter::create(
                &p,
                &self.series.names,
                &self.series.types,
                self.h,
            )?);
        }
        // Watched variables: stop conditions, then every observer's.
        let mut watch_vars: Vec<VarRef> = self.conditions.iter().map(|c| c.var).collect();
        self.cond_idx = (0..watch_vars.len()).collect();
        for (obs, idx) in self.observers.iter_mut() {
            for r in obs.variables() {
                idx.push(watch_vars.len());
                watch_vars.push(r);
            }
        }
        self.watch = Probe::new(sys, &watch_vars);

        self.verbose(|| {
            format!(
                "system '{}' ({}): {} components, {} connections; {}, t = {} .. {} s, step {} s ({} steps)",
                sys.name,
                sys.ssd_label,
                sys.components.len(),
                sys.connections.len(),
                self.opts.algorithm.as_str(),
                self.t0,
                self.t_end,
                self.h,
                self.n_steps
            )
        });
        if self.opts.verbose {
            let names = |v: &[usize]| {
                v.iter()
                    .map(|&c| sys.components[c].name.as_str())
                    .collect::<Vec<_>>()
                    .join(" -> ")
            };
            match self.opts.algorithm {
                Algorithm::GaussSeidel => {
                    self.verbose(|| format!("Gauss-Seidel order: {}", names(&self.gs.order)));
                    let lagged: Vec<String> = self
                        .gs
                        .lagged
                        .iter()
                        .map(|(u, v)| {
                            format!("{} -> {}", sys.components[*u].name, sys.components[*v].name)
                        })
                        .collect();
                    self.verbose(|| {
                        if lagged.is_empty() {
                            "no lagged edges (acyclic)".to_string()
                        } else {
                            format!("lagged edges (one step): {}", lagged.join(", "))
                        }
                    });
                }
                Algorithm::Jacobi => {
                    self.verbose(|| "Jacobi: every connection is lagged one step".to_string())
                }
            }
            for w in &self.warnings {
                eprintln!("landing-master: warning: {w}");
            }
        }

        for (i, c) in sys.components.iter().enumerate() {
            let m = &sys.models[c.model];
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
            debug_assert_eq!(self.fmus.len(), i + 1);
        }
        let params = std::mem::take(&mut self.params);
        for a in &params {
            self.verbose(|| format!("set {} = {} ({})", sys.name_of(a.target), a.value, a.origin));
            let detail = format!(
                "({} = {}, from {})",
                sys.var(a.target).name,
                a.value,
                a.origin
            );
            if let Err(e) = self.set_value(a.target, &a.value, &detail) {
                self.params = params;
                return Err(e);
            }
        }
        self.params = params;

        for c in 0..self.fmus.len() {
            let r = ok(
                self.fmus[c].setup_experiment(None, self.t0, Some(self.t_end)),
                "fmi2SetupExperiment",
            );
            r.map_err(|e| self.fmi_error(c, e, ""))?;
        }
        for c in 0..self.fmus.len() {
            let r = ok(
                Common::enter_initialization_mode(&mut self.fmus[c]),
                "fmi2EnterInitializationMode",
            );
            self.states[c] = InstState::Initializing;
            r.map_err(|e| self.fmi_error(c, e, ""))?;
        }
        let n = self.fmus.len();
        for c in 0..n {
            self.get_outputs(c)?;
        }
        for _pass in 0..n {
            for i in 0..n {
                let c = self.gs.order[i];
                self.set_inputs(c)?;
                self.get_outputs(c)?;
            }
        }
        for i in 0..n {
            let c = self.gs.order[i];
            let r = ok(
                Common::exit_initialization_mode(&mut self.fmus[c]),
                "fmi2ExitInitializationMode",
            );
            r.map_err(|e| self.fmi_error(c, e, ""))?;
            self.states[c] = InstState::Running;
        }
        self.phase = Phase::Running;
        for c in 0..n {
            self.get_outputs(c)?;
        }
        for c in 0..n {
            self.set_inputs(c)?;
        }
        self.write_row(self.t0)?;
        self.init_wall = start.elapsed().as_secs_f64();
        Ok(())
    }

    fn apply_events(&mut self, t: f64) -> Result<()> {
        let tol = 1e-9 * t.abs().max(1.0);
        while let Some(ev) = self.scenario.events.get(self.next_event) {
            if ev.time > t + tol {
                break;
            }
            let ev = ev.clone();
            self.next_event += 1;
            self.events_applied += 1;
            let mi = self
                .manips
                .iter()
                .position(|m| m.target == ev.target)
                .unwrap_or(0);
            self.manips[mi].modifier = match &ev.action {
                Action::Override(v) => Modifier::Override(v.clone()),
                Action::Bias(b) => Modifier::Bias(*b),
                Action::Reset => Modifier::None,
            };
            self.verbose(|| {
                format!(
                    "t = {t} s: scenario event {} (time {}): {} {}",
                    ev.index + 1,
                    ev.time,
                    self.sys.name_of(ev.target),
                    match &ev.action {
                        Action::Override(v) => format!("override {v}"),
                        Action::Bias(b) => format!("bias {b}"),
                        Action::Reset => "reset".to_string(),
                    }
                )
            });
            if !self.manips[mi].connected {
                let target = self.manips[mi].target;
                if self.manips[mi].base.is_none() {
                    let b = self.get_value(target)?;
                    self.manips[mi].base = Some(b);
                }
                let m = &self.manips[mi];
                let base = m.base.clone().unwrap_or(Value::Real(0.0));
                let v = apply_modifier(&m.modifier, base)
                    .coerce(m.ty, "scenario value")
                    .unwrap_or_else(|_| m.base.clone().unwrap_or(Value::Real(0.0)));
                let detail = format!(
                    "({} = {v}, scenario {} event {})",
                    self.sys.var(target).name,
                    self.scenario.label,
                    ev.index + 1
                );
                self.set_value(target, &v, &detail)?;
            }
        }
        Ok(())
    }

    fn do_step(&mut self, c: usize, t: f64, dt: f64) -> Result<()> {
        let r = ok(self.fmus[c].do_step(t, dt, true), "fmi2DoStep");
        r.map_err(|e| self.fmi_error(c, e, &format!("(t = {t}, h = {dt})")))
    }

    /// Take one communication step. Returns `false` when the run has ended (stop time reached or a
    /// stop condition held); then call [`Simulation::finish`].
    pub fn step(&mut self) -> Result<bool> {
        match self.phase {
            Phase::New => self.initialize()?,
            Phase::Running => {}
            Phase::Done | Phase::Finished => return Ok(false),
            Phase::Failed => return Err(Error::usage("the simulation has failed")),
        }
        let start = Instant::now();
        let r = self.step_inner();
        self.loop_wall += start.elapsed().as_secs_f64();
        if r.is_err() {
            self.abort();
        }
        r
    }

    fn step_inner(&mut self) -> Result<bool> {
        // An error of this step carries only the FMU lines logged during this step.
        crate::fmu_log::clear();
        self.stepping = true;
        let n = self.step;
        let t = self.time_at(n);
        let t_next = self.time_at(n + 1);
        let dt = t_next - t;
        self.apply_events(t)?;
        match self.opts.algorithm {
            Algorithm::GaussSeidel => {
                for i in 0..self.step_order.len() {
                    let c = self.step_order[i];
                    self.set_inputs(c)?;
                    self.do_step(c, t, dt)?;
                    self.get_outputs(c)?;
                }
            }
            Algorithm::Jacobi => {
                for i in 0..self.step_order.len() {
                    let c = self.step_order[i];
                    self.set_inputs(c)?;
                    self.do_step(c, t, dt)?;
                }
                for c in 0..self.fmus.len() {
                    self.get_outputs(c)?;
                }
            }
        }
        self.step += 1;
        // Watched variables: stop conditions and observers.
        let mut stop = false;
        if !self.watch.map.is_empty() {
            self.read_probe(false)?;
            for (ci, &wi) in self.cond_idx.iter().enumerate() {
                let cond = &self.conditions[ci];
                if cond.holds(self.watch.values[wi]) {
                    stop = true;
                    self.fired.push(Fired {
                        condition: cond.text.clone(),
                        time: t_next,
                        step: self.step,
                    });
                }
            }
            let values = &self.watch.values;
            for (obs, idx) in self.observers.iter_mut() {
                let v: Vec<f64> = idx.iter().map(|&i| values[i]).collect();
                obs.observe(t_next, &v);
            }
        }
        let last = self.step >= self.n_steps;
        if stop || last || self.step.is_multiple_of(self.opts.decimation) {
            self.write_row(t_next)?;
        }
        if stop {
            self.stop_reason = StopReason::Condition;
            self.verbose(|| {
                format!(
                    "stop condition {} at t = {t_next} s",
                    self.fired
                        .iter()
                        .map(|f| format!("'{}'", f.condition))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            });
        }
        if stop || last {
            self.phase = Phase::Done;
            return Ok(false);
        }
        Ok(true)
    }

    /// After an error: keep what was recorded, terminate the instances that can be terminated.
    fn abort(&mut self) {
        self.phase = Phase::Failed;
        if let Some(csv) = &mut self.csv {
            let _ = csv.flush();
        }
        for (fmu, st) in self.fmus.iter_mut().zip(self.states.iter_mut()) {
            if *st == InstState::Running {
                let _ = Common::terminate(fmu);
                *st = InstState::Terminated;
            }
        }
    }

    /// Terminate the instances, flush the results and return the summary.
    pub fn finish(&mut self) -> Result<Summary> {
        match self.phase {
            Phase::Done | Phase::Running => {}
            Phase::New => return Err(Error::usage("the simulation has not run")),
            Phase::Finished => return Err(Error::usage("the simulation is already finished")),
            Phase::Failed => return Err(Error::usage("the simulation has failed")),
        }
        self.phase = Phase::Finished;
        for c in 0..self.fmus.len() {
            if self.states[c] == InstState::Running {
                let r = ok(Common::terminate(&mut self.fmus[c]), "fmi2Terminate");
                self.states[c] = InstState::Terminated;
                r.map_err(|e| self.fmi_error(c, e, ""))?;
            }
        }
        if let Some(csv) = &mut self.csv {
            csv.flush()?;
        }
        let domain = self.observers.iter().map(|(o, _)| o.report()).collect();
        let end_time = self.time_at(self.step);
        let wall = self.loop_wall;
        Ok(Summary {
            system: self.sys.path.display().to_string(),
            algorithm: self.opts.algorithm,
            start_time: self.t0,
            stop_time: self.t_end,
            step_size: self.h,
            end_time,
            steps: self.step,
            stop_reason: self.stop_reason.clone(),
            fired: self.fired.clone(),
            events_applied: self.events_applied,
            init_wall_time: self.init_wall,
            wall_time: wall,
            steps_per_second: if wall > 0.0 {
                self.step as f64 / wall
            } else {
                f64::INFINITY
            },
            real_time_factor: if wall > 0.0 {
                (end_time - self.t0) / wall
            } else {
                f64::INFINITY
            },
            rows_written: self.rows_written,
            output_file: self.opts.output_file.clone(),
            domain,
        })
    }

    /// Initialize, step to the end and finish.
    pub fn run(&mut self) -> Result<Summary> {
        if self.phase == Phase::New {
            self.initialize()?;
        }
        while self.step()? {}
        self.finish()
    }

    /// Rows recorded so far (also after a failure: they are in the CSV too).
    pub fn rows_written(&self) -> usize {
        self.rows_written
    }

    /// The recorded variables.
    pub fn recorded(&self) -> &[VarRef] {
        &self.record_vars
    }
}

impl Drop for Simulation<'_> {
    fn drop(&mut self) {
        // fmi2Terminate where it is allowed; the `fmi` crate's Drop then calls fmi2FreeInstance.
        for (fmu, st) in self.fmus.iter_mut().zip(self.states.iter()) {
            if *st == InstState::Running {
                let _ = Common::terminate(fmu);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_count_tolerates_float_ratios() {
        assert_eq!(num_steps(0.0, 1.0, 0.1), 10);
        assert_eq!(num_steps(0.0, 60.0, 0.01), 6000);
        assert_eq!(num_steps(0.0, 1.05, 0.1), 11);
        assert_eq!(num_steps(1.0, 1.3, 0.1), 3);
    }

    #[test]
    fn modifiers() {
        let o = Modifier::Override(Value::Real(5.0));
        assert_eq!(apply_modifier(&o, Value::Real(1.0)), Value::Real(5.0));
        assert_eq!(
            apply_modifier(&Modifier::Bias(2.5), Value::Real(1.0)),
            Value::Real(3.5)
        );
        assert_eq!(
            apply_modifier(&Modifier::Bias(2.0), Value::Integer(1)),
            Value::Integer(3)
        );
        assert_eq!(
            apply_modifier(&Modifier::None, Value::Boolean(true)),
            Value::Boolean(true)
        );
        assert!(Algorithm::parse("seidel").is_err());
        assert_eq!(Algorithm::parse("jacobi").unwrap(), Algorithm::Jacobi);
    }
}
