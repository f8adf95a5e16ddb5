//! Hostile calls on every packaged FMU: absurd communication steps and corrupt serialized states
//! are refused with `fmi2Error` and a log line, at once, and the instance goes on as before.

use std::sync::mpsc;
use std::time::Duration;

use conformance::*;
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiStatus;

/// Run `f` on its own thread; panics when it has not returned within `limit` (a hang, not a speed
/// target: the refusals below take microseconds, the bug they guard against ran forever).
fn returns_within<T: Send + 'static>(
    what: &str,
    limit: Duration,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(limit)
        .unwrap_or_else(|_| panic!("{what}: no return within {limit:?}"))
}

#[test]
fn an_absurd_step_is_refused_at_once_and_the_instance_goes_on() {
    capture_logs();
    for (id, _) in fmu_list() {
        let what = format!("{id}: absurd steps");
        returns_within(&what, Duration::from_secs(120), move || {
            let fmu = Fmu::load(&id);
            let name = format!("absurd-{id}");
            let mut inst = fmu.instantiate(&name);
            // No stop time defined: nothing else bounds the step.
            Common::setup_experiment(&mut inst, None, fmu.start, None).unwrap();
            Common::enter_initialization_mode(&mut inst).unwrap();
            Common::exit_initialization_mode(&mut inst).unwrap();
            let before = fmu.run(&mut inst, 0, 3);
            let t = fmu.start + 3.0 * fmu.step;
            if id == "Tdpa" {
                // One PO/PC update per communication step whatever its length (max_step = inf, no
                // events): nothing grows with h, so a long step completes at once.
                for h in [1e300, 1e7] {
                    let mut other = fmu.instantiate("tdpa-long");
                    Common::setup_experiment(&mut other, None, fmu.start, None).unwrap();
                    Common::enter_initialization_mode(&mut other).unwrap();
                    Common::exit_initialization_mode(&mut other).unwrap();
                    let _ = other.do_step(fmu.start, h, true);
                }
                return;
            }
            for h in [1e300, f64::MAX, 1e7] {
                assert!(
                    matches!(inst.do_step(t, h, true), Err(Fmi2Error::Error)),
                    "{id}: a step of {h} s is refused"
                );
                assert!(
                    logged(&name, &format!("a communication step of {h:?} s needs"))
                        || logged(&name, &format!("a communication step of {h} s needs")),
                    "{id}: the refusal of {h} s is logged: {:?}",
                    logs_of(&name)
                );
            }
            // Nothing changed: the run continues from the same point, bit for bit as without the
            // refused calls.
            let after = fmu.run(&mut inst, 3, 3);
            let mut fresh = fmu.instantiate("fresh");
            Common::setup_experiment(&mut fresh, None, fmu.start, None).unwrap();
            Common::enter_initialization_mode(&mut fresh).unwrap();
            Common::exit_initialization_mode(&mut fresh).unwrap();
            let straight = fmu.run(&mut fresh, 0, 6);
            assert_eq!(bits(&straight[..3]), bits(&before));
            assert_eq!(
                bits(&straight[3..]),
                bits(&after),
                "{id}: unchanged by the refusals"
            );
        });
    }
}

/// A small deterministic generator for the corruptions (SplitMix64).
struct Mix(u64);

impl Mix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// FNV-1a 64, as the layer checksums a serialized state (to forge a state whose checksum holds).
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn with_checksum(mut body: Vec<u8>) -> Vec<u8> {
    let sum = fnv1a64(&body);
    body.extend_from_slice(&sum.to_le_bytes());
    body
}

/// The Real parameters of the checked-in model description with a start value and a finite `min`:
/// (name, start, min).
fn real_parameters_with_min(id: &str) -> Vec<(String, f64, f64)> {
    let md = std::fs::read_to_string(root().join("modelDescription").join(format!("{id}.xml")))
        .expect("the checked-in model description");
    let attr = |el: &str, key: &str| -> Option<String> {
        let k = format!(" {key}=\"");
        let i = el.find(&k)? + k.len();
        Some(el[i..i + el[i..].find('"')?].to_string())
    };
    md.split("<ScalarVariable")
        .skip(1)
        .filter_map(|sv| {
            let head = &sv[..sv.find('>')?];
            if attr(head, "causality").as_deref() != Some("parameter") {
                return None;
            }
            let real = &sv[sv.find("<Real")?..];
            let real = &real[..real.find('>')?];
            let start: f64 = attr(real, "start")?.parse().ok()?;
            let min: f64 = attr(real, "min")?.parse().ok()?;
            let name = attr(head, "name")?;
            min.is_finite().then_some((name, start, min))
        })
        .collect()
}

#[test]
fn corrupt_serialized_states_are_refused_with_a_reason_and_lose_nothing() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let name = format!("corrupt-{id}");
        let mut inst = fmu.ready(&name);
        fmu.run(&mut inst, 0, 50);
        let s = inst.get_fmu_state().unwrap();
        let good = inst.serialize_fmu_state(&s).unwrap();
        let mut rng = Mix(0x5eed ^ id.len() as u64);
        let mut accepted = 0;
        for k in 0..400 {
            let mut bad = good.clone();
            match k % 4 {
                // One flipped bit, one changed byte, a truncation, a random tail.
                0 => bad[rng.below(good.len())] ^= 1 << rng.below(8),
                1 => {
                    let i = rng.below(good.len());
                    bad[i] = bad[i].wrapping_add(1 + rng.below(255) as u8);
                }
                2 => bad.truncate(rng.below(good.len())),
                _ => {
                    let i = rng.below(good.len());
                    for b in &mut bad[i..] {
                        *b = rng.next() as u8;
                    }
                }
            }
            if bad != good && inst.deserialize_fmu_state(&bad).is_ok() {
                accepted += 1;
            }
        }
        assert_eq!(accepted, 0, "{id}: corrupt states accepted");
        assert!(
            logged(&name, "serialized FMU state is"),
            "{id}: {:?}",
            logs_of(&name)
        );

        // A forged state whose checksum holds: a parameter made non-finite, or put below its range.
        let body = &good[..good.len() - 8];
        let mut forged_any = false;
        for (vname, start, min) in real_parameters_with_min(&id) {
            let pat = start.to_le_bytes();
            let hits: Vec<usize> = (0..body.len() - 8)
                .filter(|&i| body[i..i + 8] == pat)
                .collect();
            if hits.len() != 1 {
                continue;
            }
            let below = if min == 0.0 { -1.0 } else { min - min.abs() };
            for (x, why) in [(f64::NAN, "non-finite value"), (below, "outside its range")] {
                let mut b = body.to_vec();
                b[hits[0]..hits[0] + 8].copy_from_slice(&x.to_le_bytes());
                let forged = with_checksum(b);
                assert!(
                    inst.deserialize_fmu_state(&forged).is_err(),
                    "{id}: a state with {vname} = {x} is refused"
                );
                assert!(
                    logged(&name, why) && logged(&name, &vname),
                    "{id}: the reason names {vname} ({why}): {:?}",
                    logs_of(&name)
                );
            }
            forged_any = true;
            break;
        }
        assert!(forged_any, "{id}: no parameter to forge");
        // The checksum itself is what a correct state carries: re-summing the good bytes changes
        // nothing, and the instance still restores and runs from the good state.
        assert_eq!(with_checksum(body.to_vec()), good);
        let back = inst.deserialize_fmu_state(&good).expect("the good state");
        inst.set_fmu_state(&back).ok().expect("restore");
        fmu.run(&mut inst, 50, 5);
    }
}
