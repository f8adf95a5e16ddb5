//! Benchmark: cost of one 10 ms `fmi2DoStep` of the Aircraft FMU through its C ABI (the exported
//! `fmi2*` functions of this crate, called directly in-process) and the real-time factor of the FMU
//! alone. Run with `cargo bench -p aircraft-fmu`. Prints, for each case, the best and the median of
//! several repetitions of 60 s of simulated flight.
//!
//! Cases: steady flight (default parameters); the same with a master that writes `V_k_des` and reads
//! `T_cmd` and `dT_cmd_dV` every step (the TDPA's use); moderate turbulence; and, for comparison only,
//! steady flight with the 1 ms reference configuration (`dt_internal = 1 ms`, autopilot every internal
//! step: the configuration the touchdown test compares the default with).

use aircraft_fmu as fmi;
use std::ffi::CString;
use std::time::Instant;

const H: f64 = 0.01;
const STEPS: usize = 6000; // 60 s
const REPS: usize = 7;

struct Fmu(fmi2_export::ffi::Fmi2Component);

/// Default internal step and autopilot period: no parameter written.
const DEFAULT_DT: (f64, f64) = (0.0, 0.0);
/// The 1 ms reference: `dt_internal = dt_autopilot = 1 ms`.
const REFERENCE_DT: (f64, f64) = (0.001, 0.001);

impl Fmu {
    fn new(turbulence: i32, dt: (f64, f64)) -> Self {
        let name = CString::new("bench").unwrap();
        let guid = CString::new(aircraft_fmu::__fmi2_meta().guid.clone()).unwrap();
        // SAFETY: valid C strings; NULL callbacks and resource location are allowed by the layer.
        let c = unsafe {
            fmi::fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let vr_turb = aircraft_fmu_vr("turbulence");
        // SAFETY: c is a live instance; arrays of length 1.
        unsafe {
            assert_eq!(fmi::fmi2SetInteger(c, &vr_turb, 1, &turbulence), 0);
            if dt != DEFAULT_DT {
                let vr = [
                    aircraft_fmu_vr("dt_internal"),
                    aircraft_fmu_vr("dt_autopilot"),
                ];
                let v = [dt.0, dt.1];
                assert_eq!(fmi::fmi2SetReal(c, vr.as_ptr(), 2, v.as_ptr()), 0);
            }
            assert_eq!(fmi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi::fmi2EnterInitializationMode(c), 0);
            assert_eq!(fmi::fmi2ExitInitializationMode(c), 0);
        }
        Fmu(c)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once.
        unsafe { fmi::fmi2FreeInstance(self.0) }
    }
}

fn aircraft_fmu_vr(name: &str) -> u32 {
    fmi2_export::Instance::<aircraft_fmu::Aircraft>::vr(name).expect("variable")
}

/// Run 60 s; returns wall time in ns.
fn run(turbulence: i32, with_io: bool, dt: (f64, f64)) -> f64 {
    let fmu = Fmu::new(turbulence, dt);
    let vr_in = [aircraft_fmu_vr("V_k_des")];
    let vr_out = [aircraft_fmu_vr("T_cmd"), aircraft_fmu_vr("dT_cmd_dV")];
    let mut out = [0.0f64; 2];
    let start = Instant::now();
    let mut sink = 0.0;
    for k in 0..STEPS {
        let t = k as f64 * H;
        // SAFETY: live instance; arrays match their lengths.
        unsafe {
            if with_io {
                let v = 20.0 + 0.1 * ((k / 100) % 2) as f64;
                assert_eq!(fmi::fmi2SetReal(fmu.0, vr_in.as_ptr(), 1, &v), 0);
            }
            let s = fmi::fmi2DoStep(fmu.0, t, H, 1);
            assert_eq!(s, 0, "fmi2DoStep failed at t = {t}");
            if with_io {
                assert_eq!(
                    fmi::fmi2GetReal(fmu.0, vr_out.as_ptr(), 2, out.as_mut_ptr()),
                    0
                );
                sink += out[0] + out[1];
            }
        }
    }
    let ns = start.elapsed().as_nanos() as f64;
    std::hint::black_box(sink);
    ns
}

fn main() {
    let filter = std::env::args().skip(1).find(|a| !a.starts_with("--"));
    println!(
        "Aircraft FMU: {STEPS} x fmi2DoStep(h = {H} s) = {} s of flight, default dt_internal and dt_autopilot unless stated, {REPS} repetitions",
        STEPS as f64 * H
    );
    for (label, turb, io, dti) in [
        ("steady flight, doStep only", 0, false, DEFAULT_DT),
        (
            "steady flight + SetReal(V_k_des) + GetReal(T_cmd, dT_cmd_dV) per step",
            0,
            true,
            DEFAULT_DT,
        ),
        ("moderate turbulence, doStep only", 2, false, DEFAULT_DT),
        (
            "(comparison) steady flight, 1 ms reference, doStep only",
            0,
            false,
            REFERENCE_DT,
        ),
        (
            "(comparison) steady flight, dt_internal = 2.5 ms, dt_autopilot = 5 ms",
            0,
            false,
            (0.0025, 0.005),
        ),
    ] {
        // `cargo bench -p aircraft-fmu -- WORD`: only the cases whose label contains WORD (for perf).
        if filter.as_ref().is_some_and(|f| !label.contains(f.as_str())) {
            continue;
        }
        let _ = run(turb, io, dti); // warm-up
        let mut v: Vec<f64> = (0..REPS).map(|_| run(turb, io, dti)).collect();
        v.sort_by(f64::total_cmp);
        let per = |ns: f64| ns / STEPS as f64;
        let (best, med) = (per(v[0]), per(v[REPS / 2]));
        let rtf = |ns_per_step: f64| H * 1e9 / ns_per_step;
        println!(
            "{label:>72}: {best:8.0} ns/doStep best, {med:8.0} median; real-time factor {:7.0} best, {:7.0} median",
            rtf(best),
            rtf(med)
        );
    }
}
