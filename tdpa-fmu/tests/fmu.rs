//! The Tdpa FMU through `fmi2_export::Instance<Tdpa>`: hand-computed values of eqs. 12-21 on crafted
//! sequences for both sides and both ports, the exact PC, the packet rules (stale, reordered, lost
//! packets; epochs), bad parameters, and loop-level properties (zero delay, effort scaling,
//! extrapolation) with the in-test delay line and first-order vehicles of `common/reduced.rs`.

mod common;

use common::reduced::Config;
use common::{Fmu, run_reduced};
use fmi2_export::{Instance, Status};
use tdpa_fmu::Tdpa;

const DT: f64 = 0.01;

fn instance(side: i32, port: i32, params: &[(&str, f64)]) -> Instance<Tdpa> {
    instance_with(side, port, &[], params)
}

/// [`instance`] with integer parameters too (`effort_mode`, `budget`, ...).
fn instance_with(
    side: i32,
    port: i32,
    ints: &[(&str, i32)],
    params: &[(&str, f64)],
) -> Instance<Tdpa> {
    let mut i = Fmu::new("t").inst;
    assert_eq!(i.set_int("side", side), Status::Ok);
    assert_eq!(i.set_int("port", port), Status::Ok);
    for &(n, v) in ints {
        assert_eq!(i.set_int(n, v), Status::Ok, "{n}");
    }
    for &(n, v) in params {
        assert_eq!(i.set(n, v), Status::Ok, "{n}");
    }
    assert_eq!(i.init(1.0, None), Status::Ok, "{:?}", i.logs());
    i
}

/// Own vehicle: x, y, vx, vy, V_k, chi, f, df_dV, f_lat, df_lat_dchi.
fn own(i: &mut Instance<Tdpa>, v: [f64; 10]) {
    let names = [
        "x",
        "y",
        "vx",
        "vy",
        "V_k",
        "chi",
        "f",
        "df_dV",
        "f_lat",
        "df_lat_dchi",
    ];
    for (n, x) in names.iter().zip(v) {
        assert_eq!(i.set(n, x), Status::Ok);
    }
}

/// Partner packet: t_sent, x, y, vx, vy, f, fx, fy, e_in, epoch.
fn packet(i: &mut Instance<Tdpa>, v: [f64; 10]) {
    let names = [
        "t_sent_r", "x_r", "y_r", "vx_r", "vy_r", "f_r", "fx_r", "fy_r", "e_in_r", "epoch_r",
    ];
    for (n, x) in names.iter().zip(v) {
        assert_eq!(i.set(n, x), Status::Ok);
    }
    assert_eq!(i.set_bool("valid_r", true), Status::Ok);
}

/// A ground vehicle at 20 m/s with a 400 N drive force (300 N/(m/s)) and a 30 N lateral effort (900
/// N/rad), and a packet of the aircraft 50 m behind and 2 m to the side, closing at 21 m/s.
fn ground_ahead(i: &mut Instance<Tdpa>) {
    own(
        i,
        [0.0, 0.0, 20.0, 0.0, 20.0, 0.0, 400.0, 300.0, 30.0, 900.0],
    );
    packet(i, [0.6, -50.0, 2.0, 21.0, 0.0, 12.0, 12.0, 0.0, 0.0, 0.0]);
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tol {tol})");
}

/// Largest root in (0, 1) of ΔT [λ f̂ v̂ - λ (1 - λ) f̂²/b] = w (`docs/tdpa-reduced-study.md` finding 3).
fn lambda_finding3(f_hat: f64, v_hat: f64, b: f64, w: f64) -> f64 {
    let (qa, qb, qc) = (
        DT * f_hat * f_hat / b,
        DT * (f_hat * v_hat - f_hat * f_hat / b),
        -w,
    );
    (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)
}

