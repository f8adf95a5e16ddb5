//! The aircraft inputs' time stamp `t_a`: the relative state is the geometry of one instant whether a
//! master hands over the aircraft's state of the step's start (Jacobi, or Gauss-Seidel with the ground
//! vehicle first) or of its end (Gauss-Seidel with the aircraft first), and a stamp that is not within
//! one step of the model time is ignored with a warning, not a silent shift of the aircraft.
//!
//! The car drives straight at 20 m/s from x = 0; the aircraft flies 5 m behind it at the same speed,
//! 20 m up, so `dx` (platform minus aircraft) is 5 m at every instant.

mod common;
use common::{H, instance};
use fmi2_export::{Instance, Status};
use ugv_fmu::Ugv;

fn aircraft(t: f64) -> [(&'static str, f64); 6] {
    [
        ("x_a", 20.0 * t - 5.0),
        ("y_a", 0.0),
        ("h_a", 20.0),
        ("h_dot_a", 0.0),
        ("vx_a", 20.0),
        ("vy_a", 0.0),
    ]
}

/// Run 1 s; before each step write the aircraft's state at `t + lead` (0: Jacobi, H: the aircraft
/// stepped first), with the stamp `t + lead` when `stamped`. Returns the largest |dx - 5| m.
fn largest_dx_error(lead: f64, stamped: bool) -> f64 {
    let mut inst = instance(&aircraft(0.0));
    let mut worst = 0.0f64;
    for _ in 0..100 {
        let t = inst.time();
        for (name, v) in aircraft(t + lead) {
            inst.set(name, v);
        }
        if stamped {
            inst.set("t_a", t + lead);
        }
        assert_eq!(inst.do_step(t, H), Status::Ok);
        worst = worst.max((inst.get("dx") - 5.0).abs());
    }
    worst
}

#[test]
fn the_stamp_tells_the_step_s_start_from_its_end() {
    assert!(largest_dx_error(0.0, false) < 1e-9, "Jacobi, unstamped");
    assert!(largest_dx_error(0.0, true) < 1e-9, "Jacobi, stamped t");
    assert!(
        largest_dx_error(H, true) < 1e-9,
        "aircraft first, stamped t + h"
    );
    // Unstamped, the end-of-step state counts the step twice: V h = 0.2 m.
    let e = largest_dx_error(H, false);
    assert!(
        (e - 20.0 * H).abs() < 1e-9,
        "aircraft first, unstamped: {e}"
    );
}

#[test]
fn a_stamp_far_from_the_model_time_is_ignored_with_one_warning() {
    // A host that holds the unconnected input at 0 (its start value) while time runs on.
    let mut inst: Instance<Ugv> = instance(&aircraft(0.0));
    let mut statuses = Vec::new();
    for k in 0..100 {
        let t = inst.time();
        for (name, v) in aircraft(t) {
            inst.set(name, v);
        }
        inst.set("t_a", 0.0);
        statuses.push(inst.do_step(t, H));
        // (At t = h the stamp 0 is still a possible one and is taken.)
        if k >= 2 {
            assert!(
                (inst.get("dx") - 5.0).abs() < 1e-9,
                "the stamp is ignored at {t}"
            );
        }
    }
    // 0 is within one step of t at the first two steps, then ignored: one warning, then OK.
    assert_eq!(statuses[..3], [Status::Ok, Status::Ok, Status::Warning]);
    assert!(statuses[3..].iter().all(|s| *s == Status::Ok));
    let log = fmi2_export::testing::log_tail(&inst);
    assert!(
        log.iter().any(|l| l.status == Status::Warning
            && l.message.contains("input t_a ignored")
            && l.message.contains("not within one communication step")),
        "{log:?}"
    );
}
