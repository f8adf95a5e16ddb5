//! fmi2GetReal, fmi2GetInteger, fmi2GetBoolean, fmi2GetString and the setters (FMI 2.0 section
//! 2.1.7): C arrays in, the generic [`Instance`](crate::Instance) value access, C arrays out.
//!
//! Every getter and setter has one body, [`values`]: the arrays as slices (`fmi2Error` for a NULL
//! array), then the part specific to the value type as a closure.

use std::ffi::{CString, c_char, c_int};

use super::raw::{InArray, OutArray, component, cstr, slice, slice_mut};
use super::{Component, Fmi2Boolean, Fmi2Component, Fmi2Status, Fmi2ValueReference, with};
use crate::instance::Status;
use crate::model::Model;
use crate::state_machine::Function;

/// The `value` argument of a getter (`*mut T`, an array the FMU fills) or of a setter (`*const T`,
/// an array the FMU reads).
trait ValueArray<'a> {
    type Slice;
    /// The array as a slice, or an error message for NULL.
    ///
    /// # Safety
    /// As for [`slice_mut`] (`*mut T`) or [`slice`] (`*const T`).
    unsafe fn to_slice(self, n: usize) -> Result<Self::Slice, String>;
}

impl<'a, T: Copy + 'a> ValueArray<'a> for *mut T {
    type Slice = OutArray<'a, T>;
    unsafe fn to_slice(self, n: usize) -> Result<Self::Slice, String> {
        // SAFETY: the caller's contract is the one `slice_mut` requires.
        unsafe { slice_mut(self, n, "value") }
    }
}

impl<'a, T: Clone + 'a> ValueArray<'a> for *const T {
    type Slice = InArray<'a, T>;
    unsafe fn to_slice(self, n: usize) -> Result<Self::Slice, String> {
        // SAFETY: the caller's contract is the one `slice` requires.
        unsafe { slice(self, n, "value") }
    }
}

/// The body of every getter and setter: `vr` and `value` as slices, then `body` moves the values
/// between `value` and the instance.
///
/// # Safety
/// `c` as for every entry point; `vr` and `value` must be NULL or point to `nvr` elements.
unsafe fn values<'a, M: Model, A: ValueArray<'a>>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: A,
    body: impl FnOnce(&mut Component<M>, &[Fmi2ValueReference], A::Slice) -> Status,
) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.7 (fmi2GetXXX, fmi2SetXXX): `vr` is a vector of nvr value
    // references.
    let vrs = unsafe { slice(vr, nvr, "vr") };
    // SAFETY: FMI 2.0 section 2.1.7: `value` is a vector of nvr elements, read by fmi2SetXXX and
    // filled by fmi2GetXXX.
    let vals = unsafe { value.to_slice(nvr) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, function, |comp| match (vrs, vals) {
        (Ok(vrs), Ok(vals)) => body(comp, &vrs, vals),
        (Err(e), _) | (_, Err(e)) => comp.inst.fail(Status::Error, &format!("{function}: {e}")),
    })
}

/// Values per call that the getters and setters convert on the stack; a longer call uses the heap.
/// The buffer is initialized on every call, so it is sized for an importer's typical batch (the
/// landing passes at most 37 values per call), not for the largest.
const STACK_VALUES: usize = 48;

/// Hand `f` a buffer of `n` values set to `init`: on the stack up to [`STACK_VALUES`], else a `Vec`
/// (a heap allocation and free in every fmi2Get/Set call were a measurable part of an importer's
/// step; the values themselves are the same).
fn with_buffer<T: Copy, R>(n: usize, init: T, f: impl FnOnce(&mut [T]) -> R) -> R {
    if n <= STACK_VALUES {
        let mut buf = [init; STACK_VALUES];
        f(&mut buf[..n])
    } else {
        f(&mut vec![init; n])
    }
}

