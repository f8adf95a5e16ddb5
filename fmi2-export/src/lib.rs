//! # fmi2-export
//!
//! The shared FMI 2.0 Co-Simulation export layer of this workspace. A model crate writes its equations
//! (a struct implementing [`Model`]) and one table of its variables ([`VarTable`]); `export_fmu!(Model)`
//! emits the whole C API, and the crate's tool binary ([`tool::main`]) generates `modelDescription.xml`
//! and packages the `.fmu`.
//!
//! - [`model`]: the model trait and the variable table.
//! - [`state_machine`]: the FMI 2.0 co-simulation states and the one table of legal calls.
//! - [`log_category`]: the log categories every FMU declares.
//! - [`instance`]: the safe instance core (state machine, values, sub-stepping, FMU state, logging).
//! - [`ffi`]: the C ABI, the only place with `unsafe` code.
//! - [`xml`]: modelDescription.xml and the GUID.
//! - [`package`], [`tool`]: `.fmu` writing and the per-crate command-line tool.
//! - [`rng`]: a seeded, serializable random number generator for models.
//! - `testing` (cargo feature `testing`): asserting helpers for the model crates' tests.

#![deny(unsafe_code)]

pub mod ffi;
pub mod instance;
pub mod log_category;
pub mod model;
pub mod package;
pub mod rng;
pub mod stamp;
pub mod state_machine;
#[cfg(feature = "testing")]
pub mod testing;
pub mod tool;
pub mod uri;
pub mod xml;

pub use instance::{Instance, LogRecord, Meta, Sink, Snapshot, Status};
pub use log_category::LogCategory;
pub use model::{
    Causality, Enumeration, Initial, Model, ModelError, ModelInfo, StepOutcome, VarTable,
    Variability,
};
pub use state_machine::{Function, LEGAL_STATES, State, States};

/// The most work one `fmi2DoStep` may take: internal sub-steps plus model events
/// ([`Model::events_in_step`]). A step that needs more is refused with `fmi2Error` and a log line
/// before anything changes. At the 1 ms internal step of the ground vehicle it is a communication step
/// of 1000 s (5000 s at the aircraft's 5 ms), a few seconds of computing.
pub const MAX_STEP_WORK: f64 = 1e6;

/// `f64::clamp` without its panic, for the control laws of the models: the same value whenever
/// `lo <= hi`, and NaN when a bound is NaN or the bounds are inverted (`f64::clamp` panics there).
/// Bounds computed from the state (a thrust limit at an airspeed that an absurd but finite input
/// made infinite) can be NaN; the NaN then reaches an output, and the layer answers `fmi2Error`
/// ("output ... became non-finite") instead of a panic turned into `fmi2Fatal`.
pub trait ClampOrNan {
    fn clamp_or_nan(self, lo: f64, hi: f64) -> f64;
}

impl ClampOrNan for f64 {
    #[inline]
    fn clamp_or_nan(self, lo: f64, hi: f64) -> f64 {
        if lo <= hi {
            self.clamp(lo, hi)
        } else {
            f64::NAN
        }
    }
}
