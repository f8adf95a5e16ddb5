//! The fixed-step co-simulation execution.
//!
//! The execution (libcosim's `execution`): the instances, the time grid and the lifecycle. A step is
//! the manipulators ([`crate::manipulator`]), then the algorithm ([`crate::algorithm`]), then the
//! observers ([`crate::observer`]), each behind its own interface.
//!
//! Calling sequence (FMI 2.0 standard, section 4.2.4, the Co-Simulation state machine):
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

use std::time::Instant;

use crate::algorithm::CoSimAlgorithm;
use crate::domain::DomainObserver;
use crate::error::{Error, Result};
use crate::input_file::InputTable;
use crate::instances::{Instances, Phase};
use crate::manipulator::{Manipulator, ScenarioManipulator};
use crate::observer::{Domain, Flow, Observer, Recorder, StopConditions};
use crate::options::{self, OrderSource};
use crate::order::Order;
use crate::record::Series;
use crate::scenario::Scenario;
use crate::summary::{StopReason, Summary};
use crate::system::{Assignment, System, VarRef};
use crate::time_grid::TimeGrid;
use crate::value::Value;

pub use crate::options::{Algorithm, Options};

/// One co-simulation run of a [`System`].
pub struct Simulation<'a> {
    sys: &'a System,
    opts: Options,
    grid: TimeGrid,
    params: Vec<Assignment>,
    x: Instances<'a>,
    algorithm: Box<dyn CoSimAlgorithm>,
    order_source: OrderSource,
    manipulators: Vec<Box<dyn Manipulator + 'a>>,
    stops: StopConditions,
    domain: Vec<Domain<'a>>,
    recorder: Recorder,
    init_wall: f64,
    loop_wall: f64,
    /// Why the run was stopped early ([`Simulation::stop_early`]).
    interrupted: Option<String>,
    /// Notes that do not stop the run (printed by the CLI).
    pub warnings: Vec<String>,
}

/// The observers in the order they see a step: the stop conditions, the domain observers, the
/// recorder (which writes the row of a step at which the run stops).
fn observers<'s, 'a: 's>(
    stops: &'s mut StopConditions,
    domain: &'s mut [Domain<'a>],
    recorder: &'s mut Recorder,
) -> impl Iterator<Item = &'s mut dyn Observer> {
    std::iter::once(stops as &mut dyn Observer)
        .chain(domain.iter_mut().map(|d| d as &mut dyn Observer))
        .chain(std::iter::once(recorder as &mut dyn Observer))
}

