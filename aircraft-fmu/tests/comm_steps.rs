//! Results at communication steps of 5, 10 and 20 ms agree: the internal step (`dt_internal`, default
//! 5 ms) does the integration and the autopilot ticks on its own grid (`dt_autopilot`, default 5 ms), so
//! the three runs take the same sub-steps and ticks and differ only by rounding of the sub-step size and
//! of the time grid. Stated tolerance: 1e-6 in every compared output (m, m/s, rad,
//! N), over 30 s of manoeuvring flight (speed, height and course steps), with and without turbulence.

mod common;
use common::*;

/// `(dt_internal, dt_autopilot)` to set, or None for the defaults.
type Rates = Option<(f64, f64)>;

fn manoeuvre(h: f64, turbulence: i32, rates: Rates) -> Vec<Sample> {
    let mut inst = Inst::new("aircraft");
    assert_eq!(
        inst.set_int("turbulence", turbulence),
        fmi2_export::Status::Ok
    );
    if let Some((dt, dt_ap)) = rates {
        assert_eq!(inst.set("dt_internal", dt), fmi2_export::Status::Ok);
        assert_eq!(inst.set("dt_autopilot", dt_ap), fmi2_export::Status::Ok);
    }
    assert_eq!(inst.init(0.0, None), fmi2_export::Status::Ok);
    // Inputs change at multiples of 20 ms so that every grid sees them at the same instant.
    run(&mut inst, 30.0, h, |t, i| {
        if t >= 2.0 - 1e-9 {
            i.set("V_k_des", 22.0);
        }
        if t >= 6.0 - 1e-9 {
            i.set("chi_des", 0.8);
            i.set("h_des", 20.0);
        }
    })
}

fn compare(turbulence: i32, rates: Rates) -> f64 {
    let r20 = manoeuvre(0.02, turbulence, rates);
    let r10 = manoeuvre(0.01, turbulence, rates);
    let r05 = manoeuvre(0.005, turbulence, rates);
    let mut worst: f64 = 0.0;
    for (k, a) in r20.iter().enumerate() {
        for b in [&r10[2 * k], &r05[4 * k]] {
            assert!((a.t - b.t).abs() < 1e-9);
            for (p, q) in [
                (a.x, b.x),
                (a.y, b.y),
                (a.h, b.h),
                (a.v_k, b.v_k),
                (a.chi, b.chi),
                (a.phi, b.phi),
                (a.theta, b.theta),
                (a.t_cmd, b.t_cmd),
                (a.delta_e, b.delta_e),
            ] {
                worst = worst.max((p - q).abs());
            }
        }
    }
    // The manoeuvre really happened.
    let last = r20.last().unwrap();
    assert!(
        (last.v_k - 22.0).abs() < 0.3
            && (last.chi - 0.8).abs() < 0.05
            && (last.h - 20.0).abs() < 1.0
    );
    worst
}

#[test]
fn communication_steps_of_5_10_20_ms_agree() {
    let still = compare(0, None);
    let turb = compare(2, None);
    println!(
        "largest difference between 5/10/20 ms communication steps over 30 s: still air {still:.2e}, moderate turbulence {turb:.2e}"
    );
    assert!(still < 1e-6, "{still}");
    assert!(turb < 1e-6, "{turb}");
}

/// The same with the autopilot held over several sub-steps (2.5 ms sub-steps, a tick every 10 ms): the
/// ticks lie on the autopilot's own grid, so a 5 ms communication step that ends between two ticks
/// changes nothing (its inputs, written every step, wait for the next tick).
#[test]
fn communication_steps_of_5_10_20_ms_agree_with_a_held_autopilot() {
    let rates = Some((0.0025, 0.01));
    let still = compare(0, rates);
    let turb = compare(2, rates);
    println!(
        "held autopilot (2.5 ms sub-steps, 10 ms ticks), largest difference between 5/10/20 ms communication steps over 30 s: still air {still:.2e}, moderate turbulence {turb:.2e}"
    );
    assert!(still < 1e-6, "{still}");
    assert!(turb < 1e-6, "{turb}");
}
