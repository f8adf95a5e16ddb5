//! Getting, setting, freeing and (de)serializing the FMU state (FMI 2.0 section 2.1.8).

use super::raw::{component, free_snapshot, out, slice, slice_mut, snapshot, store_snapshot};
use super::{Fmi2Component, Fmi2FmuState, Fmi2Status, with};
use crate::instance::Status;
use crate::model::Model;
use crate::state_machine::Function;

/// # Safety
/// `c` as for every entry point; `state` must be NULL or point to a state pointer that is NULL or came
/// from this model.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: Function = Function::GetFmuState;
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2GetFMUstate): `FMUstate` points to the importer's state
    // variable, which the FMU writes.
    let slot = unsafe { out(state) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| {
        let Some(slot) = slot else {
            return comp.inst.fail(
                Status::Error,
                &format!("{F}: argument FMUstate must not be NULL"),
            );
        };
        let snap = comp.inst.save_state();
        // SAFETY: FMI 2.0 section 2.1.8: `*FMUstate` is NULL or a state this FMU created earlier by
        // fmi2GetFMUstate or fmi2DeSerializeFMUstate and did not free.
        unsafe { store_snapshot::<M>(slot, snap) };
        Status::Ok
    })
}

/// # Safety
/// `c` as for every entry point; `state` must be NULL or a state from this model.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    const F: Function = Function::SetFmuState;
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2SetFMUstate): `FMUstate` is a state this FMU created by
    // fmi2GetFMUstate or fmi2DeSerializeFMUstate and did not free.
    let snap = unsafe { snapshot::<M>(state) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| match snap {
        None => comp.inst.fail(
            Status::Error,
            &format!("{F}: argument FMUstate must not be NULL"),
        ),
        Some(snap) => comp.inst.restore_state(snap),
    })
}

/// # Safety
/// `c` as for every entry point; `state` must be NULL or point to a state pointer that is NULL or came
/// from this model.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2FreeFMUstate): `FMUstate` points to the importer's state
    // variable, which the FMU sets to NULL.
    let slot = unsafe { out(state) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, Function::FreeFmuState, |_comp| {
        if let Some(slot) = slot {
            // SAFETY: FMI 2.0 section 2.1.8: `*FMUstate` is NULL or a state this FMU created and
            // did not free yet.
            unsafe { free_snapshot::<M>(slot) };
        }
        Status::Ok
    })
}

/// # Safety
/// `c` as for every entry point; `state` must be NULL or a state from this model; `size` NULL or
/// writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const F: Function = Function::SerializedFmuStateSize;
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2SerializedFMUstateSize): `FMUstate` is a state this FMU
    // created and did not free.
    let snap = unsafe { snapshot::<M>(state) };
    // SAFETY: FMI 2.0 section 2.1.8: `size` points to the importer's variable the FMU writes.
    let size = unsafe { out(size) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| {
        let (Some(snap), Some(size)) = (snap, size) else {
            return comp.inst.fail(
                Status::Error,
                &format!("{F}: arguments FMUstate and size must not be NULL"),
            );
        };
        match comp.inst.serialize_state(snap) {
            Ok(bytes) => {
                *size = bytes.len();
                Status::Ok
            }
            Err(e) => comp.inst.fail(Status::Error, &format!("{F}: {e}")),
        }
    })
}

/// # Safety
/// `c` as for every entry point; `state` must be NULL or a state from this model; `bytes` NULL or
/// `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut u8,
    size: usize,
) -> Fmi2Status {
    const F: Function = Function::SerializeFmuState;
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2SerializeFMUstate): `FMUstate` is a state this FMU created
    // and did not free.
    let snap = unsafe { snapshot::<M>(state) };
    // SAFETY: FMI 2.0 section 2.1.8: `serializedState` is a buffer of `size` bytes the FMU fills.
    let buf = unsafe { slice_mut(bytes, size, "serializedState") };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| {
        let (Some(snap), Ok(mut buf), false) = (snap, buf, bytes.is_null()) else {
            return comp.inst.fail(
                Status::Error,
                &format!("{F}: arguments FMUstate and serializedState must not be NULL"),
            );
        };
        match comp.inst.serialize_state(snap) {
            Ok(data) if data.len() <= size => {
                buf[..data.len()].copy_from_slice(&data);
                Status::Ok
            }
            Ok(data) => comp.inst.fail(
                Status::Error,
                &format!(
                    "{F}: buffer of {size} bytes is too small; fmi2SerializedFMUstateSize says {}",
                    data.len()
                ),
            ),
            Err(e) => comp.inst.fail(Status::Error, &format!("{F}: {e}")),
        }
    })
}

/// # Safety
/// `c` as for every entry point; `bytes` NULL or `size` readable bytes; `state` NULL or pointing to
/// NULL or a state of this model.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const u8,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: Function = Function::DeSerializeFmuState;
    // SAFETY: FMI 2.0 section 2.1.8 (fmi2DeSerializeFMUstate): `serializedState` is a buffer of
    // `size` bytes.
    let data = unsafe { slice(bytes, size, "serializedState") };
    // SAFETY: FMI 2.0 section 2.1.8: `FMUstate` points to the importer's state variable, which the
    // FMU writes.
    let slot = unsafe { out(state) };
    // SAFETY: FMI 2.0 section 2.1.5: `c` is the handle fmi2Instantiate returned, not yet freed.
    let comp = unsafe { component::<M>(c) };
    with(comp, F, |comp| {
        let data = match data {
            Ok(d) => d,
            Err(e) => return comp.inst.fail(Status::Error, &format!("{F}: {e}")),
        };
        let Some(slot) = slot else {
            return comp.inst.fail(
                Status::Error,
                &format!("{F}: argument FMUstate must not be NULL"),
            );
        };
        match comp.inst.deserialize_state(&data) {
            Ok(snap) => {
                // SAFETY: FMI 2.0 section 2.1.8: `*FMUstate` is NULL or a state this FMU created
                // earlier and did not free (its memory is reused).
                unsafe { store_snapshot::<M>(slot, snap) };
                Status::Ok
            }
            Err(e) => comp.inst.fail(Status::Error, &format!("{F}: {e}")),
        }
    })
}
