//! The C ABI of FMI 2.0 Co-Simulation. This is the only module with `unsafe` code: it turns raw
//! pointers into slices and strings, checks every argument, catches every panic, and hands the call to
//! the safe [`Instance`]. The [`export_fmu!`](crate::export_fmu) macro emits the 34 unprefixed
//! `fmi2*` symbols of a model crate, each a one-line call into a generic function here.
//!
//! Every function has the same shape (as `fmi2Functions.c` of the Modelica Reference-FMUs): check the
//! arguments (log and return `fmi2Error` if they are bad), do the work inside `panics::catch` (caught, logged, never printed), return
//! the worst status.
//!
//! The unsafe code is confined to the small helpers of `raw`, one per kind of pointer operation, and
//! to one narrow block per call of them, each with a `// SAFETY:` comment naming the FMI 2.0
//! precondition it relies on. Everything else in this module is safe Rust.
//!
//! - this file: the C types, the component behind an instance handle, and `with`, the shape shared
//!   by every entry point (state check from the one table, panic catching, worst status);
//! - `raw`: the raw-pointer helpers; `logger`: the importer's logger; `panics`: the silent catch;
//! - `lifecycle`, `values`, `fmu_state`, `status`: the entry points by concern;
//! - `export`: the `export_fmu!` macro.

#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

mod export;
mod fmu_state;
mod lifecycle;
mod logger;
mod panics;
mod raw;
mod status;
mod values;

pub use fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state,
    serialized_fmu_state_size, set_fmu_state,
};
pub use lifecycle::{
    do_step, enter_initialization_mode, exit_initialization_mode, free_instance, instantiate,
    reset, set_debug_logging, setup_experiment, terminate, types_platform, unsupported, version,
};
pub use logger::c_message;
pub use status::{
    get_boolean_status, get_integer_status, get_real_status, get_status, get_string_status,
};
pub use values::{
    get_boolean, get_integer, get_real, get_string, set_boolean, set_integer, set_real, set_string,
};

use std::ffi::{CString, c_char, c_int, c_void};
use std::path::PathBuf;

use crate::instance::{Instance, Status};
use crate::model::Model;
use crate::state_machine::Function;

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2Status = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2ValueReference = u32;

/// `fmi2CallbackLogger`: C-variadic, printf-style. We always pass a finished, `%`-escaped message.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        Fmi2ComponentEnvironment,
        *const c_char,
        Fmi2Status,
        *const c_char,
        *const c_char,
        ...
    ),
>;

/// `fmi2CallbackFunctions`, copied by value at instantiation (FMI 2.0.5: the pointer is only valid
/// during the call). Every member may be NULL.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Fmi2CallbackLogger,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>,
    pub component_environment: Fmi2ComponentEnvironment,
}

const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

/// An instance as the importer sees it.
pub struct Component<M: Model> {
    pub inst: Instance<M>,
    /// Results of the last `fmi2GetString`: valid until the next call, as the standard requires.
    strings: Vec<CString>,
    /// The resource folder, if the importer gave a usable one.
    pub resource_dir: Option<PathBuf>,
}

/// Run `f` on the component if the state machine allows `function` in its present state
/// ([`Instance::require`]), catching panics. `None` (a NULL instance) is refused with `fmi2Error`:
/// there is no instance, so no logger to tell.
fn with<M: Model>(
    comp: Option<&mut Component<M>>,
    function: Function,
    f: impl FnOnce(&mut Component<M>) -> Status,
) -> Fmi2Status {
    let Some(comp) = comp else {
        return Status::Error as Fmi2Status;
    };
    let checked = |comp: &mut Component<M>| match comp.inst.require(function) {
        Ok(()) => f(comp),
        Err(s) => s,
    };
    match panics::catch(|| checked(comp)) {
        Ok(s) => s as Fmi2Status,
        Err(what) => {
            let _ = panics::catch(|| comp.inst.set_fatal(function.name(), &what));
            Status::Fatal as Fmi2Status
        }
    }
}
