//! What a model provides: its equations (the [`Model`] trait) and one table of its variables
//! ([`VarTable`]). Everything FMI-specific (states, C ABI, XML, packaging) lives elsewhere in this crate.

use serde::{Serialize, de::DeserializeOwned};

/// Static facts about a model that end up in `modelDescription.xml`.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (a C identifier): the library is `binaries/linux64/<name>.so`.
    pub name: &'static str,
    /// One sentence for the `description` attribute.
    pub description: &'static str,
    /// `DefaultExperiment` start time, s.
    pub start_time: f64,
    /// `DefaultExperiment` stop time, s.
    pub stop_time: f64,
    /// `DefaultExperiment` step size (preferred communication step), s.
    pub step_size: f64,
}

/// Why a model refused to initialize or to step. The message is logged verbatim; it should name the
/// offending parameter or state.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl ModelError {
    pub fn new(msg: impl Into<String>) -> Self {
        ModelError(msg.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Outcome of one internal step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// Keep going.
    Continue,
    /// The model asks to end the simulation (the step is complete up to the returned time; the layer
    /// answers `fmi2Discard`, `fmi2Terminated = true` and `fmi2LastSuccessfulTime`).
    Terminate(String),
}

/// A co-simulation model: a plain struct holding parameters, inputs, states and outputs.
///
/// The layer builds an instance as `Self::default()` and then applies every start value of the
/// variable table through its setter, so the table is the only place where start values live.
pub trait Model:
    std::fmt::Debug + Default + Clone + Send + Serialize + DeserializeOwned + 'static
{
    /// Name, description and default experiment.
    const INFO: ModelInfo;

    /// Whether any output depends directly on the inputs of the same instant. A model whose outputs
    /// follow only from its state (a delay line, a plant integrated over the step) sets this to false,
    /// and `ModelStructure/Outputs` then says `dependencies=""`, so that masters see no algebraic loop
    /// through it.
    const DIRECT_FEEDTHROUGH: bool = true;

    /// Declare every FMU variable once: name, causality, variability, start, unit, range, description,
    /// and how to read and write it. Value references follow declaration order (`time` is 0).
    fn variables(t: &mut VarTable<Self>);

    /// Validate parameters and compute the initial state and outputs. Called by
    /// `fmi2ExitInitializationMode` with the experiment's start time. An error names the parameter.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;

    /// Largest internal step, s. Each communication step `h` is split into `ceil(h / max_step)` equal
    /// sub-steps. Event-driven models return `f64::INFINITY` (one call per communication step).
    fn max_step(&self) -> f64;

    /// Called once at the start of every communication step `[t, t + h]`, before its sub-steps, with
    /// the inputs of time `t` in place. Default: nothing to do.
    fn begin_step(&mut self, _t: f64, _h: f64) {}

    /// Advance from `t` to `t + dt` with the inputs held constant.
    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError>;

    /// Recompute outputs that follow directly from inputs and parameters (no time advance). The layer
    /// calls it lazily before a read that follows a write. Default: nothing to do.
    fn calculate(&mut self, _t: f64) {}
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

type Getter<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
type Setter<M, T> = Box<dyn Fn(&mut M, T) + Send + Sync>;

/// Base type of a variable with its accessors and type-specific attributes.
pub enum Kind<M> {
    Real {
        get: Getter<M, f64>,
        set: Option<Setter<M, f64>>,
        start: Option<f64>,
        unit: &'static str,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        get: Getter<M, i32>,
        set: Option<Setter<M, i32>>,
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        get: Getter<M, bool>,
        set: Option<Setter<M, bool>>,
        start: Option<bool>,
    },
    Str {
        get: Getter<M, String>,
        set: Option<Setter<M, String>>,
        start: Option<String>,
    },
}

/// Base type tag, used to check that a value reference is read with the right `fmi2Get*`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn as_str(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// One declared FMU variable.
pub struct Var<M> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind<M>,
}

impl<M> Var<M> {
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::Str { .. } => BaseType::String,
        }
    }

    /// Does the declaration carry a start value?
    pub fn has_start(&self) -> bool {
        match &self.kind {
            Kind::Real { start, .. } => start.is_some(),
            Kind::Integer { start, .. } => start.is_some(),
            Kind::Boolean { start, .. } => start.is_some(),
            Kind::Str { start, .. } => start.is_some(),
        }
    }

    /// A parameter fixed at initialization.
    pub fn is_fixed_parameter(&self) -> bool {
        self.causality == Causality::Parameter && self.variability == Variability::Fixed
    }

    /// Start value of a Real variable, when declared.
    pub fn real_start(&self) -> Option<f64> {
        match &self.kind {
            Kind::Real { start, .. } => *start,
            _ => None,
        }
    }

    // ---- builder methods: each returns `&mut Self` so that attributes chain after the declaration.

    /// Start value (Real). Panics at table construction if the variable is not Real: a programming error
    /// caught by every test that builds the table.
    pub fn start(&mut self, value: f64) -> &mut Self {
        match &mut self.kind {
            Kind::Real { start, .. } => *start = Some(value),
            _ => panic!("start(f64) on non-Real variable {}", self.name),
        }
        self
    }

    /// Start value (Integer).
    pub fn start_int(&mut self, value: i32) -> &mut Self {
        match &mut self.kind {
            Kind::Integer { start, .. } => *start = Some(value),
            _ => panic!("start_int on non-Integer variable {}", self.name),
        }
        self
    }

    /// Start value (Boolean).
    pub fn start_bool(&mut self, value: bool) -> &mut Self {
        match &mut self.kind {
            Kind::Boolean { start, .. } => *start = Some(value),
            _ => panic!("start_bool on non-Boolean variable {}", self.name),
        }
        self
    }

    /// Start value (String).
    pub fn start_str(&mut self, value: &str) -> &mut Self {
        match &mut self.kind {
            Kind::Str { start, .. } => *start = Some(value.to_string()),
            _ => panic!("start_str on non-String variable {}", self.name),
        }
        self
    }

    /// Unit of a Real variable (must be declared for every Real: use "1" for dimensionless).
    pub fn unit(&mut self, u: &'static str) -> &mut Self {
        match &mut self.kind {
            Kind::Real { unit, .. } => *unit = u,
            _ => panic!("unit on non-Real variable {}", self.name),
        }
        self
    }

    /// Inclusive range of a Real variable. Setting a parameter outside it is refused.
    pub fn range(&mut self, lo: f64, hi: f64) -> &mut Self {
        match &mut self.kind {
            Kind::Real { min, max, .. } => {
                *min = Some(lo);
                *max = Some(hi);
            }
            _ => panic!("range on non-Real variable {}", self.name),
        }
        self
    }

    /// Lower bound of a Real variable.
    pub fn min(&mut self, lo: f64) -> &mut Self {
        match &mut self.kind {
            Kind::Real { min, .. } => *min = Some(lo),
            _ => panic!("min on non-Real variable {}", self.name),
        }
        self
    }

    /// Upper bound of a Real variable.
    pub fn max(&mut self, hi: f64) -> &mut Self {
        match &mut self.kind {
            Kind::Real { max, .. } => *max = Some(hi),
            _ => panic!("max on non-Real variable {}", self.name),
        }
        self
    }

    /// Inclusive range of an Integer variable.
    pub fn int_range(&mut self, lo: i32, hi: i32) -> &mut Self {
        match &mut self.kind {
            Kind::Integer { min, max, .. } => {
                *min = Some(lo);
                *max = Some(hi);
            }
            _ => panic!("int_range on non-Integer variable {}", self.name),
        }
        self
    }

    /// Make a parameter tunable (settable during the simulation).
    pub fn tunable(&mut self) -> &mut Self {
        assert!(
            self.causality == Causality::Parameter,
            "tunable() on non-parameter {}",
            self.name
        );
        self.variability = Variability::Tunable;
        self
    }

    /// Make an input or output discrete (piecewise constant between steps).
    pub fn discrete(&mut self) -> &mut Self {
        self.variability = Variability::Discrete;
        self
    }
}

