//! A loaded system: the SSD checked against the FMUs' model descriptions. [`System::load`] reads
//! the SSD, imports every FMU once per distinct source (with the `fmi` crate), resolves every
//! connection and parameter binding to value references, and refuses anything that would make the
//! run wrong (unknown names, type mismatches, an input driven twice, a connection the wrong way
//! round). A `System` can run many [`crate::Simulation`]s (parameter sweeps load it once).

use std::collections::HashMap;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::schema::fmi2 as schema;
use fmi::traits::FmiImport;

use crate::error::{Error, Result};
use crate::source::Container;
use crate::ssp::{self, ParameterSet};
use crate::value::{Value, VarType};

/// Causality and variability of an FMI 2.0 variable: the `fmi` crate's model-description types.
pub use fmi::schema::fmi2::{Causality, Variability};

/// The effective `initial` attribute (FMI 2.0 default applied when the attribute is absent).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
    /// Not allowed for this causality (inputs, the independent variable).
    None,
}

/// One variable of a model description.
#[derive(Debug, Clone, PartialEq)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub description: String,
    /// The `unit` of a Real or Integer (its own, else its declared type's); "" when none.
    pub unit: String,
    /// The model description's start value, as written there; `None` when it has none.
    pub start: Option<String>,
}

impl VarInfo {
    /// May it be set before `fmi2EnterInitializationMode` (instantiated state)? FMI 2.0: variables
    /// with variability != constant and initial exact or approx; and inputs, which FMPy, fmusim and
    /// libcosim set there too (FMI 2.0 standard, section 4.2.4: the set of functions callable in the
    /// state "instantiated").
    pub fn settable_at_start(&self) -> bool {
        self.variability != Variability::Constant
            && (self.causality == Causality::Input
                || matches!(self.initial, Initial::Exact | Initial::Approx))
    }

    /// May it be set between steps? FMI 2.0: inputs and tunable parameters.
    pub fn settable_while_running(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }

    /// "a parameter (fixed)", "an output": for messages ("x is an output").
    pub fn kind(&self) -> String {
        match self.causality {
            Causality::Parameter => format!("a parameter ({})", self.variability),
            Causality::CalculatedParameter => {
                format!("a calculatedParameter ({})", self.variability)
            }
            Causality::Input => "an input".to_string(),
            Causality::Output => "an output".to_string(),
            Causality::Local => "a local variable".to_string(),
            Causality::Independent => "the independent variable".to_string(),
        }
    }
}

/// One imported FMU (shared by every component with the same source).
pub struct Model {
    /// `source` as written in the SSD.
    pub source: String,
    /// Where it was read from, for messages.
    pub label: String,
    pub model_name: String,
    pub guid: String,
    pub vars: Vec<VarInfo>,
    by_name: HashMap<String, usize>,
    /// DefaultExperiment stepSize of the FMU, s.
    pub default_step: Option<f64>,
    /// DefaultExperiment startTime and stopTime of the FMU, s (the defaults of a single-FMU run).
    pub default_start: Option<f64>,
    pub default_stop: Option<f64>,
    pub can_handle_variable_step: bool,
    pub(crate) import: Fmi2Import,
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Model")
            .field("source", &self.source)
            .field("model_name", &self.model_name)
            .field("vars", &self.vars.len())
            .finish()
    }
}

impl Model {
    pub fn var(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }
}

/// A component (FMU instance) of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// Index into [`System::models`].
    pub model: usize,
    /// Line of the `ssd:Component` in the SSD.
    pub line: usize,
}

/// A variable of a component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    pub comp: usize,
    pub var: usize,
}

/// A checked connection from an output to an input.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
    pub ty: VarType,
    /// `ssc:LinearTransformation` (factor, offset): input = factor * output + offset.
    pub linear: Option<(f64, f64)>,
    pub line: usize,
}

/// A value to set before initialization, with where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    pub target: VarRef,
    pub value: Value,
    pub origin: String,
}

