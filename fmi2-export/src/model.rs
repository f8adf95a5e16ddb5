//! What a model provides: its equations (the [`Model`] trait) and one table of its variables
//! ([`VarTable`]). Everything FMI-specific (states, C ABI, XML, packaging) lives elsewhere in this crate.

use serde::{Serialize, de::DeserializeOwned};

/// Static facts about a model that end up in `modelDescription.xml`.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (a C identifier): the library is
    /// `binaries/<platform>/<name>.<ext>` (`binaries/linux64/<name>.so` on Linux).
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
/// `Self::default()` is the only place where start values live: the variable table reads the start
/// value of every parameter and input from a default instance through the variable's getter (the
/// model description's `start`), and the layer builds an instance as `Self::default()`.
pub trait Model:
    std::fmt::Debug + Default + Clone + Send + Serialize + DeserializeOwned + 'static
{
    /// Name, description and default experiment.
    const INFO: ModelInfo;

    /// Declare every FMU variable once: name, causality, variability, unit, range, description, and
    /// how to read and write it (the start value is the default instance's). Value references follow
    /// declaration order (`time` is 0).
    fn variables(t: &mut VarTable<Self>);

    /// Validate parameters and compute the initial state and outputs. Called by
    /// `fmi2ExitInitializationMode` with the experiment's start time. An error names the parameter.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;

    /// Largest internal step, s. Each communication step `h` is split into `ceil(h / max_step)` equal
    /// sub-steps. Event-driven models return `f64::INFINITY` (one call per communication step).
    fn max_step(&self) -> f64;

    /// Events the model handles inside one communication step of length `h` besides its sub-steps
    /// (the channel's packets), counted with the sub-steps against the layer's bound on the work of
    /// one `fmi2DoStep` ([`crate::MAX_STEP_WORK`]). Default: none.
    fn events_in_step(&self, _h: f64) -> f64 {
        0.0
    }

    /// Called once at the start of every communication step `[t, t + h]`, before its sub-steps, with
    /// the inputs of time `t` in place. Default: nothing to do.
    fn begin_step(&mut self, _t: f64, _h: f64) {}

    /// Advance from `t` to `t + dt` with the inputs held constant.
    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError>;

    /// Called once after the sub-steps of a communication step that all continued, at its end time
    /// `t`, before the outputs are read (a model that samples its outputs less often than it steps
    /// brings them to the present instant here). Default: nothing to do.
    fn end_step(&mut self, _t: f64) {}

    /// A warning of the communication step just completed (an input the model ignored, say), taken
    /// by the layer after `end_step`: `fmi2DoStep` logs it and returns `fmi2Warning`; the step's
    /// results stand. Default: none.
    fn take_warning(&mut self) -> Option<String> {
        None
    }

    /// The invariants of an initialized model that the variable table cannot state (relations of
    /// parameters, internal states), checked when a serialized state is restored. The layer has
    /// already checked every table value (finite, in range). Default: none.
    fn check_state(&self) -> Result<(), String> {
        Ok(())
    }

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
        /// Display unit (FMI 2.0 section 2.2.2), one of the unit's `DisplayUnit`s; empty: the
        /// unit's default (`deg` for `rad`, `deg/s` for `rad/s`, `deg/s2` for `rad/s2`, else the
        /// unit itself).
        display_unit: &'static str,
        min: Option<f64>,
        max: Option<f64>,
        /// Declared with [`Var::positive`]: a parameter value must be > 0 (FMI's `min` is inclusive,
        /// so this is a rule of its own, not written to the model description).
        positive: bool,
    },
    Integer {
        get: Getter<M, i32>,
        set: Option<Setter<M, i32>>,
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
        /// Declared with [`Var::enumeration`]: a mode selector, an FMI `Enumeration` of this type
        /// (still read and written with fmi2Get/SetInteger).
        enumeration: Option<&'static Enumeration>,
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

/// A value type of FMU variables: builds the variable's [`Kind`] from its accessors.
pub trait VarValue: Sized + 'static {
    /// Variability of an input or output of this type: continuous for Real, discrete otherwise.
    const VARIABILITY: Variability;
    fn kind<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Kind<M>;
}