impl<'a> Simulation<'a> {
    /// Prepare a run: resolve every name in the options against the system. No FMU is
    /// instantiated yet (that is [`Simulation::initialize`]). Domain observers (such as the landing
    /// report, [`crate::landing::attach`]) are added with [`Simulation::add_observer`].
    pub fn new(sys: &'a System, opts: Options) -> Result<Simulation<'a>> {
        let (grid, warnings) = TimeGrid::resolve(sys, &opts)?;
        let decimation = options::decimation(&opts)?;
        let params = options::start_values(sys, &opts)?;
        let conditions = options::stop_conditions(sys, &opts)?;
        let scenario = match &opts.scenario {
            Some(p) => Some(Scenario::load(p, sys)?),
            None => None,
        };
        let record = options::recorded_variables(sys, &opts)?;
        let (gs, order_source) = options::gauss_seidel_order(sys, &opts)?;

        let mut x = Instances::new(sys, grid);
        if opts.profile {
            x.enable_profile();
        }
        let mut manipulators: Vec<Box<dyn Manipulator + 'a>> = Vec::new();
        if let Some(p) = &opts.input_file {
            manipulators.push(Box::new(InputTable::load(p, sys)?));
        }
        if let Some(s) = scenario {
            manipulators.push(Box::new(ScenarioManipulator::new(s, &mut x, opts.verbose)));
        }
        Ok(Simulation {
            sys,
            grid,
            params,
            x,
            algorithm: opts.algorithm.build(gs),
            order_source,
            manipulators,
            stops: StopConditions::new(sys, conditions, opts.verbose),
            domain: Vec::new(),
            recorder: Recorder::new(
                sys,
                record,
                opts.output_file.clone(),
                grid.h,
                decimation,
                opts.keep_series,
            ),
            init_wall: 0.0,
            loop_wall: 0.0,
            interrupted: None,
            warnings,
            opts,
        })
    }

    /// Add a domain observer (before [`Simulation::initialize`]).
    pub fn add_observer(&mut self, obs: Box<dyn DomainObserver + 'a>) {
        self.domain.push(Domain::new(self.sys, obs));
    }

    /// Add a manipulator (before [`Simulation::initialize`]); it acts after the scenario's.
    pub fn add_manipulator(&mut self, m: Box<dyn Manipulator + 'a>) {
        self.manipulators.push(m);
    }

    /// Replace the algorithm chosen by the options (before [`Simulation::initialize`]).
    pub fn set_algorithm(&mut self, a: Box<dyn CoSimAlgorithm>) -> Result<()> {
        if self.x.clock.phase != Phase::New {
            return Err(Error::usage(
                "the algorithm can only be changed before initialization",
            ));
        }
        self.algorithm = a;
        self.order_source = OrderSource::Algorithm;
        Ok(())
    }

    pub fn system(&self) -> &System {
        self.sys
    }

    pub fn start_time(&self) -> f64 {
        self.grid.t0
    }

    pub fn stop_time(&self) -> f64 {
        self.grid.t_end
    }

    pub fn step_size(&self) -> f64 {
        self.grid.h
    }

    /// Number of communication steps from the start to the stop time.
    pub fn num_steps(&self) -> u64 {
        self.grid.n_steps
    }

    pub fn steps_taken(&self) -> u64 {
        self.x.clock.step
    }

    /// Current simulation time.
    pub fn time(&self) -> f64 {
        self.grid.time_at(self.x.clock.step)
    }

    pub fn gauss_seidel_order(&self) -> &Order {
        self.algorithm.gauss_seidel_order()
    }

    /// Where the Gauss-Seidel order comes from (`--order`, the SSD's annotation, the connections).
    pub fn order_source(&self) -> OrderSource {
        self.order_source
    }

    /// Instance names in the order they step.
    pub fn step_order_names(&self) -> Vec<&str> {
        self.algorithm
            .step_order()
            .iter()
            .map(|&c| self.sys.components[c].name.as_str())
            .collect()
    }

    /// The recorded series so far.
    pub fn series(&self) -> &Series {
        self.recorder.series()
    }

    pub fn take_series(&mut self) -> Series {
        self.recorder.take_series()
    }

    /// The start values in the order they are set (SSD, --ssv, --set).
    pub fn start_values(&self) -> &[Assignment] {
        &self.params
    }

    fn verbose(&self, msg: impl FnOnce() -> String) {
        if self.opts.verbose {
            say!("landing-master: {}", msg());
        }
    }

    /// The current value of `instance.variable` (after [`Simulation::initialize`]).
    pub fn get(&mut self, name: &str) -> Result<Value> {
        let r = self.sys.resolve(name)?;
        if self.x.is_empty() {
            return Err(Error::usage(format!(
                "{name}: the simulation is not initialized yet"
            )));
        }
        if self.x.failed(r.comp) {
            return Err(Error::fmu(format!(
                "{name}: instance '{}' has failed",
                self.sys.components[r.comp].name
            )));
        }
        self.x.get_value(r)
    }

    /// Instantiate, set start values, initialize and propagate; records the row at the start time.
    pub fn initialize(&mut self) -> Result<()> {
        if self.x.clock.phase != Phase::New || !self.x.is_empty() {
            return Err(Error::usage("the simulation is already initialized"));
        }
        let r = self.initialize_inner();
        if r.is_err() {
            self.abort();
        }
        r
    }

    fn print_plan(&self) {
        let sys = self.sys;
        let g = &self.grid;
        self.verbose(|| {
            format!(
                "system '{}' ({}): {} components, {} connections; {}, t = {} .. {} s, step {} s ({} steps)",
                sys.name,
                sys.ssd_label,
                sys.components.len(),
                sys.connections.len(),
                self.algorithm.name(),
                g.t0,
                g.t_end,
                g.h,
                g.n_steps
            )
        });
        if self.opts.verbose {
            for line in self.algorithm.describe(sys) {
                self.verbose(|| line);
            }
            for w in &self.warnings {
                say!("landing-master: warning: {w}");
            }
        }
    }

    fn set_start_values(&mut self) -> Result<()> {
        let sys = self.sys;
        for a in &self.params {
            self.verbose(|| format!("set {} = {} ({})", sys.name_of(a.target), a.value, a.origin));
            let detail = format!(
                "({} = {}, from {})",
                sys.var(a.target).name,
                a.value,
                a.origin
            );
            self.x.set_value(a.target, &a.value, &detail)?;
        }
        Ok(())
    }

    fn initialize_inner(&mut self) -> Result<()> {
        crate::fmu_log::clear();
        let start = Instant::now();
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.simulation_starting()?;
        }
        self.print_plan();
        self.x.instantiate_all()?;
        self.set_start_values()?;
        self.x.setup_experiment_all()?;
        self.x.enter_initialization_all()?;
        let t0 = self.grid.t0;
        for m in self.manipulators.iter_mut() {
            m.initializing(&mut self.x, t0)?;
        }
        self.algorithm.initialize(&mut self.x)?;
        let n = self.x.len();
        for i in 0..n {
            let c = self.algorithm.gauss_seidel_order().order[i];
            self.x.exit_initialization(c)?;
        }
        self.x.clock.phase = Phase::Running;
        for c in 0..n {
            self.x.get_outputs(c)?;
        }
        for c in 0..n {
            self.x.set_inputs(c)?;
        }
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.simulation_initialized(&mut self.x, t0)?;
        }
        self.init_wall = start.elapsed().as_secs_f64();
        Ok(())
    }

    /// Take one communication step. Returns `false` when the run has ended (stop time reached or a
    /// stop condition held); then call [`Simulation::finish`].
    pub fn step(&mut self) -> Result<bool> {
        match self.x.clock.phase {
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

    /// Manipulators, then the algorithm, then the observers.
    fn step_inner(&mut self) -> Result<bool> {
        // An error of this step carries only the FMU lines logged during this step.
        crate::fmu_log::clear();
        self.x.clock.stepping = true;
        let n = self.x.clock.step;
        let t = self.grid.time_at(n);
        let t_next = self.grid.time_at(n + 1);
        let dt = t_next - t;
        for m in self.manipulators.iter_mut() {
            m.step_commencing(&mut self.x, t)?;
        }
        self.algorithm.step(&mut self.x, t, dt)?;
        self.x.clock.step += 1;
        let step = self.x.clock.step;
        // An FMU that ended the simulation ends the run after this step (its row is recorded).
        let mut stop = self.x.ended.is_some();
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            stop |= o.step_complete(&mut self.x, step, t_next)? == Flow::Stop;
        }
        let last = step >= self.grid.n_steps;
        if stop || last {
            for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
                o.simulation_ending(&mut self.x, step, t_next)?;
            }
            self.x.clock.phase = Phase::Done;
            return Ok(false);
        }
        Ok(true)
    }

    /// End a running simulation after the last step taken, as a stop condition would: the
    /// observers see the end of the run (the recorder writes the row of this step), and
    /// [`Simulation::finish`] gives the summary, with [`StopReason::Interrupted`] and `why`.
    /// Nothing to do when the run has already ended.
    pub fn stop_early(&mut self, why: &str) -> Result<()> {
        if self.x.clock.phase != Phase::Running {
            return Ok(());
        }
        let step = self.x.clock.step;
        let t = self.grid.time_at(step);
        let r = (|| {
            for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
                o.simulation_ending(&mut self.x, step, t)?;
            }
            Ok(())
        })();
        if r.is_err() {
            self.abort();
            return r;
        }
        self.x.clock.phase = Phase::Done;
        self.interrupted = Some(why.to_string());
        Ok(())
    }

    /// After an error: keep what was recorded, terminate the instances that can be terminated.
    fn abort(&mut self) {
        self.x.clock.phase = Phase::Failed;
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.simulation_aborted();
        }
        self.x.terminate_quietly();
    }

    /// Terminate the instances, flush the results and return the summary.
    pub fn finish(&mut self) -> Result<Summary> {
        match self.x.clock.phase {
            Phase::Done | Phase::Running => {}
            Phase::New => return Err(Error::usage("the simulation has not run")),
            Phase::Finished => return Err(Error::usage("the simulation is already finished")),
            Phase::Failed => return Err(Error::usage("the simulation has failed")),
        }
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.simulation_finishing(&mut self.x)?;
        }
        self.x.clock.phase = Phase::Finished;
        self.x.terminate_all()?;
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.simulation_finished()?;
        }
        let g = self.grid;
        let end_time = g.time_at(self.x.clock.step);
        let steps = self.x.clock.step;
        let wall = self.loop_wall;
        let mut summary = Summary {
            system: self.sys.path.display().to_string(),
            algorithm: self.algorithm.name().to_string(),
            order: self
                .algorithm
                .gauss_seidel_order()
                .order
                .iter()
                .map(|&c| self.sys.components[c].name.clone())
                .collect(),
            order_source: self.order_source,
            start_time: g.t0,
            stop_time: g.t_end,
            step_size: g.h,
            end_time,
            steps,
            stop_reason: StopReason::StopTime,
            fired: Vec::new(),
            events_applied: 0,
            init_wall_time: self.init_wall,
            wall_time: wall,
            steps_per_second: if wall > 0.0 {
                steps as f64 / wall
            } else {
                f64::INFINITY
            },
            real_time_factor: if wall > 0.0 {
                (end_time - g.t0) / wall
            } else {
                f64::INFINITY
            },
            rows_written: 0,
            output_file: None,
            domain: Vec::new(),
            fmi_profile: self.x.profile.as_deref().cloned(),
        };
        for m in &self.manipulators {
            m.contribute(&mut summary);
        }
        for o in observers(&mut self.stops, &mut self.domain, &mut self.recorder) {
            o.contribute(&mut summary);
        }
        if let Some(why) = &self.interrupted {
            summary.stop_reason = StopReason::Interrupted(why.clone());
        }
        if let Some(e) = &self.x.ended {
            summary.stop_reason = StopReason::Terminated(e.clone());
        }
        Ok(summary)
    }

    /// Initialize, step to the end and finish.
    pub fn run(&mut self) -> Result<Summary> {
        if self.x.clock.phase == Phase::New {
            self.initialize()?;
        }
        while self.step()? {}
        self.finish()
    }

    /// Rows recorded so far (also after a failure: they are in the CSV too).
    pub fn rows_written(&self) -> usize {
        self.recorder.rows_written()
    }

    /// The recorded variables.
    pub fn recorded(&self) -> &[VarRef] {
        self.recorder.variables()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exchange::Modifier;

    #[test]
    fn modifiers() {
        let o = Modifier::Override(Value::Real(5.0));
        assert_eq!(o.apply(Value::Real(1.0)), Value::Real(5.0));
        assert_eq!(
            Modifier::Bias(2.5).apply(Value::Real(1.0)),
            Value::Real(3.5)
        );
        assert_eq!(
            Modifier::Bias(2.0).apply(Value::Integer(1)),
            Value::Integer(3)
        );
        assert_eq!(
            Modifier::None.apply(Value::Boolean(true)),
            Value::Boolean(true)
        );
        assert!(Algorithm::parse("seidel").is_err());
        assert_eq!(Algorithm::parse("jacobi").unwrap(), Algorithm::Jacobi);
    }
}