/// A loaded, checked system.
#[derive(Debug)]
pub struct System {
    /// The path given to [`System::load`].
    pub path: PathBuf,
    /// How the SSD is named in messages.
    pub ssd_label: String,
    pub name: String,
    pub models: Vec<Model>,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// Parameter bindings of the SSD, in the order they apply (component bindings in document
    /// order, then system bindings); a later value for the same variable wins.
    pub parameters: Vec<Assignment>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// libcosim `osp:FixedStepAlgorithm baseStepSize`, s.
    pub base_step_size: Option<f64>,
    /// The SSD's recommended Gauss-Seidel stepping order (annotation
    /// [`ssp::STEPPING_ORDER_ANNOTATION`]): component indices, every component once. The default of
    /// a run without `--order`.
    pub stepping_order: Option<Vec<usize>>,
    /// Things that do not stop the run but that the user should know (printed by the CLI).
    pub warnings: Vec<String>,
    /// Loaded from a single `.fmu` ([`System::load`]): one instance, and variables are named
    /// without the instance prefix (as FMPy and the FMI Cross-Check files name them).
    pub single_fmu: bool,
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// " (did you mean 'x'?)" for the closest candidate, if it is close.
fn suggestion<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let best = candidates
        .map(|c| (levenshtein(name, c), c))
        .min_by_key(|(d, _)| *d);
    match best {
        Some((d, c)) if d <= 2.max(name.len() / 4) => format!(" (did you mean '{c}'?)"),
        _ => String::new(),
    }
}

fn convert_var(sv: &schema::ScalarVariable) -> VarInfo {
    let ty = match &sv.elem {
        schema::ScalarVariableElement::Real(_) => VarType::Real,
        schema::ScalarVariableElement::Integer(_) => VarType::Integer,
        schema::ScalarVariableElement::Boolean(_) => VarType::Boolean,
        schema::ScalarVariableElement::String => VarType::String,
        // FMI 2.0 section 2.2.7: an Enumeration's values are the integers of its type's items, read
        // and written with fmi2GetInteger/fmi2SetInteger.
        schema::ScalarVariableElement::Enumeration => VarType::Integer,
    };
    let causality = sv.causality.clone();
    let variability = sv.variability.unwrap_or_default();
    // FMI 2.0 table of defaults for `initial`.
    let initial = match &sv.initial {
        Some(schema::Initial::Exact) => Initial::Exact,
        Some(schema::Initial::Approx) => Initial::Approx,
        Some(schema::Initial::Calculated) => Initial::Calculated,
        None => match (&causality, variability) {
            (Causality::Input | Causality::Independent, _) => Initial::None,
            (Causality::Parameter, _) => Initial::Exact,
            (_, Variability::Constant) => Initial::Exact,
            _ => Initial::Calculated,
        },
    };
    let start = match &sv.elem {
        schema::ScalarVariableElement::Real(r) => r.start.map(|x| x.to_string()),
        schema::ScalarVariableElement::Integer(i) => i.start.map(|x| x.to_string()),
        schema::ScalarVariableElement::Boolean(b) => b.start.map(|x| x.to_string()),
        _ => None,
    };
    VarInfo {
        name: sv.name.clone(),
        vr: sv.value_reference,
        ty,
        causality,
        variability,
        initial,
        description: sv.description.clone().unwrap_or_default(),
        unit: String::new(),
        start,
    }
}

/// The `unit` of every Real and Integer variable of the FMU's modelDescription.xml by name (the
/// `fmi` crate's schema does not read it): the variable's own, else that of its declared type. An
/// FMU whose description cannot be read here gives none (its import reports the problem). Read from
/// the folder the import extracted, not inflated a second time.
fn variable_units(dir: &Path) -> HashMap<String, String> {
    let mut units = HashMap::new();
    let Ok(text) = std::fs::read_to_string(dir.join("modelDescription.xml")) else {
        return units;
    };
    let Ok(root) = crate::xml::parse(&text, "modelDescription.xml") else {
        return units;
    };
    let typed = |e: &crate::xml::Element| {
        e.children
            .iter()
            .find(|c| c.local == "Real" || c.local == "Integer")
            .map(|c| {
                (
                    c.attr("unit").map(str::to_string),
                    c.attr("declaredType").map(str::to_string),
                )
            })
    };
    let mut type_units = HashMap::new();
    if let Some(td) = root.child("TypeDefinitions") {
        for t in td.children_named("SimpleType") {
            if let (Some(name), Some((Some(u), _))) = (t.attr("name"), typed(t)) {
                type_units.insert(name.to_string(), u);
            }
        }
    }
    if let Some(mv) = root.child("ModelVariables") {
        for v in mv.children_named("ScalarVariable") {
            let (Some(name), Some((unit, declared))) = (v.attr("name"), typed(v)) else {
                continue;
            };
            let unit = unit.or_else(|| declared.and_then(|d| type_units.get(&d).cloned()));
            if let Some(u) = unit {
                units.insert(name.to_string(), u);
            }
        }
    }
    units
}

