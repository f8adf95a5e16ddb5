//! Observers (libcosim's `observer` interface): they read the instances after initialization and
//! after each step and contribute to the summary. Built in: the [`Recorder`] (time series and CSV),
//! the [`StopConditions`] and [`Domain`], which runs a [`DomainObserver`] such as the landing report.

use std::path::PathBuf;

use crate::condition::Condition;
use crate::domain::DomainObserver;
use crate::error::Result;
use crate::exchange::Probe;
use crate::instances::Instances;
use crate::record::{CsvWriter, Series};
use crate::summary::{Fired, StopReason, Summary};
use crate::system::{System, VarRef};

/// Whether the run goes on after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    Continue,
    /// End the run after this step.
    Stop,
}

/// Watches a run.
pub trait Observer {
    /// Before the instances are instantiated (open files here, so that a bad path fails first).
    fn simulation_starting(&mut self) -> Result<()> {
        Ok(())
    }

    /// After initialization, at the start time.
    fn simulation_initialized(&mut self, _x: &mut Instances, _t: f64) -> Result<()> {
        Ok(())
    }

    /// After step `step` (1-based), which ended at `t`.
    fn step_complete(&mut self, _x: &mut Instances, _step: u64, _t: f64) -> Result<Flow> {
        Ok(Flow::Continue)
    }

    /// The run ends after step `step` at `t` (the stop time, or an observer stopped it).
    fn simulation_ending(&mut self, _x: &mut Instances, _step: u64, _t: f64) -> Result<()> {
        Ok(())
    }

    /// The run is being finished ([`crate::Simulation::finish`]): the instances are still as after
    /// the last step taken, about to be terminated.
    fn simulation_finishing(&mut self, _x: &mut Instances) -> Result<()> {
        Ok(())
    }

    /// The run is finished (the instances are terminated).
    fn simulation_finished(&mut self) -> Result<()> {
        Ok(())
    }

    /// The run failed: keep what can be kept.
    fn simulation_aborted(&mut self) {}

    /// Add its results to the summary.
    fn contribute(&self, _summary: &mut Summary) {}
}

/// Records the chosen variables at the start time, every `decimation` steps and at the last step,
/// into a [`Series`] and optionally a CSV file.
pub struct Recorder {
    vars: Vec<VarRef>,
    probe: Probe,
    series: Series,
    output_file: Option<PathBuf>,
    csv: Option<CsvWriter>,
    h: f64,
    decimation: u64,
    rows_written: usize,
    last_row_step: Option<u64>,
    /// Keep rows in `series` (only when something is recorded and the options ask for it).
    keep: bool,
}

impl Recorder {
    pub(crate) fn new(
        sys: &System,
        vars: Vec<VarRef>,
        output_file: Option<PathBuf>,
        h: f64,
        decimation: u64,
        keep_series: bool,
    ) -> Recorder {
        Recorder {
            keep: keep_series && !vars.is_empty(),
            series: Series::new(
                vars.iter().map(|r| sys.name_of(*r)).collect(),
                vars.iter().map(|r| sys.var(*r).ty).collect(),
            ),
            probe: Probe::new(sys, &vars),
            vars,
            output_file,
            csv: None,
            h,
            decimation,
            rows_written: 0,
            last_row_step: None,
        }
    }

    pub(crate) fn series(&self) -> &Series {
        &self.series
    }

    pub(crate) fn take_series(&mut self) -> Series {
        std::mem::replace(&mut self.series, Series::new(Vec::new(), Vec::new()))
    }

    pub(crate) fn rows_written(&self) -> usize {
        self.rows_written
    }

    pub(crate) fn variables(&self) -> &[VarRef] {
        &self.vars
    }

    fn row(&mut self, x: &mut Instances, step: u64, t: f64) -> Result<()> {
        x.read(&mut self.probe)?;
        if self.keep {
            self.series.push(t, &self.probe.values);
        }
        if let Some(csv) = &mut self.csv {
            csv.row(t, &self.probe.values)?;
        }
        self.rows_written += 1;
        self.last_row_step = Some(step);
        Ok(())
    }
}

