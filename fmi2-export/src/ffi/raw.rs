//! The raw-pointer helpers, the only unsafe operations of the C ABI: each does one kind of pointer
//! operation and states in `# Safety` what the pointer must be; every call site says, in its
//! `// SAFETY:` comment, which FMI 2.0 rule guarantees it.

use std::ffi::{CStr, c_char};

use super::{Component, Fmi2Component, Fmi2FmuState};
use crate::instance::Snapshot;
use crate::model::Model;

/// The component behind an instance handle, or `None` for NULL.
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`instantiate`](super::instantiate) for the same model type, not yet passed
/// to [`free_instance`](super::free_instance), and not in use by another call at the same time.
pub(super) unsafe fn component<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Component<M>> {
    // SAFETY: by the contract above a non-NULL `c` is the `Box<Component<M>>` leaked by
    // `instantiate`, alive and not aliased for the duration of this call.
    unsafe { (c as *mut Component<M>).as_mut() }
}

/// A C array the FMU reads: borrowed when it is aligned for `T`, else copied element by element
/// with unaligned reads (a misaligned array is valid memory for C on x86-64, but a Rust slice over
/// it would be undefined behaviour).
pub(super) type InArray<'a, T> = std::borrow::Cow<'a, [T]>;

/// A slice from a C array, or an error message naming the argument.
///
/// # Safety
/// If `n > 0` and `p` is non-NULL, `p` must point to `n` initialized elements, readable and not
/// written by anyone else for the lifetime `'a` (the duration of the FMI call); it need not be
/// aligned.
pub(super) unsafe fn slice<'a, T: Clone>(
    p: *const T,
    n: usize,
    what: &str,
) -> Result<InArray<'a, T>, String> {
    if n == 0 {
        return Ok(InArray::Borrowed(&[]));
    }
    if p.is_null() {
        return Err(format!("argument {what} must not be NULL"));
    }
    if !p.is_aligned() {
        // SAFETY: `n` readable elements from `p` by the contract above; read without alignment.
        let v = (0..n)
            .map(|i| unsafe { p.add(i).read_unaligned() })
            .collect();
        return Ok(InArray::Owned(v));
    }
    // SAFETY: non-NULL, aligned, and `n` elements long by the contract above.
    Ok(InArray::Borrowed(unsafe {
        std::slice::from_raw_parts(p, n)
    }))
}

/// A C array the FMU fills: the array itself when it is aligned for `T`, else a buffer that is
/// written back with unaligned writes when it is dropped.
pub(super) enum OutArray<'a, T: Copy> {
    Aligned(&'a mut [T]),
    Misaligned { p: *mut T, buf: Vec<T> },
}

impl<T: Copy> std::ops::Deref for OutArray<'_, T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        match self {
            OutArray::Aligned(s) => s,
            OutArray::Misaligned { buf, .. } => buf,
        }
    }
}

impl<T: Copy> std::ops::DerefMut for OutArray<'_, T> {
    fn deref_mut(&mut self) -> &mut [T] {
        match self {
            OutArray::Aligned(s) => s,
            OutArray::Misaligned { buf, .. } => buf,
        }
    }
}

impl<T: Copy> Drop for OutArray<'_, T> {
    fn drop(&mut self) {
        if let OutArray::Misaligned { p, buf } = self {
            for (i, v) in buf.iter().enumerate() {
                // SAFETY: `p` points to `buf.len()` writable elements (the contract of
                // `slice_mut`, which made `buf` that long); written without alignment.
                unsafe { p.add(i).write_unaligned(*v) };
            }
        }
    }
}

/// A mutable slice from a C array, or an error message naming the argument.
///
/// # Safety
/// If `n > 0` and `p` is non-NULL, `p` must point to `n` writable, initialized elements that nothing
/// else reads or writes for the lifetime `'a` (the duration of the FMI call); it need not be aligned.
pub(super) unsafe fn slice_mut<'a, T: Copy>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<OutArray<'a, T>, String> {
    if n == 0 {
        return Ok(OutArray::Aligned(&mut []));
    }
    if p.is_null() {
        return Err(format!("argument {what} must not be NULL"));
    }
    if !p.is_aligned() {
        // SAFETY: `n` readable elements from `p` by the contract above; read without alignment.
        let buf = (0..n)
            .map(|i| unsafe { p.add(i).read_unaligned() })
            .collect();
        return Ok(OutArray::Misaligned { p, buf });
    }
    // SAFETY: non-NULL, aligned, and `n` exclusive elements long by the contract above.
    Ok(OutArray::Aligned(unsafe {
        std::slice::from_raw_parts_mut(p, n)
    }))
}

/// A C string as UTF-8, or None if NULL or not UTF-8.
///
/// # Safety
/// If non-NULL, `p` must be a NUL-terminated string that stays valid and unchanged for `'a`.
pub(super) unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the contract above.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// The place an output argument points to, or `None` for NULL.
///
/// # Safety
/// If non-NULL, `p` must point to a writable, properly aligned `T` that nothing else uses for `'a`.
pub(super) unsafe fn out<'a, T>(p: *mut T) -> Option<&'a mut T> {
    // SAFETY: NULL or valid and exclusive by the contract above.
    unsafe { p.as_mut() }
}

/// The snapshot behind an FMU state handle, or `None` for NULL.
///
/// # Safety
/// `state` must be NULL or a handle this module created for model `M` (by [`store_snapshot`]) and
/// not yet freed.
pub(super) unsafe fn snapshot<'a, M: Model>(state: Fmi2FmuState) -> Option<&'a Snapshot<M>> {
    // SAFETY: NULL or a live `Box<Snapshot<M>>` leaked by `store_snapshot`, by the contract above.
    unsafe { (state as *const Snapshot<M>).as_ref() }
}

/// Store `snap` in the importer's state slot: a new allocation if the slot holds NULL, else in
/// place of the snapshot it points to (FMI 2.0 section 2.1.8, fmi2GetFMUstate: "If on input
/// *FMUstate != NULL, then *FMUstate is a pointer to a previously created state; this memory is
/// reused").
///
/// # Safety
/// `*slot` must be NULL or a live handle this module created for model `M`.
pub(super) unsafe fn store_snapshot<M: Model>(slot: &mut Fmi2FmuState, snap: Snapshot<M>) {
    // SAFETY: `*slot` is NULL or one of our live snapshots of model `M`, by the contract above.
    match unsafe { (*slot as *mut Snapshot<M>).as_mut() } {
        None => *slot = Box::into_raw(Box::new(snap)) as Fmi2FmuState,
        Some(old) => *old = snap,
    }
}

/// Free the snapshot in a state slot (if any) and set the slot to NULL.
///
/// # Safety
/// As for [`store_snapshot`]; the handle is invalid afterwards.
pub(super) unsafe fn free_snapshot<M: Model>(slot: &mut Fmi2FmuState) {
    if slot.is_null() {
        return;
    }
    // SAFETY: a live `Box<Snapshot<M>>` leaked by `store_snapshot`, by the contract above; the slot is
    // cleared, so it is freed once.
    drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
    *slot = std::ptr::null_mut();
}