#[test]
fn aircraft_side_hand_computed_eqs_12_to_21() {
    let mut i = instance(
        0,
        0,
        &[
            ("kd_x", 1.0),
            ("T_f", 0.1),
            ("kd_y", 0.0),
            ("dv_x_max", 50.0),
            ("dv_y_max", 50.0),
        ],
    );
    // Step 1 at t = 1.0: packet sent at 0.6 s (age 0.4 s).
    own(
        &mut i,
        [0.0, 0.0, 21.0, 0.0, 21.0, 0.0, 12.0, 5.5, 0.0, 0.0],
    );
    packet(&mut i, [0.6, 0.5, 0.2, 2.5, 0.5, 100.0, 0.0, 0.0, 0.3, 0.0]);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // Eq. 20: x̂_rel,a = x_g(t-T) + T v_xg - x_a = 0.5 + 0.4 * 2.5 - 0 = 1.5; ŷ = 0.2 + 0.4 * 0.5 = 0.4.
    close(i.get("age"), 0.4, 1e-12, "age");
    close(i.get("x_rel_hat"), 1.5, 1e-12, "x_rel_hat");
    close(i.get("y_rel_hat"), 0.4, 1e-12, "y_rel_hat");
    // Eq. 18 as the norm of (v_land + C_XA, C_YA), C = kp x̂ (first sample: no derivative kick).
    let (ux, uy) = (20.0 + 1.5 * 1.5, 1.5 * 0.4);
    let v_hat = f64::hypot(ux, uy);
    close(i.get("v_hat"), v_hat, 1e-12, "v_hat");
    close(i.get("chi_hat"), uy.atan2(ux), 1e-12, "chi_hat (eq. 1)");
    // Eq. 6 on the own port: f_r (V_k - v_land) = 100 W -> 1.0 J.
    close(i.get("e_in"), 1.0, 1e-12, "e_in");
    // Eqs. 7, 12: f̂ = 12 + 5.5 (V̂ - 20) with V_held = v_land (the neutral initial command).
    let f_hat = 12.0 + 5.5 * (v_hat - 20.0);
    let p_hat = f_hat * (v_hat - 20.0);
    close(i.get("E_out"), DT * p_hat, 1e-12, "E_out (eq. 7)");
    close(i.get("W"), 0.3 - DT * p_hat, 1e-12, "W (eq. 12)");
    assert!(i.get_bool("pc_active"));
    // Exact series PC (docs/tdpa-reduced-study.md, finding 3): V = V0 + λ (V̂ - V0) with V0 = V_held -
    // f/b, f = λ f̂, β = (1 - λ)/(b λ).
    let lam = lambda_finding3(f_hat, v_hat - 20.0, 5.5, 0.3);
    let v0 = 20.0 - 12.0 / 5.5;
    let v1 = v0 + lam * (v_hat - v0);
    close(i.get("lambda"), lam, 1e-12, "lambda");
    close(i.get("V_k_des"), v1, 1e-10, "V_k_des");
    close(
        i.get("chi_des"),
        uy.atan2(ux),
        1e-12,
        "scalar PC keeps the course",
    );
    close(
        i.get("beta"),
        (1.0 - lam) / (5.5 * lam),
        1e-9,
        "beta (eq. 16 analogue)",
    );
    // Exact PC: the effort sent is the vehicle's model at the modified command, and equals λ f̂.
    close(
        i.get("f_pred"),
        12.0 + 5.5 * (i.get("V_k_des") - 20.0),
        1e-12,
        "f_pred",
    );
    close(i.get("f_pred"), lam * f_hat, 1e-10, "f_pred = λ f̂");
    // Eq. 17 analogue: E_PC = E_out - E_out,sent; here the whole excess over the 0.3 J available.
    close(i.get("E_in"), 0.3, 0.0, "E_in");
    close(i.get("E_pc"), DT * p_hat - 0.3, 1e-12, "E_pc");
    close(i.get("margin_pred"), 0.0, 1e-12, "margin_pred");
    let (v_sent, f_sent) = (i.get("V_k_des"), i.get("f_pred"));

    // Step 2 at t = 1.01: newer packet (sent 0.62 s, E_in 0.5 J); the vehicle reports the effort it
    // applied for step 1's command and a new effort model around it.
    own(
        &mut i,
        [0.21, 0.0, 21.0, 0.0, 21.0, 0.0, 15.0, 5.5, 0.0, 0.0],
    );
    packet(
        &mut i,
        [0.62, 0.6, 0.2, 2.5, 0.5, 100.0, 0.0, 0.0, 0.5, 0.0],
    );
    assert_eq!(i.set("f_applied", f_sent), Status::Ok);
    assert_eq!(i.do_step(1.01, DT), Status::Ok);
    let x2 = 0.6 + 0.39 * 2.5 - 0.21;
    close(i.get("x_rel_hat"), x2, 1e-12, "x_rel_hat step 2");
    // Filtered derivative (backward Euler of kd s/(T_f s + 1)).
    let e_f = (0.1 * 1.5 + DT * x2) / (0.1 + DT);
    let d = (e_f - 1.5) / DT;
    let ux2 = 20.0 + 1.5 * x2 + 1.0 * d;
    let uy2 = 1.5 * (0.2 + 0.39 * 0.5);
    let v_hat2 = ux2.hypot(uy2);
    close(
        i.get("v_hat"),
        v_hat2,
        1e-10,
        "v_hat step 2 (PID with filtered derivative)",
    );
    close(i.get("e_in"), 2.0, 1e-12, "e_in step 2");
    // Margin from applied quantities: E_in(step 1) - ΔT f_applied (V_sent - v_land) = 0.
    close(
        i.get("margin"),
        0.3 - DT * f_sent * (v_sent - 20.0),
        1e-12,
        "margin",
    );
    close(
        i.get("margin"),
        0.0,
        1e-12,
        "margin is zero: the PC used exactly what was available",
    );
    // W(k) = E_in(k) - E_out(k) + E_PC(k-1), with 0.2 J newly available: this step's power fits, so
    // the PC stays off and the command is the unmodified one.
    let f_hat2 = 15.0 + 5.5 * (v_hat2 - v_sent);
    let p_hat2 = f_hat2 * (v_hat2 - 20.0);
    let w2 = 0.5 - DT * p_hat - DT * p_hat2 + (DT * p_hat - 0.3);
    close(i.get("W"), w2, 1e-12, "W step 2");
    assert!(w2 > 0.0 && !i.get_bool("pc_active"));
    assert_eq!(
        i.get("V_k_des"),
        i.get("v_hat"),
        "V_k_des step 2 is the unmodified command"
    );
    close(
        i.get("margin_pred"),
        0.2 - DT * p_hat2,
        1e-12,
        "margin_pred step 2",
    );
    let f_pred2 = i.get("f_pred");
    // Step 3: the partner's E_in does not grow, a faster command needs the PC again.
    own(
        &mut i,
        [0.42, 0.0, 21.0, 0.0, 21.0, 0.0, 14.0, 5.5, 0.0, 0.0],
    );
    packet(
        &mut i,
        [0.64, 1.2, 0.2, 2.5, 0.5, 100.0, 0.0, 0.0, 0.5, 0.0],
    );
    // The vehicle reports the effort it applied for step 2's command (the predicted one).
    assert_eq!(i.set("f_applied", f_pred2), Status::Ok);
    assert_eq!(i.do_step(1.02, DT), Status::Ok);
    let v_hat3 = i.get("v_hat");
    let f_hat3 = 14.0 + 5.5 * (v_hat3 - v_hat2);
    let avail = 0.2 - DT * p_hat2;
    let lam3 = lambda_finding3(f_hat3, v_hat3 - 20.0, 5.5, avail);
    let v03 = v_hat2 - 14.0 / 5.5;
    assert!(i.get_bool("pc_active"));
    close(
        i.get("V_k_des"),
        v03 + lam3 * (v_hat3 - v03),
        1e-10,
        "V_k_des step 3",
    );
    close(i.get("margin_pred"), 0.0, 1e-12, "margin_pred step 3");
}

