//! Lateral behaviour: course step against the designed first-order loop, lateral-acceleration,
//! steering-rate and steering-angle limits.

mod common;
use common::{first_crossing, instance, step};

/// Designed course loop: chi_dot = K_chi (chi_des - chi), tau_chi = 1/K_chi = 1 s (course_control.rs).
#[test]
fn course_step_follows_the_designed_first_order_loop() {
    let mut inst = instance(&[]);
    let step_rad = 10f64.to_radians();
    inst.set("chi_des", step_rad);
    let (mut ts, mut fr) = (vec![0.0], vec![0.0]);
    let mut max_ay: f64 = 0.0;
    for _ in 0..800 {
        step(&mut inst);
        ts.push(inst.time());
        fr.push(inst.get("chi") / step_rad);
        max_ay = max_ay.max(inst.get("a_y").abs());
    }
    let t63 = first_crossing(&ts, &fr, 1.0 - (-1.0f64).exp()).expect("reaches 63 %");
    println!("course t63 = {t63:.3} s, max a_y = {max_ay:.3} m/s2");
    assert!((t63 / 1.0 - 1.0).abs() <= 0.2, "t63 {t63} s vs tau_chi 1 s");
    assert!(
        (inst.get("chi") - step_rad).abs() < 1e-4,
        "chi(8 s) {}",
        inst.get("chi")
    );
    // A positive course turns towards +y (right); the car keeps its speed.
    assert!(inst.get("y") > 0.0 && inst.get("vy") > 0.0);
    assert!((inst.get("V_k") - 20.0).abs() < 0.01);
    // 10 deg at 20 m/s asks for at most V K_chi 0.1745 = 3.49 m/s2: below the 4 m/s2 limit.
    assert!(max_ay < 3.6, "max a_y {max_ay}");
}

#[test]
fn large_course_step_is_limited_in_lateral_acceleration_and_steering_rate() {
    let mut inst = instance(&[]);
    inst.set("chi_des", 60f64.to_radians());
    let (mut max_ay, mut max_rate): (f64, f64) = (0.0, 0.0);
    let mut delta_prev = inst.get("delta");
    for _ in 0..1200 {
        step(&mut inst);
        max_ay = max_ay.max(inst.get("a_y").abs());
        let d = inst.get("delta");
        max_rate = max_rate.max((d - delta_prev).abs() / common::H);
        delta_prev = d;
    }
    println!("max a_y = {max_ay:.4} m/s2, max steering rate {max_rate:.4} rad/s");
    assert!(max_ay <= 4.0 * 1.001, "a_y limit: {max_ay}");
    assert!(max_ay >= 4.0 * 0.999, "limit reached: {max_ay}");
    assert!(max_rate <= 0.4 + 1e-9, "steering rate {max_rate}");
    // Course rate at the limit is a_y_max / V = 0.2 rad/s: 60 deg take more than 5 s, then the
    // first-order tail; settled by 12 s.
    assert!(
        (inst.get("chi") - 60f64.to_radians()).abs() < 1e-3,
        "chi(12 s) {}",
        inst.get("chi")
    );
}

#[test]
fn steering_angle_limit_holds_at_low_speed() {
    // At 1 m/s a 3 rad course error asks for a curvature far beyond the kinematic limit.
    let mut inst = instance(&[("V_k0", 1.0), ("V_k_des", 1.0)]);
    inst.set("chi_des", 3.0);
    let mut max_delta: f64 = 0.0;
    for _ in 0..500 {
        step(&mut inst);
        max_delta = max_delta.max(inst.get("delta").abs());
    }
    assert!(max_delta <= 1.066 + 1e-12);
    assert!(
        max_delta >= 1.066 - 1e-12,
        "angle limit reached: {max_delta}"
    );
}

#[test]
fn course_wraps_through_pi() {
    // Driving towards -x (chi = 175 deg) and asked for -175 deg: turn +10 deg through pi.
    let c0 = 175f64.to_radians();
    let mut inst = instance(&[("chi0", c0), ("chi_des", c0)]);
    inst.set("chi_des", (-175f64).to_radians());
    for _ in 0..800 {
        step(&mut inst);
        let chi = inst.get("chi");
        // The short way stays near +-pi: |chi| > 0.9 pi throughout.
        assert!(chi.abs() > std::f64::consts::PI * 0.9, "short way: {chi}");
    }
    assert!((inst.get("chi") - (-175f64).to_radians()).abs() < 1e-4);
}