/// The FMU's linux64 library checked before anything maps it ([`crate::elf::problem`]), read from
/// the folder the import extracted (`dir`); the archive only names the platforms when it is missing.
fn check_library(fmu: &[u8], dir: &Path, model_identifier: &str, label: &str) -> Result<()> {
    let entry = format!("binaries/linux64/{model_identifier}.so");
    let path = dir.join(&entry);
    if !path.is_file() {
        let zip = zip::ZipArchive::new(Cursor::new(fmu)).map_err(|e| {
            Error::fmu(format!(
                "the FMU {label} is not a readable zip archive: {e}"
            ))
        })?;
        let mut platforms: Vec<String> = zip
            .file_names()
            .filter_map(|n| n.strip_prefix("binaries/")?.split('/').next())
            .filter(|p| !p.is_empty())
            .map(str::to_string)
            .collect();
        platforms.sort();
        platforms.dedup();
        return Err(Error::fmu(format!(
            "the FMU {label} has no {entry} (binaries for: {})",
            if platforms.is_empty() {
                "none".to_string()
            } else {
                platforms.join(", ")
            }
        )));
    }
    let so = std::fs::read(&path)
        .map_err(|e| Error::fmu(format!("the FMU {label}: cannot read {entry}: {e}")))?;
    match crate::elf::problem(&so) {
        Some(why) => Err(Error::fmu(format!(
            "the FMU {label}: {entry} cannot be loaded: {why}"
        ))),
        None => Ok(()),
    }
}

fn import_model(source: &str, label: String, bytes: Vec<u8>) -> Result<Model> {
    let import: Fmi2Import = fmi::import::new(Cursor::new(&bytes[..]))
        .map_err(|e| Error::fmu(format!("cannot import the FMU {label}: {e}")))?;
    let units = variable_units(import.archive_path());
    let md = import.model_description();
    let Some(cs) = md.co_simulation.as_ref() else {
        return Err(Error::fmu(format!(
            "the FMU {label} has no CoSimulation interface (landing-master runs FMI 2.0 CS FMUs)"
        )));
    };
    let can_handle_variable_step = cs.can_handle_variable_communication_step_size == Some(true);
    if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        check_library(&bytes, import.archive_path(), &cs.model_identifier, &label)?;
    }
    let mut vars = Vec::new();
    let mut by_name = HashMap::new();
    for sv in &md.model_variables.variables {
        let mut v = convert_var(sv);
        v.unit = units.get(&v.name).cloned().unwrap_or_default();
        by_name.insert(v.name.clone(), vars.len());
        vars.push(v);
    }
    Ok(Model {
        source: source.to_string(),
        label,
        model_name: md.model_name.clone(),
        guid: md.guid.clone(),
        vars,
        by_name,
        default_step: md.default_experiment.as_ref().and_then(|d| d.step_size),
        default_start: md.default_experiment.as_ref().and_then(|d| d.start_time),
        default_stop: md.default_experiment.as_ref().and_then(|d| d.stop_time),
        can_handle_variable_step,
        import,
    })
}