#[test]
fn ground_side_hand_computed_eqs_19_21() {
    let mut i = instance(
        1,
        0,
        &[
            ("kd_x", 0.0),
            ("kd_y", 0.0),
            ("dv_x_max", 50.0),
            ("dv_y_max", 50.0),
        ],
    );
    own(
        &mut i,
        [6.0, 0.5, 19.0, 0.0, 19.0, 0.0, 490.0, 1650.0, 0.0, 0.0],
    );
    // Aircraft packet sent at 0.8 s: x_a = 1 m, v_xa = 20 m/s, f_a = 12 N, E_in 10 J.
    packet(
        &mut i,
        [0.8, 1.0, 0.0, 20.0, 0.0, 12.0, 0.0, 0.0, 10.0, 0.0],
    );
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // Eq. 21: x̂_rel,g = x_g - x_a(t-T) - T v_xa = 6 - 1 - 0.2 * 20 = 1; ŷ = 0.5.
    close(i.get("x_rel_hat"), 1.0, 1e-12, "x_rel_hat");
    close(i.get("y_rel_hat"), 0.5, 1e-12, "y_rel_hat");
    // Eq. 19 (with T_f, as the norm): (v_xa(t-T_f) + C_XG, C_YG), C_XG = -kp x̂, C_YG = -kp ŷ.
    let (ux, uy) = (20.0 - 1.5, -0.75);
    let v_hat = f64::hypot(ux, uy);
    close(i.get("v_hat"), v_hat, 1e-12, "v_hat");
    close(i.get("chi_hat"), uy.atan2(ux), 1e-12, "chi_hat");
    // Eq. 6: f_a (V_g - v_land) = -12 W < 0: nothing enters.
    assert_eq!(i.get("e_in"), 0.0);
    // Slowing down with a braking effort: f̂ < 0, v̂ < 0, P̂ > 0.
    let f_hat = 490.0 + 1650.0 * (v_hat - 20.0);
    let p_hat = f_hat * (v_hat - 20.0);
    assert!(f_hat < 0.0 && p_hat > 0.0);
    close(i.get("W"), 10.0 - DT * p_hat, 1e-9, "W (eq. 13)");
    let lam = lambda_finding3(f_hat, v_hat - 20.0, 1650.0, 10.0);
    let v0 = 20.0 - 490.0 / 1650.0;
    close(i.get("V_k_des"), v0 + lam * (v_hat - v0), 1e-10, "V_k_des");
    close(
        i.get("f_pred"),
        490.0 + 1650.0 * (i.get("V_k_des") - 20.0),
        1e-9,
        "f_pred exact",
    );
    close(i.get("E_pc"), DT * p_hat - 10.0, 1e-9, "E_pc");
}

#[test]
fn vector_port_hand_computed_power_and_exact_pc() {
    let mut i = instance(
        0,
        1,
        &[
            ("dv_x_max", 50.0),
            ("dv_y_max", 50.0),
            ("kd_x", 0.0),
            ("kd_y", 0.0),
        ],
    );
    let chi = 0.05f64;
    own(
        &mut i,
        [
            0.0,
            0.0,
            21.0 * chi.cos(),
            21.0 * chi.sin(),
            21.0,
            chi,
            12.0,
            5.5,
            1.0,
            115.5,
        ],
    );
    packet(
        &mut i,
        [0.9, 1.0, 1.0, 20.0, 0.0, 100.0, 90.0, 30.0, 0.05, 0.0],
    );
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // Input port (2-D): f_vec,r . (v - v_land e_x).
    let p_in = 90.0 * (21.0 * chi.cos() - 20.0) + 30.0 * 21.0 * chi.sin();
    close(i.get("e_in"), DT * p_in, 1e-12, "e_in (2-D)");
    // Output port: f_vec = f(V) e_t(chi) + f_lat(chi_cmd) e_n(chi); the command before the PC.
    let (xh, yh) = (1.0 + 0.1 * 20.0, 1.0);
    let (ux, uy): (f64, f64) = (20.0 + 1.5 * xh, 1.5 * yh);
    let (vh, ch) = (ux.hypot(uy), uy.atan2(ux));
    let (fl, fn_) = (12.0 + 5.5 * (vh - 20.0), 1.0 + 115.5 * ch);
    let f_vec = [
        fl * chi.cos() - fn_ * chi.sin(),
        fl * chi.sin() + fn_ * chi.cos(),
    ];
    let p_hat = f_vec[0] * (ux - 20.0) + f_vec[1] * uy;
    close(i.get("E_out"), DT * p_hat, 1e-10, "E_out (2-D)");
    close(i.get("W"), 0.05 - DT * p_hat, 1e-10, "W (2-D)");
    // The PC changes speed and course; the effort vector sent is the model's at the sent command and
    // the power sent uses exactly the 0.05 J available.
    let (v, c) = (i.get("V_k_des"), i.get("chi_des"));
    let (fl, fn_) = (12.0 + 5.5 * (v - 20.0), 1.0 + 115.5 * c);
    close(i.get("f_pred"), fl, 1e-12, "f_pred");
    close(i.get("f_lat_pred"), fn_, 1e-12, "f_lat_pred");
    let fx = fl * chi.cos() - fn_ * chi.sin();
    let fy = fl * chi.sin() + fn_ * chi.cos();
    close(i.get("fx_pred"), fx, 1e-12, "fx_pred");
    close(i.get("fy_pred"), fy, 1e-12, "fy_pred");
    let p_sent = fx * (v * c.cos() - 20.0) + fy * v * c.sin();
    assert!(DT * p_sent <= 0.05, "{}", DT * p_sent);
    close(DT * p_sent, 0.05, 1e-12, "power sent");
    assert!((c - ch).abs() > 1e-3, "the 2-D PC modifies the course too");
}

#[test]
fn lost_stale_and_reordered_packets_never_lower_the_held_e_in() {
    let mut i = instance(0, 0, &[]);
    own(
        &mut i,
        [0.0, 0.0, 20.0, 0.0, 20.0, 0.0, 12.0, 5.5, 0.0, 0.0],
    );
    let mut t = 1.0;
    let mut step = |i: &mut Instance<Tdpa>, pkt: Option<(f64, f64)>| {
        match pkt {
            Some((ts, e)) => packet(i, [ts, 0.0, 0.0, 20.0, 0.0, 12.0, 0.0, 0.0, e, 0.0]),
            None => assert_eq!(i.set_bool("valid_r", false), Status::Ok),
        }
        assert_eq!(i.do_step(t, DT), Status::Ok);
        t += DT;
        i.get("E_in")
    };
    assert_eq!(step(&mut i, Some((0.5, 5.0))), 5.0);
    // Reordered: an older packet with a larger E_in is ignored entirely.
    assert_eq!(step(&mut i, Some((0.4, 9.0))), 5.0);
    // Lost (valid = false): held.
    assert_eq!(step(&mut i, None), 5.0);
    assert_eq!(step(&mut i, None), 5.0);
    // Newer packet with a lower value (cannot come from a monotone counter; still never lowers it).
    assert_eq!(step(&mut i, Some((0.6, 4.0))), 5.0);
    assert_eq!(step(&mut i, Some((0.7, 7.5))), 7.5);
    // The held packet repeated (no new delivery): unchanged.
    assert_eq!(step(&mut i, Some((0.7, 7.5))), 7.5);
}

