//! FMI 2.0 Co-Simulation conformance of every packaged FMU (`fmus/fmus.txt`), driven through the Rust
//! `fmi` crate and the raw C ABI. Each check loops over the list, so a new FMU is covered by one line.

use std::collections::BTreeSet;
use std::ffi::CString;

use conformance::*;
use fmi::fmi2::binding;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::{CallbackFunctions, Fmi2Error};
use fmi::traits::{FmiImport, FmiStatus};

#[test]
fn exports_exactly_the_34_cs_functions() {
    for (id, _) in fmu_list() {
        let so = zip_entry(&fmu_path(&id), &format!("binaries/linux64/{id}.so"));
        let dir = std::env::temp_dir().join(format!("conformance-nm-{id}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let lib = dir.join(format!("{id}.so"));
        std::fs::write(&lib, so).unwrap();
        let out = std::process::Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(&lib)
            .output()
            .expect("nm (binutils) must be installed: scripts/setup does it");
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout);
        let exported: BTreeSet<String> = text
            .lines()
            .filter_map(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                // Functions and data symbols; version-definition entries (type A) are not symbols.
                (f.len() == 3 && f[1] != "A").then(|| f[2].to_string())
            })
            .collect();
        let want: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
        assert_eq!(
            exported, want,
            "{id}: nm -D shows exactly the 34 FMI 2.0 CS functions"
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}

#[test]
fn checked_in_model_description_is_the_packaged_one() {
    for (id, _) in fmu_list() {
        let packaged = zip_entry(&fmu_path(&id), "modelDescription.xml");
        let checked_in = std::fs::read(root().join("modelDescription").join(format!("{id}.xml")))
            .unwrap_or_else(|_| {
                panic!(
                    "modelDescription/{id}.xml is missing: run scripts/update-model-descriptions"
                )
            });
        assert!(
            packaged == checked_in,
            "modelDescription/{id}.xml is stale: run scripts/update-model-descriptions"
        );
        let md = String::from_utf8(packaged).unwrap();
        let doc = String::from_utf8(zip_entry(&fmu_path(&id), "documentation/index.html")).unwrap();
        assert!(
            doc.contains("<table>"),
            "{id}: documentation/index.html lists the variables"
        );
        assert!(md.contains(&format!("modelIdentifier=\"{id}\"")));
    }
}

#[test]
fn full_calling_sequence_runs_the_default_experiment() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let mut inst = fmu.instantiate("seq");
        assert_eq!(Common::get_version(&inst), "2.0");
        assert_eq!(Common::get_types_platform(&inst), "default");
        Common::set_debug_logging(&mut inst, true, &[]).expect("set debug logging");
        Common::setup_experiment(&mut inst, None, fmu.start, Some(fmu.stop)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        // Reads in initialization mode are allowed (libcosim reads every variable there).
        let vrs: Vec<u32> = fmu.reals.iter().map(|(vr, _)| *vr).collect();
        let mut v = vec![0.0; vrs.len()];
        Common::get_real(&mut inst, &vrs, &mut v).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        let n = ((fmu.stop - fmu.start) / fmu.step).round() as usize;
        let rows = fmu.run(&mut inst, 0, n);
        for (k, row) in rows.iter().enumerate() {
            for (x, (_, name)) in row.iter().zip(&fmu.reals) {
                assert!(x.is_finite(), "{id}: {name} = {x} at step {k}");
            }
        }
        assert!(
            (rows.last().unwrap()[0] - fmu.stop).abs() < 1e-9,
            "{id}: time reached the stop time"
        );
        Common::terminate(&mut inst).unwrap();
        // Reads after termination are allowed.
        Common::get_real(&mut inst, &vrs, &mut v).unwrap();
        Common::reset(&mut inst).unwrap();
    }
}

#[test]
fn illegal_calls_return_error_with_a_log_line_and_keep_the_instance() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let name = format!("illegal-{id}");
        let mut inst = fmu.instantiate(&name);
        // Step before initialization.
        assert!(matches!(
            inst.do_step(0.0, fmu.step, true),
            Err(Fmi2Error::Error)
        ));
        assert!(logged(
            &name,
            "fmi2DoStep: Illegal call sequence: not allowed in state Instantiated"
        ));
        Common::setup_experiment(&mut inst, None, fmu.start, Some(fmu.start + 1.0)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        // Wrong communication point, h <= 0, past the defined stop time.
        assert!(matches!(
            inst.do_step(fmu.start + 0.5, fmu.step, true),
            Err(Fmi2Error::Error)
        ));
        assert!(logged(&name, "expected currentCommunicationPoint"));
        assert!(matches!(
            inst.do_step(fmu.start, 0.0, true),
            Err(Fmi2Error::Error)
        ));
        assert!(matches!(
            inst.do_step(fmu.start, -fmu.step, true),
            Err(Fmi2Error::Error)
        ));
        assert!(logged(&name, "must be > 0"));
        assert!(matches!(
            inst.do_step(fmu.start, 2.0, true),
            Err(Fmi2Error::Error)
        ));
        assert!(logged(&name, "passes the defined stop time"));
        // A fixed parameter after initialization.
        if let Some((vr, pname, start)) = &fmu.fixed_real_parameter {
            assert!(matches!(
                Common::set_real(&mut inst, &[*vr], &[*start]),
                Err(Fmi2Error::Error)
            ));
            assert!(logged(
                &name,
                &format!("fixed parameter {pname} cannot be set after initialization")
            ));
        }
        // Unknown value reference.
        let mut v = [0.0];
        assert!(matches!(
            Common::get_real(&mut inst, &[999_999], &mut v),
            Err(Fmi2Error::Error)
        ));
        assert!(logged(&name, "unknown value reference 999999"));
        // A NaN input is refused and the old value kept.
        if let Some((vr, iname, _)) = fmu.real_inputs.first() {
            let mut before = [0.0];
            Common::get_real(&mut inst, &[*vr], &mut before).unwrap();
            assert!(matches!(
                Common::set_real(&mut inst, &[*vr], &[f64::NAN]),
                Err(Fmi2Error::Error)
            ));
            assert!(logged(
                &name,
                &format!("non-finite value NaN for {iname} refused")
            ));
            let mut after = [0.0];
            Common::get_real(&mut inst, &[*vr], &mut after).unwrap();
            assert_eq!(before[0].to_bits(), after[0].to_bits());
        }
        // Unsupported functions: logged errors, no crash.
        assert!(matches!(inst.cancel_step(), Err(Fmi2Error::Error)));
        assert!(logged(&name, "fmi2CancelStep: not supported"));
        // The instance lost nothing: it still steps.
        inst.do_step(fmu.start, fmu.step, true)
            .expect("steps after refused calls");
    }
}

