//! What a run is asked to do (the CLI flags), and the small named steps that resolve it against a
//! system: the start values, the stop conditions, the recorded variables and the stepping order.
//! (The time grid is resolved in [`crate::time_grid`].)

use std::path::PathBuf;

use crate::algorithm::{CoSimAlgorithm, GaussSeidel, Jacobi};
use crate::condition::Condition;
use crate::error::{Error, Result};
use crate::order::{self, Order};
use crate::system::{Assignment, Causality, System, VarRef};
use crate::value::{Value, VarType};

/// The co-simulation algorithm to use (the `--algorithm` flag); [`CoSimAlgorithm`] is the interface.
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

    /// The algorithm stepping in the Gauss-Seidel order `gs` (Jacobi steps in SSD order and uses
    /// `gs` only for the initial propagation).
    pub fn build(self, gs: Order) -> Box<dyn CoSimAlgorithm> {
        match self {
            Algorithm::GaussSeidel => Box::new(GaussSeidel::new(gs)),
            Algorithm::Jacobi => Box::new(Jacobi::new(gs)),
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
    /// Explicit Gauss-Seidel stepping order (every instance once); default: the SSD's
    /// stepping-order annotation, else derived from the connections (see `order.rs`).
    pub order: Option<Vec<String>>,
    /// Further parameter sets, names `instance.variable`, applied after the SSD's bindings.
    pub ssv_files: Vec<PathBuf>,
    /// `instance.variable=value` overrides, applied last.
    pub sets: Vec<String>,
    /// Stop conditions; any true stops the run.
    pub stop_when: Vec<String>,
    pub scenario: Option<PathBuf>,
    /// A CSV table of input values over time (FMI Cross-Check `_in.csv` layout), played into
    /// unconnected inputs before every step ([`crate::input_file`]).
    pub input_file: Option<PathBuf>,
    /// Variables to record (`instance.variable`, or `instance.*` for all outputs of an instance).
    pub record: Vec<String>,
    /// Record every output of every instance (after `record`).
    pub record_all_outputs: bool,
    /// Record every Nth step (plus the first and the last row). At least 1.
    pub decimation: u64,
    pub output_file: Option<PathBuf>,
    /// Keep the recorded rows in memory ([`crate::Simulation::series`]); the CLI, which only
    /// writes them to the output file, turns it off so that its memory does not grow with the run.
    /// Nothing is kept when nothing is recorded.
    pub keep_series: bool,
    /// Print the order, the lagged edges and every applied event to stderr.
    pub verbose: bool,
    /// Time the FMI calls of the steps ([`crate::profile`]; the summary's `fmi_profile`).
    pub profile: bool,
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
            input_file: None,
            record: Vec::new(),
            record_all_outputs: false,
            decimation: 1,
            output_file: None,
            keep_series: true,
            verbose: false,
            profile: false,
        }
    }
}

/// The row decimation (`--decimation`), at least 1.
pub(crate) fn decimation(opts: &Options) -> Result<u64> {
    if opts.decimation == 0 {
        return Err(Error::usage("--decimation must be at least 1"));
    }
    Ok(opts.decimation)
}

/// Start values in the order they are set: the SSD's parameter bindings, then the `--ssv` files,
/// then `--set` (a later value for the same variable wins).
pub(crate) fn start_values(sys: &System, opts: &Options) -> Result<Vec<Assignment>> {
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
        let value = Value::parse(v.ty, text, &sys.name_of(target)).map_err(|e| e.context(&ctx))?;
        params.push(sys.assignment(target, value, ctx)?);
    }

    Ok(params)
}

/// The stop conditions (`--stop-when`).
pub(crate) fn stop_conditions(sys: &System, opts: &Options) -> Result<Vec<Condition>> {
    opts.stop_when
        .iter()
        .map(|c| Condition::parse(c, sys))
        .collect()
}

/// The recorded variables: `--record` (with `INST.*` for every output of an instance), then every
/// output with `--record-all-outputs`; each once, Strings refused.
pub(crate) fn recorded_variables(sys: &System, opts: &Options) -> Result<Vec<VarRef>> {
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

    Ok(record_vars)
}

/// Where the Gauss-Seidel order of a run comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrderSource {
    /// `--order` ([`Options::order`]).
    Flag,
    /// The SSD's stepping-order annotation ([`crate::ssp::STEPPING_ORDER_ANNOTATION`]).
    Annotation,
    /// Derived from the connections ([`crate::order::gauss_seidel`]).
    Connections,
    /// The algorithm given to [`crate::Simulation::set_algorithm`].
    Algorithm,
}

impl OrderSource {
    /// Its name in `--summary-json`: `flag`, `ssd-annotation`, `connections`, `algorithm`.
    pub fn as_str(self) -> &'static str {
        match self {
            OrderSource::Flag => "flag",
            OrderSource::Annotation => "ssd-annotation",
            OrderSource::Connections => "connections",
            OrderSource::Algorithm => "algorithm",
        }
    }

    /// For the printed summary.
    pub fn describe(self) -> &'static str {
        match self {
            OrderSource::Flag => "--order",
            OrderSource::Annotation => "the SSD's stepping-order annotation",
            OrderSource::Connections => "derived from the connections",
            OrderSource::Algorithm => "the algorithm given to the simulation",
        }
    }
}

/// The Gauss-Seidel order: `--order` (every instance once), else the SSD's stepping-order
/// annotation, else derived from the connections.
pub(crate) fn gauss_seidel_order(sys: &System, opts: &Options) -> Result<(Order, OrderSource)> {
    let n = sys.components.len();
    let edges: Vec<(usize, usize)> = sys
        .connections
        .iter()
        .map(|c| (c.from.comp, c.to.comp))
        .collect();
    Ok(match (&opts.order, &sys.stepping_order) {
        (Some(names), _) => {
            let idx = sys
                .instance_order(names)
                .map_err(|e| Error::usage(format!("--order: {e}")))?;
            (order::with_order(idx, &edges), OrderSource::Flag)
        }
        (None, Some(idx)) => (
            order::with_order(idx.clone(), &edges),
            OrderSource::Annotation,
        ),
        (None, None) => (order::gauss_seidel(n, &edges), OrderSource::Connections),
    })
}
