//! A panic inside an FMU entry point is caught, returned as `fmi2Fatal`, logged through the
//! importer's logger with its message and location, and never printed into the host's stderr.
//!
//! A panic of the host program outside an entry point is printed as before. The test runs itself again as a child process (the panicking calls happen there) and looks at
//! the child's stderr, which is what a host application would see.

#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use fmi2_export::ffi::{Fmi2CallbackFunctions, Fmi2CallbackLogger, Fmi2Status};
use fmi2_export::{Model, ModelError, ModelInfo, StepOutcome, VarTable};
use serde::{Deserialize, Serialize};

/// A model whose step panics when its input is negative.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Boom {
    u: f64,
    y: f64,
}

impl Model for Boom {
    const INFO: ModelInfo = ModelInfo {
        name: "Boom",
        description: "Panics in fmi2DoStep when u < 0",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.1,
    };
    fn variables(t: &mut VarTable<Self>) {
        t.input("u", "Input", fmi2_export::field!(u)).unit("1");
        t.output("y", "Output", |m| m.y).unit("1");
    }
    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }
    fn step(&mut self, _t: f64, _dt: f64) -> Result<StepOutcome, ModelError> {
        if self.u < 0.0 {
            panic!("u = {} is negative", self.u);
        }
        self.y = self.u;
        Ok(StepOutcome::Continue)
    }
}

fmi2_export::export_fmu!(Boom);

/// A model whose variable table panics when it is built (in `fmi2Instantiate`).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct BadTable;

impl Model for BadTable {
    const INFO: ModelInfo = ModelInfo {
        name: "BadTable",
        description: "Panics while its variable table is built",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.1,
    };
    fn variables(_t: &mut VarTable<Self>) {
        panic!("no table today");
    }
    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }
    fn step(&mut self, _t: f64, _dt: f64) -> Result<StepOutcome, ModelError> {
        Ok(StepOutcome::Continue)
    }
}

fn bad_meta() -> std::sync::Arc<fmi2_export::Meta<BadTable>> {
    std::sync::Arc::new(fmi2_export::Meta::new())
}

static LOGGED: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// The logger: called by the layer with a pre-formatted message and no variadic arguments.
extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: Fmi2Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the layer passes a NUL-terminated message valid during the call.
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOGGED.lock().unwrap().push(m);
}

const CHILD: &str = "FMI2_EXPORT_PANIC_CHILD";

/// The child: a panicking fmi2DoStep through the C ABI; prints what the logger got to stdout.
fn child() {
    // SAFETY: a function with the logger's five fixed parameters; the layer calls it with exactly
    // those and no variadic arguments (its messages have `%` escaped), which on the C calling
    // conventions of our platforms reads the same registers as the variadic declaration.
    let log: Fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                Fmi2Status,
                *const c_char,
                *const c_char,
                ...
            ),
        >(logger)
    });
    let cb = Fmi2CallbackFunctions {
        logger: log,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("boom").unwrap();
    let guid = CString::new(__fmi2_meta().guid.clone()).unwrap();
    // SAFETY: the FMI 2.0 calling sequence with valid arguments.
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        let vr = [1u32];
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 1, [-1.0].as_ptr()), 0);
        let status = fmi2DoStep(c, 0.0, 0.1, 1);
        println!("STATUS {status}");
        fmi2FreeInstance(c);
    }
    // A panic inside fmi2Instantiate: NULL, and the panic in the importer's log.
    // SAFETY: the fmi2Instantiate arguments as above.
    let bad = unsafe {
        fmi2_export::ffi::instantiate::<BadTable>(
            bad_meta,
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    println!("BAD {}", bad.is_null());
    for m in LOGGED.lock().unwrap().iter() {
        println!("LOGGED {m}");
    }
    // The hook chains: a panic of the host program outside any entry point is printed by the
    // hook that was there before, as without the FMU.
    let _ = std::panic::catch_unwind(|| panic!("the host's own panic"));
}

#[test]
fn a_panic_is_logged_not_printed() {
    if std::env::var_os(CHILD).is_some() {
        child();
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "a_panic_is_logged_not_printed", "--nocapture"])
        .env(CHILD, "1")
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "child failed: {stdout}\n{stderr}");
    assert!(stdout.contains("STATUS 4"), "fmi2Fatal: {stdout}");
    assert!(
        stdout.lines().any(|l| l.starts_with("LOGGED")
            && l.contains("u = -1 is negative")
            && l.contains("panics.rs:")),
        "the logger got the panic's message and location: {stdout}"
    );
    assert!(
        stdout.contains("BAD true"),
        "fmi2Instantiate returned NULL: {stdout}"
    );
    assert!(
        stdout
            .lines()
            .any(|l| l.starts_with("LOGGED fmi2Instantiate: no table today (at ")),
        "the instantiate panic is logged: {stdout}"
    );
    assert!(
        !stderr.contains("is negative")
            && !stderr.contains("no table today")
            && !stderr.contains("panics.rs:4"),
        "nothing about the FMU's panic on stderr: {stderr}"
    );
    assert!(
        stderr.contains("the host's own panic"),
        "the host's panic is printed as before: {stderr}"
    );
}
