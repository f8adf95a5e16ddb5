//! "The FMU never crashes the host, whatever it is sent": seeded random sequences of FMI 2.0 calls,
//! through the C ABI of every packaged FMU (`fmus/fmus.txt`), in any order and state, with any value
//! reference (valid, of another type, unknown) and any value (start values, extremes, NaN, infinities),
//! and doStep with any communication point and step size.
//!
//! Asserted for every call: the FMU returns a valid status (the `fmi` crate panics on anything else),
//! never `fmi2Fatal` (which the layer returns only for a caught panic), and logs a message before every
//! `fmi2Error` or `fmi2Discard`. After each sequence the instance is reset and must run its default
//! experiment again as a fresh instance does: nothing a caller sent can break it for good.

use conformance::*;
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;

/// Sequences per FMU and calls per sequence.
const SEQUENCES: usize = 6;
const CALLS: usize = 400;

/// xorshift64*: a small, seeded generator (no dependency needed for test input).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// The variables of one FMU by type, with the Real start values.
struct Vars {
    reals: Vec<(u32, f64)>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    max_vr: u32,
}

fn vars(fmu: &Fmu) -> Vars {
    let md = fmu.import.model_description();
    let mut v = Vars {
        reals: Vec::new(),
        integers: Vec::new(),
        booleans: Vec::new(),
        max_vr: 0,
    };
    for sv in md.get_model_variables() {
        v.max_vr = v.max_vr.max(sv.value_reference);
        match &sv.elem {
            ScalarVariableElement::Real(r) => {
                v.reals.push((sv.value_reference, r.start.unwrap_or(0.0)))
            }
            ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                v.integers.push(sv.value_reference)
            }
            ScalarVariableElement::Boolean(_) => v.booleans.push(sv.value_reference),
            _ => {}
        }
    }
    v
}

/// A value reference: mostly of the right type, sometimes any variable's, sometimes unknown.
fn vr_of(rng: &mut Rng, own: &[u32], v: &Vars) -> u32 {
    match rng.below(10) {
        0 => v.max_vr + 1 + rng.below(1000) as u32,
        1 => rng.below(v.max_vr as usize + 1) as u32,
        _ if !own.is_empty() => rng.pick(own),
        _ => rng.below(v.max_vr as usize + 1) as u32,
    }
}

fn real_value(rng: &mut Rng, start: f64) -> f64 {
    match rng.below(12) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => rng.pick(&[1e300, -1e300, 1e-300, -0.0, f64::MAX, f64::MIN_POSITIVE]),
        4 => rng.pick(&[0.0, 1.0, -1.0]),
        5 => (rng.unit() - 0.5) * 2e6,
        _ => start * (1.0 + 0.2 * (rng.unit() - 0.5)) + 0.5 * (rng.unit() - 0.5),
    }
}

/// The instance's current time (`time` is value reference 0 in every FMU of the layer).
fn time_of(inst: &mut InstanceCS) -> Option<f64> {
    let mut t = [0.0];
    Common::get_real(inst, &[0], &mut t).ok().map(|_| t[0])
}