#[test]
fn epoch_change_resets_the_accounts_and_old_epochs_are_ignored() {
    let mut i = instance(0, 0, &[]);
    own(
        &mut i,
        [0.0, 0.0, 21.0, 0.0, 21.0, 0.0, 12.0, 5.5, 0.0, 0.0],
    );
    packet(&mut i, [0.5, 3.0, 0.0, 20.0, 0.0, 50.0, 0.0, 0.0, 5.0, 0.0]);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    assert_eq!(i.get("E_in"), 5.0);
    assert!(i.get("E_out") > 0.0);
    close(i.get("e_in"), DT * 50.0, 1e-12, "own e_in");
    // The partner switched on: its packet carries epoch 1. Adopt and reset (E_in of its new epoch).
    packet(
        &mut i,
        [0.52, 3.0, 0.0, 20.0, 0.0, 50.0, 0.0, 0.0, 0.1, 1.0],
    );
    assert_eq!(i.do_step(1.01, DT), Status::Ok);
    assert_eq!(i.get("epoch"), 1.0);
    assert_eq!(i.get_int("n_resets"), 1);
    assert_eq!(i.get("E_in"), 0.1);
    close(i.get("e_in"), DT * 50.0, 1e-12, "own e_in restarted");
    assert!(i.get("E_out") < 1.0, "E_out restarted: {}", i.get("E_out"));
    // Own switch-off and on: epoch = max(own, partner) + 1 = 2; partner packets of epoch 1 ignored.
    assert_eq!(i.set_bool("tdpa_on", false), Status::Ok);
    packet(
        &mut i,
        [0.54, 3.0, 0.0, 20.0, 0.0, 50.0, 0.0, 0.0, 0.2, 1.0],
    );
    assert_eq!(i.do_step(1.02, DT), Status::Ok);
    assert_eq!(i.get("E_in"), 0.2);
    assert_eq!(i.set_bool("tdpa_on", true), Status::Ok);
    packet(
        &mut i,
        [0.56, 3.0, 0.0, 20.0, 0.0, 50.0, 0.0, 0.0, 0.3, 1.0],
    );
    assert_eq!(i.do_step(1.03, DT), Status::Ok);
    assert_eq!(i.get("epoch"), 2.0);
    assert_eq!(i.get_int("n_resets"), 2);
    assert_eq!(
        i.get("E_in"),
        0.0,
        "epoch-1 E_in must not feed the epoch-2 observer"
    );
    // With nothing available the PC lets no energy out.
    assert!(i.get("margin_pred") >= -1e-12);
    close(
        i.get("E_out_sent"),
        0.0,
        1e-12,
        "no output energy without input energy",
    );
}

#[test]
fn epoch_change_resets_both_sides_in_the_loop() {
    // Aircraft switches off at 5 s and on again at 6 s; 0.5 s delays. The aircraft starts epoch 1 at
    // 6 s, the ground vehicle adopts it when the first epoch-1 packet arrives (6.5 s).
    let c = Config {
        delay_ag: 0.5,
        delay_ga: 0.5,
        on_a: Some(0.0),
        on_g: Some(0.0),
        off_a: Some((5.0, 6.0)),
        t_end: 12.0,
        ..Config::default()
    };
    let (s, tr) = run_reduced(&c);
    assert_eq!((s.n_resets_a, s.n_resets_g), (1, 1));
    let first = |v: &[f64]| tr.t[v.iter().position(|&e| e == 1.0).expect("epoch 1 reached")];
    let (ta, tg) = (first(&tr.epoch_a), first(&tr.epoch_g));
    close(
        ta,
        6.01,
        1e-9,
        "aircraft epoch 1 (trace time = end of the step at 6.00 s)",
    );
    close(tg, 6.51, 1e-9, "ground adopts epoch 1 after the delay");
    // Both sides' accounts restart at their reset step.
    for (v, t0) in [(&tr.e_out_a, ta), (&tr.e_out_g, tg)] {
        let k = tr.t.iter().position(|&t| t == t0).unwrap();
        assert!(
            v[k - 1] > 100.0 * v[k].max(1e-9),
            "E_out before {} after {}",
            v[k - 1],
            v[k]
        );
    }
    assert!(s.min_margin_a >= -1e-6 && s.min_margin_g >= -1e-6, "{s:?}");
}

#[test]
fn zero_delay_from_an_exactly_synchronised_start_beta_is_zero_at_every_step() {
    for port in [0, 1] {
        let c = Config {
            x0_a: 0.0,
            y0_a: 0.0,
            x0_g: 0.0,
            y0_g: 0.0,
            on_a: Some(0.0),
            on_g: Some(0.0),
            port,
            t_end: 30.0,
            ..Config::default()
        };
        let (s, tr) = run_reduced(&c);
        assert!(
            tr.beta_a.iter().chain(&tr.beta_g).all(|&b| b == 0.0),
            "port {port}"
        );
        assert!(tr.pc_a.iter().chain(&tr.pc_g).all(|&p| !p), "port {port}");
        assert!(s.max_d < 1e-9, "port {port}: {}", s.max_d);
        // E_in and E_out stay at rounding level: the flows are rounding noise (~1e-12 m/s, from the
        // packet ages t - t_sent) times 490 N over 3000 steps, measured 1e-8 J against an energy scale
        // F0 v_land t = 3e5 J.
        let e = tr
            .e_out_a
            .iter()
            .chain(&tr.e_out_g)
            .chain(&tr.e_in_obs_a)
            .chain(&tr.e_in_obs_g)
            .fold(0.0f64, |m, &v| m.max(v.abs()));
        assert!(e < 1e-6, "port {port}: {e}");
    }
}

