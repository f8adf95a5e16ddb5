//! The effort model of the aircraft's energy port (`docs/tdpa-reduced-study.md`, finding 3):
//! `dT_cmd_dV` and `dF_lat_dchi` against finite differences of the FMU itself (FMU state
//! save/restore), and the prediction `T_cmd + dT_cmd_dV (V' - V)` against the thrust command actually
//! applied in the first internal step of the next `fmi2DoStep` (`T_cmd_applied`; likewise
//! `F_lat_cmd_applied`).

mod common;
use common::*;
use fmi2_export::Status;

const H: f64 = 0.01;

/// Drive the aircraft into a non-trivial state: accelerating, climbing and turning.
fn busy_aircraft() -> Inst {
    let mut inst = init_with(&[]);
    run(&mut inst, 6.0, H, |t, i| {
        if t >= 1.0 {
            i.set("V_k_des", 21.5);
            i.set("h_des", 18.0);
            i.set("chi_des", 0.3);
        }
    });
    inst
}

/// Central difference of output `out` with respect to input `inp` at the present state, through the
/// FMU (write, read with the layer's lazy recalculation, restore).
fn fd(inst: &mut Inst, inp: &str, out: &str, delta: f64) -> f64 {
    let snap = inst.save_state();
    let v0 = inst.get(inp);
    assert_eq!(inst.set(inp, v0 + delta), Status::Ok);
    let up = inst.get(out);
    assert_eq!(inst.set(inp, v0 - delta), Status::Ok);
    let dn = inst.get(out);
    assert_eq!(inst.restore_state(&snap), Status::Ok);
    (up - dn) / (2.0 * delta)
}

#[test]
fn thrust_and_lateral_slopes_match_finite_differences_of_the_fmu() {
    let mut inst = busy_aircraft();
    let mut worst_t: f64 = 0.0;
    let mut worst_f: f64 = 0.0;
    let mut checked = (0, 0);
    for k in 0..40 {
        assert_eq!(inst.do_step(6.0 + k as f64 * H, H), Status::Ok);
        if k % 4 != 0 {
            continue;
        }
        let slope = inst.get("dT_cmd_dV");
        let fd_t = fd(&mut inst, "V_k_des", "T_cmd", 1e-3);
        let lat = inst.get("dF_lat_dchi");
        let fd_f = fd(&mut inst, "chi_des", "F_lat_cmd", 1e-4);
        if slope != 0.0 {
            worst_t = worst_t.max(((fd_t - slope) / slope).abs());
            checked.0 += 1;
        }
        if lat != 0.0 {
            worst_f = worst_f.max(((fd_f - lat) / lat).abs());
            checked.1 += 1;
        }
        // The slope is the closed form m (1 + FW_T_THR_DAMP) / FW_T_TAS_TC away from under-speed.
        if slope != 0.0 {
            assert!((slope - 11.0 * 1.5 / 2.0).abs() < 1e-9, "slope {slope}");
        }
    }
    println!(
        "effort slopes: dT_cmd_dV worst relative error {worst_t:.2e} over {} points, dF_lat_dchi {worst_f:.2e} over {} points",
        checked.0, checked.1
    );
    assert!(checked.0 >= 5 && checked.1 >= 5, "{checked:?}");
    assert!(worst_t < 1e-7, "{worst_t}");
    assert!(worst_f < 1e-7, "{worst_f}");
}

#[test]
fn slopes_are_zero_when_a_limit_acts_and_so_is_the_true_sensitivity() {
    let mut inst = busy_aircraft();
    // A speed command far beyond the envelope: the envelope clamp acts, T_cmd does not move.
    assert_eq!(inst.set("V_k_des", 40.0), Status::Ok);
    assert_eq!(inst.get("dT_cmd_dV"), 0.0);
    assert!(fd(&mut inst, "V_k_des", "T_cmd", 1e-3).abs() < 1e-9);
    // A course command beyond the roll limit: zero lateral slope.
    assert_eq!(inst.set("chi_des", 2.5), Status::Ok);
    assert_eq!(inst.get("dF_lat_dchi"), 0.0);
    assert!(fd(&mut inst, "chi_des", "F_lat_cmd", 1e-4).abs() < 1e-9);
    let f_max = 11.0 * inst.get("g") * inst.get("phi_max").tan();
    assert!((inst.get("F_lat_cmd") - f_max).abs() < 1e-9);
}

