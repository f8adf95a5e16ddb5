//! Closed-loop flight tests of the aircraft FMU: level flight, TECS decoupling both ways, 90 deg course
//! step. Each asserts numbers; the measured values are printed (`--nocapture`).

mod common;
use common::*;
use fmi2_export::Status;
use std::f64::consts::FRAC_PI_2;
use std::io::Write;

const H: f64 = 0.01;

#[test]
fn level_flight_60_s_in_still_air_holds_height_and_speed() {
    let mut inst = init_with(&[]);
    let s = run(&mut inst, 60.0, H, |_, _| {});
    let dh = max_abs_dev(&s, |x| x.h, 15.0);
    let dv = max_abs_dev(&s, |x| x.v_k, 20.0);
    let dchi = max_abs_dev(&s, |x| x.chi, 0.0);
    println!(
        "level flight: max |h - 15| = {dh:.3e} m, max |V_k - 20| = {dv:.3e} m/s, max |chi| = {dchi:.3e} rad"
    );
    assert!(dh < 0.5, "height deviation {dh} m");
    assert!(dv < 0.2, "speed deviation {dv} m/s");
    // Trimmed start: the deviations are numerical only.
    assert!(
        dh < 1e-6 && dv < 1e-6 && dchi < 1e-6,
        "not trimmed: {dh} {dv} {dchi}"
    );
    assert!(inst.model().trim_residual() < 1e-10);
    // Distance flown: 60 s at 20 m/s.
    assert!((s.last().unwrap().x - 1200.0).abs() < 1e-3);
}

/// TECS decoupling: a ground-speed step 20 -> 23 m/s keeps the height within 1.5 m; a 10 m height step
/// keeps the speed within 1 m/s; both settle without limit cycling. With `AIRCRAFT_DECOUPLING_CSV` set,
/// the two time series are written there (plotted by `aircraft-fmu/plot_tecs_decoupling.py`).
#[test]
fn tecs_decouples_speed_and_height() {
    let t_step = 5.0;
    let t_end = 60.0;
    // Speed step.
    let mut a = init_with(&[]);
    let sa = run(&mut a, t_end, H, |t, i| {
        if t >= t_step - 1e-9 {
            i.set("V_k_des", 23.0);
        }
    });
    // Height step.
    let mut b = init_with(&[]);
    let sb = run(&mut b, t_end, H, |t, i| {
        if t >= t_step - 1e-9 {
            i.set("h_des", 25.0);
        }
    });

    let dh = max_abs_dev(&sa, |x| x.h, 15.0);
    let dv = max_abs_dev(&sb, |x| x.v_k, 20.0);
    let tail_a: Vec<_> = sa.iter().filter(|x| x.t >= 40.0).copied().collect();
    let tail_b: Vec<_> = sb.iter().filter(|x| x.t >= 40.0).copied().collect();
    let (va_end, hb_end) = (sa.last().unwrap().v_k, sb.last().unwrap().h);
    let ptp = [
        peak_to_peak(&tail_a, |x| x.v_k),
        peak_to_peak(&tail_a, |x| x.h),
        peak_to_peak(&tail_a, |x| x.t_cmd),
        peak_to_peak(&tail_b, |x| x.v_k),
        peak_to_peak(&tail_b, |x| x.h),
        peak_to_peak(&tail_b, |x| x.t_cmd),
    ];
    // Time to settle within 2 % of the step.
    let settle = |s: &[Sample], f: &dyn Fn(&Sample) -> f64, target: f64, band: f64| {
        s.iter()
            .rev()
            .find(|x| (f(x) - target).abs() > band)
            .map(|x| x.t)
            .unwrap_or(0.0)
            - t_step
    };
    let ts_v = settle(&sa, &|x| x.v_k, 23.0, 0.06);
    let ts_h = settle(&sb, &|x| x.h, 25.0, 0.2);
    println!(
        "speed step 20 -> 23 m/s: max |h - 15| = {dh:.3} m, V_k(60 s) = {va_end:.4} m/s, 2 % settling {ts_v:.1} s"
    );
    println!(
        "height step 15 -> 25 m: max |V_k - 20| = {dv:.3} m/s, h(60 s) = {hb_end:.4} m, 2 % settling {ts_h:.1} s"
    );
    println!(
        "peak-to-peak over 40..60 s (V_k, h, T_cmd): speed step {:.2e} {:.2e} {:.2e}, height step {:.2e} {:.2e} {:.2e}",
        ptp[0], ptp[1], ptp[2], ptp[3], ptp[4], ptp[5]
    );

    assert!(dh < 1.5, "height deviation during the speed step {dh} m");
    assert!(dv < 1.0, "speed deviation during the height step {dv} m/s");
    assert!((va_end - 23.0).abs() < 0.01, "speed not reached: {va_end}");
    assert!((hb_end - 25.0).abs() < 0.05, "height not reached: {hb_end}");
    assert!(ts_v < 15.0 && ts_h < 20.0, "slow settling {ts_v} {ts_h}");
    // No limit cycle: the last 20 s are quiet (the residual is the exponential tail of the approach).
    for (k, p) in ptp.iter().enumerate() {
        assert!(*p < 0.05, "tail {k} peak-to-peak {p}");
    }

    if let Ok(path) = std::env::var("AIRCRAFT_DECOUPLING_CSV") {
        let mut f = std::fs::File::create(&path).expect("create CSV");
        writeln!(
            f,
            "t,speed_step_V_k,speed_step_h,speed_step_T_cmd,speed_step_theta,height_step_V_k,height_step_h,height_step_T_cmd,height_step_theta,V_k_des_speed_step,h_des_height_step"
        )
        .unwrap();
        for (x, y) in sa.iter().zip(&sb) {
            let on = x.t > t_step + 1e-9;
            writeln!(
                f,
                "{:.3},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{}",
                x.t,
                x.v_k,
                x.h,
                x.t_cmd,
                x.theta,
                y.v_k,
                y.h,
                y.t_cmd,
                y.theta,
                if on { 23.0 } else { 20.0 },
                if on { 25.0 } else { 15.0 }
            )
            .unwrap();
        }
        println!("wrote {path}");
    }
}

