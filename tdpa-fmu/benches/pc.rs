//! Benchmark: cost of one passivity observer + controller step (`popc::pc_step`) while the PC acts
//! every step, the part of the TDPA's `fmi2DoStep` whose cost depends on the solve. Run with
//! `cargo bench -p tdpa-fmu`. Prints the best and the median of several repetitions.
//!
//! Cases: the aircraft's scalar port (TECS's clamped line, 8.25 N s/m, thrust bounds -40 / +60 N about
//! the held command) with a varying command and 50 W of input power against about 300 W of demanded
//! output power, so the PC cuts every command to the energy that entered (the closed form applies);
//! the same commands with the path reaching the lower bound (the bracketed solver); the 2-D port (the
//! bracketed solver, for reference); and the PC off (observer only). Each PC-active case with sigma = 0
//! (the exact PC trusting the model) and with the FMU's default `pc_safety` sigma = 0.2 and a 2 N
//! effort error, whose pessimistic power adds the gain, slope and effort-error terms.

use std::time::Instant;
use tdpa_fmu::popc::{Accounts, PcInput, PcSettings, pc_step};
use tdpa_fmu::port::{EffortModel, PortKind};

const N: usize = 200_000;
const REPS: usize = 7;
const DT: f64 = 0.01;

fn run(kind: PortKind, f_min: f64, enabled: bool, sigma: f64) -> (f64, usize) {
    let model = EffortModel {
        f: 30.0,
        f_min,
        f_max: 60.0,
        df_dv: 8.25,
        v_held: 20.0,
        f_lat: 5.0,
        df_lat_dchi: 400.0,
        chi_held: 0.0,
        chi_act: 0.01,
    };
    let settings = PcSettings {
        safety: sigma,
        ..PcSettings::default()
    };
    let mut acc = Accounts::default();
    let mut active = 0;
    let mut sink = 0.0;
    let start = Instant::now();
    for k in 0..N {
        let ph = k as f64 * 0.001;
        acc.e_in_r += DT * 50.0;
        let inp = PcInput {
            kind,
            model: &model,
            v_hat: 22.0 + ph.sin(),
            chi_hat: 0.05 * ph.cos(),
            v_land: 15.0,
            dt: DT,
            dt_hold: DT,
            unseen: None,
            model_prev: None,
            enabled,
            settings: &settings,
            f_err: if sigma > 0.0 { 2.0 } else { 0.0 },
        };
        let out = pc_step(&mut acc, std::hint::black_box(&inp));
        active += out.active as usize;
        sink += out.v;
    }
    let ns = start.elapsed().as_nanos() as f64 / N as f64;
    std::hint::black_box(sink);
    (ns, active)
}

fn main() {
    println!("TDPA PO/PC step (popc::pc_step): {N} steps, {REPS} repetitions");
    for (label, kind, f_min, enabled, sigma) in [
        (
            "scalar port, PC active, unclamped line",
            PortKind::Scalar,
            -40.0,
            true,
            0.0,
        ),
        ("the same, sigma 0.2", PortKind::Scalar, -40.0, true, 0.2),
        (
            "scalar port, PC active, path reaches f_min = 20 N",
            PortKind::Scalar,
            20.0,
            true,
            0.0,
        ),
        ("2-D port, PC active", PortKind::Vector, -40.0, true, 0.0),
        ("the same, sigma 0.2", PortKind::Vector, -40.0, true, 0.2),
        (
            "scalar port, PC off (observer only)",
            PortKind::Scalar,
            -40.0,
            false,
            0.0,
        ),
    ] {
        let (_, active) = run(kind, f_min, enabled, sigma); // warm-up
        let mut v: Vec<f64> = (0..REPS)
            .map(|_| run(kind, f_min, enabled, sigma).0)
            .collect();
        v.sort_by(f64::total_cmp);
        println!(
            "{label:>52}: {:7.1} ns/step best, {:7.1} median (PC active in {active} of {N} steps)",
            v[0],
            v[REPS / 2]
        );
    }
}
