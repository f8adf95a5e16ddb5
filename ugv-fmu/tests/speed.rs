//! Longitudinal behaviour through the FMU interface: steady start, speed step against the designed
//! closed loop, force estimate on speed ramps, drive and brake limits.

mod common;
use common::{H, first_crossing, instance, step};
use ugv_fmu::longitudinal::road_load;
use ugv_fmu::params::Params;

#[test]
fn starts_in_steady_state() {
    let mut inst = instance(&[]);
    let p = Params::default();
    let f0 = inst.get("F_x");
    assert!((f0 - road_load(&p, 20.0)).abs() < 1e-9);
    assert!((inst.get("f_est") - f0).abs() < 1e-9);
    for _ in 0..6000 {
        step(&mut inst);
    }
    // 60 s with the command equal to the initial speed: nothing moves but the car.
    assert!(
        (inst.get("V_k") - 20.0).abs() < 1e-9,
        "V_k {}",
        inst.get("V_k")
    );
    assert!((inst.get("x") - 1200.0).abs() < 1e-6, "x {}", inst.get("x"));
    assert!(inst.get("y").abs() < 1e-12);
    assert!((inst.get("F_x") - f0).abs() < 1e-6);
    assert!(inst.get("a_x").abs() < 1e-9);
}

/// Designed closed loop: V/V_des = 1/(tau_v s + 1), tau_v = 2 s (speed_control.rs; drive lag and limits
/// neglected in the design). 63.2 % rise at tau_v = 2 s and 2 % settling at 3.91 tau_v = 7.82 s.
#[test]
fn speed_step_20_to_25_settles_like_the_designed_first_order_loop() {
    let mut inst = instance(&[]);
    let tau_v = 2.0;
    assert_eq!(inst.set("V_k_des", 25.0), fmi2_export::Status::Ok);
    let (mut ts, mut vs) = (vec![0.0], vec![20.0]);
    for _ in 0..3000 {
        step(&mut inst);
        ts.push(inst.time());
        vs.push(inst.get("V_k"));
    }
    let frac: Vec<f64> = vs.iter().map(|v| (v - 20.0) / 5.0).collect();
    let t63 = first_crossing(&ts, &frac, 1.0 - (-1.0f64).exp()).expect("reaches 63 %");
    let t_settle = ts
        .iter()
        .zip(&frac)
        .filter(|(_, f)| (*f - 1.0).abs() > 0.02)
        .map(|(t, _)| *t)
        .fold(0.0, f64::max);
    let overshoot = frac.iter().cloned().fold(f64::MIN, f64::max) - 1.0;
    println!("t63 = {t63:.3} s, t_settle(2%) = {t_settle:.3} s, overshoot = {overshoot:.4}");
    assert!(
        (t63 / tau_v - 1.0).abs() <= 0.2,
        "t63 = {t63} s vs tau_v = {tau_v} s"
    );
    let t_settle_design = tau_v * 50f64.ln();
    assert!(
        (t_settle / t_settle_design - 1.0).abs() <= 0.2,
        "2 % settling {t_settle} s vs designed {t_settle_design} s"
    );
    assert!(overshoot < 0.01, "overshoot {overshoot}");
    // The drive lag leaves a trace of the slow integral pole (1/tau_vi): 2 mm/s at 30 s.
    assert!(
        (vs.last().unwrap() - 25.0).abs() < 0.01,
        "v(30 s) = {}",
        vs.last().unwrap()
    );
}

/// f_est against the force that actually accelerates the car, measured from the FMU's own speed
/// output: F_meas = m_g dV_k/dt (central difference) + road load(V_k). They differ only by the drive
/// lag: for a first-order lag from equilibrium |f_est - F_x| <= tau_drive max|d f_est/dt|, the stated
/// tolerance (plus 1 N for the finite difference).
#[test]
fn f_est_tracks_accelerating_force_on_speed_ramps() {
    let p = Params::default();
    let mut inst = instance(&[]);
    // 20 -> 25 m/s at +0.5 m/s^2, hold, 25 -> 15 m/s at -1 m/s^2, hold.
    let cmd = |t: f64| -> f64 {
        if t < 10.0 {
            20.0 + 0.5 * t
        } else if t < 20.0 {
            25.0
        } else if t < 30.0 {
            25.0 - (t - 20.0)
        } else {
            15.0
        }
    };
    let n = 4000;
    let (mut v, mut f) = (vec![inst.get("V_k")], vec![inst.get("f_est")]);
    for k in 0..n {
        let t = k as f64 * H;
        inst.set("V_k_des", cmd(t));
        // f_est after writing the command: the request the coming step uses.
        f[k] = inst.get("f_est");
        step(&mut inst);
        v.push(inst.get("V_k"));
        f.push(inst.get("f_est"));
    }
    let mut max_df: f64 = 0.0;
    for k in 1..n {
        max_df = max_df.max(((f[k + 1] - f[k]) / H).abs());
    }
    let tol = p.tau_drive * max_df + 1.0;
    let (mut worst, mut worst_ramp_rel, mut worst_hold): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 1..n {
        let a = (v[k + 1] - v[k - 1]) / (2.0 * H);
        let f_meas = p.m_g * a + road_load(&p, v[k]);
        let err = (f[k] - f_meas).abs();
        worst = worst.max(err);
        let t = k as f64 * H;
        // Inside the ramps, once the ramp transient has settled (4 tau_v after its start).
        if (8.0..10.0).contains(&t) || (28.0..30.0).contains(&t) {
            worst_ramp_rel = worst_ramp_rel.max(err / f_meas.abs());
        }
        // Holding speed after the ramps (5 tau_v after their end).
        if (20.0 - 10.0 * H..20.0).contains(&t) || t >= 40.0 - 10.0 * H {
            worst_hold = worst_hold.max(err);
        }
    }
    println!(
        "max |f_est - F_meas| = {worst:.2} N, bound {tol:.2} N; settled ramps: {worst_ramp_rel:.5}; hold: {worst_hold:.3} N"
    );
    assert!(worst <= tol, "worst {worst} N > {tol} N");
    assert!(
        worst_ramp_rel < 0.015,
        "settled-ramp relative error {worst_ramp_rel}"
    );
    assert!(worst_hold < 1.0, "hold error {worst_hold} N");
}