#[test]
fn course_step_of_90_deg_settles_with_small_overshoot_inside_the_roll_limit() {
    let mut inst = init_with(&[]);
    let phi_max = inst.get("phi_max");
    let s = run(&mut inst, 40.0, H, |t, i| {
        if t >= 5.0 - 1e-9 {
            i.set("chi_des", FRAC_PI_2);
        }
    });
    let chi_max = s.iter().map(|x| x.chi).fold(f64::NEG_INFINITY, f64::max);
    let overshoot = (chi_max - FRAC_PI_2).to_degrees();
    let phi_peak = s.iter().map(|x| x.phi.abs()).fold(0.0, f64::max);
    let phi_c_peak = s.iter().map(|x| x.phi_c.abs()).fold(0.0, f64::max);
    let chi_end = s.last().unwrap().chi;
    let dh = max_abs_dev(&s, |x| x.h, 15.0);
    let dv = max_abs_dev(&s, |x| x.v_k, 20.0);
    println!(
        "course step 90 deg: overshoot {overshoot:.2} deg, peak bank {:.2} deg (command peak {:.2} deg, limit {:.1} deg), chi(40 s) = {:.3} deg, max |h - 15| = {dh:.2} m, max |V_k - 20| = {dv:.2} m/s",
        phi_peak.to_degrees(),
        phi_c_peak.to_degrees(),
        phi_max.to_degrees(),
        chi_end.to_degrees()
    );
    assert!(overshoot < 10.0, "overshoot {overshoot} deg");
    assert!(
        overshoot > 0.0,
        "the step must actually be followed past 90 deg or reach it"
    );
    assert!((chi_end - FRAC_PI_2).abs().to_degrees() < 0.1);
    // The roll limit acts on the bank command; the bank protection keeps the actual bank within 0.5 deg.
    assert!(
        phi_c_peak <= phi_max + 1e-12,
        "bank command {phi_c_peak} beyond {phi_max}"
    );
    assert!(phi_peak <= phi_max + 0.5f64.to_radians(), "bank {phi_peak}");
    // The limit is used (the step is large): the bank reaches it.
    assert!(phi_peak > phi_max - 0.5f64.to_radians());
    assert!(dh < 1.5 && dv < 0.5);
}

