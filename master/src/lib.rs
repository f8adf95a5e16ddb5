//! `landing-master`: a fixed-step co-simulation master for SSP 1.0 systems of FMI 2.0
//! Co-Simulation FMUs, written for the cooperative UAV/UGV landing of this workspace but generic.
//!
//! ```no_run
//! use landing_master::{Options, Simulation, System};
//! let system = System::load("fmus/Landing.ssp")?;
//! let mut sim = Simulation::new(&system, Options {
//!     stop_when: vec!["ugv.landed".into()],
//!     record: vec!["ugv.dx".into()],
//!     ..Options::default()
//! })?;
//! landing_master::landing::attach(&mut sim);
//! let summary = sim.run()?;
//! println!("{summary}");
//! let dx = sim.series().column("ugv.dx");
//! # Ok::<(), landing_master::Error>(())
//! ```
//!
//! The shape follows libcosim: an execution ([`engine::Simulation`]: instances, time grid,
//! lifecycle) whose step runs the manipulators ([`manipulator`]), then the algorithm
//! ([`algorithm::CoSimAlgorithm`]: [`algorithm::GaussSeidel`], [`algorithm::Jacobi`]) over one
//! exchange of connection values, then the observers ([`observer`]: the recorder, the stop
//! conditions, the domain reports). The semantics (initialization, Gauss-Seidel order, Jacobi lag,
//! time labelling of rows) are described in [`engine`], [`order`] and [`record`], and in the
//! crate's README.

#![deny(unsafe_code)]

/// A line on stderr; a closed stderr is ignored (`eprintln!` panics there, and in the FMU log
/// callback a panic would unwind into the FMU's C code).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

pub mod algorithm;
pub mod condition;
pub mod domain;
pub mod elf;
pub mod engine;
pub mod error;
mod exchange;
pub mod fmu_log;
pub mod input_file;
pub mod instances;
pub mod landing;
pub mod manipulator;
pub mod observer;
pub mod options;
pub mod order;
pub mod profile;
pub mod record;
pub mod scenario;
pub mod source;
pub mod ssp;
pub mod summary;
pub mod system;
pub mod time_grid;
pub mod value;
mod xml;

pub use algorithm::CoSimAlgorithm;
pub use domain::{DomainObserver, DomainReport, ReportValue};
pub use engine::Simulation;
pub use error::{Error, ErrorKind, Result};
pub use options::{Algorithm, Options};
pub use profile::FmiProfile;
pub use record::Series;
pub use summary::{Ended, StopReason, Summary};
pub use system::System;
pub use value::{Value, VarType};

/// Load a system and run it once, with the landing report when the system is the landing: the
/// summary and the recorded series.
pub fn run(path: impl AsRef<std::path::Path>, options: Options) -> Result<(Summary, Series)> {
    let system = System::load(path)?;
    let mut sim = Simulation::new(&system, options)?;
    landing::attach(&mut sim);
    let summary = sim.run()?;
    let series = sim.take_series();
    Ok((summary, series))
}