/// The table of a model's variables, in declaration order. Value reference = position + 1 (0 is `time`).
pub struct VarTable<M> {
    pub(crate) vars: Vec<Var<M>>,
}

impl<M> Default for VarTable<M> {
    fn default() -> Self {
        VarTable { vars: Vec::new() }
    }
}

impl<M: 'static> VarTable<M> {
    fn push(&mut self, v: Var<M>) -> &mut Var<M> {
        self.vars.push(v);
        self.vars.last_mut().expect("just pushed")
    }

    /// All variables, `time` excluded; the value reference of `vars()[i]` is `i + 1`.
    pub fn vars(&self) -> &[Var<M>] {
        &self.vars
    }

    /// A Real parameter (fixed, exact). Chain `.start(..)`, `.unit(..)`, `.range(..)`, `.tunable()`.
    pub fn real_parameter(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Real {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
                unit: "",
                min: None,
                max: None,
            },
        })
    }

    /// A continuous Real input. Chain `.start(..)` (required) and `.unit(..)`.
    pub fn real_input(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
                unit: "",
                min: None,
                max: None,
            },
        })
    }

    /// A continuous Real output, calculated by the model.
    pub fn real_output(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: Kind::Real {
                get: Box::new(get),
                set: None,
                start: None,
                unit: "",
                min: None,
                max: None,
            },
        })
    }

    /// An Integer parameter (fixed, exact). Chain `.start_int(..)`, `.int_range(..)`, `.tunable()`.
    pub fn integer_parameter(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
        set: impl Fn(&mut M, i32) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Integer {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
                min: None,
                max: None,
            },
        })
    }

    /// A discrete Integer input. Chain `.start_int(..)`.
    pub fn integer_input(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
        set: impl Fn(&mut M, i32) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Input,
            variability: Variability::Discrete,
            initial: None,
            kind: Kind::Integer {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
                min: None,
                max: None,
            },
        })
    }

    /// A discrete Integer output (counters, phases).
    pub fn integer_output(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Integer {
                get: Box::new(get),
                set: None,
                start: None,
                min: None,
                max: None,
            },
        })
    }

    /// A Boolean parameter (fixed, exact). Chain `.start_bool(..)`, `.tunable()`.
    pub fn boolean_parameter(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
        set: impl Fn(&mut M, bool) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Boolean {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
            },
        })
    }

    /// A discrete Boolean input. Chain `.start_bool(..)`.
    pub fn boolean_input(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
        set: impl Fn(&mut M, bool) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Input,
            variability: Variability::Discrete,
            initial: None,
            kind: Kind::Boolean {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
            },
        })
    }

    /// A discrete Boolean output (flags).
    pub fn boolean_output(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Boolean {
                get: Box::new(get),
                set: None,
                start: None,
            },
        })
    }

    /// A String parameter (fixed, exact). Chain `.start_str(..)`.
    pub fn string_parameter(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> String + Send + Sync + 'static,
        set: impl Fn(&mut M, String) + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Str {
                get: Box::new(get),
                set: Some(Box::new(set)),
                start: None,
            },
        })
    }
}