/// Raw C calls the fmi crate cannot make: NULL arrays, a wrong GUID, NULL instance names.
#[test]
fn null_arguments_and_wrong_guid_are_refused_without_a_crash() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let b: binding::Fmi2Binding = fmu.import.binding(&id).expect("binding");
        let cb = CallbackFunctions::default();
        let guid = CString::new(fmu.import.model_description().guid.clone()).unwrap();
        let name = CString::new(format!("raw-{id}")).unwrap();
        let res = CString::new("file:///tmp/no%20such/resources/").unwrap();
        unsafe {
            let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                1,
                wrong.as_ptr(),
                res.as_ptr(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(c.is_null(), "{id}: wrong GUID gives NULL");
            assert!(logged(&format!("raw-{id}"), "Wrong GUID"));
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                0,
                guid.as_ptr(),
                res.as_ptr(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(c.is_null(), "{id}: Model Exchange is refused");
            let empty = CString::new("").unwrap();
            let c = b.fmi2Instantiate(
                empty.as_ptr(),
                1,
                guid.as_ptr(),
                res.as_ptr(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(c.is_null(), "{id}: empty instance name is refused");
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(c.is_null(), "{id}: NULL GUID is refused");
            // NULL callbacks, NULL resource location: accepted.
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(
                !c.is_null(),
                "{id}: NULL callbacks and resource location are accepted"
            );
            b.fmi2FreeInstance(c);
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                res.as_ptr(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(b.fmi2SetupExperiment(c, 0, 0.0, fmu.start, 0, 0.0), 0);
            assert_eq!(b.fmi2EnterInitializationMode(c), 0);
            assert_eq!(b.fmi2ExitInitializationMode(c), 0);
            let mut v = [0.0f64; 2];
            let vrs = [0u32, 1];
            assert_eq!(b.fmi2GetReal(c, std::ptr::null(), 1, v.as_mut_ptr()), 3);
            assert_eq!(b.fmi2GetReal(c, vrs.as_ptr(), 1, std::ptr::null_mut()), 3);
            assert!(logged(
                &format!("raw-{id}"),
                "argument value must not be NULL"
            ));
            assert_eq!(b.fmi2SetReal(c, std::ptr::null(), 2, v.as_ptr()), 3);
            assert_eq!(
                b.fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()),
                0,
                "nvr = 0 is OK"
            );
            assert_eq!(b.fmi2GetReal(c, vrs.as_ptr(), 1, v.as_mut_ptr()), 0);
            assert_eq!(v[0], fmu.start, "vr 0 is time");
            let mut state: binding::fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(b.fmi2GetFMUstate(c, std::ptr::null_mut()), 3);
            assert_eq!(b.fmi2SetFMUstate(c, std::ptr::null_mut()), 3);
            assert_eq!(
                b.fmi2FreeFMUstate(c, &mut state),
                0,
                "freeing a NULL state is a no-op"
            );
            let junk = [1u8, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17];
            assert_eq!(
                b.fmi2DeSerializeFMUstate(c, junk.as_ptr() as _, junk.len(), &mut state),
                3
            );
            assert!(logged(&format!("raw-{id}"), "not a serialized FMU state"));
            assert!(state.is_null());
            let mut t = 0.0;
            assert_eq!(b.fmi2GetRealStatus(c, 2, &mut t), 0);
            assert_eq!(
                b.fmi2GetStatus(c, 0, std::ptr::null_mut()),
                2,
                "unavailable status: Discard"
            );
            assert_eq!(
                b.fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1),
                3,
                "NULL instance"
            );
            assert_eq!(b.fmi2DoStep(c, fmu.start, fmu.step, 1), 0);
            b.fmi2FreeInstance(c);
            b.fmi2FreeInstance(std::ptr::null_mut());
        }
    }
}

#[test]
fn two_instances_on_two_threads_match_one_after_the_other() {
    for (id, _) in fmu_list() {
        let sequential: Vec<Vec<Vec<f64>>> = (0..2)
            .map(|i| {
                let fmu = Fmu::load(&id);
                let mut inst = fmu.ready(&format!("seq{i}"));
                fmu.run(&mut inst, 0, 300)
            })
            .collect();
        let parallel: Vec<Vec<Vec<f64>>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..2)
                .map(|i| {
                    let id = id.clone();
                    s.spawn(move || {
                        let fmu = Fmu::load(&id);
                        let mut inst = fmu.ready(&format!("par{i}"));
                        fmu.run(&mut inst, 0, 300)
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(bits(&sequential[0]), bits(&parallel[0]), "{id}");
        assert_eq!(bits(&sequential[1]), bits(&parallel[1]), "{id}");
    }
}

#[test]
fn reset_rerun_and_state_restore_are_bitwise_identical() {
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let mut inst = fmu.ready("state");
        let first = fmu.run(&mut inst, 0, 200);
        Common::reset(&mut inst).unwrap();
        Common::setup_experiment(&mut inst, None, fmu.start, Some(fmu.stop)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        let again = fmu.run(&mut inst, 0, 200);
        assert_eq!(bits(&first), bits(&again), "{id}: reset and rerun");

        // Save at step 100, continue, restore, continue again, and through serialized bytes.
        Common::reset(&mut inst).unwrap();
        Common::setup_experiment(&mut inst, None, fmu.start, Some(fmu.stop)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        fmu.run(&mut inst, 0, 100);
        let saved = inst.get_fmu_state().expect("get state");
        let bytes = inst.serialize_fmu_state(&saved).expect("serialize");
        let straight = fmu.run(&mut inst, 100, 100);
        inst.set_fmu_state(&saved).ok().expect("set state");
        let restored = fmu.run(&mut inst, 100, 100);
        assert_eq!(bits(&straight), bits(&restored), "{id}: save/restore");
        let back = inst.deserialize_fmu_state(&bytes).expect("deserialize");
        inst.set_fmu_state(&back)
            .ok()
            .expect("set deserialized state");
        let deser = fmu.run(&mut inst, 100, 100);
        assert_eq!(bits(&straight), bits(&deser), "{id}: serialize round trip");
        assert_eq!(
            bits(&straight),
            bits(&first[100..200]),
            "{id}: same as the first run"
        );
    }
}

#[test]
fn a_foreign_serialized_state_is_refused() {
    capture_logs();
    let list = fmu_list();
    for (i, (id, _)) in list.iter().enumerate() {
        let fmu = Fmu::load(id);
        let mut inst = fmu.ready(&format!("foreign-{id}"));
        let s = inst.get_fmu_state().unwrap();
        let mut bytes = inst.serialize_fmu_state(&s).unwrap();
        // Another FMU's state, or this one's with a changed GUID, must be refused.
        let other = &list[(i + 1) % list.len()].0;
        if other != id {
            let ofmu = Fmu::load(other);
            let mut oinst = ofmu.ready("other");
            let os = oinst.get_fmu_state().unwrap();
            let obytes = oinst.serialize_fmu_state(&os).unwrap();
            assert!(
                inst.deserialize_fmu_state(&obytes).is_err(),
                "{id} refuses {other}'s state"
            );
        }
        bytes[20] ^= 0x01;
        assert!(
            inst.deserialize_fmu_state(&bytes).is_err(),
            "{id}: corrupted GUID"
        );
        assert!(logged(&format!("foreign-{id}"), "belongs to GUID"));
    }
}

/// Arrays that are valid memory but not aligned for their type (a C importer may pass a pointer
/// into a packed buffer): read and written element by element, with the same values as aligned
/// arrays, and nvr = 0 with any pointers is a no-op.
#[test]
fn misaligned_value_arrays_read_and_write_the_same_values() {
    capture_logs();
    for (id, _) in fmu_list() {
        let fmu = Fmu::load(&id);
        let b: binding::Fmi2Binding = fmu.import.binding(&id).expect("binding");
        let cb = CallbackFunctions::default();
        let guid = CString::new(fmu.import.model_description().guid.clone()).unwrap();
        let name = CString::new(format!("misaligned-{id}")).unwrap();
        let (in_vr, _, start) = fmu.real_inputs[0].clone();
        let out_vrs: Vec<u32> = fmu.reals.iter().map(|(vr, _)| *vr).collect();
        let n = out_vrs.len();
        unsafe {
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &cb as *const _ as _,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(b.fmi2SetupExperiment(c, 0, 0.0, fmu.start, 0, 0.0), 0);
            assert_eq!(b.fmi2EnterInitializationMode(c), 0);
            assert_eq!(b.fmi2ExitInitializationMode(c), 0);
            // A value and a value reference at odd addresses inside byte buffers.
            let mut vbuf = vec![0u8; 8 * (n + 1) + 1];
            let mut rbuf = vec![0u8; 4 * (n + 1) + 1];
            let vp = vbuf.as_mut_ptr().add(1) as *mut f64;
            let rp = rbuf.as_mut_ptr().add(1) as *mut u32;
            assert!(!vp.is_aligned() && !rp.is_aligned());
            let x = start + 0.25;
            rp.write_unaligned(in_vr);
            vp.write_unaligned(x);
            assert_eq!(b.fmi2SetReal(c, rp, 1, vp), 0, "{id}: misaligned set");
            for (i, vr) in out_vrs.iter().enumerate() {
                rp.add(i).write_unaligned(*vr);
            }
            assert_eq!(b.fmi2GetReal(c, rp, n, vp), 0, "{id}: misaligned get");
            let got: Vec<f64> = (0..n).map(|i| vp.add(i).read_unaligned()).collect();
            let mut aligned = vec![0.0; n];
            assert_eq!(
                b.fmi2GetReal(c, out_vrs.as_ptr(), n, aligned.as_mut_ptr()),
                0
            );
            assert_eq!(
                got.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                aligned.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                "{id}"
            );
            let k = out_vrs
                .iter()
                .position(|vr| *vr == in_vr)
                .expect("the input is read back");
            assert_eq!(aligned[k], x, "{id}: the misaligned set took effect");
            // nvr = 0: nothing read or written, whatever the pointers.
            assert_eq!(b.fmi2GetReal(c, rp, 0, vp), 0);
            assert_eq!(b.fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null()), 0);
            b.fmi2FreeInstance(c);
        }
    }
}
