//! Bad parameters are refused with a log naming the parameter, and nothing is lost: the instance stays
//! in initialization mode and initializes once the value is corrected. Ground contact ends the
//! simulation with fmi2Discard. The interface names the landing system connects to (commands in,
//! vehicle state out) exist with the right causality.

mod common;
use common::*;
use fmi2_export::{Causality, Status};

/// Set the parameters, try to initialize; returns the status and the instance.
fn try_init(params: &[(&str, f64)]) -> (Status, Inst) {
    let mut inst = Inst::new("aircraft");
    for &(k, v) in params {
        assert_eq!(inst.set(k, v), Status::Ok, "{k}");
    }
    let s = inst.init(0.0, None);
    (s, inst)
}

#[test]
fn bad_parameters_are_refused_at_initialization_naming_the_parameter() {
    // `at_set`: a value outside the parameter's declared range or positivity (`src/variables.rs`) is
    // refused already by fmi2SetReal (the layer) and keeps its value; the others are refused by the
    // model at initialization. (FW_T_THR_DAMP < 0, kp_theta > 0 and h0 < 0 moved from initialization
    // to fmi2SetReal when their ranges were declared.)
    for (name, value, needle, at_set) in [
        ("mass", -1.0, "mass", true),
        ("mass", 0.0, "mass", true),
        ("S_wing", 0.0, "S_wing", true),
        ("Jy", -0.1, "Jy", true),
        ("Jxz", 2.0, "Jxz", false),
        ("rho", 0.0, "rho", true),
        ("V_k0", 30.0, "V_k0", false),
        ("V_k0", 14.0, "V_k0", false),
        ("FW_T_TAS_TC", 0.0, "FW_T_TAS_TC", true),
        ("FW_T_THR_DAMP", -0.5, "FW_T_THR_DAMP", true),
        ("kp_theta", 3.0, "kp_theta", true),
        ("kp_theta", 0.0, "kp_theta", false),
        ("kp_chi", -2.0, "kp_chi", true),
        ("FW_AIRSPD_MIN", 30.0, "FW_AIRSPD_MIN", false),
        ("h0", -5.0, "h0", true),
    ] {
        let mut inst = Inst::new("aircraft");
        let set = inst.set(name, value);
        let s = if at_set {
            set
        } else {
            assert_eq!(set, Status::Ok, "{name}");
            inst.init(0.0, None)
        };
        assert_eq!(s, Status::Error, "{name} = {value} was accepted");
        assert!(has_log(&inst, needle), "{name}: logs {:?}", inst.logs());
        let good = Inst::new("fresh").meta().table.vars()[Inst::vr(name).unwrap() as usize - 1]
            .real_start()
            .unwrap();
        if at_set {
            // Nothing lost: the refused value left the start value in place.
            assert_eq!(inst.get(name), good, "{name} keeps its value");
            assert_eq!(
                inst.init(0.0, None),
                Status::Ok,
                "{name}: {:?}",
                inst.logs()
            );
        } else {
            // Nothing lost: correct the value and initialize.
            assert_eq!(inst.set(name, good), Status::Ok);
            assert_eq!(
                inst.exit_initialization_mode(),
                Status::Ok,
                "{name}: {:?}",
                inst.logs()
            );
        }
        assert_eq!(inst.do_step(0.0, 0.01), Status::Ok);
        assert!((inst.get("V_k") - 20.0).abs() < 1e-9);
    }
    // The envelope message says why.
    let (_, inst) = try_init(&[("V_k0", 30.0)]);
    assert!(has_log(&inst, "envelope"), "{:?}", inst.logs());
}