impl VarValue for f64 {
    const VARIABILITY: Variability = Variability::Continuous;
    fn kind<M>(get: Getter<M, f64>, set: Option<Setter<M, f64>>) -> Kind<M> {
        Kind::Real {
            get,
            set,
            start: None,
            unit: "",
            display_unit: "",
            min: None,
            max: None,
            positive: false,
        }
    }
}

impl VarValue for i32 {
    const VARIABILITY: Variability = Variability::Discrete;
    fn kind<M>(get: Getter<M, i32>, set: Option<Setter<M, i32>>) -> Kind<M> {
        Kind::Integer {
            get,
            set,
            start: None,
            min: None,
            max: None,
            enumeration: None,
        }
    }
}

impl VarValue for bool {
    const VARIABILITY: Variability = Variability::Discrete;
    fn kind<M>(get: Getter<M, bool>, set: Option<Setter<M, bool>>) -> Kind<M> {
        Kind::Boolean {
            get,
            set,
            start: None,
        }
    }
}

impl VarValue for String {
    const VARIABILITY: Variability = Variability::Discrete;
    fn kind<M>(get: Getter<M, String>, set: Option<Setter<M, String>>) -> Kind<M> {
        Kind::Str {
            get,
            set,
            start: None,
        }
    }
}

/// The accessors of a (nested) field of the model, for [`VarTable::parameter`] and
/// [`VarTable::input`]: `field!(p.tecs.ste_r_tc)` reads `m.p.tecs.ste_r_tc` and writes it.
#[macro_export]
macro_rules! field {
    ($($f:ident).+) => {
        (|m: &_| m.$($f).+, |m: &mut _, v| m.$($f).+ = v)
    };
}

/// An enumeration type of mode selectors (FMI 2.0 `SimpleType` with an `Enumeration`): its items'
/// values are their positions, 0, 1, ...
#[derive(Debug)]
pub struct Enumeration {
    /// The type's name (`declaredType` of its variables).
    pub name: &'static str,
    /// One sentence on what it selects.
    pub description: &'static str,
    /// `(name, description)` of each item; the item's value is its index.
    pub items: &'static [(&'static str, &'static str)],
}

