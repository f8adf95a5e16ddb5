//! Test support for the model crates' integration tests: build an in-process [`Instance`], set its
//! variables by name, initialize and step it, each call asserted to return `fmi2OK` with the end of
//! the instance's log in the failure message.
//!
//! The module is compiled only with the `testing` cargo feature, which the model crates enable in
//! their `[dev-dependencies]` alone (see `aircraft-fmu/Cargo.toml`). With the feature resolver of
//! this workspace (`resolver = "3"` in the root `Cargo.toml`), features of a dev-dependency are
//! not enabled when the same crate is built as a normal dependency (The Cargo Book, "Feature
//! resolver version 2", <https://doc.rust-lang.org/cargo/reference/features.html#feature-resolver-version-2>),
//! so the FMU libraries and their tools are built without it. Every helper panics on failure: it is
//! for tests, never for an FMU.

use crate::instance::{Instance, LogRecord, Status};
use crate::model::Model;

/// How many of the last log records a failure message shows (a long run's whole log would bury the
/// message that matters, which is the last one).
const LOG_TAIL: usize = 20;

/// The last [`LOG_TAIL`] records of the instance's log.
pub fn log_tail<M: Model>(inst: &Instance<M>) -> Vec<LogRecord> {
    let mut logs = inst.logs();
    logs.drain(..logs.len().saturating_sub(LOG_TAIL));
    logs
}

/// Does any log record contain `needle`?
pub fn has_log<M: Model>(inst: &Instance<M>, needle: &str) -> bool {
    inst.logs().iter().any(|r| r.message.contains(needle))
}

/// Set each Real variable by name, asserting `fmi2OK` for each.
pub fn set_all<M: Model>(inst: &mut Instance<M>, reals: &[(&str, f64)]) {
    for &(name, v) in reals {
        let s = inst.set(name, v);
        assert_eq!(s, Status::Ok, "set {name} = {v}: {:?}", log_tail(inst));
    }
}

/// Set each Integer variable by name, asserting `fmi2OK` for each.
pub fn set_all_int<M: Model>(inst: &mut Instance<M>, ints: &[(&str, i32)]) {
    for &(name, v) in ints {
        let s = inst.set_int(name, v);
        assert_eq!(s, Status::Ok, "set {name} = {v}: {:?}", log_tail(inst));
    }
}

/// Initialize at `start_time` (no stop time), asserting `fmi2OK`.
pub fn init<M: Model>(inst: &mut Instance<M>, start_time: f64) {
    let s = inst.init(start_time, None);
    assert_eq!(s, Status::Ok, "init at {start_time}: {:?}", log_tail(inst));
}

/// A new instance named `name` with the given Real variables set, initialized at 0.
pub fn init_with<M: Model>(name: &str, reals: &[(&str, f64)]) -> Instance<M> {
    let mut inst = Instance::new(name);
    set_all(&mut inst, reals);
    init(&mut inst, 0.0);
    inst
}

/// A new instance named `name` with the given Real variables set, initialized at 0 and stepped
/// `steps` times by `h` (asserting `fmi2OK` throughout): an operating point for a test.
pub fn stepped<M: Model>(name: &str, reals: &[(&str, f64)], steps: usize, h: f64) -> Instance<M> {
    let mut inst = init_with(name, reals);
    for k in 0..steps {
        do_step(&mut inst, k as f64 * h, h);
    }
    inst
}

/// One communication step from `t` of size `h`, asserting `fmi2OK`.
pub fn do_step<M: Model>(inst: &mut Instance<M>, t: f64, h: f64) {
    let s = inst.do_step(t, h);
    assert_eq!(
        s,
        Status::Ok,
        "do_step at t = {t}, h = {h}: {:?}",
        log_tail(inst)
    );
}

/// One changed value of an input, for [`measured_feedthrough`].
enum Probe {
    Real(f64),
    Boolean(bool),
    Integer(i32),
}