impl Observer for Recorder {
    fn simulation_starting(&mut self) -> Result<()> {
        if let Some(p) = &self.output_file {
            self.csv = Some(CsvWriter::create(
                p,
                &self.series.names,
                &self.series.types,
                self.h,
            )?);
        }
        Ok(())
    }

    fn simulation_initialized(&mut self, x: &mut Instances, t: f64) -> Result<()> {
        self.row(x, 0, t)
    }

    fn step_complete(&mut self, x: &mut Instances, step: u64, t: f64) -> Result<Flow> {
        if step.is_multiple_of(self.decimation) {
            self.row(x, step, t)?;
        }
        Ok(Flow::Continue)
    }

    fn simulation_ending(&mut self, x: &mut Instances, step: u64, t: f64) -> Result<()> {
        if self.last_row_step != Some(step) {
            self.row(x, step, t)?;
        }
        Ok(())
    }

    fn simulation_finished(&mut self) -> Result<()> {
        if let Some(csv) = &mut self.csv {
            csv.flush()?;
        }
        Ok(())
    }

    fn simulation_aborted(&mut self) {
        if let Some(csv) = &mut self.csv {
            let _ = csv.flush();
        }
    }

    fn contribute(&self, summary: &mut Summary) {
        summary.rows_written = self.rows_written;
        summary.output_file = self.output_file.clone();
    }
}

/// Stops the run after the first step at which any condition holds.
pub struct StopConditions {
    conditions: Vec<Condition>,
    probe: Probe,
    fired: Vec<Fired>,
    verbose: bool,
}

impl StopConditions {
    pub(crate) fn new(sys: &System, conditions: Vec<Condition>, verbose: bool) -> StopConditions {
        let vars: Vec<VarRef> = conditions.iter().map(|c| c.var).collect();
        StopConditions {
            probe: Probe::new(sys, &vars),
            conditions,
            fired: Vec::new(),
            verbose,
        }
    }
}

impl Observer for StopConditions {
    fn step_complete(&mut self, x: &mut Instances, step: u64, t: f64) -> Result<Flow> {
        if self.conditions.is_empty() {
            return Ok(Flow::Continue);
        }
        x.read(&mut self.probe)?;
        let mut flow = Flow::Continue;
        for (cond, &v) in self.conditions.iter().zip(&self.probe.values) {
            if cond.holds(v) {
                flow = Flow::Stop;
                self.fired.push(Fired {
                    condition: cond.text.clone(),
                    time: t,
                    step,
                });
            }
        }
        if flow == Flow::Stop && self.verbose {
            say!(
                "landing-master: stop condition {} at t = {t} s",
                self.fired
                    .iter()
                    .map(|f| format!("'{}'", f.condition))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        Ok(flow)
    }

    fn contribute(&self, summary: &mut Summary) {
        if !self.fired.is_empty() {
            summary.stop_reason = StopReason::Condition;
        }
        summary.fired = self.fired.clone();
    }
}

/// Runs a [`DomainObserver`]: reads its variables after every step and adds its report.
pub struct Domain<'a> {
    inner: Box<dyn DomainObserver + 'a>,
    probe: Probe,
    /// The variables read once at the end ([`DomainObserver::final_variables`]).
    final_probe: Probe,
}

impl<'a> Domain<'a> {
    pub(crate) fn new(sys: &System, inner: Box<dyn DomainObserver + 'a>) -> Domain<'a> {
        Domain {
            probe: Probe::new(sys, &inner.variables()),
            final_probe: Probe::new(sys, &inner.final_variables()),
            inner,
        }
    }
}

impl Observer for Domain<'_> {
    fn step_complete(&mut self, x: &mut Instances, _step: u64, t: f64) -> Result<Flow> {
        if !self.probe.map.is_empty() {
            x.read(&mut self.probe)?;
        }
        self.inner.observe(t, &self.probe.values);
        Ok(Flow::Continue)
    }

    fn simulation_finishing(&mut self, x: &mut Instances) -> Result<()> {
        if !self.final_probe.map.is_empty() {
            x.read(&mut self.final_probe)?;
        }
        self.inner.observe_final(&self.final_probe.values);
        Ok(())
    }

    fn contribute(&self, summary: &mut Summary) {
        summary.domain.push(self.inner.report());
    }
}