/// One declared FMU variable.
pub struct Var<M> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind<M>,
    /// For an output: the inputs it depends on directly, at the same instant (declared with
    /// [`Var::depends_on`]; none by default: an output that follows only from the state and the
    /// parameters). Written to `ModelStructure/Outputs` (FMI 2.0 section 2.2.8), so that masters see an
    /// algebraic loop only where one exists.
    pub dependencies: &'static [&'static str],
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

    /// Unit of a Real variable (must be declared for every Real: use "1" for dimensionless).
    pub fn unit(&mut self, u: &'static str) -> &mut Self {
        match &mut self.kind {
            Kind::Real { unit, .. } => *unit = u,
            _ => panic!("unit on non-Real variable {}", self.name),
        }
        self
    }

    /// Display unit of a Real variable, one its unit defines (`km/h` for `m/s`, ...): tools show and
    /// accept values in it. Angles get `deg` without asking.
    pub fn display_unit(&mut self, d: &'static str) -> &mut Self {
        match &mut self.kind {
            Kind::Real { display_unit, .. } => *display_unit = d,
            _ => panic!("display_unit on non-Real variable {}", self.name),
        }
        self
    }

    /// The inputs this output depends on directly (direct feedthrough: a change of one of them changes
    /// the output at the same communication point, without a step). Every model crate's feedthrough
    /// test probes each input and checks that the outputs it moves declare it.
    pub fn depends_on(&mut self, inputs: &'static [&'static str]) -> &mut Self {
        assert!(
            self.causality == Causality::Output,
            "depends_on on {}, which is not an output",
            self.name
        );
        self.dependencies = inputs;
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

    /// A Real parameter that must be strictly positive (value > 0; NaN is never positive). FMI's
    /// `min` is inclusive (FMI 2.0 section 2.2.7: the variable value is at least `min`), so
    /// positivity is a rule of its own: setting a value of zero or below is refused like an
    /// out-of-range value, and [`crate::xml::check_table`] refuses a start value that is not above
    /// zero. It combines with `.range(..)`, `.min(..)` and `.max(..)`; the model description is
    /// unchanged by it.
    pub fn positive(&mut self) -> &mut Self {
        match &mut self.kind {
            Kind::Real { positive, .. } => *positive = true,
            _ => panic!("positive on non-Real variable {}", self.name),
        }
        self
    }

    /// Is the variable declared positive ([`Var::positive`])?
    pub fn is_positive(&self) -> bool {
        matches!(self.kind, Kind::Real { positive: true, .. })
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

    /// A mode selector: the Integer variable is of the enumeration type `e` (FMI 2.0 section 2.2.3,
    /// `SimpleType`/`Enumeration`), its items numbered 0, 1, ... in order; the range is that of the
    /// items (a value outside it is refused when set).
    pub fn enumeration(&mut self, e: &'static Enumeration) -> &mut Self {
        match &mut self.kind {
            Kind::Integer {
                min,
                max,
                enumeration,
                ..
            } => {
                *min = Some(0);
                *max = Some(e.items.len() as i32 - 1);
                *enumeration = Some(e);
            }
            _ => panic!("enumeration on non-Integer variable {}", self.name),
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
    /// The default instance the start values are read from (in a Mutex so that the table is `Sync`
    /// for every `Send` model; only the declaring thread touches it).
    defaults: std::sync::Mutex<M>,
}

impl<M: Default> Default for VarTable<M> {
    fn default() -> Self {
        VarTable {
            vars: Vec::new(),
            defaults: std::sync::Mutex::new(M::default()),
        }
    }
}

impl<M: 'static> VarTable<M> {
    /// Add a variable; a parameter or an input gets its start value from the default instance.
    fn push(&mut self, mut v: Var<M>) -> &mut Var<M> {
        if matches!(v.causality, Causality::Parameter | Causality::Input) {
            let d = self.defaults.lock().unwrap_or_else(|e| e.into_inner());
            let d = &*d;
            match &mut v.kind {
                Kind::Real { get, start, .. } => *start = Some(get(d)),
                Kind::Integer { get, start, .. } => *start = Some(get(d)),
                Kind::Boolean { get, start, .. } => *start = Some(get(d)),
                Kind::Str { get, start, .. } => *start = Some(get(d)),
            }
        }
        self.vars.push(v);
        self.vars.last_mut().expect("just pushed")
    }

    /// All variables, `time` excluded; the value reference of `vars()[i]` is `i + 1`.
    pub fn vars(&self) -> &[Var<M>] {
        &self.vars
    }

    /// A parameter (fixed, exact) of type `T` (f64, i32, bool or String), read and written through
    /// `access`: [`crate::field!`] for a field of the model, or a `(getter, setter)` pair of closures.
    /// Its start value is the default instance's. Chain `.unit(..)`, `.range(..)`, `.positive()`,
    /// `.tunable()`.
    pub fn parameter<T: VarValue, G, S>(
        &mut self,
        name: &'static str,
        description: &'static str,
        (get, set): (G, S),
    ) -> &mut Var<M>
    where
        G: Fn(&M) -> T + Send + Sync + 'static,
        S: Fn(&mut M, T) + Send + Sync + 'static,
    {
        self.push(Var {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            dependencies: &[],
            kind: T::kind(Box::new(get), Some(Box::new(set))),
        })
    }

    /// An input of type `T` (continuous for f64, discrete otherwise); start value from the default
    /// instance.
    pub fn input<T: VarValue, G, S>(
        &mut self,
        name: &'static str,
        description: &'static str,
        (get, set): (G, S),
    ) -> &mut Var<M>
    where
        G: Fn(&M) -> T + Send + Sync + 'static,
        S: Fn(&mut M, T) + Send + Sync + 'static,
    {
        self.push(Var {
            name,
            description,
            causality: Causality::Input,
            variability: T::VARIABILITY,
            initial: None,
            dependencies: &[],
            kind: T::kind(Box::new(get), Some(Box::new(set))),
        })
    }

    /// An output of type `T` calculated by the model (continuous for f64, discrete otherwise).
    pub fn output<T: VarValue>(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: impl Fn(&M) -> T + Send + Sync + 'static,
    ) -> &mut Var<M> {
        self.push(Var {
            name,
            description,
            causality: Causality::Output,
            variability: T::VARIABILITY,
            initial: Some(Initial::Calculated),
            dependencies: &[],
            kind: T::kind(Box::new(get), None),
        })
    }
}