#[test]
fn scaling_the_effort_leaves_the_velocity_correction_unchanged() {
    // TDPN g->a carries only the aircraft's effort (at both ports), TDPN a->g only the ground's: scaling
    // one vehicle's effort by c scales that TDPN's energies by c and beta by 1/c; beta f and the
    // commands are unchanged. c a power of two makes it exact in floating point; eps = 0 so that the
    // trigger does not carry a scale.
    for port in [0, 1] {
        let base = Config {
            delay_ag: 0.9,
            delay_ga: 0.9,
            on_a: Some(0.0),
            on_g: Some(0.0),
            port,
            t_end: 40.0,
            params: vec![
                ("dv_x_max", 50.0),
                ("dv_y_max", 50.0),
                ("eps", 0.0),
                ("f_eps", 0.0),
            ],
            ..Config::default()
        };
        let (s0, t0) = run_reduced(&base);
        assert!(
            s0.pc_duty_a > 0.3 && s0.pc_duty_g > 0.1,
            "the PC acts: {s0:?}"
        );
        for (ca, cg) in [(8.0, 1.0), (1.0, 0.125), (4.0, 1.0 / 1024.0)] {
            let c = Config {
                effort_scale_a: ca,
                effort_scale_g: cg,
                ..base.clone()
            };
            let (_, t1) = run_reduced(&c);
            assert_eq!(t0.v_cmd_a, t1.v_cmd_a, "port {port}, scale {ca}/{cg}");
            assert_eq!(t0.v_cmd_g, t1.v_cmd_g, "port {port}, scale {ca}/{cg}");
            for (b0, b1) in t0.beta_a.iter().zip(&t1.beta_a) {
                assert_eq!(*b0, b1 * ca, "beta scales with 1/c");
            }
        }
        // A scale that is not a power of two: the same up to rounding over 5 s.
        let short = Config {
            t_end: 5.0,
            ..base.clone()
        };
        let (_, t0) = run_reduced(&short);
        let (_, t1) = run_reduced(&Config {
            effort_scale_a: 3.7,
            effort_scale_g: 0.37,
            ..short
        });
        let d = t0
            .v_cmd_a
            .iter()
            .zip(&t1.v_cmd_a)
            .chain(t0.v_cmd_g.iter().zip(&t1.v_cmd_g))
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(d < 1e-9, "port {port}: {d}");
    }
}

#[test]
fn extrapolation_removes_the_bias_of_the_delay() {
    // Both vehicles side by side at 20 m/s, 0.9 s delay, PC off: the delayed position lags 18 m; with
    // the measured-age extrapolation the estimate stays 0 and the vehicles stay together.
    let c = Config {
        x0_a: 0.0,
        y0_a: 0.0,
        x0_g: 0.0,
        y0_g: 0.0,
        delay_ag: 0.9,
        delay_ga: 0.9,
        jitter: 0.05,
        t_end: 20.0,
        ..Config::default()
    };
    let (s, tr) = run_reduced(&c);
    let k0 = tr.t.iter().position(|&t| t > 1.0).unwrap();
    let worst = tr.x_rel_hat_a[k0..]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(worst < 1e-9, "x_rel_hat {worst}");
    assert!(s.max_d < 1e-9, "{}", s.max_d);
    // Single crafted step (ground side): x_a(t - T) = x_a - v T with T = 0.9 s, own x equal.
    let mut i = instance(1, 1, &[]);
    own(
        &mut i,
        [100.0, 0.0, 20.0, 0.0, 20.0, 0.0, 490.0, 1650.0, 0.0, 0.0],
    );
    packet(
        &mut i,
        [0.1, 100.0 - 18.0, 0.0, 20.0, 0.0, 12.0, 12.0, 0.0, 0.0, 0.0],
    );
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    close(i.get("x_rel_hat"), 0.0, 1e-12, "extrapolated");
}

#[test]
fn bad_parameters_are_refused_with_a_log_naming_them() {
    // NaN gains: refused when set (the layer), the gain keeps its value.
    let mut i = Fmu::new("bad").inst;
    assert_eq!(i.set("kp_x", f64::NAN), Status::Error);
    assert!(
        i.logs().iter().any(|l| l.message.contains("kp_x")),
        "{:?}",
        i.logs()
    );
    assert_eq!(i.get("kp_x"), 1.5);
    // Inverted saturation bounds: refused at initialization, instance stays in initialization mode.
    let mut i = Fmu::new("bad").inst;
    assert_eq!(i.set("Z_sat_min_a", 26.0), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Error);
    let log = i
        .logs()
        .iter()
        .map(|l| l.message.clone())
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        log.contains("Z_sat_min_a") && log.contains("inverted"),
        "{log}"
    );
    // Corrected, the same instance initializes.
    assert_eq!(i.set("Z_sat_min_a", 15.0), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    // v_land outside Z_sat of the ground side.
    let mut i = Fmu::new("bad").inst;
    assert_eq!(i.set("Z_sat_max_g", 19.0), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Error);
    assert!(
        i.logs().iter().any(|l| l.message.contains("v_land")),
        "{:?}",
        i.logs()
    );
    // Landing thresholds out of order.
    let mut i = Fmu::new("bad").inst;
    assert_eq!(i.set("h_flare", 6.0), Status::Ok);
    assert_eq!(i.init(0.0, None), Status::Error);
    assert!(
        i.logs().iter().any(|l| l.message.contains("h_flare")),
        "{:?}",
        i.logs()
    );
    // Out-of-range Integer parameters.
    for name in ["port", "pc_path"] {
        let mut i = Fmu::new("bad").inst;
        assert_ne!(i.set_int(name, 2), Status::Ok);
        assert!(
            i.logs().iter().any(|l| l.message.contains(name)),
            "{name}: {:?}",
            i.logs()
        );
    }
}

#[test]
fn parameters_that_must_be_positive_are_refused_at_set() {
    // Formerly "must be > 0" loops at initialization (`LandingParams::validate`, the PID limits
    // dv_x_max/dv_y_max); now declared `.positive()` and refused by the layer at fmi2SetReal.
    let mut i = Fmu::new("positive").inst;
    for (name, bad, unit) in [
        ("descent_rate", 0.0, "m/s"),
        ("h_hold", 0.0, "m"),
        ("gate_phi", 0.0, "rad"),
        ("t_hold_max", 0.0, "s"),
        ("climb_rate", 0.0, "m/s"),
        ("dv_x_max", 0.0, "m/s"),
        ("dv_y_max", 0.0, "m/s"),
    ] {
        let before = i.get(name);
        assert_eq!(i.set(name, bad), Status::Error, "{name} = {bad}");
        let needle = format!("parameter {name} = {bad} {unit} must be > 0");
        assert!(
            i.logs().iter().any(|l| l.message.contains(&needle)),
            "{name}: {:?}",
            i.logs()
        );
        assert_eq!(i.get(name), before, "{name} keeps its value");
    }
    assert_eq!(i.init(0.0, None), Status::Ok, "{:?}", i.logs());
}

