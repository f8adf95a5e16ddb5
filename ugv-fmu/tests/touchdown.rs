//! Touchdown verdicts on crafted aircraft trajectories, driven through the FMU interface like a
//! master would (aircraft true state written at every communication point).
//!
//! The car drives straight at 20 m/s from x = 0 (steady start), so its position is x_g(t) = 20 t.
//! Each trajectory is straight and linear in time relative to the platform, so the touchdown time and
//! the errors at touchdown are known in closed form.

mod common;
use common::{H, instance, step};
use fmi2_export::{Instance, Status};
use ugv_fmu::Ugv;

const H_P: f64 = 1.75; // default platform_height

/// A straight aircraft trajectory relative to the platform centre: position offset (ahead, right)
/// at t = 0, height above the runway at t = 0, relative velocity (along, right) and sink speed.
#[derive(Clone, Copy)]
struct Traj {
    ox: f64,
    oy: f64,
    h0: f64,
    dvx: f64,
    dvy: f64,
    sink: f64,
}

impl Traj {
    fn state(&self, t: f64) -> [(&'static str, f64); 6] {
        [
            ("x_a", 20.0 * t + self.ox + self.dvx * t),
            ("y_a", self.oy + self.dvy * t),
            ("h_a", self.h0 - self.sink * t),
            ("h_dot_a", -self.sink),
            ("vx_a", 20.0 + self.dvx),
            ("vy_a", self.dvy),
        ]
    }
}

/// Fly the trajectory until t_end; `every_step` writes the aircraft state at every communication
/// point, otherwise only once before initialization (the FMU propagates it).
fn fly(tr: Traj, t_end: f64, every_step: bool) -> Instance<Ugv> {
    let s0 = tr.state(0.0);
    let mut inst = instance(&s0);
    let n = (t_end / H).round() as usize;
    for _ in 0..n {
        if every_step {
            for (name, v) in tr.state(inst.time()) {
                inst.set(name, v);
            }
        }
        step(&mut inst);
    }
    inst
}

fn verdict(inst: &mut Instance<Ugv>) -> (bool, bool, bool, i32) {
    (
        inst.get_bool("touchdown"),
        inst.get_bool("landed"),
        inst.get_bool("crashed"),
        inst.get_int("td_outcome"),
    )
}

#[test]
fn gentle_touchdown_inside_the_window_lands_with_exact_errors() {
    // 0.5 m ahead, 0.3 m left, 0.9 m above the surface, sinking 0.3 m/s, 0.2 m/s faster than the car:
    // touchdown at t = 3 s with dx = -(0.5 + 0.2*3) = -1.1 m, dy = +0.3 m.
    let tr = Traj {
        ox: 0.5,
        oy: -0.3,
        h0: H_P + 0.9,
        dvx: 0.2,
        dvy: 0.0,
        sink: 0.3,
    };
    for every_step in [true, false] {
        let mut inst = fly(tr, 4.0, every_step);
        assert_eq!(verdict(&mut inst), (true, true, false, 1));
        let t_td = inst.get("t_td");
        assert!((t_td - 3.0).abs() < 1e-9, "t_td {t_td}");
        assert!(
            (inst.get("dx_td") + 1.1).abs() < 1e-6,
            "dx_td {}",
            inst.get("dx_td")
        );
        assert!((inst.get("dy_td") - 0.3).abs() < 1e-9);
        assert!((inst.get("dvz_td") - 0.3).abs() < 1e-12);
        assert!((inst.get("dvxy_td") - 0.2).abs() < 1e-9);
    }
}

#[test]
fn verdict_is_latched() {
    let tr = Traj {
        ox: 0.0,
        oy: 0.0,
        h0: H_P + 0.3,
        dvx: 0.0,
        dvy: 0.0,
        sink: 0.3,
    };
    let mut inst = fly(tr, 1.5, true);
    assert_eq!(verdict(&mut inst), (true, true, false, 1));
    let (t_td, dx_td) = (inst.get("t_td"), inst.get("dx_td"));
    // The aircraft then leaves sideways and falls to the runway: nothing changes.
    inst.set("vy_a", 15.0);
    inst.set("h_dot_a", -3.0);
    for _ in 0..200 {
        step(&mut inst);
    }
    assert!(inst.get("h_rel") < -H_P, "aircraft below the runway now");
    assert_eq!(verdict(&mut inst), (true, true, false, 1));
    assert_eq!((inst.get("t_td"), inst.get("dx_td")), (t_td, dx_td));
}

#[test]
fn descending_outside_the_footprint_is_no_touchdown_until_the_ground() {
    // 3 m behind the centre (half-length 2 m): passes the surface height at t = 1 s, misses.
    let tr = Traj {
        ox: -3.0,
        oy: 0.0,
        h0: H_P + 0.3,
        dvx: 0.0,
        dvy: 0.0,
        sink: 0.3,
    };
    let mut inst = fly(tr, 3.0, true);
    assert!(inst.get("h_rel") < -0.5);
    assert_eq!(verdict(&mut inst), (false, false, false, 0));
    assert_eq!(inst.get("t_td"), -1.0);
    // Reaches the runway at t = 2.05 / 0.3 = 6.833 s: ground strike.
    let mut inst = fly(tr, 7.0, true);
    assert_eq!(verdict(&mut inst), (false, false, true, 5));
    assert!(
        (inst.get("t_td") - 2.05 / 0.3).abs() < 1.001e-3,
        "t_td {}",
        inst.get("t_td")
    );
}

#[test]
fn too_fast_a_sink_is_a_crash_on_the_platform() {
    let tr = Traj {
        ox: 0.0,
        oy: 0.0,
        h0: H_P + 1.5,
        dvx: 0.0,
        dvy: 0.0,
        sink: 1.5,
    };
    let mut inst = fly(tr, 1.5, true);
    assert_eq!(verdict(&mut inst), (true, false, true, 3));
    assert!((inst.get("dvz_td") - 1.5).abs() < 1e-12);
    assert!((inst.get("t_td") - 1.0).abs() < 1e-9);
}

#[test]
fn touchdowns_outside_the_landing_limits_are_neither_landed_nor_crashed() {
    let cases = [
        // (what, trajectory)
        (
            "|dx| 1.7 > 1.5",
            Traj {
                ox: 1.7,
                oy: 0.0,
                h0: H_P + 0.3,
                dvx: 0.0,
                dvy: 0.0,
                sink: 0.3,
            },
        ),
        (
            "|dy| 2.2 > 2.0",
            Traj {
                ox: 0.0,
                oy: 2.2,
                h0: H_P + 0.3,
                dvx: 0.0,
                dvy: 0.0,
                sink: 0.3,
            },
        ),
        (
            "sink 0.7 > 0.5",
            Traj {
                ox: 0.0,
                oy: 0.0,
                h0: H_P + 0.7,
                dvx: 0.0,
                dvy: 0.0,
                sink: 0.7,
            },
        ),
        (
            "dvxy 1.5 > 1.0",
            Traj {
                ox: 0.0,
                oy: 0.0,
                h0: H_P + 0.3,
                dvx: 0.9,
                dvy: 1.2,
                sink: 0.3,
            },
        ),
    ];
    for (what, tr) in cases {
        let mut inst = fly(tr, 1.5, true);
        assert_eq!(verdict(&mut inst), (true, false, false, 2), "{what}");
        assert!((inst.get("t_td") - 1.0).abs() < 1e-9, "{what}");
    }
}

#[test]
fn entering_the_platform_from_the_side_below_its_surface_is_a_crash() {
    // 0.5 m below the surface, 5 m behind, closing at 2 m/s: reaches the edge (dx = 2 m) at 1.5 s.
    let tr = Traj {
        ox: -5.0,
        oy: 0.0,
        h0: H_P - 0.5,
        dvx: 2.0,
        dvy: 0.0,
        sink: 0.0,
    };
    let mut inst = fly(tr, 1.4, true);
    assert_eq!(verdict(&mut inst), (false, false, false, 0));
    let mut inst = fly(tr, 2.0, true);
    assert_eq!(verdict(&mut inst), (false, false, true, 4));
    let t_td = inst.get("t_td");
    assert!((1.5..=1.5 + 1.001e-3).contains(&t_td), "t_td {t_td}");
}

#[test]
fn aircraft_resting_on_the_platform_at_start_is_judged_at_start() {
    let tr = Traj {
        ox: 0.2,
        oy: 0.1,
        h0: H_P - 0.01,
        dvx: 0.0,
        dvy: 0.0,
        sink: 0.0,
    };
    let mut inst = fly(tr, 0.1, true);
    assert_eq!(verdict(&mut inst), (true, true, false, 1));
    assert_eq!(inst.get("t_td"), 0.0);
}

#[test]
fn aircraft_inputs_at_their_start_values_are_not_judged() {
    // A master that does not propagate initial values (FMPy's simulate_ssp) leaves every aircraft
    // input at 0 for the first step: no verdict until the aircraft has been seen above the runway.
    let mut inst = Instance::<Ugv>::new("ugv");
    assert_eq!(inst.init(0.0, None), Status::Ok);
    for k in 0..10 {
        assert_eq!(inst.do_step(k as f64 * H, H), Status::Ok);
    }
    assert_eq!(verdict(&mut inst), (false, false, false, 0));
    // Then the real aircraft shows up 15 m above the runway and dives into the ground far behind.
    let t0 = inst.time();
    for k in 0..400 {
        let t = t0 + k as f64 * H;
        for (name, v) in [
            ("x_a", -100.0),
            ("y_a", 0.0),
            ("h_a", 15.0 - 5.0 * (t - t0)),
            ("h_dot_a", -5.0),
        ] {
            assert_eq!(inst.set(name, v), Status::Ok);
        }
        assert_eq!(inst.do_step(t, H), Status::Ok);
    }
    assert_eq!(verdict(&mut inst), (false, false, true, 5));
}

#[test]
fn live_relative_outputs_follow_the_aircraft() {
    let tr = Traj {
        ox: 10.0,
        oy: -1.0,
        h0: 30.0,
        dvx: -1.0,
        dvy: 0.5,
        sink: 2.0,
    };
    let mut inst = fly(tr, 2.0, false);
    // At 2 s: aircraft 8 m ahead, 0 m right, at 26 m.
    assert!((inst.get("dx") + 8.0).abs() < 1e-6, "dx {}", inst.get("dx"));
    assert!(inst.get("dy").abs() < 1e-9, "dy {}", inst.get("dy"));
    assert!((inst.get("h_rel") - (26.0 - H_P)).abs() < 1e-9);
    assert_eq!(inst.get("h_platform"), H_P);
}
