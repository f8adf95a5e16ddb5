//! The aircraft's default internal step and autopilot rate (`dt_internal`, `dt_autopilot`) against the
//! 1 ms reference (`dt_internal = dt_autopilot = 1 ms`: RK4 and the autopilot every millisecond) in the
//! full system: the default landing (`fmus/Landing.ssp`, run by the master binary as a user runs it)
//! touches down within 0.02 s and within 2 cm (distance of the touchdown points on the platform,
//! `(dx_td, dy_td)`) of the reference's touchdown. Run `cargo build --release -p landing-master && scripts/package` first.

use std::process::Command;

use conformance::{master, root};

/// Touchdown time tolerance against the reference, s.
const TOL_T: f64 = 0.02;
/// Touchdown position tolerance against the reference (distance in the platform's plane), m.
const TOL_XY: f64 = 0.02;

/// `(landing_time, dx_td, dy_td)` of the default landing with `sets` (`--set` overrides).
fn touchdown(label: &str, sets: &[&str]) -> (f64, f64, f64) {
    let dir = std::env::temp_dir().join(format!("internal-step-{label}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("s.json");
    let mut cmd = Command::new(master());
    cmd.arg("run")
        .arg(root().join("fmus/Landing.ssp"))
        .args(["--stop-when", "ugv.landed", "--stop-when", "ugv.crashed"])
        .args(["--stop-time", "150", "--summary-json"])
        .arg(&json);
    for s in sets {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{label}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let l = &v["domain"]["landing"];
    assert_eq!(l["landed"], serde_json::Value::Bool(true), "{label}: {l}");
    let num = |k: &str| {
        l[k].as_f64()
            .unwrap_or_else(|| panic!("{label}: domain.landing.{k} missing: {l}"))
    };
    (num("landing_time"), num("dx_td"), num("dy_td"))
}

#[test]
fn default_internal_step_lands_where_the_1_ms_reference_lands() {
    let reference = touchdown(
        "reference",
        &["aircraft.dt_internal=0.001", "aircraft.dt_autopilot=0.001"],
    );
    let default = touchdown("default", &[]);
    let (dt, dx, dy) = (
        default.0 - reference.0,
        default.1 - reference.1,
        default.2 - reference.2,
    );
    println!(
        "touchdown, default vs 1 ms reference: t {:.4} vs {:.4} s ({dt:+.2e} s), dx_td {:.5} vs {:.5} m ({dx:+.2e} m), dy_td {:.5} vs {:.5} m ({dy:+.2e} m)",
        default.0, reference.0, default.1, reference.1, default.2, reference.2
    );
    assert!(dt.abs() <= TOL_T, "touchdown time differs by {dt} s");
    let d = dx.hypot(dy);
    assert!(d <= TOL_XY, "touchdown points {d} m apart");
}
