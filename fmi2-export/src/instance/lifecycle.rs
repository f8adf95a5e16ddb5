//! The life cycle of an instance: experiment set-up, initialization, stepping, termination and reset
//! (FMI 2.0 sections 2.1.6 and 4.2.2).

use super::{Instance, LogCategory, State, Status};
use crate::model::{Kind, Model, StepOutcome};
use crate::state_machine::Function;

/// Relative tolerance for comparing communication points: importers compute times as `t0 + n h` or by
/// accumulating `t += h`, which differ in the last bits.
pub(super) fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl<M: Model> Instance<M> {
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(s) = self.require(Function::SetupExperiment) {
            return s;
        }
        if !start_time.is_finite() {
            return self.fail(
                Status::Error,
                &format!("fmi2SetupExperiment: startTime = {start_time} is not finite"),
            );
        }
        if let Some(stop) = stop_time
            && (stop.is_nan() || stop < start_time)
        {
            return self.fail(
                Status::Error,
                &format!(
                    "fmi2SetupExperiment: stopTime = {stop} must not be before startTime = {start_time}"
                ),
            );
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.require(Function::EnterInitializationMode) {
            return s;
        }
        self.state = State::InitializationMode;
        self.dirty = true;
        Status::Ok
    }

    /// Runs the model's `initialize`. On a refusal (a bad parameter) the model is left exactly as it was
    /// and the instance stays in initialization mode, so the importer may correct the value and retry.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.require(Function::ExitInitializationMode) {
            return s;
        }
        self.init_view = None;
        let backup = self.model.clone();
        match self.model.initialize(self.start_time) {
            Ok(()) => {
                if let Some(bad) = self.first_non_finite_output() {
                    self.model = backup;
                    let msg = format!(
                        "fmi2ExitInitializationMode: initialization produced a non-finite value for {bad}"
                    );
                    return self.fail(Status::Error, &msg);
                }
                self.state = State::StepComplete;
                self.dirty = false;
                self.time = self.start_time;
                let msg = format!("{}: initialized at t = {}", M::INFO.name, self.start_time);
                self.log(Status::Ok, LogCategory::Events, &msg);
                Status::Ok
            }
            Err(e) => {
                self.model = backup;
                let msg = format!("fmi2ExitInitializationMode: {e}");
                self.fail(Status::Error, &msg)
            }
        }
    }

    /// Convenience: `setup_experiment`, `enter_initialization_mode`, `exit_initialization_mode`.
    pub fn init(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        let s = self.setup_experiment(start_time, stop_time);
        if s > Status::Warning {
            return s;
        }
        let s = self.enter_initialization_mode();
        if s > Status::Warning {
            return s;
        }
        self.exit_initialization_mode()
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.require(Function::Terminate) {
            return s;
        }
        self.state = State::Terminated;
        self.log(Status::Ok, LogCategory::Events, "terminated");
        Status::Ok
    }

    /// Back to the state right after instantiation, every start value restored.
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.require(Function::Reset) {
            return s;
        }
        self.model = self.meta.start_model();
        self.init_view = None;
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.terminated = false;
        self.dirty = true;
        self.log(Status::Ok, LogCategory::Events, "reset to start values");
        Status::Ok
    }

    fn first_non_finite_output(&self) -> Option<&'static str> {
        for &i in &self.meta.real_outputs {
            let v = &self.meta.table.vars[i];
            if let Kind::Real { get, .. } = &v.kind
                && !get(&self.model).is_finite()
            {
                return Some(v.name);
            }
        }
        None
    }

    /// `fmi2DoStep`: advance from `t` to `t + h` in `ceil(h / max_step)` equal sub-steps.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.require(Function::DoStep) {
            return s;
        }
        if h.is_nan() || h <= 0.0 || !h.is_finite() {
            let msg = format!("fmi2DoStep: communicationStepSize = {h} must be > 0 and finite");
            return self.fail(Status::Error, &msg);
        }
        if !t.is_finite() || (t - self.time).abs() > time_tolerance(self.time) {
            let msg = format!(
                "fmi2DoStep: expected currentCommunicationPoint = {} but was {t}",
                self.time
            );
            return self.fail(Status::Error, &msg);
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + time_tolerance(stop)
        {
            let msg =
                format!("fmi2DoStep: a step of {h} from {t} passes the defined stop time {stop}");
            return self.fail(Status::Error, &msg);
        }
        let max_step = self.model.max_step();
        let substeps = if max_step.is_finite() && max_step > 0.0 {
            ((h / max_step) * (1.0 - 1e-12)).ceil().max(1.0)
        } else {
            1.0
        };
        let events = self.model.events_in_step(h);
        // A bound on the work of one call, so that an absurd step (or a corrupt internal step) is
        // refused at once instead of running for hours or, once the count saturates, forever.
        let work = substeps + events;
        if work.is_nan() || work > crate::MAX_STEP_WORK {
            let what = if events > 0.0 {
                format!("{substeps} internal steps and {events} model events")
            } else {
                format!("{substeps} internal steps of {max_step} s")
            };
            let msg = format!(
                "fmi2DoStep: a communication step of {h} s needs {what}, more than the {:e} one \
                 call may take: use shorter communication steps",
                crate::MAX_STEP_WORK
            );
            return self.fail(Status::Error, &msg);
        }
        let n = substeps as u64;
        let dt = h / n as f64;
        // Start from the importer's own time value so that its clock, not ours, defines the grid.
        let t0 = t;
        self.model.begin_step(t0, h);
        for i in 0..n {
            let ts = t0 + dt * i as f64;
            match self.model.step(ts, dt) {
                Ok(StepOutcome::Continue) => {}
                Ok(StepOutcome::Terminate(why)) => {
                    self.time = ts + dt;
                    self.terminated = true;
                    self.state = State::StepFailed;
                    self.dirty = false;
                    let msg = format!(
                        "fmi2DoStep: the model ends the simulation at t = {}: {why}",
                        self.time
                    );
                    return self.fail(Status::Discard, &msg);
                }
                Err(e) => {
                    self.time = ts;
                    self.state = State::Error;
                    let msg = format!("fmi2DoStep: model step from t = {ts} failed: {e}");
                    return self.fail(Status::Error, &msg);
                }
            }
        }
        self.model.end_step(t0 + h);
        self.time = t0 + h;
        self.dirty = false;
        if let Some(bad) = self.first_non_finite_output() {
            self.state = State::Error;
            let msg = format!(
                "fmi2DoStep: output {bad} became non-finite in the step from t = {t0} to {}",
                self.time
            );
            return self.fail(Status::Error, &msg);
        }
        if let Some(w) = self.model.take_warning() {
            let msg = format!("fmi2DoStep from t = {t0}: {w}");
            return self.fail(Status::Warning, &msg);
        }
        Status::Ok
    }
}