#[test]
fn inverted_effort_bounds_are_an_error_naming_them() {
    let mut i = instance(0, 1, &[]);
    assert_eq!(i.set("f_min", 5.0), Status::Ok);
    assert_eq!(i.set("f_max", 1.0), Status::Ok);
    assert_eq!(i.do_step(1.0, 0.01), Status::Error);
    assert!(
        i.logs()
            .iter()
            .any(|l| l.message.contains("f_min = 5 N and f_max = 1 N")),
        "{:?}",
        i.logs()
    );
}

#[test]
fn state_save_and_restore_is_bitwise() {
    let mut i = instance(0, 1, &[]);
    own(
        &mut i,
        [0.0, 0.0, 21.0, 0.5, 21.0, 0.02, 12.0, 5.5, 0.3, 115.0],
    );
    let mut t = 1.0;
    for k in 0..50 {
        packet(
            &mut i,
            [
                0.5 + 0.02 * k as f64,
                30.0,
                3.0,
                19.0,
                0.0,
                300.0,
                290.0,
                10.0,
                0.01 * k as f64,
                0.0,
            ],
        );
        assert_eq!(i.do_step(t, DT), Status::Ok);
        t += DT;
    }
    let snap = i.save_state();
    let run = |i: &mut Instance<Tdpa>, mut t: f64| {
        let mut out = Vec::new();
        for k in 50..80 {
            packet(
                i,
                [
                    0.5 + 0.02 * k as f64,
                    30.0,
                    3.0,
                    19.0,
                    0.0,
                    300.0,
                    290.0,
                    10.0,
                    0.01 * k as f64,
                    0.0,
                ],
            );
            assert_eq!(i.do_step(t, DT), Status::Ok);
            t += DT;
            out.push((
                i.get("V_k_des").to_bits(),
                i.get("chi_des").to_bits(),
                i.get("W").to_bits(),
            ));
        }
        out
    };
    let a = run(&mut i, t);
    assert_eq!(i.restore_state(&snap), Status::Ok);
    let b = run(&mut i, t);
    assert_eq!(a, b);
}

/// In deviation mode (`effort_mode = 1`) the effort is the deviation from the vehicle's trim: the
/// applied effort of a step is reduced by the trim that step's command was sized with.
#[test]
fn in_deviation_mode_the_applied_effort_is_reduced_by_the_trim_of_its_own_step() {
    let mut i = instance_with(1, 1, &[("effort_mode", 1)], &[("pc_safety", 0.2)]);
    ground_ahead(&mut i);
    assert_eq!(i.set("f_trim", 250.0), Status::Ok);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // The vehicle applies 330 N over that step; by the next step its trim estimate has moved.
    assert_eq!(i.set("f_applied", 330.0), Status::Ok);
    assert_eq!(i.set("f_trim", 280.0), Status::Ok);
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    close(
        i.get("f_sent"),
        80.0,
        1e-12,
        "applied minus the command step's trim",
    );
}

/// The effort error the PC allows for (`e_err`) includes the held-effort gap: the model's effort at
/// the held command against the effort the vehicle applied with that command. A lagged model shows
/// there at the step the held effort moves, while the applied effort still matches the prediction it
/// was sized with (measured error 0).
#[test]
fn a_lagged_effort_model_shows_in_the_held_effort_gap_at_once() {
    let tau = 0.1;
    let mut i = instance(1, 1, &[("model_err_lag", tau), ("pc_safety", 0.2)]);
    ground_ahead(&mut i);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    assert_eq!(i.get("e_err"), 0.0, "nothing applied yet");
    // The vehicle applies exactly the predicted effort of that command, which it now holds.
    let (f1, fl1) = (i.get("f_pred"), i.get("f_lat_pred"));
    assert!((f1 - 400.0).abs() > 10.0, "the command moved: {f1}");
    for (n, v) in [
        ("f_applied", f1),
        ("f_lat_applied", fl1),
        ("f", f1),
        ("f_lat", fl1),
    ] {
        assert_eq!(i.set(n, v), Status::Ok);
    }
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    // The PC sees f_l = 400 + DT / (tau + DT) (f1 - 400) at the held command.
    let gap = (tau / (tau + DT) * (f1 - 400.0)).abs();
    close(i.get("e_err"), gap, 1e-9, "e_err = the lag gap");
}

/// In deviation mode (`effort_mode = 1`) the held-effort gap compares both efforts on the trim of the
/// present step: a trim that moves between steps is no model error.
#[test]
fn in_deviation_mode_a_moving_trim_is_no_held_effort_gap() {
    let mut i = instance_with(1, 1, &[("effort_mode", 1)], &[("pc_safety", 0.2)]);
    ground_ahead(&mut i);
    assert_eq!(i.set("f_trim", 250.0), Status::Ok);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // An exact vehicle: it applies the predicted effort (plus the trim of that step) and now holds
    // that command at that effort; its trim estimate has moved by 30 N.
    let (f1, fl1) = (i.get("f_pred") + 250.0, i.get("f_lat_pred"));
    for (n, v) in [
        ("f_applied", f1),
        ("f_lat_applied", fl1),
        ("f", f1),
        ("f_lat", fl1),
        ("f_trim", 280.0),
    ] {
        assert_eq!(i.set(n, v), Status::Ok);
    }
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    close(
        i.get("e_err"),
        0.0,
        1e-9,
        "no error, whatever the trim does",
    );
}

