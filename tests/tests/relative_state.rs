//! The ground vehicle's relative state (`ugv.dx`, `ugv.dy`, `ugv.h_rel`, the quantities its touchdown
//! verdict judges) is the geometry of the two vehicles at the same instant, in the packaged system's
//! own stepping order and in a Jacobi master.
//!
//! The ground vehicle extrapolates its aircraft inputs over its step with the aircraft's velocity,
//! from the time they hold. Stepped after the aircraft in a Gauss-Seidel order, it receives the state
//! at the end of the step; taken as the state at the communication point, the step would count twice:
//! the aircraft would appear V h = 0.2 m further along (20 m/s, 10 ms) and the touchdown would be
//! detected one step early. The aircraft's `t_state`, connected to the ground vehicle's `t_a`, says
//! which; the system's own order steps the ground vehicle first anyway (README, "The landing system
//! and the master").

use landing_master::{Algorithm, Options, Simulation, System};

/// What one step's extrapolation may leave: half the aircraft's acceleration times h^2 (a few
/// m/s^2 in turbulence, h = 10 ms) is below 1e-3 m; the error this test guards against is 0.2 m.
const TOL: f64 = 1e-3;

fn system() -> System {
    let p = conformance::root().join("fmus/landing");
    System::load(&p).unwrap_or_else(|e| panic!("{}: {e} (run scripts/package)", p.display()))
}

/// Largest |reported - geometric| of dx, dy and h_rel over the default landing in light turbulence,
/// up to the step before the touchdown.
fn largest_error(algorithm: Algorithm, order: Option<&[&str]>) -> [f64; 3] {
    let sys = system();
    let names = [
        "ugv.x",
        "ugv.y",
        "ugv.psi",
        "ugv.h_platform",
        "ugv.dx",
        "ugv.dy",
        "ugv.h_rel",
        "aircraft.x",
        "aircraft.y",
        "aircraft.h",
    ];
    let mut sim = Simulation::new(
        &sys,
        Options {
            stop_time: Some(60.0),
            algorithm,
            order: order.map(|o| o.iter().map(|s| s.to_string()).collect()),
            ssv_files: vec![conformance::root().join("fmus/landing/fig9.ssv")],
            stop_when: vec!["ugv.touchdown".into(), "ugv.crashed".into()],
            record: names.iter().map(|s| s.to_string()).collect(),
            ..Options::default()
        },
    )
    .expect("simulation");
    sim.run().expect("run");
    let s = sim.take_series();
    let col = |n: &str| s.column(n).unwrap_or_else(|| panic!("{n} not recorded"));
    let (xg, yg, psi, hp) = (
        col("ugv.x"),
        col("ugv.y"),
        col("ugv.psi"),
        col("ugv.h_platform"),
    );
    let (dx, dy, h_rel) = (col("ugv.dx"), col("ugv.dy"), col("ugv.h_rel"));
    let (xa, ya, ha) = (col("aircraft.x"), col("aircraft.y"), col("aircraft.h"));
    assert!(s.len() > 1000, "only {} rows", s.len());
    let mut worst = [0.0f64; 3];
    // Row 0 is the initial state, before any step. The last row is the touchdown step, in which the
    // aircraft is already carried (it keeps its offset from the car at the step's start, on the
    // surface), while the verdict holds the crossing: up to one step of relative motion apart.
    for k in 1..s.len() - 1 {
        let (sn, cs) = psi[k].sin_cos();
        let (ex, ey) = (xg[k] - xa[k], yg[k] - ya[k]);
        let want = [cs * ex + sn * ey, -sn * ex + cs * ey, ha[k] - hp[k]];
        for (w, (got, want)) in worst
            .iter_mut()
            .zip([dx[k], dy[k], h_rel[k]].iter().zip(want))
        {
            *w = w.max((got - want).abs());
        }
    }
    worst
}

#[test]
fn gauss_seidel_in_the_system_s_order_reports_the_same_instant_s_geometry() {
    let e = largest_error(Algorithm::GaussSeidel, None);
    assert!(e.iter().all(|v| *v < TOL), "dx, dy, h_rel errors {e:?} m");
}

/// The aircraft stepped before the ground vehicle (what an importer that follows the SSD's element
/// order does): the ground vehicle then receives the aircraft's state of the step's end, stamped
/// with the aircraft's `t_state`, and reports the same geometry (0.247 m off in `ugv.dx` before the
/// stamp existed).
#[test]
fn gauss_seidel_with_the_aircraft_first_reports_the_same_instant_s_geometry() {
    let order = ["tdpa_a", "tdpa_g", "link_ag", "link_ga", "aircraft", "ugv"];
    let e = largest_error(Algorithm::GaussSeidel, Some(&order));
    assert!(e.iter().all(|v| *v < TOL), "dx, dy, h_rel errors {e:?} m");
}

#[test]
fn jacobi_reports_the_same_instant_s_geometry() {
    let e = largest_error(Algorithm::Jacobi, None);
    assert!(e.iter().all(|v| *v < TOL), "dx, dy, h_rel errors {e:?} m");
}
