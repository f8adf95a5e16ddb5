//! FMU state snapshots and their serialized form (FMI 2.0 section 2.1.8).

use bincode::Options as _;
use serde::{Deserialize, Serialize};

use super::values::ScalarValue;
use super::{Instance, State, Status};
use crate::model::{Kind, Model};
use crate::state_machine::Function;

/// Everything needed to continue a simulation exactly: the model and the instance's own state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    model: M,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    terminated: bool,
    dirty: bool,
}

/// Magic bytes at the start of a serialized FMU state.
const STATE_MAGIC: &[u8; 8] = b"FMI2RSST";
/// Version of the serialized FMU state layout; bump it when `Snapshot` changes shape. Version 2
/// appends a checksum.
pub const STATE_FORMAT_VERSION: u32 = 2;

/// FNV-1a, 64 bits (Fowler, Noll and Vo; the parameters of the IETF draft
/// draft-eastlake-fnv): the checksum at the end of a serialized state. It finds any change of one
/// byte and almost every other corruption; it is no defence against a state forged on purpose,
/// which the validation of every value after decoding is.
pub(crate) fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The bincode configuration of serialized FMU states: fixed-width little-endian integers, a size limit,
/// trailing bytes refused.
fn codec(limit: u64) -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit)
        .reject_trailing_bytes()
}

impl<M: Model> Instance<M> {
    /// `fmi2GetFMUstate`: a copy of everything needed to continue exactly from here.
    pub fn save_state(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            terminated: self.terminated,
            dirty: self.dirty,
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn restore_state(&mut self, s: &Snapshot<M>) -> Status {
        if let Err(s) = self.require(Function::SetFmuState) {
            return s;
        }
        self.model = s.model.clone();
        self.init_view = None;
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.terminated = s.terminated;
        self.dirty = s.dirty;
        Status::Ok
    }

    /// `fmi2SerializeFMUstate`: magic, format version, GUID, then the snapshot.
    pub fn serialize_state(&self, s: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let payload = codec(u64::MAX).serialize(s).map_err(|e| e.to_string())?;
        Ok(self.seal_payload(&payload))
    }

    /// The serialized form of an arbitrary snapshot payload: this instance's header (magic, format
    /// version, GUID), `payload`, and the checksum. For fuzzing the decoding and the validation
    /// behind the checksum ([`crate::testing::seal_state`]).
    pub fn seal_payload(&self, payload: &[u8]) -> Vec<u8> {
        let guid = self.meta.guid.as_bytes();
        let mut out = Vec::with_capacity(payload.len() + guid.len() + 24);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid);
        out.extend_from_slice(payload);
        let sum = fnv1a64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// `fmi2DeSerializeFMUstate`: refuses foreign, corrupt or differently versioned bytes with a
    /// reason: a wrong checksum, a layout that does not decode, or a decoded state that a set and an
    /// initialization would not have produced ([`Instance::check_snapshot`]).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let head = STATE_MAGIC.len() + 8;
        if bytes.len() < head || &bytes[..STATE_MAGIC.len()] != STATE_MAGIC {
            return Err("the bytes are not a serialized FMU state of this exporter".into());
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != STATE_FORMAT_VERSION {
            return Err(format!(
                "serialized FMU state has format version {version}, this FMU reads version {STATE_FORMAT_VERSION}"
            ));
        }
        let glen = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
        if bytes.len() < head + glen {
            return Err("serialized FMU state is truncated".into());
        }
        let guid = &bytes[head..head + glen];
        if guid != self.meta.guid.as_bytes() {
            return Err(format!(
                "serialized FMU state belongs to GUID {} but this FMU is {}",
                String::from_utf8_lossy(guid),
                self.meta.guid
            ));
        }
        if bytes.len() < head + glen + 8 {
            return Err("serialized FMU state is truncated".into());
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let sum = u64::from_le_bytes(sum.try_into().expect("8 bytes"));
        if fnv1a64(body) != sum {
            return Err(
                "serialized FMU state is corrupt: its checksum does not match its bytes".into(),
            );
        }
        let payload = &body[head + glen..];
        // The size limit bounds every allocation by the length of the bytes we were given, and trailing
        // bytes are refused, so a corrupt length field cannot make us allocate or read past the input.
        let snap: Snapshot<M> = codec(payload.len() as u64)
            .deserialize(payload)
            .map_err(|e| format!("serialized FMU state is corrupt: {e}"))?;
        self.check_snapshot(&snap)
            .map_err(|e| format!("serialized FMU state is invalid: {e}"))?;
        Ok(snap)
    }

    /// Is `s` a state that sets and an initialization could have produced? Every Real of the
    /// variable table finite, every parameter within its range (and > 0 where declared positive),
    /// every Integer within its range, the times finite and in order, and the model's own
    /// invariants ([`Model::check_state`]) for a state past initialization.
    pub fn check_snapshot(&self, s: &Snapshot<M>) -> Result<(), String> {
        if !s.time.is_finite() || !s.start_time.is_finite() {
            return Err(format!(
                "time {} s or start time {} s is not finite",
                s.time, s.start_time
            ));
        }
        if s.time < s.start_time - super::lifecycle::time_tolerance(s.start_time) {
            return Err(format!(
                "time {} s is before the start time {} s",
                s.time, s.start_time
            ));
        }
        if let Some(stop) = s.stop_time
            && !(stop.is_finite() && stop >= s.start_time)
        {
            return Err(format!(
                "stop time {stop} s is not finite or before the start time"
            ));
        }
        for v in &self.meta.table.vars {
            let why = match &v.kind {
                Kind::Real { get, .. } => f64::refusal(v, &get(&s.model)),
                Kind::Integer { get, .. } => i32::refusal(v, &get(&s.model)),
                _ => None,
            };
            if let Some(why) = why {
                // The refusal reads as for a set ("... keeps its value"); keep its first clause.
                let why = why.split("; ").next().unwrap_or(&why).to_string();
                return Err(why);
            }
        }
        if matches!(
            s.state,
            State::StepComplete | State::StepFailed | State::Terminated
        ) {
            s.model.check_state()?;
        }
        Ok(())
    }
}