/// The applied effort is paired with the command the vehicle echoes (`v_applied`, `chi_applied`):
/// in a Jacobi master that is not the command this FMU sent at the previous step. The margin then
/// counts the power of the effort with the echoed command.
#[test]
fn the_margin_pairs_the_applied_effort_with_the_echoed_command() {
    let mut i = instance(1, 1, &[]);
    ground_ahead(&mut i);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    let u1 = (i.get("V_k_des"), i.get("chi_des"));
    // The vehicle applied 500 N along its course (0 rad) and 40 N across it, with a command of its own.
    let echo = (21.5, 0.05);
    for (n, v) in [
        ("f_applied", 500.0),
        ("f_lat_applied", 40.0),
        ("v_applied", echo.0),
        ("chi_applied", echo.1),
    ] {
        assert_eq!(i.set(n, v), Status::Ok);
    }
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    let p = |(v, chi): (f64, f64)| 500.0 * (v * chi.cos() - 20.0) + 40.0 * v * chi.sin();
    assert!((p(echo) - p(u1)).abs() > 100.0, "{} {}", p(echo), p(u1));
    // No input energy, no initial storage on the ground side: the margin is minus the output energy.
    close(
        i.get("margin"),
        -DT * p(echo).max(0.0),
        1e-9,
        "margin with the echoed command",
    );
}

/// In a Jacobi master the effort that arrives belongs to the command of two steps ago: with the echo
/// the model error is measured against the prediction made for that command (0 for an exact
/// vehicle), not against the last one's.
#[test]
fn in_a_jacobi_master_the_error_is_measured_against_the_echoed_commands_prediction() {
    let mut i = instance(1, 1, &[("pc_safety", 0.2)]);
    ground_ahead(&mut i);
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    let (u1, f1, fl1) = (
        (i.get("V_k_des"), i.get("chi_des")),
        i.get("f_pred"),
        i.get("f_lat_pred"),
    );
    // Step 2: the vehicle still reports the effort of the command it held before u1 (the initial one).
    for (n, v) in [("v_applied", 20.0), ("chi_applied", 0.0)] {
        assert_eq!(i.set(n, v), Status::Ok);
    }
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    let f2 = i.get("f_pred");
    // Step 3: it applied exactly the predicted effort of u1 and now holds u1 at that effort.
    for (n, v) in [
        ("v_applied", u1.0),
        ("chi_applied", u1.1),
        ("f_applied", f1),
        ("f_lat_applied", fl1),
        ("f", f1),
        ("f_lat", fl1),
    ] {
        assert_eq!(i.set(n, v), Status::Ok);
    }
    assert_eq!(i.do_step(1.0 + 2.0 * DT, DT), Status::Ok);
    assert!(
        (f1 - f2).abs() > 1.0,
        "the two predictions differ: {f1} {f2}"
    );
    close(
        i.get("e_err"),
        0.0,
        1e-9,
        "no error against u1's prediction",
    );
}

/// The packet's effort (`f_sent`, `fx_sent`, `fy_sent`, `f_lat_sent`) is the effort the vehicle
/// applied over the previous step, not the model's prediction: the partner's input energy (eq. 6)
/// then rests on applied quantities even when the effort model is wrong. None before the first
/// applied effort of an epoch.
#[test]
fn the_packet_carries_the_applied_effort_of_the_previous_step() {
    let mut i = instance(1, 1, &[("model_err_offset", 0.2)]);
    own(
        &mut i,
        [0.0, 0.0, 20.0, 0.0, 20.0, 0.1, 400.0, 300.0, 30.0, 900.0],
    );
    packet(
        &mut i,
        [0.6, -50.0, 2.0, 21.0, 0.0, 12.0, 12.0, 0.0, 0.0, 0.0],
    );
    assert_eq!(i.do_step(1.0, DT), Status::Ok);
    // First step: nothing applied yet, so no effort goes out (no input energy at the partner).
    for n in ["f_sent", "f_lat_sent", "fx_sent", "fy_sent"] {
        assert_eq!(i.get(n), 0.0, "{n} before the first applied effort");
    }
    // The vehicle applies another effort than the (perturbed) model predicts; by the next step it
    // has turned to another course.
    let f_pred_1 = i.get("f_pred");
    let (fl, fn_) = (f_pred_1 - 60.0, 25.0);
    assert_eq!(i.set("f_applied", fl), Status::Ok);
    assert_eq!(i.set("f_lat_applied", fn_), Status::Ok);
    assert_eq!(i.set("chi", 0.3), Status::Ok);
    assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
    close(i.get("f_sent"), fl, 1e-12, "f_sent = applied");
    close(i.get("f_lat_sent"), fn_, 1e-12, "f_lat_sent = applied");
    // The vector along / across the course the vehicle flew at the start of the applied step (0.1
    // rad), not the course now (0.3 rad).
    let (s, c) = 0.1f64.sin_cos();
    close(i.get("fx_sent"), fl * c - fn_ * s, 1e-12, "fx_sent");
    close(i.get("fy_sent"), fl * s + fn_ * c, 1e-12, "fy_sent");
    // Not the prediction of the step it goes with.
    assert!((f_pred_1 - i.get("f_sent")).abs() > 50.0);

    // A coordinated reset (own switch-off and on) starts a new epoch: the effort applied in the old
    // one is not sent, so no input energy of the new epoch rests on it.
    assert_eq!(i.set_bool("tdpa_on", false), Status::Ok);
    assert_eq!(i.do_step(1.0 + 2.0 * DT, DT), Status::Ok);
    assert_eq!(i.set_bool("tdpa_on", true), Status::Ok);
    assert_eq!(i.do_step(1.0 + 3.0 * DT, DT), Status::Ok);
    assert_eq!(i.get("epoch"), 1.0);
    for n in ["f_sent", "f_lat_sent", "fx_sent", "fy_sent"] {
        assert_eq!(i.get(n), 0.0, "{n} at the first step of the new epoch");
    }
    assert_eq!(i.do_step(1.0 + 4.0 * DT, DT), Status::Ok);
    close(
        i.get("f_sent"),
        fl,
        1e-12,
        "f_sent once the new epoch has an applied effort",
    );
}