#[test]
fn trimmed_start_in_steady_wind_holds_ground_speed_and_course() {
    // 3 m/s headwind and 2 m/s crosswind from the left (air moving towards +y).
    let mut inst = init_with(&[("wind_x", -3.0), ("wind_y", 2.0)]);
    let s = run(&mut inst, 30.0, H, |_, _| {});
    let dv = max_abs_dev(&s, |x| x.v_k, 20.0);
    let dchi = max_abs_dev(&s, |x| x.chi, 0.0);
    let dh = max_abs_dev(&s, |x| x.h, 15.0);
    let va = s[0].v_a;
    let psi = inst.get("psi");
    println!(
        "steady wind (-3, 2) m/s: V_a = {va:.4} m/s, heading {:.3} deg, max |V_k - 20| = {dv:.2e}, max |chi| = {dchi:.2e}, max |h - 15| = {dh:.2e}",
        psi.to_degrees()
    );
    assert!(dv < 1e-6 && dchi < 1e-6 && dh < 1e-6);
    // The air-relative velocity is the ground velocity minus the wind: (23, -2) m/s.
    assert!((va - (23.0f64 * 23.0 + 4.0).sqrt()).abs() < 0.01, "{va}");
    // Crab into the wind: heading to the left of the course.
    assert!(psi < -0.05 && psi > -0.12, "{psi}");
}

#[test]
fn crosswind_gust_acts_through_the_air_relative_velocity_and_is_rejected() {
    // The paper's Fig. 11 gust: 5 m/s crosswind, from 5 s, 2 s ramp-up, 3 s hold, 2 s ramp-down.
    let mut inst = init_with(&[("gust_amp", 5.0)]);
    let mut wind_hold: f64 = 0.0;
    let mut beta_peak: f64 = 0.0;
    let s = run(&mut inst, 40.0, H, |t, i| {
        if (7.5..9.5).contains(&t) {
            wind_hold = wind_hold.max(i.get("wind_total_y"));
        }
        beta_peak = beta_peak.max(i.get("beta").abs());
    });
    let y_peak = s.iter().map(|x| x.y.abs()).fold(0.0, f64::max);
    let chi_peak = s.iter().map(|x| x.chi.abs()).fold(0.0, f64::max);
    let end = s.last().unwrap();
    println!(
        "gust 5 m/s: wind_total_y {wind_hold:.3} m/s during the hold, peak sideslip {:.2} deg, peak course deviation {:.2} deg, peak |y| {y_peak:.2} m, chi(40 s) {:.3} deg",
        beta_peak.to_degrees(),
        chi_peak.to_degrees(),
        end.chi.to_degrees()
    );
    assert!((wind_hold - 5.0).abs() < 1e-9);
    assert!(
        beta_peak.to_degrees() > 2.0,
        "the gust did not reach the air-relative velocity"
    );
    // The course loop (on ground course) rejects it quickly: a small, transient course deviation.
    assert!(chi_peak.to_degrees() > 0.3 && chi_peak.to_degrees() < 5.0);
    assert!(y_peak > 0.05 && y_peak < 5.0);
    assert!(end.chi.abs().to_degrees() < 0.2 && (end.v_k - 20.0).abs() < 0.05);
    assert!(max_abs_dev(&s, |x| x.h, 15.0) < 1.5);
}

#[test]
fn mean_crosswind_with_shear_is_trimmed_at_the_start_height_and_held() {
    // W20 = 5 m/s from the right; at 15 m the log profile gives 5 ln(15 m / 0.15 ft) / ln(20 / 0.15) =
    // 5.920 m/s (MIL-F-8785C 3.7.3.3), the air moving towards -y.
    let mut inst = Inst::new("aircraft");
    assert_eq!(inst.set("wind_w20", 5.0), Status::Ok);
    assert_eq!(inst.set("wind_from", FRAC_PI_2), Status::Ok);
    assert_eq!(inst.init(0.0, None), Status::Ok, "{:?}", inst.logs());
    let u = 5.0 * (15.0f64 / (0.15 * 0.3048)).ln() / (20.0f64 / 0.15).ln();
    assert!(
        (inst.get("wind_total_y") + u).abs() < 1e-9,
        "{}",
        inst.get("wind_total_y")
    );
    let s = run(&mut inst, 30.0, H, |_, _| {});
    let dv = max_abs_dev(&s, |x| x.v_k, 20.0);
    let dchi = max_abs_dev(&s, |x| x.chi, 0.0);
    let dh = max_abs_dev(&s, |x| x.h, 15.0);
    println!(
        "mean crosswind {u:.3} m/s at 15 m: max |V_k - 20| = {dv:.2e}, max |chi| = {dchi:.2e}, max |h - 15| = {dh:.2e}"
    );
    assert!(dv < 1e-6 && dchi < 1e-6 && dh < 1e-6);
    assert!(
        (s[0].v_a - (400.0 + u * u).sqrt()).abs() < 0.01,
        "{}",
        s[0].v_a
    );
    // Crab into the wind, to the right of the course.
    assert!(inst.get("psi") > 0.2, "{}", inst.get("psi"));
    // Without shear the wind is W20 at every height.
    let mut flat = Inst::new("flat");
    assert_eq!(flat.set("wind_w20", 5.0), Status::Ok);
    assert_eq!(flat.set_bool("wind_shear", false), Status::Ok);
    assert_eq!(flat.init(0.0, None), Status::Ok);
    assert!((flat.get("wind_total_y") + 5.0).abs() < 1e-12);
}