impl System {
    /// Load a system: a `.ssp` zip, a folder containing `SystemStructure.ssd`, or an `.ssd` file.
    ///
    /// A single `.fmu` is a system of one instance, named after the FMU's `modelName` (or `model`
    /// when that name contains a `.`), without connections: its variables are named without the
    /// instance prefix (`h`, and `Aircraft.h` also resolves), its DefaultExperiment gives the
    /// start and stop time, and unconnected inputs keep their start values unless an input file
    /// drives them ([`crate::Options::input_file`]).
    pub fn load(path: impl AsRef<Path>) -> Result<System> {
        let path = path.as_ref();
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
            && path.is_file()
        {
            return System::load_fmu(path);
        }
        let mut container = Container::open(path)?;
        let ssd_label = container.ssd_label();
        let text = container.read_ssd()?;
        let ssd = ssp::parse_ssd(&text, &ssd_label)?;
        let mut warnings = Vec::new();

        // Components and their FMUs (one import per distinct source).
        let mut models: Vec<Model> = Vec::new();
        let mut model_of_source: HashMap<String, usize> = HashMap::new();
        let mut components: Vec<Component> = Vec::new();
        for c in &ssd.components {
            if c.name.is_empty() || c.name.contains('.') {
                return Err(Error::system(format!(
                    "{ssd_label} line {}: component name '{}' must be non-empty and must not contain \
                     '.' (names are written instance.variable)",
                    c.line, c.name
                )));
            }
            if components.iter().any(|x| x.name == c.name) {
                return Err(Error::system(format!(
                    "{ssd_label} line {}: a second component named '{}'",
                    c.line, c.name
                )));
            }
            let key = crate::source::normalize(&c.source).unwrap_or_else(|| c.source.clone());
            let model = match model_of_source.get(&key) {
                Some(&m) => m,
                None => {
                    let (label, bytes) = container.read(&c.source).map_err(|e| {
                        e.context(format!(
                            "{ssd_label} line {}: the FMU of component '{}' (source=\"{}\")",
                            c.line, c.name, c.source
                        ))
                    })?;
                    let m = import_model(&c.source, label, bytes).map_err(|e| {
                        e.context(format!(
                            "{ssd_label} line {}: component '{}'",
                            c.line, c.name
                        ))
                    })?;
                    models.push(m);
                    model_of_source.insert(key, models.len() - 1);
                    models.len() - 1
                }
            };
            if let Some(h) = c.step_size_hint {
                warnings.push(format!(
                    "component '{}': osp:StepSizeHint {h} s is ignored; every FMU runs at the base step",
                    c.name
                ));
            }
            components.push(Component {
                name: c.name.clone(),
                model,
                line: c.line,
            });
        }

        let mut sys = System {
            path: path.to_path_buf(),
            ssd_label: ssd_label.clone(),
            name: if ssd.name.is_empty() {
                ssd.system_name.clone()
            } else {
                ssd.name.clone()
            },
            models,
            components,
            connections: Vec::new(),
            parameters: Vec::new(),
            start_time: ssd.start_time,
            stop_time: ssd.stop_time,
            base_step_size: ssd.base_step_size,
            stepping_order: None,
            warnings,
            single_fmu: false,
        };
        if let Some(so) = &ssd.stepping_order {
            let order = sys.instance_order(&so.names).map_err(|e| {
                Error::system(format!(
                    "{ssd_label} line {}: stepping-order annotation ({}): {e}",
                    so.line,
                    ssp::STEPPING_ORDER_ANNOTATION
                ))
            })?;
            sys.stepping_order = Some(order);
        }

        // Declared connectors must exist in the FMU and agree with it.
        for (ci, c) in ssd.components.iter().enumerate() {
            for k in &c.connectors {
                let at = format!("{ssd_label} line {}", k.line);
                let r = sys.resolve_in(ci, &k.name, &at)?;
                let v = sys.var(r);
                let kind_ok = match k.kind.as_str() {
                    "input" => v.causality == Causality::Input,
                    "output" => v.causality == Causality::Output,
                    "inout" => matches!(v.causality, Causality::Input | Causality::Output),
                    "parameter" => v.causality == Causality::Parameter,
                    "calculatedParameter" => v.causality == Causality::CalculatedParameter,
                    _ => {
                        return Err(Error::system(format!(
                            "{at}: connector {}.{} has an unknown kind '{}'",
                            c.name, k.name, k.kind
                        )));
                    }
                };
                if !kind_ok {
                    return Err(Error::system(format!(
                        "{at}: connector {}.{} is declared kind=\"{}\", but the FMU variable is {}",
                        c.name,
                        k.name,
                        k.kind,
                        v.kind()
                    )));
                }
                match &k.ty {
                    Some(Ok(t)) if *t != v.ty => {
                        return Err(Error::system(format!(
                            "{at}: type mismatch: connector {}.{} is declared {t}, but the FMU variable is {}",
                            c.name, k.name, v.ty
                        )));
                    }
                    _ => {}
                }
            }
        }

        // Connections.
        let mut driven: HashMap<VarRef, usize> = HashMap::new();
        for c in &ssd.connections {
            let at = format!("{ssd_label} line {}", c.line);
            let label = format!(
                "connection {}.{} -> {}.{}",
                c.start_element, c.start_connector, c.end_element, c.end_connector
            );
            let ctx = format!("{at}: {label}");
            let from = sys
                .resolve_parts(&c.start_element, &c.start_connector)
                .map_err(|e| e.context(&ctx))?;
            let to = sys
                .resolve_parts(&c.end_element, &c.end_connector)
                .map_err(|e| e.context(&ctx))?;
            let (fv, tv) = (sys.var(from).clone(), sys.var(to).clone());
            if fv.causality != Causality::Output {
                return Err(Error::system(format!(
                    "{ctx}: the start {}.{} is {}; a connection goes from an output to an input",
                    c.start_element,
                    c.start_connector,
                    fv.kind()
                )));
            }
            if tv.causality != Causality::Input {
                return Err(Error::system(format!(
                    "{ctx}: the end {}.{} is {}; a connection goes from an output to an input",
                    c.end_element,
                    c.end_connector,
                    tv.kind()
                )));
            }
            if fv.ty != tv.ty {
                return Err(Error::system(format!(
                    "{ctx}: type mismatch: {} output {}.{} to {} input {}.{}",
                    fv.ty,
                    c.start_element,
                    c.start_connector,
                    tv.ty,
                    c.end_element,
                    c.end_connector
                )));
            }
            if c.linear.is_some() && fv.ty != VarType::Real {
                return Err(Error::system(format!(
                    "{ctx}: a LinearTransformation needs Real connectors, not {}",
                    fv.ty
                )));
            }
            for (comp, name) in [
                (&c.start_element, &c.start_connector),
                (&c.end_element, &c.end_connector),
            ] {
                let ci = sys.component_index(comp).unwrap_or(0);
                let declared = ssd.components[ci]
                    .connectors
                    .iter()
                    .find(|k| &k.name == name);
                match declared {
                    None => sys.warnings.push(format!(
                        "{at}: connector {comp}.{name} is not declared in the SSD's ssd:Connectors \
                         (libcosim and FMPy need it declared)"
                    )),
                    Some(k) => {
                        if let Some(Err(t)) = &k.ty {
                            return Err(Error::system(format!(
                                "{ctx}: connector {comp}.{name} has type {t}, which is not supported"
                            )));
                        }
                    }
                }
            }
            if let Some(&prev) = driven.get(&to) {
                let p = &sys.connections[prev];
                return Err(Error::system(format!(
                    "{ctx}: the input {}.{} is already driven by {} ({ssd_label} line {}); an input \
                     takes one connection",
                    c.end_element,
                    c.end_connector,
                    sys.name_of(p.from),
                    p.line
                )));
            }
            driven.insert(to, sys.connections.len());
            sys.connections.push(Connection {
                from,
                to,
                ty: fv.ty,
                linear: c.linear,
                line: c.line,
            });
        }

        // Parameter bindings: component bindings in document order, then the system's.
        let mut params = Vec::new();
        for (ci, c) in ssd.components.iter().enumerate() {
            for b in &c.bindings {
                let set = sys.binding_set(&mut container, b, &ssd_label)?;
                for p in &set.parameters {
                    let name = format!("{}{}", b.prefix, p.name);
                    let at = format!(
                        "{} line {} (parameter set of '{}')",
                        set.origin, p.line, c.name
                    );
                    let target = sys.resolve_in(ci, &name, &at)?;
                    params.push(sys.assignment(target, p.value.clone(), at)?);
                }
            }
        }
        for b in &ssd.system_bindings {
            let set = sys.binding_set(&mut container, b, &ssd_label)?;
            params.extend(sys.assignments_from_set(&set, &b.prefix)?);
        }
        sys.parameters = params;
        Ok(sys)
    }