/// The initial storage E0 (`popc::initial_budget`) uses the effort that acts through the port: the
/// 2-D port's full vector, the paper's scalar port only the longitudinal effort along the course (its
/// power has no lateral term).
#[test]
fn the_initial_storage_uses_the_effort_of_the_port() {
    let (chi, f, f_lat) = (0.3f64, 400.0, 300.0);
    let e0 = |port: i32| {
        let mut i = instance_with(0, port, &[("budget", 1)], &[]);
        own(
            &mut i,
            [0.0, 0.0, 20.0, 0.0, 20.0, chi, f, 300.0, f_lat, 900.0],
        );
        packet(
            &mut i,
            [0.6, 100.0, 20.0, 20.0, 0.0, 12.0, 12.0, 0.0, 0.0, 0.0],
        );
        assert_eq!(i.do_step(1.0, DT), Status::Ok);
        (i.get("E0"), [i.get("x_rel_hat"), i.get("y_rel_hat")])
    };
    let (s, c) = chi.sin_cos();
    let along = |v: [f64; 2], rel: [f64; 2]| (v[0] * rel[0] + v[1] * rel[1]).max(0.0);
    let (e0_scalar, rel) = e0(0);
    assert!(rel[0] > 50.0 && rel[1] > 5.0, "{rel:?}");
    close(
        e0_scalar,
        along([f * c, f * s], rel),
        1e-9,
        "scalar port: longitudinal effort only",
    );
    let vec = [f * c - f_lat * s, f * s + f_lat * c];
    assert!(
        (e0_scalar - along(vec, rel)).abs() > 1.0,
        "the lateral effort would change it"
    );
    let (e0_vector, rel) = e0(1);
    close(
        e0_vector,
        along(vec, rel),
        1e-9,
        "2-D port: the full effort vector",
    );
}

/// A vehicle that holds its commands for two steps (`t_cmd_hold` = 2 ΔT): the PC reserves the new
/// command's energy over both, and counts the step the vehicle takes meanwhile as spent, with the
/// larger of the held command's power (its applied effort with the echoed command, 400 N x 1 m/s)
/// and the previous command's: the command it sends is the one whose two steps use exactly the credit
/// left after that.
#[test]
fn a_held_commands_unseen_step_is_counted_before_the_new_command_is_sized() {
    // (applied effort, credit): the previous command's power is the larger, then the held one's.
    for (f_applied, e_in) in [(400.0f64, 40.0), (3000.0, 80.0)] {
        let mut i = instance(1, 0, &[("pc_safety", 0.0)]);
        assert_eq!(i.set("t_cmd_hold", 2.0 * DT), Status::Ok);
        ground_ahead(&mut i);
        // The vehicle holds a command of its own, 21 m/s along the runway, from the start: both steps'
        // models are then the same line, so that no drift is counted here.
        for (n, v) in [("v_applied", 21.0), ("chi_applied", 0.0)] {
            assert_eq!(i.set(n, v), Status::Ok);
        }
        // Little credit at the first step (a first command of a known power), more at the second.
        assert_eq!(i.set("e_in_r", 9.0), Status::Ok);
        assert_eq!(i.do_step(1.0, DT), Status::Ok);
        assert_eq!(i.set("e_in_r", e_in), Status::Ok);
        let (spent_sent, u1) = (i.get("E_out_sent"), i.get("V_k_des"));
        // The vehicle applied f_applied with that command, and holds it.
        let p_held = f_applied * (21.0 - 20.0);
        assert_eq!(i.set("f_applied", f_applied), Status::Ok);
        assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
        let credit = e_in + i.get("E0");
        // The model from the echo: 400 N at 21 m/s, 300 N/(m/s); the previous command's power under
        // it.
        let p_prev = (400.0 + 300.0 * (u1 - 21.0)) * (u1 - 20.0);
        let unseen = DT * p_held.max(p_prev);
        let spent = spent_sent.max(DT * p_held + unseen);
        assert!(
            unseen > 1.0 && spent - spent_sent.max(DT * p_held) > 1.0 && credit > spent + 1.0,
            "{f_applied} N: the unseen step decides: {unseen} J, spent {spent} J, credit {credit} J"
        );
        assert!(i.get_bool("pc_active"));
        let (v, f) = (i.get("V_k_des"), i.get("f_pred"));
        close(
            2.0 * DT * f * (v - 20.0),
            credit - spent,
            1e-9,
            &format!(
                "{f_applied} N, p_held {p_held} W, p_prev {p_prev} W: the new command's two steps"
            ),
        );
    }
}

/// A command hold whose ticks fall inside a communication step (the aircraft's autopilot at 0.015 s
/// under a 0.01 s step) is outside what the passivity accounting covers: the first step says so with
/// fmi2Warning (its results stand), once; a hold of whole steps, or none, steps with fmi2OK.
#[test]
fn a_command_hold_inside_a_step_is_warned_about_once() {
    for (t_cmd_hold, first) in [
        (0.015, Status::Warning),
        (0.02, Status::Ok),
        (0.005, Status::Ok),
        (0.0, Status::Ok),
    ] {
        let mut i = instance(1, 0, &[]);
        assert_eq!(i.set("t_cmd_hold", t_cmd_hold), Status::Ok);
        ground_ahead(&mut i);
        assert_eq!(i.do_step(1.0, DT), first, "{t_cmd_hold} s");
        if first == Status::Warning {
            assert!(
                i.logs()
                    .iter()
                    .any(|l| l.status == Status::Warning && l.message.contains("t_cmd_hold")),
                "{:?}",
                i.logs()
            );
        }
        assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok, "{t_cmd_hold} s");
        assert!(i.get("V_k_des").is_finite());
    }
}

/// The effort model's change over a step is counted (`e_drift`) while the vehicle holds its commands
/// longer than a step, and not otherwise: the drive force at the held command rises by 50 N between
/// two steps.
#[test]
fn the_models_drift_is_counted_only_while_commands_are_held() {
    for (t_cmd_hold, drift) in [(2.0 * DT, 50.0), (DT, 0.0), (0.0, 0.0)] {
        let mut i = instance(1, 0, &[]);
        assert_eq!(i.set("t_cmd_hold", t_cmd_hold), Status::Ok);
        ground_ahead(&mut i);
        // The held command stays the same (the echo), so the line moves by the change of f only.
        for (n, v) in [("v_applied", 21.0), ("chi_applied", 0.0)] {
            assert_eq!(i.set(n, v), Status::Ok);
        }
        assert_eq!(i.do_step(1.0, DT), Status::Ok);
        assert_eq!(
            i.get("e_drift"),
            0.0,
            "the first step has no model before it"
        );
        assert_eq!(i.set("f", 450.0), Status::Ok);
        assert_eq!(i.do_step(1.0 + DT, DT), Status::Ok);
        close(
            i.get("e_drift"),
            drift,
            1e-9,
            &format!("t_cmd_hold {t_cmd_hold} s"),
        );
    }
}