/// The elevator servo. Off by default: the deflection the airframe sees is, bit for bit, the command
/// of the last tick. On, it is the tick's mean of the servo position that `servo::step` moves (the test
/// replays it on the recorded commands), starts at the trim, trails the command after a height step, moves at most at the rate
/// limit (which acts), and is part of the FMU state. With one tick per communication step (5 ms) the
/// command of the coming tick is the `delta_e` read after the inputs are written.
#[test]
fn the_elevator_servo_lags_and_rate_limits_the_command() {
    const DT: f64 = 0.005;
    let (tau, rate) = (0.03, 0.3);
    // Returns the (command, applied) pairs: the command read before each step, the deflection after it.
    let fly = |inst: &mut Inst, k0: usize, steps: usize| -> Vec<(f64, f64)> {
        (k0..k0 + steps)
            .map(|k| {
                let t = k as f64 * DT;
                if t >= 1.0 - 1e-9 {
                    inst.set("h_des", 20.0);
                }
                let cmd = inst.get("delta_e");
                assert_eq!(inst.do_step(t, DT), Status::Ok);
                (cmd, inst.get("delta_e_applied"))
            })
            .collect()
    };
    let mut off = init_with(&[]);
    let trim = off.get("delta_e");
    assert!((off.get("delta_e_applied") - trim).abs() < 1e-9);
    let r_off = fly(&mut off, 0, 1000);
    assert!(
        r_off.iter().all(|&(c, a)| a == c),
        "servo off: applied != command"
    );

    let mut on = init_with(&[("servo_tc", tau), ("servo_rate", rate)]);
    assert!(
        (on.get("delta_e_applied") - trim).abs() < 1e-9,
        "the servo starts at the trim"
    );
    // The servo's position, replayed from the trim; the airframe sees each tick's mean.
    let mut pos = on.get("delta_e_applied");
    let r_on = fly(&mut on, 0, 4000);
    let (mut max_rate, mut max_lag) = (0.0f64, 0.0f64);
    for &(c, a) in &r_on {
        let end = aircraft_fmu::servo::step(pos, c, DT, tau, rate);
        let replay = aircraft_fmu::servo::held(pos, end, true);
        assert!(
            (a - replay).abs() < 1e-12,
            "applied {a} against the replayed servo {replay}"
        );
        max_rate = max_rate.max((end - pos).abs() / DT);
        max_lag = max_lag.max((a - c).abs());
        pos = end;
    }
    let h_end = on.get("h");
    println!(
        "servo on (tau {tau} s, {rate} rad/s): max rate {max_rate:.3} rad/s, max lag {max_lag:.3} rad, \
         h(20 s) {h_end:.2} m"
    );
    assert!(max_rate <= rate * (1.0 + 1e-9), "{max_rate}");
    assert!(
        max_rate > 0.9 * rate,
        "the rate limit never acts: {max_rate}"
    );
    assert!(max_lag > 0.01, "the servo does not lag: {max_lag}");
    assert!((h_end - 20.0).abs() < 0.5, "{h_end}");

    // Save, continue, restore, continue again: the servo position is part of the state.
    let snap = on.save_state();
    let first = fly(&mut on, 4000, 200);
    assert_eq!(on.restore_state(&snap), Status::Ok);
    assert_eq!(fly(&mut on, 4000, 200), first);
}