/// One random call; returns its name and its outcome (Ok(()) for Ok/Warning).
fn random_call(
    rng: &mut Rng,
    fmu: &Fmu,
    v: &Vars,
    inst: &mut InstanceCS,
    saved: &mut Vec<fmi::fmi2::instance::FmuState>,
) -> (&'static str, Result<(), Fmi2Error>) {
    let ok = |r: Result<fmi::fmi2::Fmi2Res, Fmi2Error>| r.map(|_| ());
    // Weights out of 64: the calls that end a run (terminate, reset) are rare, so that most sequences
    // get into stepping; doStep and setReal are the most frequent.
    match rng.below(64) {
        0..=2 => {
            let start = rng.pick(&[fmu.start, fmu.start, -1.0, 1e9, f64::NAN]);
            let stop = rng.pick(&[None, Some(fmu.stop), Some(start - 1.0), Some(f64::INFINITY)]);
            let tol = rng.pick(&[None, Some(1e-6), Some(-1.0), Some(f64::NAN)]);
            (
                "fmi2SetupExperiment",
                ok(Common::setup_experiment(inst, tol, start, stop)),
            )
        }
        3..=5 => (
            "fmi2EnterInitializationMode",
            ok(Common::enter_initialization_mode(inst)),
        ),
        6..=8 => (
            "fmi2ExitInitializationMode",
            ok(Common::exit_initialization_mode(inst)),
        ),
        9..=20 => {
            let n = 1 + rng.below(3);
            let own: Vec<u32> = v.reals.iter().map(|(vr, _)| *vr).collect();
            let vrs: Vec<u32> = (0..n).map(|_| vr_of(rng, &own, v)).collect();
            let vals: Vec<f64> = vrs
                .iter()
                .map(|vr| {
                    let start = v
                        .reals
                        .iter()
                        .find(|(r, _)| r == vr)
                        .map_or(0.0, |(_, s)| *s);
                    real_value(rng, start)
                })
                .collect();
            ("fmi2SetReal", ok(Common::set_real(inst, &vrs, &vals)))
        }
        21..=23 => {
            let vr = vr_of(rng, &v.integers, v);
            let val = rng.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN, 7]);
            (
                "fmi2SetInteger",
                ok(Common::set_integer(inst, &[vr], &[val])),
            )
        }
        24..=26 => {
            let vr = vr_of(rng, &v.booleans, v);
            let val = rng.pick(&[0, 1, 2, -1]);
            (
                "fmi2SetBoolean",
                ok(Common::set_boolean(inst, &[vr], &[val])),
            )
        }
        27..=30 => {
            let own: Vec<u32> = v.reals.iter().map(|(vr, _)| *vr).collect();
            let vr = vr_of(rng, &own, v);
            let mut out = [0.0];
            ("fmi2GetReal", ok(Common::get_real(inst, &[vr], &mut out)))
        }
        31..=55 => {
            let t_now = time_of(inst).unwrap_or(fmu.start);
            let t = if rng.below(6) == 0 {
                rng.pick(&[t_now + 0.5, t_now - 0.01, f64::NAN, 1e12])
            } else {
                t_now
            };
            let h = rng.pick(&[
                fmu.step,
                fmu.step,
                fmu.step,
                0.5 * fmu.step,
                3.7 * fmu.step,
                0.0,
                -fmu.step,
                f64::NAN,
                f64::INFINITY,
                1e-9,
                0.3,
                // Absurd steps: refused at once (the bound on the work of one call).
                1e300,
                f64::MAX,
                1e7,
            ]);
            ("fmi2DoStep", ok(inst.do_step(t, h, true)))
        }
        56 => ("fmi2Terminate", ok(Common::terminate(inst))),
        57..=62 => match rng.below(3) {
            0 => match inst.get_fmu_state() {
                Ok(s) => {
                    saved.push(s);
                    ("fmi2GetFMUstate", Ok(()))
                }
                Err(e) => ("fmi2GetFMUstate", Err(e)),
            },
            1 if !saved.is_empty() => {
                let k = rng.below(saved.len());
                let r: Result<fmi::fmi2::Fmi2Res, Fmi2Error> = inst.set_fmu_state(&saved[k]).into();
                ("fmi2SetFMUstate", ok(r))
            }
            _ if !saved.is_empty() => {
                let k = rng.below(saved.len());
                match inst.serialize_fmu_state(&saved[k]) {
                    Ok(mut bytes) => {
                        let original = bytes.clone();
                        // Flip a bit, change a byte, truncate, overwrite a tail with noise, append
                        // bytes, or keep the bytes as they are.
                        match rng.below(6) {
                            0 if !bytes.is_empty() => {
                                let i = rng.below(bytes.len());
                                bytes[i] ^= 1 << rng.below(8);
                            }
                            1 if !bytes.is_empty() => {
                                let i = rng.below(bytes.len());
                                bytes[i] = bytes[i].wrapping_add(1 + rng.below(255) as u8);
                            }
                            2 => bytes.truncate(rng.below(bytes.len() + 1)),
                            3 if !bytes.is_empty() => {
                                let i = rng.below(bytes.len());
                                for b in &mut bytes[i..] {
                                    *b = rng.next() as u8;
                                }
                            }
                            4 => bytes.extend((0..1 + rng.below(16)).map(|_| rng.next() as u8)),
                            _ => {}
                        }
                        match inst.deserialize_fmu_state(&bytes) {
                            Ok(s) => {
                                assert_eq!(
                                    bytes, original,
                                    "{}: a corrupted serialized state was accepted",
                                    fmu.id
                                );
                                saved.push(s);
                                ("fmi2DeSerializeFMUstate", Ok(()))
                            }
                            Err(e) => ("fmi2DeSerializeFMUstate", Err(e)),
                        }
                    }
                    Err(e) => ("fmi2SerializeFMUstate", Err(e)),
                }
            }
            _ => (
                "fmi2GetFMUstate",
                inst.get_fmu_state().map(|s| saved.push(s)),
            ),
        },
        _ => ("fmi2Reset", ok(Common::reset(inst))),
    }
}

