//! Helpers of the conformance suite: the one list of packaged FMUs (`fmus/fmus.txt`), loading them
//! with the `fmi` crate, capturing what they log, and driving a generic run from the model
//! description alone (so that a new FMU is covered by adding one line to the list).

use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement, Variability};
use fmi::traits::FmiImport;

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ is inside the workspace")
        .to_path_buf()
}

/// The master binary of this build profile (`target/<profile>/landing-master`, built with the
/// workspace), or `$LANDING_MASTER`; for the tests that run the landing as a user does.
pub fn master() -> PathBuf {
    if let Some(p) = std::env::var_os("LANDING_MASTER") {
        return PathBuf::from(p);
    }
    let exe = std::env::current_exe().expect("the test binary's path");
    let p = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>")
        .join("landing-master");
    assert!(
        p.is_file(),
        "{} is missing: cargo build -p landing-master",
        p.display()
    );
    p
}

/// `(modelIdentifier, crate)` of every FMU in `fmus/fmus.txt`.
pub fn fmu_list() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root().join("fmus/fmus.txt")).expect("fmus/fmus.txt");
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut it = l.split_whitespace();
            (
                it.next().expect("id").to_string(),
                it.next().expect("crate").to_string(),
            )
        })
        .collect()
}

/// Path of a packaged FMU: `fmus/<id>.fmu`, or `$CONFORMANCE_FMUS/<id>.fmu` (scripts/asan points it
/// at the AddressSanitizer builds); panics with the command to run when it is missing.
pub fn fmu_path(id: &str) -> PathBuf {
    let dir = std::env::var_os("CONFORMANCE_FMUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("fmus"));
    let p = dir.join(format!("{id}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run scripts/package first (scripts/test does)",
        p.display()
    );
    p
}

/// Messages the FMUs logged through the fmi crate's logger: (instance name, message).
static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if r.module_path() == Some("logger") {
            LOG.lock()
                .unwrap_or_else(|e| e.into_inner())
                .push((r.target().to_string(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}

static INIT: Once = Once::new();

/// Install the capturing logger (once per test binary).
pub fn capture_logs() {
    INIT.call_once(|| {
        log::set_boxed_logger(Box::new(Capture)).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance called `name`.
pub fn logs_of(name: &str) -> Vec<String> {
    LOG.lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .filter(|(n, _)| n == name)
        .map(|(_, m)| m.clone())
        .collect()
}

/// Did instance `name` log a message containing `needle`?
pub fn logged(name: &str, needle: &str) -> bool {
    logs_of(name).iter().any(|m| m.contains(needle))
}

/// A loaded FMU and what the generic tests need to know about its variables.
pub struct Fmu {
    pub id: String,
    pub import: Fmi2Import,
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// Real inputs with their start values.
    pub real_inputs: Vec<(u32, String, f64)>,
    /// Every Real variable (time included) to read back.
    pub reals: Vec<(u32, String)>,
    /// A fixed Real parameter, if any.
    pub fixed_real_parameter: Option<(u32, String, f64)>,
}

impl Fmu {
    pub fn load(id: &str) -> Fmu {
        let import: Fmi2Import = fmi::import::from_path(fmu_path(id))
            .unwrap_or_else(|e| panic!("fmi crate cannot load {id}.fmu: {e}"));
        let md = import.model_description();
        let de = md.default_experiment.as_ref().expect("DefaultExperiment");
        let (start, stop) = (de.start_time(), de.stop_time());
        let step = de.step_size().expect("stepSize");
        let mut real_inputs = Vec::new();
        let mut reals = Vec::new();
        let mut fixed_real_parameter = None;
        for v in md.get_model_variables() {
            if let ScalarVariableElement::Real(r) = &v.elem {
                reals.push((v.value_reference, v.name.clone()));
                if v.causality == Causality::Input {
                    real_inputs.push((v.value_reference, v.name.clone(), r.start.unwrap_or(0.0)));
                }
                if v.causality == Causality::Parameter
                    && v.variability == Some(Variability::Fixed)
                    && fixed_real_parameter.is_none()
                {
                    fixed_real_parameter =
                        Some((v.value_reference, v.name.clone(), r.start.unwrap_or(0.0)));
                }
            }
        }
        Fmu {
            id: id.to_string(),
            import,
            start,
            stop,
            step,
            real_inputs,
            reals,
            fixed_real_parameter,
        }
    }

    /// A new co-simulation instance.
    pub fn instantiate(&self, name: &str) -> InstanceCS {
        self.import
            .instantiate_cs(name, false, true)
            .unwrap_or_else(|e| panic!("{}: instantiate {name}: {e}", self.id))
    }

    /// Instantiate and initialize at the default start time, with the default stop time defined.
    pub fn ready(&self, name: &str) -> InstanceCS {
        let mut inst = self.instantiate(name);
        Common::setup_experiment(&mut inst, None, self.start, Some(self.stop)).expect("setup");
        Common::enter_initialization_mode(&mut inst).expect("enter init");
        Common::exit_initialization_mode(&mut inst).expect("exit init");
        inst
    }

    /// The deterministic input pattern of the generic runs: each Real input wobbles by a small
    /// amount around its start value, so that the run exercises the model without leaving its envelope.
    pub fn inputs_at(&self, k: usize) -> Vec<f64> {
        self.real_inputs
            .iter()
            .enumerate()
            .map(|(j, (_, _, s))| s + 0.05 * ((k as f64) * 0.05 + j as f64).sin())
            .collect()
    }

    /// Run `n` steps from step index `from` (set inputs, step, read every Real) and return the readings.
    pub fn run(&self, inst: &mut InstanceCS, from: usize, n: usize) -> Vec<Vec<f64>> {
        let in_vrs: Vec<u32> = self.real_inputs.iter().map(|(vr, _, _)| *vr).collect();
        let out_vrs: Vec<u32> = self.reals.iter().map(|(vr, _)| *vr).collect();
        let mut rows = Vec::with_capacity(n);
        for k in from..from + n {
            let t = self.start + k as f64 * self.step;
            Common::set_real(inst, &in_vrs, &self.inputs_at(k)).expect("set inputs");
            inst.do_step(t, self.step, true)
                .unwrap_or_else(|e| panic!("{}: doStep at {t}: {e:?}", self.id));
            let mut v = vec![0.0; out_vrs.len()];
            Common::get_real(inst, &out_vrs, &mut v).expect("get reals");
            rows.push(v);
        }
        rows
    }
}

/// Rows as bit patterns, for bitwise comparisons.
pub fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

/// Extract one entry of a zip file.
pub fn zip_entry(path: &Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let f = std::fs::File::open(path).expect("open zip");
    let mut z = zip::ZipArchive::new(f).expect("zip");
    let mut e = z
        .by_name(name)
        .unwrap_or_else(|_| panic!("{name} in {}", path.display()));
    let mut buf = Vec::new();
    e.read_to_end(&mut buf).expect("read entry");
    buf
}

/// The 34 functions an FMI 2.0 Co-Simulation FMU exports.
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