#[test]
fn drive_power_and_traction_limits_hold() {
    let p = Params::default();
    // Power limit: 20 -> 40 m/s.
    let mut inst = instance(&[]);
    inst.set("V_k_des", 40.0);
    let mut max_power: f64 = 0.0;
    for _ in 0..2000 {
        step(&mut inst);
        let (fx, v) = (inst.get("F_x"), inst.get("V_k"));
        let power = fx * v;
        assert!(power <= p.p_max * (1.0 + 1e-12), "power {power} W at v {v}");
        max_power = max_power.max(power);
    }
    assert!(
        max_power >= 0.999 * p.p_max,
        "power limit never reached: {max_power}"
    );
    // Traction limit: from 2 m/s, command 30 m/s.
    let traction = p.mu * p.k_drive * p.m_g * ugv_fmu::params::G;
    let mut inst = instance(&[("V_k0", 2.0), ("V_k_des", 2.0)]);
    inst.set("V_k_des", 30.0);
    let mut max_fx: f64 = 0.0;
    for _ in 0..300 {
        step(&mut inst);
        let fx = inst.get("F_x");
        assert!(fx <= traction * (1.0 + 1e-12));
        max_fx = max_fx.max(fx);
    }
    assert!(
        max_fx >= 0.999 * traction,
        "traction limit never reached: {max_fx}"
    );
}

#[test]
fn brake_limit_holds_and_car_does_not_reverse() {
    let p = Params::default();
    let mut inst = instance(&[("V_k0", 25.0), ("V_k_des", 25.0)]);
    inst.set("V_k_des", 0.0);
    let mut min_fx: f64 = 0.0;
    let mut min_ax: f64 = 0.0;
    for _ in 0..1500 {
        step(&mut inst);
        let fx = inst.get("F_x");
        assert!(fx >= -p.m_g * p.a_brake * (1.0 + 1e-12));
        min_fx = min_fx.min(fx);
        min_ax = min_ax.min(inst.get("a_x"));
        assert!(inst.get("V_k") >= 0.0);
    }
    assert!(
        min_fx <= -0.999 * p.m_g * p.a_brake,
        "brake limit never reached: {min_fx}"
    );
    // Deceleration is bounded by brakes plus road load at 25 m/s.
    assert!(
        min_ax >= -(p.a_brake + road_load(&p, 25.0) / p.m_g) - 1e-9,
        "a_x {min_ax}"
    );
    // A negative command brakes to a standstill, which is then held: no reversing.
    inst.set("V_k_des", -5.0);
    for _ in 0..100 {
        step(&mut inst);
    }
    assert_eq!(inst.get("V_k"), 0.0);
    let x = inst.get("x");
    for _ in 0..500 {
        step(&mut inst);
        assert_eq!(inst.get("V_k"), 0.0);
    }
    assert_eq!(inst.get("x"), x);
    assert_eq!(inst.get("a_x"), 0.0);
}

/// Anti-windup: large steps that saturate the drive (12 -> 28 m/s: traction then power limit) or the
/// brakes (28 -> 12 m/s) settle without overshoot and without a slow integrator tail. Without
/// anti-windup the 12 -> 28 step overshoots by about 5 %, with conditional integration it creeps for
/// more than 20 s (design study, README).
#[test]
fn saturating_steps_settle_without_windup() {
    for (v0, v1) in [(12.0, 28.0), (28.0, 12.0)] {
        let mut inst = instance(&[("V_k0", v0), ("V_k_des", v0)]);
        inst.set("V_k_des", v1);
        let (mut over, mut t_settle): (f64, f64) = (f64::MIN, 0.0);
        let mut saturated = false;
        let p = Params::default();
        for _ in 0..3000 {
            step(&mut inst);
            let frac = (inst.get("V_k") - v0) / (v1 - v0);
            over = over.max(frac - 1.0);
            if (frac - 1.0).abs() > 0.02 {
                t_settle = inst.time();
            }
            let v = inst.get("V_k");
            let f = inst.get("f_est");
            saturated |= f > ugv_fmu::longitudinal::f_drive_max(&p, v) || f < -p.m_g * p.a_brake;
        }
        println!("{v0} -> {v1}: overshoot {over:.5}, 2 % settling {t_settle:.2} s");
        assert!(saturated, "{v0} -> {v1} must saturate the actuator");
        assert!(over < 0.005, "{v0} -> {v1}: overshoot {over}");
        assert!(t_settle < 10.0, "{v0} -> {v1}: settling {t_settle} s");
    }
}
