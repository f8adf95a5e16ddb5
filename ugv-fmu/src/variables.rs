//! The Ugv FMU's variable table: every variable once, with its unit, range and description; the
//! start values are the model's `Default` (read by the layer through each getter).

use super::*;

/// Declare the variables (value references follow this order; `time` is 0).
// Outputs that follow from inputs at the same instant (direct feedthrough: `Model::calculate`
// recomputes them on a read after a write): the aircraft relative to the platform, and the force
// requests of the speed and course controllers. `tests/feedthrough.rs` checks the lists both ways.
const RELATIVE_POSITION: &[&str] = &["x_a", "y_a"];

pub(crate) fn declare(t: &mut VarTable<Ugv>) {
    use std::f64::consts::PI;

    // ------------------------------------------------------------------ inputs
    t.input(
        "V_k_des",
        "Desired ground speed (after the TDPA passivity controller)",
        (
            |m| m.u.v_k_des,
            |m, v| {
                m.u.v_k_des = v;
                m.inputs_new = true;
            },
        ),
    )
    .unit("m/s")
    .display_unit("km/h");
    t.input(
        "chi_des",
        "Desired course, from the runway axis towards +y",
        (
            |m| m.u.chi_des,
            |m, v| {
                m.u.chi_des = v;
                m.inputs_new = true;
            },
        ),
    )
    .unit("rad");
    aircraft_input(
        t,
        "x_a",
        "Aircraft true position along the runway (physical contact, not the radio); propagated with vx_a between samples",
        "m",
        |a| a.x,
        |a, v| a.x = v,
    );
    aircraft_input(
        t,
        "y_a",
        "Aircraft true lateral position (right of the runway axis); propagated with vy_a between samples",
        "m",
        |a| a.y,
        |a, v| a.y = v,
    );
    aircraft_input(
        t,
        "h_a",
        "Aircraft true height above the runway (reference point); propagated with h_dot_a between samples",
        "m",
        |a| a.h,
        |a, v| a.h = v,
    );
    aircraft_input(
        t,
        "h_dot_a",
        "Aircraft true vertical speed, up positive",
        "m/s",
        |a| a.h_dot,
        |a, v| a.h_dot = v,
    );
    aircraft_input(
        t,
        "vx_a",
        "Aircraft true velocity along the runway",
        "m/s",
        |a| a.vx,
        |a, v| a.vx = v,
    );
    aircraft_input(
        t,
        "vy_a",
        "Aircraft true lateral velocity",
        "m/s",
        |a| a.vy,
        |a, v| a.vy = v,
    );
    t.input(
        "t_a",
        "Aircraft: time at which x_a, y_a and h_a hold (its t_state); when not written in a \
        communication step, or more than one step from the model time (ignored, with a warning), the \
        time of the write",
        (|m| m.t_a.value, |m, v| m.t_a.set(v)),
    )
    .unit("s");

    // ------------------------------------------------------------------ outputs
    t.output(
        "x",
        "Platform centre (car centre of gravity) along the runway",
        |m| m.lat.x,
    )
    .unit("m");
    t.output("y", "Platform centre, right of the runway axis", |m| {
        m.lat.y
    })
    .unit("m");
    t.output(
        "h_platform",
        "Height of the platform surface above the runway",
        |m| m.h_platform(),
    )
    .unit("m");
    t.output("vx", "Ground velocity along the runway", |m| m.out.vx)
        .unit("m/s");
    t.output("vy", "Ground velocity to the right", |m| m.out.vy)
        .unit("m/s");
    t.output("V_k", "Ground speed V_k,g (the port's flow)", |m| m.lon.v)
        .unit("m/s")
        .display_unit("km/h");
    t.output("chi", "Course (psi + slip angle), in (-pi, pi]", |m| {
        m.out.chi
    })
    .unit("rad");
    t.output(
        "psi",
        "Heading of the car and platform, in (-pi, pi]",
        |m| m.lat.psi,
    )
    .unit("rad");
    t.output("delta", "Front-wheel steering angle", |m| m.lat.delta)
        .unit("rad");
    t.output(
        "F_x",
        "Applied drive force (after drive lag and limits; negative = braking)",
        |m| m.lon.f_x,
    )
    .unit("N");
    t.output(
        "f_est",
        "Model-based force estimate: total force the speed controller asks of the drive \
        (feed-forward included, before limits) at the present state for the present V_k_des; the \
        ground side's TDPA effort",
        |m| m.out.f_est,
    )
    .unit("N")
    .depends_on(&["V_k_des"]);
    t.output(
        "df_est_dV",
        "Exact slope of f_est with respect to V_k_des (m_g/tau_v): f_est(V') = f_est + df_est_dV \
        (V' - V_k_des)",
        |m| m.out.df_est_dv,
    )
    .unit("N.s/m");
    t.output(
        "f_est_applied",
        "Force request used at the first sub-step of the last doStep (after the inputs were \
        written)",
        |m| m.out.f_est_applied,
    )
    .unit("N");
    t.output(
        "f_lat_est",
        "Lateral force the course controller asks for, m_g a_y_cmd (before the a_y limit), at the \
        present state for the present chi_des",
        |m| m.out.f_lat_est,
    )
    .unit("N")
    .depends_on(&["chi_des"]);
    t.output(
        "df_lat_dchi",
        "Exact slope of f_lat_est with respect to chi_des (m_g V_k K_chi)",
        |m| m.out.df_lat_dchi,
    )
    .unit("N/rad");
    t.output(
        "f_lat_est_applied",
        "Lateral force request used at the first sub-step of the last doStep",
        |m| m.out.f_lat_est_applied,
    )
    .unit("N");
    t.output(
        "f_trim",
        "Trim force: the road load at the present speed (the speed controller's feed-forward); the \
        TDPA's deviation-effort option subtracts it",
        |m| speed_control::feed_forward(&m.p, m.lon.v),
    )
    .unit("N");
    t.output("a_x", "Longitudinal acceleration", |m| m.out.a_x)
        .unit("m/s2");
    t.output(
        "a_y",
        "Lateral (centripetal) acceleration V_k^2 kappa(delta)",
        |m| m.out.a_y,
    )
    .unit("m/s2");
    t.output(
        "h_rel",
        "Aircraft height above the platform surface (h_a - h_platform)",
        |m| m.out.rel.h_rel,
    )
    .unit("m")
    .depends_on(&["h_a"]);
    t.output(
        "dx",
        "Platform minus aircraft position along the platform (live)",
        |m| m.out.rel.dx,
    )
    .unit("m")
    .depends_on(RELATIVE_POSITION);
    t.output(
        "dy",
        "Platform minus aircraft position across the platform, to its right (live)",
        |m| m.out.rel.dy,
    )
    .unit("m")
    .depends_on(RELATIVE_POSITION);
    t.output(
        "wind_car_x",
        "The car's flow field at the aircraft (potential-flow displacement of car and platform), \
        along the runway (0 with flow_field off)",
        |m| m.car_wind()[0],
    )
    .unit("m/s");
    t.output(
        "wind_car_y",
        "The car's flow field at the aircraft, to the right",
        |m| m.car_wind()[1],
    )
    .unit("m/s");
    t.output(
        "wind_car_z",
        "The car's flow field at the aircraft, upwards",
        |m| m.car_wind()[2],
    )
    .unit("m/s");
    t.output(
        "d_edge",
        "Signed horizontal distance of the aircraft to the platform footprint's edge, > 0 over the \
        platform (live; the aircraft's ground effect blends platform and road over its span with \
        it)",
        |m| m.p.footprint_distance(&m.out.rel),
    )
    .unit("m")
    .depends_on(RELATIVE_POSITION);
    t.output(
        "touchdown",
        "The aircraft reached the platform surface from above inside the footprint (latched)",
        |m| m.judge.outcome.touchdown(),
    );
    t.output(
        "landed",
        "Touchdown within |dx| <= dx_td_max, |dy| <= dy_td_max, dvz <= dvz_td_max, dvxy <= \
        dvxy_td_max (latched)",
        |m| m.judge.outcome.landed(),
    );
    t.output(
        "crashed",
        "Touchdown with sink speed above dvz_crash, or a strike of the platform side or of the \
        runway (latched)",
        |m| m.judge.outcome.crashed(),
    );
    t.output(
        "td_outcome",
        "0 pending, 1 landed, 2 touchdown outside the landing limits, 3 hard impact, 4 side strike, \
        5 ground strike",
        |m| m.judge.outcome.code(),
    );
    t.output("dx_td", "dx at touchdown (latched; 0 while pending)", |m| {
        m.judge.at_event.dx
    })
    .unit("m")
    .discrete();
    t.output("dy_td", "dy at touchdown (latched; 0 while pending)", |m| {
        m.judge.at_event.dy
    })
    .unit("m")
    .discrete();
    t.output(
        "dvz_td",
        "Relative sink speed at touchdown, -h_dot_a (latched; 0 while pending)",
        |m| m.judge.at_event.dvz,
    )
    .unit("m/s")
    .discrete();
    t.output(
        "dvxy_td",
        "Relative horizontal speed at touchdown (latched; 0 while pending)",
        |m| m.judge.at_event.dvxy,
    )
    .unit("m/s")
    .discrete();
    t.output(
        "t_td",
        "Time of the touchdown or crash event (-1 while pending)",
        |m| m.judge.t_event,
    )
    .unit("s")
    .discrete();
    t.output(
        "t_state",
        "Time at which the outputs hold (this FMU's current time): an importer stepping the vehicles \
        in sequence hands the car's state of the step's end to the aircraft, which extrapolates from \
        this time rather than from the time of the write",
        |m| m.t_now,
    )
    .unit("s");

    // ------------------------------------------------------------------ parameters
    t.parameter(
        "x0",
        "Initial position along the runway",
        fmi2_export::field!(p.x0),
    )
    .unit("m")
    .range(-1e6, 1e6);
    t.parameter("y0", "Initial lateral position", fmi2_export::field!(p.y0))
        .unit("m")
        .range(-1e6, 1e6);
    t.parameter(
        "V_k0",
        "Initial ground speed (steady state: drive force = road load, integrator preset)",
        fmi2_export::field!(p.v_k0),
    )
    .unit("m/s")
    .display_unit("km/h")
    .range(0.0, 60.0);
    t.parameter(
        "chi0",
        "Initial course and heading",
        fmi2_export::field!(p.chi0),
    )
    .unit("rad")
    .range(-PI, PI);
    t.parameter(
        "m_g",
        "Mass of car plus platform",
        fmi2_export::field!(p.m_g),
    )
    .unit("kg")
    .range(100.0, 20000.0);
    flow_field::declare(t);
    t.parameter(
        "CdA",
        "Drag area C_d A_f (car plus platform and rack)",
        fmi2_export::field!(p.cd_a),
    )
    .unit("m2")
    .range(0.0, 20.0);
    t.parameter(
        "C_rr",
        "Rolling-resistance coefficient",
        fmi2_export::field!(p.c_rr),
    )
    .unit("1")
    .range(0.0, 0.1);
    t.parameter("rho", "Air density", fmi2_export::field!(p.rho))
        .unit("kg/m3")
        .range(0.5, 1.5);
    t.parameter(
        "P_max",
        "Maximum drive power at the wheels",
        fmi2_export::field!(p.p_max),
    )
    .unit("W")
    .range(1e3, 2e6);
    t.parameter(
        "mu",
        "Tyre-road friction coefficient",
        fmi2_export::field!(p.mu),
    )
    .unit("1")
    .range(0.1, 1.5);
    t.parameter(
        "k_drive",
        "Share of the weight on the driven axle (traction limit mu k_drive m_g g)",
        fmi2_export::field!(p.k_drive),
    )
    .unit("1")
    .range(0.1, 1.0);
    t.parameter(
        "a_brake",
        "Braking deceleration limit",
        fmi2_export::field!(p.a_brake),
    )
    .unit("m/s2")
    .range(0.1, 15.0);
    t.parameter(
        "tau_drive",
        "First-order lag of powertrain and brakes",
        fmi2_export::field!(p.tau_drive),
    )
    .unit("s")
    .range(1e-3, 10.0);
    t.parameter(
        "tau_v",
        "Speed loop: closed-loop time constant of the response to V_k_des (K_pv = 1/tau_v + \
        1/tau_vi)",
        fmi2_export::field!(p.tau_v),
    )
    .unit("s")
    .range(0.1, 100.0);
    t.parameter(
        "tau_vi",
        "Speed loop: time constant of the integral pole (K_iv = 1/(tau_v tau_vi))",
        fmi2_export::field!(p.tau_vi),
    )
    .unit("s")
    .range(0.1, 1e5);
    t.parameter(
        "T_t_v",
        "Speed loop: back-calculation anti-windup tracking time constant",
        fmi2_export::field!(p.t_t_v),
    )
    .unit("s")
    .range(0.01, 1e5);
    t.parameter("l_wb", "Wheelbase (BMW 320i)", fmi2_export::field!(p.l_wb))
        .unit("m")
        .range(0.5, 10.0);
    t.parameter(
        "l_r",
        "Centre of gravity to rear axle (BMW 320i)",
        fmi2_export::field!(p.l_r),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "delta_max",
        "Steering-angle limit",
        fmi2_export::field!(p.delta_max),
    )
    .unit("rad")
    .range(0.01, 1.5);
    t.parameter(
        "delta_dot_max",
        "Steering-rate limit",
        fmi2_export::field!(p.delta_dot_max),
    )
    .unit("rad/s")
    .range(0.01, 10.0);
    t.parameter(
        "K_chi",
        "Course gain: commanded course rate per course error (tau_chi = 1/K_chi)",
        fmi2_export::field!(p.k_chi),
    )
    .unit("1/s")
    .range(0.0, 20.0);
    t.parameter(
        "a_y_max",
        "Lateral-acceleration limit of the course controller",
        fmi2_export::field!(p.a_y_max),
    )
    .unit("m/s2")
    .range(0.1, 15.0);
    t.parameter(
        "platform_height",
        "Height of the platform surface above the road (car roof plus rack and net)",
        fmi2_export::field!(p.platform_height),
    )
    .unit("m")
    .range(0.0, 10.0);
    t.parameter(
        "platform_half_length",
        "Half-length of the platform footprint, along the car",
        fmi2_export::field!(p.platform_half_length),
    )
    .unit("m")
    .range(0.1, 20.0);
    t.parameter(
        "platform_half_width",
        "Half-width of the platform footprint, across the car",
        fmi2_export::field!(p.platform_half_width),
    )
    .unit("m")
    .range(0.1, 20.0);
    t.parameter(
        "dx_td_max",
        "Landing limit on |dx| at touchdown",
        fmi2_export::field!(p.dx_td_max),
    )
    .unit("m")
    .range(0.0, 20.0);
    t.parameter(
        "dy_td_max",
        "Landing limit on |dy| at touchdown",
        fmi2_export::field!(p.dy_td_max),
    )
    .unit("m")
    .range(0.0, 20.0);
    t.parameter(
        "dvz_td_max",
        "Landing limit on the relative sink speed at touchdown",
        fmi2_export::field!(p.dvz_td_max),
    )
    .unit("m/s")
    .range(0.0, 20.0);
    t.parameter(
        "dvz_crash",
        "Sink speed at touchdown above which the touchdown is a crash",
        fmi2_export::field!(p.dvz_crash),
    )
    .unit("m/s")
    .range(0.0, 50.0);
    t.parameter(
        "dvxy_td_max",
        "Landing limit on the relative horizontal speed at touchdown",
        fmi2_export::field!(p.dvxy_td_max),
    )
    .unit("m/s")
    .range(0.0, 50.0);
    t.parameter(
        "dt_internal",
        "Largest internal integration step",
        fmi2_export::field!(p.dt_internal),
    )
    .unit("s")
    .range(1e-5, 0.1);
    // Declared last, so that every earlier variable keeps its value reference.
    t.output(
        "V_k_des_applied",
        "Speed command that f_est_applied and f_lat_est_applied belong to (the V_k_des of the first \
        sub-step of the last doStep): a TDPA pairs the applied effort with it in any master",
        |m| m.out.v_k_des_applied,
    )
    .unit("m/s");
    t.output(
        "chi_des_applied",
        "Course command that f_est_applied and f_lat_est_applied belong to",
        |m| m.out.chi_des_applied,
    )
    .unit("rad");
}
