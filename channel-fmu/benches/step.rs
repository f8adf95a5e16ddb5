//! Benchmark: cost of one 10 ms `fmi2DoStep` of the Channel FMU through its C ABI (the exported `fmi2*`
//! functions of this crate, called directly in-process), with the sender's 16 lanes written and the
//! receiver's 16 lanes read every step (the landing's use). Run with `cargo bench -p channel-fmu`.
//! Prints, for each case, the best and the median of several repetitions of 600 s of simulated time.
//!
//! Cases: nominal delays of 0.1, 1 and 10 s with buffers sized for 1, 10 and 100 s (`max_delay`: 54,
//! 504 and 5004 slots at the default 50 Hz send rate), and the longest with +-0.1 s uniform jitter. A
//! step whose cost does not depend on the delay or the buffer length shows the same time in every row.

use channel_fmu as fmi;
use std::ffi::CString;
use std::time::Instant;

const H: f64 = 0.01;
const STEPS: usize = 60_000; // 600 s
const REPS: usize = 5;

struct Fmu(fmi2_export::ffi::Fmi2Component);

fn vr(name: &str) -> u32 {
    fmi2_export::Instance::<channel_fmu::Channel>::vr(name).expect("variable")
}

impl Fmu {
    fn new(delay: f64, max_delay: f64, jitter: f64) -> Self {
        let name = CString::new("bench").unwrap();
        let guid = CString::new(channel_fmu::__fmi2_meta().guid.clone()).unwrap();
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
        let vrs = [vr("delay"), vr("max_delay"), vr("jitter")];
        let vals = [delay, max_delay, jitter];
        // SAFETY: c is a live instance; arrays of length 3.
        unsafe {
            assert_eq!(fmi::fmi2SetReal(c, vrs.as_ptr(), 3, vals.as_ptr()), 0);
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

/// Run 600 s; returns wall time in ns.
fn run(delay: f64, max_delay: f64, jitter: f64) -> f64 {
    let fmu = Fmu::new(delay, max_delay, jitter);
    let lanes = channel_fmu::lanes::LANES;
    let vr_in: Vec<u32> = lanes.iter().map(|l| vr(l.input)).collect();
    let vr_out: Vec<u32> = lanes.iter().map(|l| vr(l.output)).collect();
    let n = lanes.len();
    let mut input = vec![0.0f64; n];
    let mut out = vec![0.0f64; n];
    let mut sink = 0.0;
    let start = Instant::now();
    for k in 0..STEPS {
        let t = k as f64 * H;
        for (j, v) in input.iter_mut().enumerate() {
            *v = t + j as f64;
        }
        // SAFETY: live instance; arrays match their lengths.
        unsafe {
            assert_eq!(
                fmi::fmi2SetReal(fmu.0, vr_in.as_ptr(), n, input.as_ptr()),
                0
            );
            assert_eq!(fmi::fmi2DoStep(fmu.0, t, H, 1), 0, "fmi2DoStep at t = {t}");
            assert_eq!(
                fmi::fmi2GetReal(fmu.0, vr_out.as_ptr(), n, out.as_mut_ptr()),
                0
            );
        }
        sink += out[0];
    }
    let ns = start.elapsed().as_nanos() as f64;
    std::hint::black_box(sink);
    ns
}

fn main() {
    println!(
        "Channel FMU: {STEPS} x (SetReal 16 lanes, fmi2DoStep(h = {H} s), GetReal 16 lanes) = {} s, 50 Hz sends, {REPS} repetitions",
        STEPS as f64 * H
    );
    for (delay, max_delay, jitter) in [
        (0.1, 1.0, 0.0),
        (1.0, 10.0, 0.0),
        (10.0, 100.0, 0.0),
        (10.0, 100.0, 0.1),
    ] {
        let label = format!("delay {delay} s, max_delay {max_delay} s, jitter {jitter} s");
        let _ = run(delay, max_delay, jitter); // warm-up
        let mut v: Vec<f64> = (0..REPS).map(|_| run(delay, max_delay, jitter)).collect();
        v.sort_by(f64::total_cmp);
        let per = |ns: f64| ns / STEPS as f64;
        println!(
            "{label:>50}: {:8.0} ns/step best, {:8.0} median",
            per(v[0]),
            per(v[REPS / 2])
        );
    }
}
