//! Creation, destruction, logging control, initialization, stepping, termination and reset
//! (FMI 2.0 sections 2.1.4 to 2.1.6 and 4.2.2), and the functions this FMU does not provide.

use std::ffi::{c_char, c_int, c_void};
use std::sync::Arc;

use super::FMI2_CO_SIMULATION;
use super::logger::{CLogger, c_message};
use super::raw::{component, cstr, slice};
use super::{Component, Fmi2Boolean, Fmi2CallbackFunctions, Fmi2Component, Fmi2Status, with};
use crate::instance::{Instance, LogCategory, Meta, Sink, Status};
use crate::model::Model;
use crate::state_machine::Function;

pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Pointer arguments must be NULL or valid for the duration of the call, as the standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    meta: fn() -> Arc<Meta<M>>,
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    // SAFETY: FMI 2.0 section 2.1.5 (fmi2Instantiate): `functions` points to a callback struct that is
    // valid during this call (we copy it); NULL is refused below by `as_ref`.
    let cb: Option<Fmi2CallbackFunctions> = unsafe { functions.as_ref() }.copied();
    // SAFETY: FMI 2.0 section 2.1.5: instanceName, fmuGUID and fmuResourceLocation are NULL or
    // NUL-terminated strings valid during this call; they are only read before we return.
    let (name, guid, resource_location) =
        unsafe { (cstr(instance_name), cstr(guid), cstr(resource_location)) };
    let r = super::panics::catch(|| {
        let name_s = name.unwrap_or("").to_string();
        let logger = cb.and_then(|cb| {
            cb.logger.map(|l| CLogger {
                logger: l,
                env: cb.component_environment,
                name: c_message(if name_s.is_empty() { "?" } else { &name_s }),
            })
        });
        let early_fail = |msg: &str| {
            if let Some(l) = &logger {
                l.emit(Status::Error, LogCategory::StatusError, msg);
            }
            std::ptr::null_mut::<c_void>()
        };
        if instance_name.is_null() || name_s.is_empty() {
            return early_fail("fmi2Instantiate: instanceName must be a non-empty string");
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return early_fail(&format!(
                "fmi2Instantiate: fmuType = {fmu_type} requested, but {} is a Co-Simulation FMU only (fmi2CoSimulation = 1)",
                M::INFO.name
            ));
        }
        let meta = meta();
        match guid {
            Some(g) if g == meta.guid => {}
            other => {
                return early_fail(&format!(
                    "fmi2Instantiate: Wrong GUID {:?}; this {} FMU has GUID {}",
                    other.unwrap_or("(NULL)"),
                    M::INFO.name,
                    meta.guid
                ));
            }
        }
        let sink = match logger {
            Some(l) => Sink::Callback(Box::new(move |s, c, m| l.emit(s, c, m))),
            None => Sink::Callback(Box::new(|_, _, _| {})),
        };
        let mut inst = Instance::with_meta(meta, &name_s, sink, logging_on != 0);
        let resource_dir = match resource_location {
            None => None,
            Some(uri) => match crate::uri::resource_path(uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    inst.fail(
                        Status::Warning,
                        &format!("fmi2Instantiate: ignoring fmuResourceLocation: {e}"),
                    );
                    None
                }
            },
        };
        inst.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "fmi2Instantiate: {} instance {name_s} created",
                M::INFO.name
            ),
        );
        let comp = Box::new(Component {
            inst,
            strings: Vec::new(),
            resource_dir,
        });
        Box::into_raw(comp) as Fmi2Component
    });
    match r {
        Ok(c) => c,
        Err(what) => {
            // No instance: tell the importer through its logger, if it gave one.
            let _ = super::panics::catch(|| {
                if let Some(cb) = cb
                    && let Some(l) = cb.logger
                {
                    let logger = CLogger {
                        logger: l,
                        env: cb.component_environment,
                        name: c_message(name.filter(|n| !n.is_empty()).unwrap_or("?")),
                    };
                    logger.emit(
                        Status::Fatal,
                        LogCategory::StatusFatal,
                        &format!("fmi2Instantiate: {what}"),
                    );
                }
            });
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live pointer from [`instantiate`] of the same model; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: FMI 2.0 section 2.1.5 (fmi2FreeInstance): `c` is the handle fmi2Instantiate returned,
    // i.e. the `Box<Component<M>>` leaked there, and the importer does not use it afterwards.
    let comp = unsafe { Box::from_raw(c as *mut Component<M>) };
    let _ = super::panics::catch(move || drop(comp));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` as for every entry point; `categories` must be NULL or point to `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    const F: Function = Function::SetDebugLogging;
    // SAFETY: FMI 2.0 section 2.1.5 (fmi2SetDebugLogging): `categories` is a vector of nCategories
    // elements.
    let cats = unsafe { slice(categories, n, "categories") };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed, and
    // the importer makes one call on an instance at a time.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| {
        let cats = match cats {
            Ok(c) => c,
            Err(e) => return comp.inst.fail(Status::Error, &format!("{F}: {e}")),
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats.iter() {
            // SAFETY: FMI 2.0 section 2.1.5: each category is a NUL-terminated string (the names of
            // the modelDescription's LogCategories), valid during the call.
            match unsafe { cstr(p) } {
                Some(s) => names.push(s),
                None => {
                    return comp.inst.fail(
                        Status::Error,
                        &format!("{F}: a category is NULL or not UTF-8"),
                    );
                }
            }
        }
        comp.inst.set_debug_logging(logging_on != 0, &names)
    })
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::SetupExperiment, |comp| {
        let stop = (stop_time_defined != 0).then_some(stop_time);
        comp.inst.setup_experiment(start_time, stop)
    })
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::EnterInitializationMode, |comp| {
        comp.inst.enter_initialization_mode()
    })
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::ExitInitializationMode, |comp| {
        comp.inst.exit_initialization_mode()
    })
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::Terminate, |comp| comp.inst.terminate())
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::Reset, |comp| comp.inst.reset())
}

/// Directional derivatives, input interpolation, output derivatives and step cancellation are not
/// provided (the capability flags say so); each call is refused with a log.
///
/// # Safety
/// `c` as for every entry point.
pub unsafe fn unsupported<M: Model>(c: Fmi2Component, function: Function, why: &str) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, function, |comp| {
        comp.inst.fail(
            Status::Error,
            &format!("{}: not supported: {why}", function.name()),
        )
    })
}

/// # Safety
/// `c` as for every entry point.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::DoStep, |comp| comp.inst.do_step(current, h))
}