    /// [`System::load`] of a single `.fmu`.
    fn load_fmu(path: &Path) -> Result<System> {
        let label = path.display().to_string();
        let bytes =
            std::fs::read(path).map_err(|e| Error::io(format!("cannot read {label}"), &e))?;
        let source = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| label.clone());
        let model = import_model(&source, label.clone(), bytes)?;
        let name = if model.model_name.is_empty() || model.model_name.contains('.') {
            "model".to_string()
        } else {
            model.model_name.clone()
        };
        Ok(System {
            path: path.to_path_buf(),
            ssd_label: label,
            name: name.clone(),
            start_time: model.default_start,
            stop_time: model.default_stop,
            models: vec![model],
            components: vec![Component {
                name,
                model: 0,
                line: 0,
            }],
            connections: Vec::new(),
            parameters: Vec::new(),
            base_step_size: None,
            stepping_order: None,
            warnings: Vec::new(),
            single_fmu: true,
        })
    }

    fn binding_set(
        &self,
        container: &mut Container,
        b: &ssp::SsdBinding,
        ssd_label: &str,
    ) -> Result<ParameterSet> {
        match (&b.inline, &b.source) {
            (Some(set), _) => Ok(set.clone()),
            (None, Some(src)) => {
                let (label, bytes) = container.read(src).map_err(|e| {
                    e.context(format!(
                        "{ssd_label} line {}: the parameter set source=\"{src}\"",
                        b.line
                    ))
                })?;
                let text = String::from_utf8(bytes).map_err(|_| {
                    Error::syntax(format!("{label}: malformed XML: the file is not UTF-8"))
                })?;
                ssp::parse_ssv(&text, &label)
            }
            (None, None) => Ok(ParameterSet {
                name: None,
                parameters: Vec::new(),
                origin: format!("{ssd_label} line {}", b.line),
            }),
        }
    }

    /// Read an `.ssv` file whose names are `instance.variable` (`--ssv`).
    pub fn load_ssv(&self, path: impl AsRef<Path>) -> Result<Vec<Assignment>> {
        let path = path.as_ref();
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::io(format!("cannot read the parameter set {label}"), &e))?;
        let set = ssp::parse_ssv(&text, &label)?;
        self.assignments_from_set(&set, "")
    }

    /// Resolve a parameter set whose names are `prefix + instance.variable`.
    pub fn assignments_from_set(
        &self,
        set: &ParameterSet,
        prefix: &str,
    ) -> Result<Vec<Assignment>> {
        let mut out = Vec::new();
        for p in &set.parameters {
            let name = format!("{prefix}{}", p.name);
            let at = format!("{} line {}", set.origin, p.line);
            let target = self.resolve(&name).map_err(|e| e.context(&at))?;
            out.push(self.assignment(target, p.value.clone(), at)?);
        }
        Ok(out)
    }

    /// Check that a value may be set on `target` before initialization and convert it to its type.
    pub fn assignment(&self, target: VarRef, value: Value, origin: String) -> Result<Assignment> {
        let v = self.var(target);
        let name = self.name_of(target);
        let value = value.coerce(v.ty, &name).map_err(|e| e.context(&origin))?;
        if !v.settable_at_start() {
            return Err(Error::system(format!(
                "{origin}: {name} is {} and cannot be set (only parameters, inputs and \
                 variables with initial exact or approx can)",
                v.kind()
            )));
        }
        if let Some(c) = self.connections.iter().find(|c| c.to == target) {
            return Err(Error::system(format!(
                "{origin}: {name} is driven by the connection from {} (SSD line {}); a value set \
                 here would be overwritten (use a scenario override to change a driven input)",
                self.name_of(c.from),
                c.line
            )));
        }
        Ok(Assignment {
            target,
            value,
            origin,
        })
    }

    /// A stepping order given by instance names (`--order`, the SSD's annotation): the component
    /// indices, or what is wrong (an unknown name, a name given twice, an instance left out).
    pub fn instance_order(&self, names: &[String]) -> std::result::Result<Vec<usize>, String> {
        let all = || {
            self.components
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut idx = Vec::with_capacity(names.len());
        for name in names {
            let i = self.component_index(name).ok_or_else(|| {
                format!(
                    "unknown instance '{name}'{} (instances: {})",
                    suggestion(name, self.components.iter().map(|c| c.name.as_str())),
                    all()
                )
            })?;
            if idx.contains(&i) {
                return Err(format!("instance '{name}' is listed twice"));
            }
            idx.push(i);
        }
        if idx.len() != self.components.len() {
            let missing: Vec<&str> = (0..self.components.len())
                .filter(|i| !idx.contains(i))
                .map(|i| self.components[i].name.as_str())
                .collect();
            return Err(format!(
                "{} of the {} instances listed, missing: {}; list every instance exactly once",
                idx.len(),
                self.components.len(),
                missing.join(", ")
            ));
        }
        Ok(idx)
    }

    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    pub fn model_of(&self, comp: usize) -> &Model {
        &self.models[self.components[comp].model]
    }

    pub fn var(&self, r: VarRef) -> &VarInfo {
        &self.model_of(r.comp).vars[r.var]
    }

    /// `instance.variable` (the variable's name alone in a single-FMU system).
    pub fn name_of(&self, r: VarRef) -> String {
        if self.single_fmu {
            return self.var(r).name.clone();
        }
        format!("{}.{}", self.components[r.comp].name, self.var(r).name)
    }

    /// Resolve `instance.variable` (split at the first `.`: instance names contain none). In a
    /// single-FMU system the variable's own name (which may contain dots) is tried first, then
    /// `instance.variable`.
    pub fn resolve(&self, full: &str) -> Result<VarRef> {
        let full = full.trim();
        if self.single_fmu {
            if let Some(v) = self.models[0].var(full) {
                return Ok(VarRef { comp: 0, var: v });
            }
            let prefix = format!("{}.", self.components[0].name);
            return match full.strip_prefix(&prefix) {
                Some(var) => self.resolve_in(0, var, ""),
                None => self.resolve_in(0, full, ""),
            };
        }
        let Some((inst, var)) = full.split_once('.') else {
            return Err(Error::system(format!(
                "'{full}' is not of the form instance.variable"
            )));
        };
        self.resolve_parts(inst, var)
    }

    /// Resolve an instance and a variable name.
    pub fn resolve_parts(&self, inst: &str, var: &str) -> Result<VarRef> {
        let Some(comp) = self.component_index(inst) else {
            let names: Vec<&str> = self.components.iter().map(|c| c.name.as_str()).collect();
            return Err(Error::system(format!(
                "unknown instance '{inst}'{} (instances: {})",
                suggestion(inst, names.iter().copied()),
                names.join(", ")
            )));
        };
        self.resolve_in(comp, var, "")
    }

    fn resolve_in(&self, comp: usize, var: &str, at: &str) -> Result<VarRef> {
        let m = self.model_of(comp);
        match m.var(var) {
            Some(v) => Ok(VarRef { comp, var: v }),
            None => {
                let msg = format!(
                    "instance '{}' ({}) has no variable '{var}'{}",
                    self.components[comp].name,
                    m.model_name,
                    suggestion(var, m.vars.iter().map(|v| v.name.as_str()))
                );
                Err(if at.is_empty() {
                    Error::system(msg)
                } else {
                    Error::system(format!("{at}: {msg}"))
                })
            }
        }
    }

    /// The connection that drives an input, if any.
    pub fn driver_of(&self, input: VarRef) -> Option<&Connection> {
        self.connections.iter().find(|c| c.to == input)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestion_finds_close_names() {
        let names = ["delay", "send_period", "max_delay"];
        assert_eq!(
            suggestion("dealy", names.iter().copied()),
            " (did you mean 'delay'?)"
        );
        assert_eq!(suggestion("zzzzzzzz", names.iter().copied()), "");
    }

    #[test]
    fn default_initial_follows_fmi2_table() {
        let mk = |c, v| schema::ScalarVariable {
            name: "x".into(),
            value_reference: 1,
            causality: c,
            variability: v,
            ..Default::default()
        };
        let p = convert_var(&mk(
            schema::Causality::Parameter,
            Some(schema::Variability::Fixed),
        ));
        assert_eq!(p.initial, Initial::Exact);
        assert!(p.settable_at_start());
        assert!(!p.settable_while_running());
        let t = convert_var(&mk(
            schema::Causality::Parameter,
            Some(schema::Variability::Tunable),
        ));
        assert!(t.settable_while_running());
        let o = convert_var(&mk(schema::Causality::Output, None));
        assert_eq!(o.initial, Initial::Calculated);
        assert!(!o.settable_at_start());
        let i = convert_var(&mk(schema::Causality::Input, None));
        assert_eq!(i.initial, Initial::None);
        assert!(i.settable_at_start() && i.settable_while_running());
        let c = convert_var(&mk(
            schema::Causality::CalculatedParameter,
            Some(schema::Variability::Fixed),
        ));
        assert!(!c.settable_at_start());
    }

    #[test]
    fn an_enumeration_is_an_integer_variable() {
        let e = convert_var(&schema::ScalarVariable {
            name: "mode".into(),
            value_reference: 7,
            causality: schema::Causality::Parameter,
            variability: Some(schema::Variability::Fixed),
            elem: schema::ScalarVariableElement::Enumeration,
            ..Default::default()
        });
        assert_eq!(e.ty, VarType::Integer);
        assert_eq!((e.name.as_str(), e.vr), ("mode", 7));
        assert!(e.settable_at_start());
    }
}