#[test]
fn positive_parameters_are_refused_when_set_and_keep_their_value() {
    // Formerly the model's "must be > 0" loops at initialization (airframe, TECS, lateral); now
    // declared `.positive()` in the variable table and refused by the layer at fmi2SetReal.
    let mut inst = Inst::new("aircraft");
    for (name, bad, unit) in [
        ("mass", 0.0, "kg"),
        ("b", -1.5, "m"),
        ("FW_T_STE_R_TC", 0.0, "s"),
        ("FW_AIRSPD_TRIM", -20.0, "m/s"),
        ("tau_yaw_washout", 0.0, "s"),
        ("phi_max", -0.1, "rad"),
        ("V_k0", 0.0, "m/s"),
    ] {
        let before = inst.get(name);
        assert_eq!(inst.set(name, bad), Status::Error, "{name} = {bad}");
        assert!(
            has_log(
                &inst,
                &format!("parameter {name} = {bad} {unit} must be > 0")
            ),
            "{name}: {:?}",
            inst.logs()
        );
        assert_eq!(inst.get(name), before, "{name} keeps its value");
    }
    assert_eq!(inst.init(0.0, None), Status::Ok, "{:?}", inst.logs());
}

#[test]
fn nan_gains_are_refused_when_set_naming_the_parameter() {
    let mut inst = Inst::new("aircraft");
    for name in ["FW_T_I_GAIN_THR", "kp_phi", "FW_T_SPDWEIGHT", "mass"] {
        assert_eq!(inst.set(name, f64::NAN), Status::Error, "{name}");
        assert!(has_log(&inst, name));
    }
    assert_eq!(inst.set("kp_chi", f64::INFINITY), Status::Error);
    // Below the declared range (a negative reference height) is refused at set, too.
    assert_eq!(inst.set("turb_h_ref", -1.0), Status::Error);
    assert!(has_log(&inst, "turb_h_ref"), "{:?}", inst.logs());
    // The refused values left the start values in place: initialization works.
    assert_eq!(inst.init(0.0, None), Status::Ok, "{:?}", inst.logs());
}

#[test]
fn ground_contact_ends_the_simulation_with_discard() {
    let mut inst = init_with(&[("h0", 4.0)]);
    assert_eq!(inst.set("h_des", -30.0), Status::Ok);
    let mut last = Status::Ok;
    let mut t = 0.0;
    for k in 0..3000 {
        t = k as f64 * 0.01;
        last = inst.do_step(t, 0.01);
        if last != Status::Ok {
            break;
        }
    }
    println!(
        "ground contact after t = {t:.2} s: {:?}",
        inst.logs().last().map(|r| r.message.clone())
    );
    assert_eq!(last, Status::Discard);
    assert!(inst.terminated());
    assert!(has_log(&inst, "hit the ground"));
    assert!(inst.get("h") < -1.0 && inst.get("h") > -1.2);
    assert!(inst.last_successful_time() > t && inst.last_successful_time() <= t + 0.01 + 1e-12);
    // Further steps are refused.
    assert!(inst.do_step(inst.last_successful_time(), 0.01) >= Status::Error);
}

#[test]
fn interface_names_exist_with_their_causality() {
    let inst = Inst::new("aircraft");
    let vars = inst.meta().table.vars();
    let causality = |n: &str| {
        vars.iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("{n} missing"))
            .causality
    };
    for n in ["V_k_des", "chi_des", "h_des"] {
        assert_eq!(causality(n), Causality::Input, "{n}");
    }
    for n in [
        "x",
        "y",
        "h",
        "vx",
        "vy",
        "h_dot",
        "V_k",
        "chi",
        "V_a",
        "alpha",
        "beta",
        "phi",
        "theta",
        "psi",
        "p",
        "q",
        "r",
        "delta_e",
        "delta_a",
        "delta_r",
        "delta_t",
        "T",
        "T_cmd",
        "T_trim",
        "STE_dot_sp",
        "STE_dot_est",
        "dT_cmd_dV",
        "F_lat_cmd",
        "dF_lat_dchi",
        "T_cmd_applied",
    ] {
        assert_eq!(causality(n), Causality::Output, "{n}");
    }
    for n in [
        "x0",
        "y0",
        "h0",
        "V_k0",
        "chi0",
        "wind_x",
        "wind_y",
        "turbulence",
        "turb_seed",
        "gust_amp",
        "dt_internal",
    ] {
        assert_eq!(causality(n), Causality::Parameter, "{n}");
    }
    assert!(
        fmi2_export::Meta::<aircraft_fmu::Aircraft>::new()
            .xml
            .contains("modelIdentifier=\"Aircraft\"")
    );
}