#[test]
fn predicted_thrust_command_equals_the_applied_one() {
    let mut inst = busy_aircraft();
    let mut worst: f64 = 0.0;
    let mut worst_lat: f64 = 0.0;
    let mut n_affine = 0;
    for k in 0..2000 {
        let t = 6.0 + k as f64 * H;
        // A TDPA-like command: chattering around a slowly varying value.
        let v_new = 21.0 + 0.8 * (0.3 * t).sin() + if k % 2 == 0 { 0.05 } else { -0.05 };
        let chi_new = 0.3 + 0.05 * (0.2 * t).sin();
        let (t_cmd, slope, v_old) = (
            inst.get("T_cmd"),
            inst.get("dT_cmd_dV"),
            inst.get("V_k_des"),
        );
        let (f_lat, lslope, chi_old) = (
            inst.get("F_lat_cmd"),
            inst.get("dF_lat_dchi"),
            inst.get("chi_des"),
        );
        let predicted = t_cmd + slope * (v_new - v_old);
        let predicted_lat = f_lat + lslope * (chi_new - chi_old);
        assert_eq!(inst.set("V_k_des", v_new), Status::Ok);
        assert_eq!(inst.set("chi_des", chi_new), Status::Ok);
        // After the write, the FMU's own T_cmd (lazy recalculation) is the prediction too.
        let t_cmd_new = inst.get("T_cmd");
        assert_eq!(inst.do_step(t, H), Status::Ok);
        let applied = inst.get("T_cmd_applied");
        if slope != 0.0 {
            n_affine += 1;
        }
        worst = worst
            .max((applied - predicted).abs())
            .max((t_cmd_new - applied).abs());
        worst_lat = worst_lat.max((inst.get("F_lat_cmd_applied") - predicted_lat).abs());
        // The echo of the command those efforts belong to (a TDPA pairs them with it).
        assert_eq!(inst.get("V_k_des_applied"), v_new);
        assert_eq!(inst.get("chi_des_applied"), chi_new);
    }
    println!(
        "prediction vs applied over 2000 steps ({n_affine} in the affine range): thrust worst {worst:.2e} N, lateral force worst {worst_lat:.2e} N"
    );
    assert!(n_affine > 1900, "{n_affine}");
    assert!(worst < 1e-9, "worst {worst} N");
    assert!(worst_lat < 1e-9);
}

#[test]
fn thrust_slope_with_respect_to_the_height_command_matches_finite_differences() {
    // Level flight with a small height error: the height-rate setpoint is inside its limits, so T_cmd
    // is affine in h_des with the slope the FMU publishes.
    let mut inst = init_with(&[]);
    run(&mut inst, 2.0, H, |_, i| {
        i.set("h_des", 15.3);
    });
    let mut worst: f64 = 0.0;
    let mut worst_line: f64 = 0.0;
    let mut checked = 0;
    for k in 0..40 {
        assert_eq!(inst.do_step(2.0 + k as f64 * H, H), Status::Ok);
        if k % 4 != 0 {
            continue;
        }
        let slope = inst.get("dT_cmd_dh");
        let fd_h = fd(&mut inst, "h_des", "T_cmd", 1e-3);
        if slope != 0.0 {
            worst = worst.max(((fd_h - slope) / slope).abs());
            checked += 1;
        }
        // The clamped line and its bounds move with h_des by their published slopes.
        for (out, slope_name) in [
            ("T_line", "dT_line_dh"),
            ("T_cmd_lo", "dT_cmd_lo_dh"),
            ("T_cmd_hi", "dT_cmd_hi_dh"),
        ] {
            let s = inst.get(slope_name);
            let fd_s = fd(&mut inst, "h_des", out, 1e-3);
            worst_line = worst_line.max((fd_s - s).abs() / s.abs().max(1.0));
        }
    }
    println!("T_line, T_cmd_lo, T_cmd_hi h_des slopes: worst error {worst_line:.2e}");
    assert!(worst_line < 1e-7, "{worst_line}");
    println!("dT_cmd_dh worst relative error {worst:.2e} over {checked} points");
    assert!(checked >= 5, "{checked}");
    assert!(worst < 1e-7, "{worst}");
}

/// The clamped line `clamp(T_line + dT_line_dV (V' - V), T_cmd_lo, T_cmd_hi)` is the thrust command
/// of any speed command V' at the present state, limits included: in turbulence, in under-speed and with
/// commands far beyond the envelope (the regime where the local slope alone mispredicts: the landing's
/// passivity controller moves the command by several m/s in one step).
#[test]
fn clamped_line_gives_the_thrust_command_of_every_speed_command() {
    let mut inst = Inst::new("aircraft");
    assert_eq!(inst.set_int("turbulence", 3), Status::Ok);
    assert_eq!(inst.set_int("turb_seed", 5), Status::Ok);
    assert_eq!(inst.init(0.0, None), Status::Ok, "{:?}", inst.logs());
    let mut worst: f64 = 0.0;
    let (mut n_clamped, mut n_line, mut n_under) = (0, 0, 0);
    for k in 0..1500 {
        let t = k as f64 * H;
        // Slow speed and height excursions that reach under-speed and the thrust limits.
        let v_cmd = 17.0 + 6.0 * (0.05 * t).sin();
        assert_eq!(inst.set("V_k_des", v_cmd), Status::Ok);
        assert_eq!(
            inst.set("h_des", 30.0 + 15.0 * (0.03 * t).sin()),
            Status::Ok
        );
        assert_eq!(inst.do_step(t, H), Status::Ok);
        if k % 10 != 0 {
            continue;
        }
        if inst.get("underspeed") > 0.0 {
            n_under += 1;
        }
        let (line, slope, lo, hi) = (
            inst.get("T_line"),
            inst.get("dT_line_dV"),
            inst.get("T_cmd_lo"),
            inst.get("T_cmd_hi"),
        );
        assert!(lo <= hi, "bounds {lo} > {hi}");
        let snap = inst.save_state();
        for dv in [-30.0, -8.0, -3.0, -0.7, 0.0, 0.4, 2.5, 6.0, 30.0] {
            assert_eq!(inst.set("V_k_des", v_cmd + dv), Status::Ok);
            let actual = inst.get("T_cmd");
            let unclamped = line + slope * dv;
            let predicted = unclamped.max(lo).min(hi);
            if predicted != unclamped {
                n_clamped += 1;
            } else {
                n_line += 1;
            }
            worst = worst.max((actual - predicted).abs());
        }
        assert_eq!(inst.restore_state(&snap), Status::Ok);
    }
    println!(
        "clamped line vs T_cmd: worst {worst:.2e} N ({n_line} on the line, {n_clamped} clamped, {n_under} samples in under-speed)"
    );
    assert!(worst < 1e-9, "worst {worst} N");
    assert!(
        n_clamped > 100 && n_line > 100 && n_under > 0,
        "{n_line} / {n_clamped} / {n_under}"
    );
}