/// The direct feedthrough of an initialized instance at its present communication point, measured:
/// for each input, the outputs whose value changes when that input alone is changed, read at the same
/// instant without a step (FMI 2.0 section 2.2.8: `ModelStructure/Outputs` dependencies are the
/// inputs an output depends on directly). A Real input is moved twice, by `max(1e-3 |u|, 1e-3)` (a
/// smooth dependency) and by `max(0.25 |u|, 1)` (one that acts only past a limit, such as an exact
/// slope that drops to zero while a clamp acts), each within its range; a Boolean is flipped and an
/// Integer moved by one (within its range). The instance is restored from a snapshot after each
/// probe, so the inputs are probed one at a time. Returns, per output name, the input names it was
/// seen to depend on.
pub fn measured_feedthrough<M: Model>(
    inst: &mut Instance<M>,
) -> std::collections::BTreeMap<&'static str, std::collections::BTreeSet<&'static str>> {
    use crate::model::{Causality, Kind};
    let meta = inst.meta().clone();
    let vars = &meta.table.vars;
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .collect();
    let read = |inst: &Instance<M>| -> Vec<String> {
        outputs
            .iter()
            .map(|&i| match &vars[i].kind {
                Kind::Real { get, .. } => format!("{:e}", get(inst.model())),
                Kind::Integer { get, .. } => get(inst.model()).to_string(),
                Kind::Boolean { get, .. } => get(inst.model()).to_string(),
                Kind::Str { get, .. } => get(inst.model()),
            })
            .collect()
    };
    let mut deps: std::collections::BTreeMap<_, std::collections::BTreeSet<_>> = outputs
        .iter()
        .map(|&i| (vars[i].name, Default::default()))
        .collect();
    let snap = inst.save_state();
    // Outputs as the layer reports them: an fmi2GetReal (even of nothing) first recomputes what
    // follows from inputs written since the last read.
    let refresh =
        |inst: &mut Instance<M>| assert_eq!(inst.get_values::<f64>(&[], &mut []), Status::Ok);
    refresh(inst);
    let base = read(inst);
    for (i, v) in vars.iter().enumerate() {
        if v.causality != Causality::Input {
            continue;
        }
        let vr = [i as u32 + 1];
        let probes: Vec<Probe> = match &v.kind {
            Kind::Real { get, min, max, .. } => {
                let u = get(inst.model());
                let (lo, hi) = (
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY),
                );
                [(1e-3 * u.abs()).max(1e-3), (0.25 * u.abs()).max(1.0)]
                    .into_iter()
                    .map(|d| Probe::Real(if u + d <= hi { u + d } else { (u - d).max(lo) }))
                    .collect()
            }
            Kind::Boolean { get, .. } => vec![Probe::Boolean(!get(inst.model()))],
            Kind::Integer { get, max, .. } => {
                let k = get(inst.model());
                vec![Probe::Integer(if max.is_none_or(|m| k < m) {
                    k + 1
                } else {
                    k - 1
                })]
            }
            Kind::Str { .. } => continue,
        };
        for probe in probes {
            let s = match probe {
                Probe::Real(w) => inst.set_real(&vr, &[w]),
                Probe::Boolean(b) => inst.set_boolean(&vr, &[b]),
                Probe::Integer(k) => inst.set_integer(&vr, &[k]),
            };
            assert_eq!(s, Status::Ok, "probe {}: {:?}", v.name, log_tail(inst));
            refresh(inst);
            let after = read(inst);
            for (k, &j) in outputs.iter().enumerate() {
                if after[k] != base[k] {
                    deps.get_mut(vars[j].name).unwrap().insert(v.name);
                }
            }
            assert_eq!(inst.restore_state(&snap), Status::Ok);
        }
    }
    deps
}

/// The (output, input) pairs that [`measured_feedthrough`] sees at the instance's present point but
/// the output does not declare ([`crate::Var::depends_on`]): each is a wrong model description, an
/// algebraic loop a master would not know of.
pub fn undeclared_feedthrough<M: Model>(
    inst: &mut Instance<M>,
) -> Vec<(&'static str, &'static str)> {
    let meta = inst.meta().clone();
    let mut bad = Vec::new();
    for (out, ins) in measured_feedthrough(inst) {
        let v = meta
            .table
            .vars
            .iter()
            .find(|v| v.name == out)
            .expect("an output");
        for i in ins {
            if !v.dependencies.contains(&i) {
                bad.push((out, i));
            }
        }
    }
    bad
}

