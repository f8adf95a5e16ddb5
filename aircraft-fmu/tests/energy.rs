//! Energy: with the thrust command held at the trim thrust in still air, an elevator-driven climb (the
//! TECS pitch loop following a height step) trades speed for height, and the specific total energy
//! `g h + |v|^2/2` changes only by the work of the non-conservative forces: the aerodynamic force (drag)
//! and the thrust (constant, balancing the trim drag). Both works are integrated by RK4 with the state.
//! Stated tolerance: 1e-6 J/kg over the climb.

mod common;
use common::*;
use fmi2_export::Status;

#[test]
fn elevator_climb_with_thrust_held_exchanges_kinetic_for_potential_energy() {
    let mut inst = Inst::new("aircraft");
    assert_eq!(inst.set_bool("thrust_hold", true), Status::Ok);
    assert_eq!(inst.init(0.0, None), Status::Ok);
    let g = inst.get("g");
    let t_trim = inst.get("T_cmd");
    let (e0, wt0, wa0, h0, v0) = (
        inst.get("E_spec"),
        inst.get("W_thrust"),
        inst.get("W_aero"),
        inst.get("h"),
        inst.get("V_k"),
    );
    let h = 0.01;
    let mut worst_balance: f64 = 0.0;
    let mut t_dev: f64 = 0.0;
    let mut dt_cmd: f64 = 0.0;
    for k in 0..1000 {
        let t = k as f64 * h;
        assert_eq!(inst.set("h_des", 20.0), Status::Ok);
        assert_eq!(inst.do_step(t, h), Status::Ok);
        let de = inst.get("E_spec") - e0;
        let work = (inst.get("W_thrust") - wt0) + (inst.get("W_aero") - wa0);
        worst_balance = worst_balance.max((de - work).abs());
        t_dev = t_dev.max((inst.get("T") - t_trim).abs());
        dt_cmd = dt_cmd.max((inst.get("T_cmd") - t_trim).abs());
    }
    let (e1, h1, v1) = (inst.get("E_spec"), inst.get("h"), inst.get("V_k"));
    let dpe = g * (h1 - h0);
    let dke = 0.5 * (v1 * v1 - v0 * v0);
    let de = e1 - e0;
    let w_t = inst.get("W_thrust") - wt0;
    let w_a = inst.get("W_aero") - wa0;
    println!(
        "thrust held at {t_trim:.3} N, 10 s climb: dh = {:.3} m, dV_k = {:.3} m/s; dPE = {dpe:.3}, dKE = {dke:.3}, dE = {de:.4} J/kg; thrust work {w_t:.4}, aerodynamic work {w_a:.4} J/kg; worst |dE - work| = {worst_balance:.2e} J/kg; max |T - T_trim| = {t_dev:.2e} N",
        h1 - h0,
        v1 - v0
    );
    // Speed is traded for height.
    assert!(h1 - h0 > 1.0, "no climb");
    assert!(v1 - v0 < -0.5, "no speed loss");
    // Mostly an exchange: the kinetic energy lost pays for at least 3/4 of the potential energy gained;
    // the rest is the net work of thrust and drag (the drag falls as the aircraft slows).
    assert!(dke < -0.75 * dpe, "dKE {dke} vs dPE {dpe}");
    assert!(de > 0.0 && de < 0.25 * dpe, "dE {de} vs dPE {dpe}");
    // The energy balance closes: dE = W_thrust + W_aero.
    assert!(worst_balance < 1e-6, "energy balance {worst_balance}");
    // The aerodynamic force only removes energy (drag), the thrust command is held.
    assert!(w_a < 0.0);
    assert_eq!(dt_cmd, 0.0);
    assert!(t_dev < 1e-6, "thrust moved by {t_dev} N");
    assert_eq!(inst.get("dT_cmd_dV"), 0.0);
}