#[test]
fn random_call_sequences_never_crash_and_every_error_is_logged() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let v = vars(&fmu);
        // The reference: a fresh instance's default run.
        let mut fresh = fmu.ready(&format!("fresh-{id}"));
        let reference = bits(&fmu.run(&mut fresh, 0, 50));
        let mut counts = std::collections::BTreeMap::<(&str, &str), usize>::new();
        for seq in 0..SEQUENCES {
            let name = format!("random-{id}-{seq}");
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ ((seq as u64 + 1) << 32) ^ id.len() as u64);
            let mut inst = fmu.instantiate(&name);
            let mut saved = Vec::new();
            for call in 0..CALLS {
                let before = logs_of(&name).len();
                let (f, r) = random_call(&mut rng, &fmu, &v, &mut inst, &mut saved);
                let outcome = match &r {
                    Ok(()) => "ok",
                    Err(Fmi2Error::Discard) => "discard",
                    Err(Fmi2Error::Error) => "error",
                    Err(Fmi2Error::Fatal) => "fatal",
                    Err(_) => "other",
                };
                *counts.entry((f, outcome)).or_default() += 1;
                assert!(
                    !matches!(r, Err(Fmi2Error::Fatal)),
                    "{id} sequence {seq} call {call}: {f} returned fmi2Fatal: {:?}",
                    logs_of(&name).last()
                );
                if matches!(r, Err(Fmi2Error::Error) | Err(Fmi2Error::Discard)) {
                    assert!(
                        logs_of(&name).len() > before,
                        "{id} sequence {seq} call {call}: {f} returned {outcome} without a log line"
                    );
                }
            }
            // Nothing sent can break the instance for good: reset, and it runs like a fresh one.
            Common::reset(&mut inst)
                .unwrap_or_else(|e| panic!("{id} sequence {seq}: reset: {e:?}"));
            Common::setup_experiment(&mut inst, None, fmu.start, Some(fmu.stop)).expect("setup");
            Common::enter_initialization_mode(&mut inst).expect("enter init");
            Common::exit_initialization_mode(&mut inst)
                .unwrap_or_else(|e| panic!("{id} sequence {seq}: exit init after reset: {e:?}"));
            assert_eq!(
                bits(&fmu.run(&mut inst, 0, 50)),
                reference,
                "{id} sequence {seq}: the run after reset differs from a fresh instance's"
            );
        }
        // The sequences reached the interesting outcomes (steps that succeed and refusals), so the
        // test is not passing by never getting past the first call.
        let n = |f: &str, o: &str| counts.get(&(f, o)).copied().unwrap_or(0);
        assert!(n("fmi2DoStep", "ok") > 50, "{id}: {counts:?}");
        assert!(n("fmi2DoStep", "error") > 50, "{id}: {counts:?}");
        assert!(n("fmi2SetReal", "error") > 50, "{id}: {counts:?}");
        assert!(n("fmi2SetReal", "ok") > 20, "{id}: {counts:?}");
        eprintln!("{id}: {counts:?}");
    }
}
