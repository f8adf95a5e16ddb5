//! The TDPA port: f_est and f_lat_est with their slopes, checked against finite differences of the
//! FMU itself (save_state / restore_state), and the affine prediction against the force actually
//! applied at the first sub-step of the next doStep.

mod common;
use common::{H, instance, step};
use fmi2_export::Status;

/// Drive into a transient (accelerating, turning) so that no term of the request is trivially zero.
fn transient() -> fmi2_export::Instance<ugv_fmu::Ugv> {
    let mut inst = instance(&[]);
    inst.set("V_k_des", 24.0);
    inst.set("chi_des", 0.15);
    for _ in 0..130 {
        step(&mut inst);
    }
    inst
}

#[test]
fn speed_slope_matches_finite_differences_of_the_fmu() {
    let mut inst = transient();
    let v_held = inst.get("V_k_des");
    let f0 = inst.get("f_est");
    let slope = inst.get("df_est_dV");
    assert!(
        (slope - 1650.0 / 2.0).abs() < 1e-9,
        "m_g / tau_v = 825 N.s/m, got {slope}"
    );
    let snap = inst.save_state();
    let applied = |inst: &mut fmi2_export::Instance<ugv_fmu::Ugv>, v: f64| -> f64 {
        assert_eq!(inst.restore_state(&snap), Status::Ok);
        assert_eq!(inst.set("V_k_des", v), Status::Ok);
        step(inst);
        inst.get("f_est_applied")
    };
    for dv in [1e-3, 0.1, 2.0] {
        let up = applied(&mut inst, v_held + dv);
        let down = applied(&mut inst, v_held - dv);
        let fd = (up - down) / (2.0 * dv);
        assert!(
            (fd - slope).abs() < 1e-6 * slope,
            "dV {dv}: FD slope {fd} vs {slope}"
        );
        // The prediction of the applied effort is exact (affine request), for any new command.
        for (v, a) in [(v_held + dv, up), (v_held - dv, down)] {
            let pred = f0 + slope * (v - v_held);
            assert!(
                (pred - a).abs() < 1e-9 * a.abs(),
                "V' {v}: predicted {pred} vs applied {a}"
            );
        }
    }
    // Large changes too (the TDPA may modify the command by several m/s).
    let a = applied(&mut inst, 12.0);
    assert!((f0 + slope * (12.0 - v_held) - a).abs() < 1e-9 * a.abs());
}

#[test]
fn f_est_after_writing_the_command_is_the_applied_request() {
    let mut inst = transient();
    for (v, chi) in [(18.0, 0.0), (21.5, 0.05), (27.0, -0.1)] {
        inst.set("V_k_des", v);
        inst.set("chi_des", chi);
        let f_read = inst.get("f_est");
        step(&mut inst);
        assert_eq!(inst.get("f_est_applied"), f_read);
        // The echo of the command it belongs to (a TDPA pairs the effort with it).
        assert_eq!(inst.get("V_k_des_applied"), v);
        assert_eq!(inst.get("chi_des_applied"), chi);
    }
}

#[test]
fn lateral_slope_matches_finite_differences_of_the_fmu() {
    let mut inst = transient();
    let chi_held = inst.get("chi_des");
    let f0 = inst.get("f_lat_est");
    let slope = inst.get("df_lat_dchi");
    // m_g V_k K_chi.
    assert!((slope - 1650.0 * inst.get("V_k") * 1.0).abs() < 1e-9 * slope);
    assert!(f0.abs() > 100.0, "transient has a lateral request: {f0}");
    let snap = inst.save_state();
    let applied = |inst: &mut fmi2_export::Instance<ugv_fmu::Ugv>, chi: f64| -> f64 {
        assert_eq!(inst.restore_state(&snap), Status::Ok);
        assert_eq!(inst.set("chi_des", chi), Status::Ok);
        step(inst);
        inst.get("f_lat_est_applied")
    };
    for dchi in [1e-4, 0.01, 0.3] {
        let up = applied(&mut inst, chi_held + dchi);
        let down = applied(&mut inst, chi_held - dchi);
        let fd = (up - down) / (2.0 * dchi);
        assert!(
            (fd - slope).abs() < 1e-6 * slope,
            "dchi {dchi}: FD {fd} vs {slope}"
        );
        for (c, a) in [(chi_held + dchi, up), (chi_held - dchi, down)] {
            let pred = f0 + slope * (c - chi_held);
            assert!(
                (pred - a).abs() < 1e-9 * slope.max(a.abs()),
                "chi' {c}: {pred} vs {a}"
            );
        }
    }
    // The lateral request is not limited (the a_y limit acts on the steering, after the request).
    let big = applied(&mut inst, chi_held + 1.0);
    assert!(
        big / 1650.0 > 4.0,
        "request {} m/s2 exceeds a_y_max",
        big / 1650.0
    );
}

#[test]
fn state_restore_replays_bitwise() {
    let mut inst = transient();
    let snap = inst.save_state();
    let run = |inst: &mut fmi2_export::Instance<ugv_fmu::Ugv>| -> Vec<f64> {
        for k in 0..50 {
            inst.set("V_k_des", 20.0 + (k % 7) as f64);
            step(inst);
        }
        ["x", "y", "V_k", "chi", "F_x", "f_est", "f_lat_est"]
            .iter()
            .map(|n| inst.get(n))
            .collect()
    };
    let a = run(&mut inst);
    assert_eq!(inst.restore_state(&snap), Status::Ok);
    let b = run(&mut inst);
    assert_eq!(a, b);
    assert!((inst.time() - (1.3 + 50.0 * H)).abs() < 1e-9);
}
