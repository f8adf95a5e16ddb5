//! The Aircraft FMU's variable table: every variable once, with its unit, range and description; the
//! start values are the model's `Default` (read by the layer through each getter).

use super::*;

/// Declare the variables (value references follow this order; `time` is 0).
// Inputs the outputs of the law depend on at the same instant (direct feedthrough: the layer
// re-evaluates the law on a read after a write, `Model::calculate`). The car's flow field moves the
// airspeed, hence the air data, the trim and the thrust; the commands move the loops they feed.
// `tests/feedthrough.rs` probes every input at five operating points and checks these lists both
// ways: no output moves with an input it does not list, and every listed input is seen to act.
const AIR_DATA: &[&str] = &["wind_car_x", "wind_car_y", "wind_car_z"];
const THRUST: &[&str] = &[
    "V_k_des",
    "h_des",
    "h_dot_des",
    "wind_car_x",
    "wind_car_y",
    "wind_car_z",
];
/// The thrust at the ends of the speed-command range: not the speed command itself.
const THRUST_BOUND: &[&str] = &[
    "h_des",
    "h_dot_des",
    "wind_car_x",
    "wind_car_y",
    "wind_car_z",
];
const PITCH: &[&str] = &[
    "V_k_des",
    "h_des",
    "h_dot_des",
    "flare",
    "wind_car_x",
    "wind_car_y",
    "wind_car_z",
];
const LATERAL_LAW: &[&str] = &["chi_des"];