/// A slower autopilot (`dt_autopilot` = two communication steps) reads its commands only at its
/// ticks: between them the command written is not in effect, the applied effort stays the tick's, and
/// the echo stays the tick's command. The effort line is referenced to the command in effect (the
/// echo), so `T_cmd + dT_cmd_dV (V' - V_k_des_applied)` still predicts the thrust command of the next
/// tick, and `t_cmd_hold` publishes the period a TDPA reserves a command's energy over.
#[test]
fn between_ticks_the_effort_line_is_referenced_to_the_command_in_effect() {
    let mut inst = init_with(&[("dt_autopilot", 2.0 * H)]);
    run(&mut inst, 6.0, H, |t, i| {
        if t >= 1.0 {
            i.set("V_k_des", 21.5);
            i.set("h_des", 18.0);
            i.set("chi_des", 0.3);
        }
    });
    assert_eq!(inst.get("t_cmd_hold"), 2.0 * H);
    let (mut worst, mut worst_lat): (f64, f64) = (0.0, 0.0);
    let (mut n_tick, mut n_held) = (0, 0);
    for k in 0..2000 {
        let t = 6.0 + k as f64 * H;
        let v_new = 21.0 + 0.8 * (0.3 * t).sin() + if k % 3 == 0 { 0.05 } else { -0.05 };
        let chi_new = 0.3 + 0.05 * (0.2 * t).sin();
        // Read before the write: a write makes the layer's lazy recalculation evaluate the law for the
        // inputs.
        let (t_cmd, slope, lat, lslope) = (
            inst.get("T_cmd"),
            inst.get("dT_cmd_dV"),
            inst.get("F_lat_cmd"),
            inst.get("dF_lat_dchi"),
        );
        // The clamped line the SSD connects to the TDPA.
        let (line, line_slope, lo, hi) = (
            inst.get("T_line"),
            inst.get("dT_line_dV"),
            inst.get("T_cmd_lo"),
            inst.get("T_cmd_hi"),
        );
        let (v_eff, chi_eff) = (inst.get("V_k_des_applied"), inst.get("chi_des_applied"));
        let (held, held_lat) = (inst.get("T_cmd_applied"), inst.get("F_lat_cmd_applied"));
        assert_eq!(inst.set("V_k_des", v_new), Status::Ok);
        assert_eq!(inst.set("chi_des", chi_new), Status::Ok);
        assert_eq!(inst.do_step(t, H), Status::Ok);
        let (applied, applied_lat) = (inst.get("T_cmd_applied"), inst.get("F_lat_cmd_applied"));
        if inst.get("V_k_des_applied") == v_new {
            // A tick read the new command: the line from the command in effect predicts it.
            n_tick += 1;
            assert_eq!(inst.get("chi_des_applied"), chi_new);
            worst = worst.max((applied - (t_cmd + slope * (v_new - v_eff))).abs());
            let clamped = (line + line_slope * (v_new - v_eff)).max(lo).min(hi);
            worst = worst.max((applied - clamped).abs());
            worst_lat = worst_lat.max((applied_lat - (lat + lslope * (chi_new - chi_eff))).abs());
        } else {
            // Between ticks: the tick's effort and command stay in effect.
            n_held += 1;
            assert_eq!(inst.get("V_k_des_applied"), v_eff);
            assert_eq!((applied, applied_lat), (held, held_lat));
        }
    }
    println!(
        "{n_tick} ticks, {n_held} held: thrust worst {worst:.2e} N, lateral {worst_lat:.2e} N"
    );
    assert!(n_tick == 1000 && n_held == 1000, "{n_tick} / {n_held}");
    assert!(worst < 1e-9, "worst {worst} N");
    assert!(worst_lat < 1e-9, "worst {worst_lat} N");
}