/// The feedthrough check of every model crate: at each named operating point, no output moves with
/// an input it does not declare ([`undeclared_feedthrough`]), and every declared dependency is seen
/// to act at one of the points at least (a declared dependency that never acts would be a fictitious
/// algebraic loop for the master). Panics with the offending pairs.
pub fn assert_feedthrough_declared<M: Model>(points: Vec<(&str, Instance<M>)>) {
    use std::collections::{BTreeMap, BTreeSet};
    let meta = points.first().expect("an operating point").1.meta().clone();
    let mut seen: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for (what, mut inst) in points {
        let bad = undeclared_feedthrough(&mut inst);
        assert!(
            bad.is_empty(),
            "{what}: outputs move with inputs they do not declare: {bad:?}"
        );
        for (o, ins) in measured_feedthrough(&mut inst) {
            seen.entry(o).or_default().extend(ins);
        }
    }
    let fictitious: Vec<_> = meta
        .table
        .vars()
        .iter()
        .flat_map(|v| v.dependencies.iter().map(move |d| (v.name, *d)))
        .filter(|(o, d)| !seen.get(o).is_some_and(|s| s.contains(d)))
        .collect();
    assert!(
        fictitious.is_empty(),
        "declared but never seen to act: {fictitious:?}"
    );
}

/// Fuzzing the FMU state and the value access of a model in process (the fuzz targets of `fuzz/`
/// call it with libFuzzer's bytes). The first byte selects what the rest is:
/// - 0: serialized-state bytes as an importer could pass them (`fmi2DeSerializeFMUstate`);
/// - 1: a snapshot payload, sealed with a valid header and checksum ([`Instance::seal_payload`]), so
///   that the decoding and the validation behind the checksum are reached;
/// - otherwise: a sequence of 11-byte records (value reference, type, 8 value bytes) set on an
///   initialized instance, with a step after each fourth one and every variable read at the end.
///
/// A state that is accepted is restored and stepped. Any panic is a finding (the C entry points
/// would turn it into `fmi2Fatal`).
pub fn fuzz_instance<M: Model>(data: &[u8]) {
    let mut inst = Instance::<M>::new("fuzz");
    let (t0, h) = (M::INFO.start_time, M::INFO.step_size);
    let _ = inst.setup_experiment(t0, None);
    let _ = inst.enter_initialization_mode();
    if inst.exit_initialization_mode() != Status::Ok {
        return;
    }
    let _ = inst.do_step(t0, h);
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let step_on = |inst: &mut Instance<M>, n: usize| {
        for _ in 0..n {
            let t = inst.get("time");
            let _ = inst.do_step(t, h);
        }
    };
    match mode {
        0 | 1 => {
            let bytes = if mode == 0 {
                rest.to_vec()
            } else {
                inst.seal_payload(rest)
            };
            if let Ok(s) = inst.deserialize_state(&bytes)
                && inst.restore_state(&s) == Status::Ok
            {
                step_on(&mut inst, 3);
            }
        }
        _ => {
            let n_vars = inst.meta().table.vars.len() as u32 + 1;
            for (k, rec) in rest.chunks_exact(11).enumerate() {
                let vr = u32::from(u16::from_le_bytes([rec[0], rec[1]])) % n_vars;
                let x = f64::from_le_bytes(rec[3..11].try_into().expect("8 bytes"));
                let _ = match rec[2] % 3 {
                    0 => inst.set_real(&[vr], &[x]),
                    1 => inst.set_integer(&[vr], &[x as i32]),
                    _ => inst.set_boolean(&[vr], &[x.to_bits() & 1 == 1]),
                };
                if k % 4 == 3 {
                    step_on(&mut inst, 1);
                }
            }
            let vrs: Vec<u32> = (0..n_vars).collect();
            let mut out = vec![0.0; vrs.len()];
            let _ = inst.get_real(&vrs, &mut out);
        }
    }
}