pub(crate) fn declare(t: &mut VarTable<Aircraft>) {
    // ---------------------------------------------------------------- inputs
    t.input(
        "V_k_des",
        "Desired ground speed (horizontal)",
        (
            |m| m.u.v_k_des,
            |m, v| {
                m.u.v_k_des = v;
                m.mark_inputs();
            },
        ),
    )
    .unit("m/s");
    t.input(
        "chi_des",
        "Desired course, from the runway axis towards y",
        (
            |m| m.u.chi_des,
            |m, v| {
                m.u.chi_des = v;
                m.mark_inputs();
            },
        ),
    )
    .unit("rad");
    t.input(
        "h_des",
        "Desired height above the runway",
        (
            |m| m.u.h_des,
            |m, v| {
                m.u.h_des = v;
                m.mark_inputs();
            },
        ),
    )
    .unit("m");
    t.input(
        "h_dot_des",
        "Rate of the commanded height trajectory, fed forward by TECS (0: PX4's law unchanged)",
        (
            |m| m.u.h_dot_des,
            |m, v| {
                m.u.h_dot_des = v;
                m.mark_inputs();
            },
        ),
    )
    .unit("m/s")
    .range(-10.0, 10.0);
    t.input("flare", "Flare mode: the pitch loop tracks the height rate with the flare gains FL_PTCH_DAMP, FL_SPDWEIGHT", (|m| m.u.flare, |m, v| {
            m.u.flare = v;
            m.mark_inputs();
        }));
    // The ground vehicle's state (ground effect, capture). The car's position holds at `t_g` when
    // that input is written in the communication step (the car's `t_state`), else at the time of the
    // write; the carried aircraft extrapolates the car from it with the car's velocity. A Jacobi
    // master hands over the car's state at t, a Gauss-Seidel master that steps the car first its
    // state at t + h: only the car's own time stamp tells the two apart (fmi2_export::stamp).
    type Get = fn(&Aircraft) -> f64;
    type Set = fn(&mut Aircraft, f64);
    let ground: [(&'static str, &'static str, &'static str, Get, Set); 7] = [
        (
            "h_platform_g",
            "Ground vehicle: platform surface height above the runway (ground effect, capture)",
            "m",
            |m| m.u.h_platform_g,
            |m, v| m.u.h_platform_g = v,
        ),
        (
            "d_edge_g",
            "Ground vehicle: signed horizontal distance of the aircraft to the platform footprint's edge, > 0 over the platform (ground effect; the default means far from it)",
            "m",
            |m| m.u.d_edge_g,
            |m, v| m.u.d_edge_g = v,
        ),
        (
            "x_g",
            "Ground vehicle: platform centre along the runway (capture)",
            "m",
            |m| m.u.x_g,
            |m, v| {
                m.u.x_g = v;
                m.t_g_in = m.t;
            },
        ),
        (
            "y_g",
            "Ground vehicle: platform centre to the right (capture)",
            "m",
            |m| m.u.y_g,
            |m, v| {
                m.u.y_g = v;
                m.t_g_in = m.t;
            },
        ),
        (
            "vx_g",
            "Ground vehicle: velocity along the runway (capture)",
            "m/s",
            |m| m.u.vx_g,
            |m, v| m.u.vx_g = v,
        ),
        (
            "vy_g",
            "Ground vehicle: velocity to the right (capture)",
            "m/s",
            |m| m.u.vy_g,
            |m, v| m.u.vy_g = v,
        ),
        (
            "psi_g",
            "Ground vehicle: heading of the platform (capture)",
            "rad",
            |m| m.u.psi_g,
            |m, v| m.u.psi_g = v,
        ),
    ];
    for (name, desc, unit, get, set) in ground {
        t.input(name, desc, (get, set)).unit(unit);
    }
    t.input(
        "t_g",
        "Ground vehicle: time at which x_g and y_g hold (its t_state); when not written in a \
        communication step, or more than one step from the model time (ignored, with a warning), the \
        time of the write",
        (|m| m.t_g.value, |m, v| m.t_g.set(v)),
    )
    .unit("s");
    for (i, (name, desc)) in [
        (
            "wind_car_x",
            "The ground vehicle's flow field at the aircraft, along the runway (added to the wind)",
        ),
        (
            "wind_car_y",
            "The ground vehicle's flow field at the aircraft, to the right",
        ),
        (
            "wind_car_z",
            "The ground vehicle's flow field at the aircraft, upwards",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        t.input(
            name,
            desc,
            (
                move |m| m.u.wind_car[i],
                move |m, v| {
                    m.u.wind_car[i] = v;
                    m.mark_inputs();
                },
            ),
        )
        .unit("m/s")
        .range(-50.0, 50.0);
    }
    t.input(
        "captured",
        "The aircraft has touched down on the platform (the ground vehicle's latched touchdown): \
        from then on it is carried by the platform",
        fmi2_export::field!(u.captured),
    );

    // ---------------------------------------------------------------- outputs: motion
    t.output("x", "Position along the runway", |m| m.x[ix::PN])
        .unit("m");
    t.output("y", "Position to the right of the runway axis", |m| {
        m.x[ix::PE]
    })
    .unit("m");
    t.output("h", "Height above the runway", |m| -m.x[ix::PD])
        .unit("m");
    t.output("vx", "Ground velocity along the runway", |m| m.law.v_ned[0])
        .unit("m/s");
    t.output("vy", "Ground velocity towards y", |m| m.law.v_ned[1])
        .unit("m/s");
    t.output("h_dot", "Rate of climb", |m| -m.law.v_ned[2])
        .unit("m/s");
    t.output("V_k", "Ground speed (horizontal)", |m| m.law.meas.v_k)
        .unit("m/s");
    t.output("chi", "Course, from the runway axis towards y", |m| {
        m.law.chi
    })
    .unit("rad");
    t.output("V_a", "Airspeed", |m| m.law.meas.v_a)
        .unit("m/s")
        .depends_on(AIR_DATA);
    t.output("alpha", "Angle of attack", |m| m.alpha())
        .unit("rad")
        .depends_on(AIR_DATA);
    t.output("beta", "Sideslip angle", |m| m.beta())
        .unit("rad")
        .depends_on(AIR_DATA);
    t.output("phi", "Roll angle", |m| m.law.phi).unit("rad");
    t.output("theta", "Pitch angle", |m| m.law.meas.theta)
        .unit("rad");
    t.output("psi", "Heading, from the runway axis towards y", |m| {
        m.psi()
    })
    .unit("rad");
    t.output("p", "Roll rate (body)", |m| m.x[ix::P])
        .unit("rad/s");
    t.output("q", "Pitch rate (body)", |m| m.x[ix::Q])
        .unit("rad/s");
    t.output("r", "Yaw rate (body)", |m| m.x[ix::R])
        .unit("rad/s");
    // ---------------------------------------------------------------- outputs: actuators, thrust
    t.output("delta_e", "Elevator (positive trailing edge down)", |m| {
        m.law.act.surfaces.de
    })
    .unit("rad")
    .depends_on(PITCH);
    t.output("delta_a", "Aileron", |m| m.law.act.surfaces.da)
        .unit("rad")
        .depends_on(LATERAL_LAW);
    t.output("delta_r", "Rudder (yaw damper only; 0 by default)", |m| {
        m.law.act.surfaces.dr
    })
    .unit("rad");
    t.output("delta_t", "Throttle 0..1", |m| m.law.act.delta_t)
        .unit("1")
        .depends_on(THRUST);
    t.output("T", "Thrust at the present throttle and airspeed", |m| {
        m.thrust()
    })
    .unit("N")
    .depends_on(THRUST);
    t.output(
        "T_cmd",
        "Thrust commanded by TECS at the present state for the speed command in effect \
        (V_k_des_applied; effort of the energy port)",
        |m| m.law.tecs.t_cmd,
    )
    .unit("N")
    .depends_on(THRUST);
    t.output(
        "T_trim",
        "Thrust for level trim at the present airspeed",
        |m| m.law.meas.trim.thrust,
    )
    .unit("N")
    .depends_on(AIR_DATA);
    t.output(
        "dT_cmd_dV",
        "Exact slope of T_cmd with respect to V_k_des at the present state (0 while a limit acts)",
        |m| m.law.tecs.dt_cmd_dv,
    )
    .unit("N.s/m")
    .depends_on(&["V_k_des"]);
    t.output(
        "dT_cmd_dh",
        "Exact slope of T_cmd with respect to h_des at the present state (0 while a limit acts)",
        |m| m.law.tecs.dt_cmd_dh,
    )
    .unit("N/m");
    t.output(
        "T_line",
        "Thrust command of the speed command in effect (V_k_des_applied) with the speed-path limits \
        removed: the next tick's T_cmd(V') = clamp(T_line + dT_line_dV (V' - V_k_des_applied), \
        T_cmd_lo, T_cmd_hi) exactly",
        |m| m.effort_line().t_line,
    )
    .unit("N")
    .depends_on(THRUST);
    t.output(
        "dT_line_dV",
        "Slope of T_line with respect to V_k_des",
        |m| m.effort_line().dt_line_dv,
    )
    .unit("N.s/m");
    t.output(
        "T_cmd_lo",
        "Thrust command of the lowest speed command at the present state (lower bound of T_cmd over \
        V_k_des)",
        |m| m.effort_line().t_cmd_lo,
    )
    .unit("N")
        .depends_on(THRUST_BOUND);
    t.output(
        "T_cmd_hi",
        "Thrust command of the highest speed command at the present state (upper bound of T_cmd \
        over V_k_des)",
        |m| m.effort_line().t_cmd_hi,
    )
    .unit("N")
    .depends_on(THRUST_BOUND);
    t.output(
        "dT_line_dh",
        "Slope of T_line with respect to h_des (0 while a height-rate limit acts)",
        |m| m.effort_line().dt_line_dh,
    )
    .unit("N/m");
    t.output(
        "dT_cmd_lo_dh",
        "Slope of T_cmd_lo with respect to h_des",
        |m| m.effort_line().dt_lo_dh,
    )
    .unit("N/m")
    .depends_on(&["h_des", "h_dot_des"]);
    t.output(
        "dT_cmd_hi_dh",
        "Slope of T_cmd_hi with respect to h_des",
        |m| m.effort_line().dt_hi_dh,
    )
    .unit("N/m");
    t.output(
        "dT_line_dhdot",
        "Slope of T_line with respect to h_dot_des (0 while a height-rate limit acts)",
        |m| m.effort_line().dt_line_dhdot,
    )
    .unit("N.s/m");
    t.output(
        "dT_cmd_lo_dhdot",
        "Slope of T_cmd_lo with respect to h_dot_des",
        |m| m.effort_line().dt_lo_dhdot,
    )
    .unit("N.s/m")
    .depends_on(&["h_des", "h_dot_des"]);
    t.output(
        "dT_cmd_hi_dhdot",
        "Slope of T_cmd_hi with respect to h_dot_des",
        |m| m.effort_line().dt_hi_dhdot,
    )
    .unit("N.s/m");
    t.output(
        "carried",
        "Carried by the platform since the touchdown (the input captured became true)",
        |m| m.carried.is_some(),
    );
    t.output(
        "t_state",
        "Time at which the outputs hold (this FMU's current time): the ground vehicle extrapolates \
        the aircraft's position from it (its input t_a), whichever vehicle an importer steps first",
        |m| m.t,
    )
    .unit("s");
    t.output(
        "ge_k_lift",
        "Ground-effect factor on the linear lift in the last step (1 in free air)",
        |m| m.ge.k_lift,
    )
    .unit("1");
    t.output(
        "ge_k_induced",
        "Ground-effect factor on the induced drag in the last step (McCormick's phi; 1 in free air)",
        |m| m.ge.k_induced,
    )
    .unit("1");
    t.output(
        "T_cmd_applied",
        "Thrust command used in the first internal step of the last communication step",
        |m| m.t_cmd_applied,
    )
    .unit("N");
    t.output(
        "F_lat_cmd",
        "Commanded lateral force m*a_lat (positive turns towards increasing course)",
        |m| m.law.lat.f_lat_cmd,
    )
    .unit("N")
    .depends_on(LATERAL_LAW);
    t.output(
        "dF_lat_dchi",
        "Exact slope of F_lat_cmd with respect to chi_des (0 while the roll limit acts)",
        |m| m.law.lat.df_lat_dchi,
    )
    .unit("N/rad")
    .depends_on(LATERAL_LAW);
    t.output(
        "F_lat_cmd_applied",
        "Lateral force command used in the first internal step of the last communication step",
        |m| m.f_lat_cmd_applied,
    )
    .unit("N");
    t.output("Omega", "Propeller speed", |m| m.omega())
        .unit("rad/s")
        .depends_on(THRUST);
    // ---------------------------------------------------------------- outputs: TECS
    t.output(
        "STE_dot_sp",
        "TECS specific total energy rate setpoint",
        |m| m.law.tecs.ste_dot_sp,
    )
    .unit("m2/s3")
    .depends_on(&["V_k_des", "h_des", "h_dot_des"]);
    t.output(
        "STE_dot_est",
        "TECS specific total energy rate estimate (filtered)",
        |m| m.law.tecs.ste_dot_est,
    )
    .unit("m2/s3");
    t.output(
        "SEB_dot_sp",
        "TECS specific energy balance rate setpoint",
        |m| m.law.tecs.seb_dot_sp,
    )
    .unit("m2/s3")
    .depends_on(&["V_k_des", "h_des", "h_dot_des", "flare"]);
    t.output(
        "SEB_dot_est",
        "TECS specific energy balance rate estimate",
        |m| m.law.tecs.seb_dot_est,
    )
    .unit("m2/s3")
    .depends_on(&["flare"]);
    t.output("h_dot_sp", "TECS height-rate setpoint", |m| {
        m.law.tecs.h_dot_sp
    })
    .unit("m/s")
    .depends_on(&["h_des", "h_dot_des"]);
    t.output("V_dot_sp", "TECS ground-speed-rate setpoint", |m| {
        m.law.tecs.v_dot_sp
    })
    .unit("m/s2")
    .depends_on(&["V_k_des"]);
    t.output("theta_sp", "TECS pitch setpoint", |m| m.law.tecs.theta_sp)
        .unit("rad")
        .depends_on(PITCH);
    t.output("phi_c", "Commanded roll angle", |m| m.law.lat.phi_c)
        .unit("rad")
        .depends_on(LATERAL_LAW);
    t.output("underspeed", "TECS under-speed ratio 0..1", |m| {
        m.law.tecs.underspeed
    })
    .unit("1");
    // ---------------------------------------------------------------- outputs: energy, wind
    t.output(
        "E_spec",
        "Specific total energy g*h + |v|^2/2 (ground velocity)",
        |m| m.e_spec(),
    )
    .unit("J/kg");
    t.output("W_thrust", "Specific work of the thrust since t0", |m| {
        m.x[ix::W_THRUST]
    })
    .unit("J/kg");
    t.output(
        "W_aero",
        "Specific work of the aerodynamic force (drag) since t0",
        |m| m.x[ix::W_AERO],
    )
    .unit("J/kg");
    t.output("u_g", "Turbulence velocity, body x", |m| m.dryden.gust[0])
        .unit("m/s");
    t.output("v_g", "Turbulence velocity, body y", |m| m.dryden.gust[1])
        .unit("m/s");
    t.output("w_g", "Turbulence velocity, body z", |m| m.dryden.gust[2])
        .unit("m/s");
    t.output("p_g", "Dryden roll-rate gust (turb_p_gust), body x", |m| {
        m.dryden.rates[0]
    })
    .unit("rad/s");
    t.output(
        "q_g",
        "Dryden pitch-rate gust (turb_qr_gust), body y",
        |m| m.dryden.rates[1],
    )
    .unit("rad/s");
    t.output("r_g", "Dryden yaw-rate gust (turb_qr_gust), body z", |m| {
        m.dryden.rates[2]
    })
    .unit("rad/s");
    t.output(
        "sigma_u",
        "Dryden sigma_u = sigma_v at the present height (at turb_h_ref when that is > 0)",
        |m| m.dryden.scales.sigma_u,
    )
    .unit("m/s");
    t.output(
        "sigma_w",
        "Dryden sigma_w at the present height (at turb_h_ref when that is > 0)",
        |m| m.dryden.scales.sigma_w,
    )
    .unit("m/s");
    t.output(
        "L_u",
        "Dryden scale L_u = L_v at the present height (at turb_h_ref when that is > 0)",
        |m| m.dryden.scales.l_u,
    )
    .unit("m");
    t.output(
        "L_w",
        "Dryden scale L_w at the present height (at turb_h_ref when that is > 0)",
        |m| m.dryden.scales.l_w,
    )
    .unit("m");
    t.output(
        "wind_total_x",
        "Steady wind plus gust along the runway (air velocity)",
        |m| m.law.wind_ned[0],
    )
    .unit("m/s")
    .depends_on(&["wind_car_x"]);
    t.output(
        "wind_total_y",
        "Steady wind plus gust towards y (air velocity)",
        |m| m.law.wind_ned[1],
    )
    .unit("m/s")
    .depends_on(&["wind_car_y"]);

    // ---------------------------------------------------------------- parameters: simulation
    t.parameter(
        "dt_internal",
        "Internal RK4 step; each communication step is split into equal sub-steps no longer than \
        this",
        fmi2_export::field!(p.dt_internal),
    )
    .unit("s")
    .range(1e-5, 0.02);
    t.parameter(
        "x0",
        "Initial position along the runway",
        fmi2_export::field!(p.x0),
    )
    .unit("m")
    .range(-1e6, 1e6);
    t.parameter(
        "y0",
        "Initial position towards y",
        fmi2_export::field!(p.y0),
    )
    .unit("m")
    .range(-1e6, 1e6);
    t.parameter(
        "h0",
        "Initial height above the runway",
        fmi2_export::field!(p.h0),
    )
    .unit("m")
    .range(0.0, 1e4);
    t.parameter(
        "V_k0",
        "Initial ground speed (trimmed level flight; the airspeed must lie in \
        FW_AIRSPD_MIN..FW_AIRSPD_MAX)",
        fmi2_export::field!(p.v_k0),
    )
    .unit("m/s")
    .positive()
    .max(100.0);
    t.parameter("chi0", "Initial course", fmi2_export::field!(p.chi0))
        .unit("rad")
        .range(-std::f64::consts::TAU, std::f64::consts::TAU);
    t.parameter(
        "h_crash",
        "Height below which the aircraft has hit the ground (the step ends with fmi2Discard)",
        fmi2_export::field!(p.h_crash),
    )
    .unit("m")
    .range(-100.0, 100.0);
    // ---------------------------------------------------------------- parameters: airframe
    t.parameter(
        "mass",
        "Aircraft mass",
        fmi2_export::field!(p.airframe.mass),
    )
    .unit("kg")
    .positive()
    .max(1e3);
    t.parameter(
        "Jx",
        "Roll moment of inertia",
        fmi2_export::field!(p.airframe.jx),
    )
    .unit("kg.m2")
    .positive()
    .max(1e4);
    t.parameter(
        "Jy",
        "Pitch moment of inertia",
        fmi2_export::field!(p.airframe.jy),
    )
    .unit("kg.m2")
    .positive()
    .max(1e4);
    t.parameter(
        "Jz",
        "Yaw moment of inertia",
        fmi2_export::field!(p.airframe.jz),
    )
    .unit("kg.m2")
    .positive()
    .max(1e4);
    t.parameter(
        "Jxz",
        "Product of inertia",
        fmi2_export::field!(p.airframe.jxz),
    )
    .unit("kg.m2")
    .range(-1e4, 1e4);
    t.parameter("S_wing", "Wing area", fmi2_export::field!(p.airframe.s))
        .unit("m2")
        .positive()
        .max(100.0);
    t.parameter("b", "Wing span", fmi2_export::field!(p.airframe.b))
        .unit("m")
        .positive()
        .max(100.0);
    t.parameter(
        "c",
        "Mean aerodynamic chord",
        fmi2_export::field!(p.airframe.c),
    )
    .unit("m")
    .positive()
    .max(10.0);
    t.parameter("rho", "Air density", fmi2_export::field!(p.airframe.rho))
        .unit("kg/m3")
        .positive()
        .max(2.0);
    t.parameter("g", "Gravity", fmi2_export::field!(p.airframe.g))
        .unit("m/s2")
        .positive()
        .max(20.0);
    t.parameter(
        "C_D_p",
        "Parasitic drag coefficient of the drag polar",
        fmi2_export::field!(p.airframe.c_d_p),
    )
    .unit("1")
    .range(0.0, 1.0);
    t.parameter(
        "C_n_p",
        "Yaw moment due to roll rate",
        fmi2_export::field!(p.airframe.c_n_p),
    )
    .unit("1")
    .range(-1.0, 1.0);
    // ---------------------------------------------------------------- parameters: wind
    wind::declare(t);
    ground_effect::declare(t);
    wind::declare_gust(t);
    // ---------------------------------------------------------------- parameters: TECS (PX4 names)
    tecs::declare(t);
    t.parameter(
        "thrust_hold",
        "Hold the thrust command at the initial trim thrust (energy test mode); TECS pitch stays \
        active",
        fmi2_export::field!(p.thrust_hold),
    );
    // ---------------------------------------------------------------- parameters: lateral
    lateral::declare(t);
    // Declared last so that the value references of the variables before it stay as they were.
    t.parameter(
        "dt_autopilot",
        "Period of the autopilot (TECS, lateral loops, flare): the law is sampled every whole number \
        of internal sub-steps that covers it and its actuators are held in between; at or below the \
        sub-step: every sub-step",
        fmi2_export::field!(p.dt_autopilot),
    )
    .unit("s")
    .range(1e-5, 0.1);
    t.parameter(
        "servo_tc",
        "Elevator servo: first-order lag time constant (0: none, the elevator follows the command at \
        each tick)",
        fmi2_export::field!(p.servo_tc),
    )
    .unit("s")
    .range(0.0, 0.5);
    t.parameter(
        "servo_rate",
        "Elevator servo: rate limit after the lag (0: none)",
        fmi2_export::field!(p.servo_rate),
    )
    .unit("rad/s")
    .range(0.0, 100.0);
    // Declared last, so that every earlier variable keeps its value reference.
    t.output(
        "delta_e_applied",
        "Elevator deflection the airframe sees, after the servo model (delta_e at the last tick \
        when servo_tc = servo_rate = 0)",
        |m| m.act_held.surfaces.de,
    )
    .unit("rad");
    t.output(
        "V_k_des_applied",
        "Speed command that T_cmd_applied and F_lat_cmd_applied belong to (the V_k_des of the \
        autopilot tick whose commands the last communication step used): a TDPA pairs the applied \
        effort with it in any master; -1 while carried on the platform (no command in effect)",
        |m| m.cmd_applied.0,
    )
    .unit("m/s");
    t.output(
        "chi_des_applied",
        "Course command that T_cmd_applied and F_lat_cmd_applied belong to",
        |m| m.cmd_applied.1,
    )
    .unit("rad");
    t.output(
        "t_cmd_hold",
        "Autopilot period in use (dt_autopilot rounded up to whole internal steps): the autopilot reads \
        V_k_des and chi_des only at its ticks and keeps them in effect until the next, so a TDPA \
        reserves a command's energy over this time",
        |m| m.ap_period,
    )
    .unit("s");
}