macro_rules! getter {
    ($fname:ident, $variant:ident, $cty:ty, $rty:ty, $init:expr, $get:ident, $conv:expr) => {
        /// # Safety
        /// `c` as for every entry point; `vr` and `value` must be NULL or point to `nvr` elements.
        pub unsafe fn $fname<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $cty,
        ) -> Fmi2Status {
            // SAFETY: the caller's contract is the one `values` requires.
            unsafe {
                values::<M, _>(
                    c,
                    Function::$variant,
                    vr,
                    nvr,
                    value,
                    |comp, vrs, mut out| {
                        with_buffer(vrs.len(), $init, |tmp: &mut [$rty]| {
                            let s = comp.inst.$get(vrs, tmp);
                            if s <= Status::Warning {
                                for (o, &t) in out.iter_mut().zip(tmp.iter()) {
                                    *o = $conv(t);
                                }
                            }
                            s
                        })
                    },
                )
            }
        }
    };
}

getter!(get_real, GetReal, f64, f64, 0.0, get_real, |x| x);
getter!(get_integer, GetInteger, c_int, i32, 0, get_integer, |x| x);
getter!(
    get_boolean,
    GetBoolean,
    Fmi2Boolean,
    bool,
    false,
    get_boolean,
    |x: bool| x as Fmi2Boolean
);

macro_rules! setter {
    ($fname:ident, $variant:ident, $cty:ty, $set:ident, $conv:expr) => {
        /// # Safety
        /// `c` as for every entry point; `vr` and `value` must be NULL or point to `nvr` elements.
        pub unsafe fn $fname<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $cty,
        ) -> Fmi2Status {
            // SAFETY: the caller's contract is the one `values` requires.
            unsafe {
                values::<M, _>(c, Function::$variant, vr, nvr, value, |comp, vrs, vals| {
                    let n = vals.len();
                    with_buffer(n, Default::default(), |conv| {
                        for (c, &v) in conv.iter_mut().zip(vals.iter()) {
                            *c = $conv(v);
                        }
                        comp.inst.$set(vrs, conv)
                    })
                })
            }
        }
    };
}

setter!(set_real, SetReal, f64, set_real, |x: f64| x);
setter!(set_integer, SetInteger, c_int, set_integer, |x: c_int| x);
setter!(
    set_boolean,
    SetBoolean,
    Fmi2Boolean,
    set_boolean,
    |x: Fmi2Boolean| x != 0
);

/// # Safety
/// `c` as for every entry point; `vr` and `value` must be NULL or point to `nvr` elements.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: the caller's contract is the one `values` requires.
    unsafe {
        values::<M, _>(
            c,
            Function::GetString,
            vr,
            nvr,
            value,
            |comp, vrs, mut out| {
                let mut tmp = vec![String::new(); vrs.len()];
                let s = comp.inst.get_string(vrs, &mut tmp);
                if s <= Status::Warning {
                    // FMI 2.0 section 2.1.7: the returned strings are owned by the FMU and valid until
                    // its next call, so they are kept in the component.
                    comp.strings = tmp
                        .into_iter()
                        .map(|t| CString::new(t.replace('\0', " ")).expect("NULs replaced"))
                        .collect();
                    for (o, cs) in out.iter_mut().zip(&comp.strings) {
                        *o = cs.as_ptr();
                    }
                }
                s
            },
        )
    }
}

/// # Safety
/// `c` as for every entry point; `vr` and `value` must be NULL or point to `nvr` elements; each string
/// NULL or NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    const F: Function = Function::SetString;
    let write =
        |comp: &mut Component<M>, vrs: &[Fmi2ValueReference], vals: InArray<'_, *const c_char>| {
            let mut strings = Vec::with_capacity(vals.len());
            for &p in vals.iter() {
                // SAFETY: FMI 2.0 section 2.1.7: each value of fmi2SetString is a NUL-terminated
                // string valid during the call (the FMU copies it).
                match unsafe { cstr(p) } {
                    Some(s) => strings.push(s.to_string()),
                    None => {
                        return comp
                            .inst
                            .fail(Status::Error, &format!("{F}: a value is NULL or not UTF-8"));
                    }
                }
            }
            comp.inst.set_string(vrs, &strings)
        };
    // SAFETY: the caller's contract is the one `values` requires.
    unsafe { values::<M, _>(c, F, vr, nvr, value, write) }
}
