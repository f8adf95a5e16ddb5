//! The `export_fmu!` macro: the 34 unprefixed C symbols of a model crate.

/// Emit the 34 FMI 2.0 Co-Simulation functions of a model crate, unprefixed, each a call into the
/// generic implementation in [`ffi`](crate::ffi). Use once, at the crate root: `export_fmu!(MyModel);`
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The metadata of this FMU, built for each instance and freed with it. A `static` cache
        /// would never be freed: Rust runs no destructor of a static when `dlclose` unmaps the
        /// library, so every load of the FMU would leak it (20-78 kB).
        #[doc(hidden)]
        pub fn __fmi2_meta() -> ::std::sync::Arc<$crate::Meta<$model>> {
            ::std::sync::Arc::new($crate::Meta::new())
        }

        /// The 34 C functions, also reachable from Rust (benchmarks call them through the C ABI).
        pub use __fmi2_exports::*;

        // The model crates deny `unsafe_code` at their root; the C entry points (`no_mangle`, raw
        // pointers handed on to [`ffi`](crate::ffi)) are the one place allowed to have it.
        #[doc(hidden)]
        #[allow(unsafe_code)]
        pub mod __fmi2_exports {
            use super::*;
            use ::std::ffi::{c_char, c_int, c_void};
            use $crate::ffi::{
                self as f, Fmi2Boolean, Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState,
                Fmi2Status, Fmi2ValueReference as Vr,
            };
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                f::types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                f::version()
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                on: Fmi2Boolean,
                n: usize,
                cats: *const *const c_char,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_debug_logging::<M>(c, on, n, cats) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: *const c_char,
                ty: c_int,
                guid: *const c_char,
                res: *const c_char,
                cb: *const Fmi2CallbackFunctions,
                visible: Fmi2Boolean,
                logging: Fmi2Boolean,
            ) -> Fmi2Component {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe {
                    f::instantiate::<M>(
                        super::__fmi2_meta,
                        name,
                        ty,
                        guid,
                        res,
                        cb,
                        visible,
                        logging,
                    )
                }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::free_instance::<M>(c) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                tol_def: Fmi2Boolean,
                tol: f64,
                start: f64,
                stop_def: Fmi2Boolean,
                stop: f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::setup_experiment::<M>(c, tol_def, tol, start, stop_def, stop) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::enter_initialization_mode::<M>(c) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::exit_initialization_mode::<M>(c) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::terminate::<M>(c) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::reset::<M>(c) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *mut f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_real::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *mut c_int,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_integer::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_boolean::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *mut *const c_char,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_string::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *const f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_real::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *const c_int,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_integer::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *const Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_boolean::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Vr,
                n: usize,
                v: *const *const c_char,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_string::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_fmu_state::<M>(c, s) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::set_fmu_state::<M>(c, s) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::free_fmu_state::<M>(c, s) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                s: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::serialized_fmu_state_size::<M>(c, s, size) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
                bytes: *mut u8,
                size: usize,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                bytes: *const u8,
                size: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _u: *const Vr,
                _nu: usize,
                _k: *const Vr,
                _nk: usize,
                _dk: *const f64,
                _du: *mut f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe {
                    f::unsupported::<M>(
                        c,
                        $crate::state_machine::Function::GetDirectionalDerivative,
                        "providesDirectionalDerivative=\"false\"",
                    )
                }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Vr,
                _n: usize,
                _o: *const c_int,
                _v: *const f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe {
                    f::unsupported::<M>(
                        c,
                        $crate::state_machine::Function::SetRealInputDerivatives,
                        "canInterpolateInputs=\"false\"",
                    )
                }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Vr,
                _n: usize,
                _o: *const c_int,
                _v: *mut f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe {
                    f::unsupported::<M>(
                        c,
                        $crate::state_machine::Function::GetRealOutputDerivatives,
                        "maxOutputDerivativeOrder=\"0\"",
                    )
                }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                t: f64,
                h: f64,
                no_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::do_step::<M>(c, t, h, no_prior) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe {
                    f::unsupported::<M>(
                        c,
                        $crate::state_machine::Function::CancelStep,
                        "steps are synchronous (canRunAsynchronuously=\"false\")",
                    )
                }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                k: c_int,
                v: *mut c_int,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_status::<M>(c, k, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                k: c_int,
                v: *mut f64,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_real_status::<M>(c, k, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                k: c_int,
                v: *mut c_int,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_integer_status::<M>(c, k, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                k: c_int,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_boolean_status::<M>(c, k, v) }
            }
            /// # Safety
            /// FMI 2.0 contract.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                k: c_int,
                v: *mut *const c_char,
            ) -> Fmi2Status {
                // SAFETY: the importer's arguments, passed on under the same FMI 2.0 contract.
                unsafe { f::get_string_status::<M>(c, k, v) }
            }

            #[allow(dead_code)]
            fn _unused(_: *mut c_void) {}
        }
    };
}
