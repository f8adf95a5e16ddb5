//! The Tdpa FMU's variable table: every variable once, with its unit, range and description; the
//! start values are the model's `Default` (read by the layer through each getter).

use super::*;

/// Declare the variables (value references follow this order; `time` is 0).
pub(crate) fn declare(t: &mut VarTable<Tdpa>) {
    // ------------------------------------------------------------------ parameters
    t.parameter(
        "side",
        "Role: 0 = aircraft (eqs. 18, 20), 1 = ground vehicle (eqs. 19, 21)",
        fmi2_export::field!(p.side),
    )
    .int_range(0, 1);
    t.parameter(
        "port",
        "Energy port: 0 = paper's scalar <V_k - v_land, f>, 1 = 2-D <v - v_land e_x, f_vec> \
        (docs/tdpa-reduced-study.md, finding 5)",
        fmi2_export::field!(p.port),
    )
    .int_range(0, 1);
    t.parameter(
        "effort_mode",
        "Effort: 0 = total thrust/force (paper), 1 = deviation from trim f - f_trim (freezes, \
        docs/tdpa-reduced-study.md, finding 2)",
        fmi2_export::field!(p.effort_mode),
    )
    .int_range(0, 1);
    t.parameter(
        "v_land",
        "Landing ground speed, the constant current source added after the PC",
        fmi2_export::field!(p.v_land),
    )
    .unit("m/s")
    .range(1.0, 100.0);
    t.parameter(
        "kp_x",
        "Proportional gain of C_X (along-track)",
        fmi2_export::field!(p.pid_x.kp),
    )
    .unit("1/s")
    .range(0.0, 100.0);
    t.parameter(
        "ki_x",
        "Integral gain of C_X",
        fmi2_export::field!(p.pid_x.ki),
    )
    .unit("1/s2")
    .range(0.0, 100.0);
    t.parameter(
        "kd_x",
        "Derivative gain of C_X (on the filtered derivative of the estimate)",
        fmi2_export::field!(p.pid_x.kd),
    )
    .unit("1")
    .range(0.0, 100.0);
    t.parameter(
        "kp_y",
        "Proportional gain of C_Y (lateral; tuned in the full system for a 0.85 s no-TDPA lateral \
        delay margin, README)",
        fmi2_export::field!(p.pid_y.kp),
    )
    .unit("1/s")
    .range(0.0, 100.0);
    t.parameter(
        "ki_y",
        "Integral gain of C_Y",
        fmi2_export::field!(p.pid_y.ki),
    )
    .unit("1/s2")
    .range(0.0, 100.0);
    t.parameter(
        "kd_y",
        "Derivative gain of C_Y",
        fmi2_export::field!(p.pid_y.kd),
    )
    .unit("1")
    .range(0.0, 100.0);
    t.parameter(
        "T_f",
        "Time constant of the derivative filter of C_X and C_Y",
        (
            |m| m.p.pid_x.t_f,
            |m, v| {
                m.p.pid_x.t_f = v;
                m.p.pid_y.t_f = v;
            },
        ),
    )
    .unit("s")
    .range(0.0, 10.0);
    t.parameter(
        "dv_x_max",
        "Along-track synchronisation authority |C_X| <= dv_x_max (PID output limit, anti-windup)",
        fmi2_export::field!(p.pid_x.u_max),
    )
    .unit("m/s")
    .range(0.0, 50.0)
    .positive();
    t.parameter(
        "dv_y_max",
        "Lateral synchronisation authority |C_Y| <= dv_y_max",
        fmi2_export::field!(p.pid_y.u_max),
    )
    .unit("m/s")
    .range(0.0, 50.0)
    .positive();
    t.parameter(
        "Z_sat_min_a",
        "Z_sat lower ground-speed bound, aircraft side",
        fmi2_export::field!(p.z_sat_min_a),
    )
    .unit("m/s")
    .range(0.0, 200.0);
    t.parameter(
        "Z_sat_max_a",
        "Z_sat upper ground-speed bound, aircraft side",
        fmi2_export::field!(p.z_sat_max_a),
    )
    .unit("m/s")
    .range(0.0, 200.0);
    t.parameter(
        "Z_sat_min_g",
        "Z_sat lower ground-speed bound, ground side",
        fmi2_export::field!(p.z_sat_min_g),
    )
    .unit("m/s")
    .range(0.0, 200.0);
    t.parameter(
        "Z_sat_max_g",
        "Z_sat upper ground-speed bound, ground side",
        fmi2_export::field!(p.z_sat_max_g),
    )
    .unit("m/s")
    .range(0.0, 200.0);
    t.parameter(
        "chi_max",
        "Course command limit |chi_des| <= chi_max (30 deg)",
        fmi2_export::field!(p.chi_max),
    )
    .unit("rad")
    .range(0.0, std::f64::consts::FRAC_PI_2);
    t.parameter(
        "eps",
        "The PC acts when W < -eps",
        fmi2_export::field!(p.eps),
    )
    .unit("J")
    .range(0.0, 1e9);
    t.parameter(
        "f_eps",
        "Vanishing-effort guard: beta is not reported when |f| <= f_eps",
        fmi2_export::field!(p.f_eps),
    )
    .unit("N")
    .range(0.0, 1e9);
    t.parameter(
        "pc_safety",
        "Relative effort uncertainty sigma of the PC: a modified command u is sized with the power P \
        + sigma (|P| + |f(u) - f(u_held)| |v|) + e |v|, e the larger of the effort error measured on \
        the recent commands and the gap between the model's effort at the held command and the one \
        applied with it (0 = trust the model exactly)",
        fmi2_export::field!(p.pc_safety),
    )
    .unit("1")
    .range(0.0, 10.0);
    t.parameter(
        "pc_path",
        "Path of a command the PC modifies: 0 = admittance (towards the centre of the feasible set, \
        midway between the command of zero effort and v_land; the admittance PC of eqs. 14-16), 1 = \
        flow scaling (towards v_land, zero flow; eq. 16's end on the scalar port with a constant effort)",
        fmi2_export::field!(p.pc_path),
    )
    .int_range(0, 1);
    t.parameter(
        "budget",
        "Energy accounting: 0 = paper-literal (no initial storage), 1 = initial storage E0 = d0 \
        max(0, f(0).e) from the initial offset (energy tank)",
        fmi2_export::field!(p.budget),
    )
    .int_range(0, 1);
    t.parameter(
        "E0_scale",
        "Scale of the initial storage E0 (1 = the rule as stated; for studies)",
        fmi2_export::field!(p.e0_scale),
    )
    .unit("1")
    .range(0.0, 100.0);
    model_error::declare(t);
    sensor::declare(t);

    t.parameter(
        "inputs_at_step_end",
        "Inputs are values at t + h (a Gauss-Seidel master stepped the vehicle and channel first): \
        the packet age is t + h - t_sent_r instead of t - t_sent_r",
        fmi2_export::field!(p.inputs_at_step_end),
    );
    landing::declare_parameters(t);

    // ------------------------------------------------------------------ inputs: own vehicle
    t.input(
        "x",
        "Own position along the runway (north)",
        fmi2_export::field!(u.x),
    )
    .unit("m");
    t.input(
        "y",
        "Own position across the runway (east)",
        fmi2_export::field!(u.y),
    )
    .unit("m");
    t.input("h", "Own height above the runway", fmi2_export::field!(u.h))
        .unit("m");
    t.input("h_dot", "Own climb rate", fmi2_export::field!(u.h_dot))
        .unit("m/s");
    t.input("vx", "Own ground velocity x", fmi2_export::field!(u.vx))
        .unit("m/s");
    t.input("vy", "Own ground velocity y", fmi2_export::field!(u.vy))
        .unit("m/s");
    t.input(
        "V_k",
        "Own ground speed (the measured flow of the own input port)",
        fmi2_export::field!(u.v_k),
    )
    .unit("m/s");
    t.input(
        "chi",
        "Own course (direction of the effort vector)",
        fmi2_export::field!(u.chi),
    )
    .unit("rad");
    t.input(
        "phi",
        "Own roll angle (flare gate)",
        fmi2_export::field!(u.phi),
    )
    .unit("rad");
    t.input(
        "f",
        "Effort line at the held command: f(V') = clamp(f + df_dV (V' - V_k_des), f_min, f_max); \
        aircraft: T_line (the thrust command T_cmd with the speed-path limits removed), ground: \
        f_est",
        fmi2_export::field!(u.f),
    )
    .unit("N");
    t.input(
        "f_min",
        "Lower bound of the effort over all speed commands (aircraft: T_cmd_lo; the default means \
        none)",
        fmi2_export::field!(u.f_min),
    )
    .unit("N");
    t.input(
        "f_max",
        "Upper bound of the effort over all speed commands (aircraft: T_cmd_hi; the default means \
        none)",
        fmi2_export::field!(u.f_max),
    )
    .unit("N");
    t.input(
        "df_min_dh",
        "Slope of f_min with respect to h_des (aircraft: dT_cmd_lo_dh)",
        fmi2_export::field!(u.df_min_dh),
    )
    .unit("N/m");
    t.input(
        "df_max_dh",
        "Slope of f_max with respect to h_des (aircraft: dT_cmd_hi_dh)",
        fmi2_export::field!(u.df_max_dh),
    )
    .unit("N/m");
    t.input(
        "df_dhdot",
        "Slope of the effort line with respect to the height-rate command h_dot_des (aircraft: \
        dT_line_dhdot)",
        fmi2_export::field!(u.df_dhdot),
    )
    .unit("N.s/m");
    t.input(
        "df_min_dhdot",
        "Slope of f_min with respect to h_dot_des (aircraft: dT_cmd_lo_dhdot)",
        fmi2_export::field!(u.df_min_dhdot),
    )
    .unit("N.s/m");
    t.input(
        "df_max_dhdot",
        "Slope of f_max with respect to h_dot_des (aircraft: dT_cmd_hi_dhdot)",
        fmi2_export::field!(u.df_max_dhdot),
    )
    .unit("N.s/m");
    t.input(
        "df_dV",
        "Slope of the effort line with respect to V_k_des (aircraft: dT_line_dV)",
        fmi2_export::field!(u.df_dv),
    )
    .unit("N.s/m");
    t.input(
        "df_dh",
        "Slope of the effort line with respect to h_des (aircraft: dT_line_dh; the landing state \
        machine moves h_des in the same step as the speed command)",
        fmi2_export::field!(u.df_dh),
    )
    .unit("N/m");
    t.input(
        "f_lat",
        "Lateral effort at the held course command",
        fmi2_export::field!(u.f_lat),
    )
    .unit("N");
    t.input(
        "df_lat_dchi",
        "Slope of the lateral effort with respect to chi_des",
        fmi2_export::field!(u.df_lat_dchi),
    )
    .unit("N/rad");
    t.input(
        "f_trim",
        "Trim effort at the present state (deviation mode only)",
        fmi2_export::field!(u.f_trim),
    )
    .unit("N");
    t.input(
        "f_applied",
        "Effort the vehicle actually applied for the previous command (T_cmd_applied / \
        f_est_applied)",
        fmi2_export::field!(u.f_applied),
    )
    .unit("N");
    t.input(
        "f_lat_applied",
        "Lateral effort actually applied for the previous command (2-D margin)",
        fmi2_export::field!(u.f_lat_applied),
    )
    .unit("N");
    // ------------------------------------------------------------------ inputs: partner packet
    t.input(
        "x_r",
        "Partner's delayed position x (packet)",
        fmi2_export::field!(u.x_r),
    )
    .unit("m");
    t.input(
        "y_r",
        "Partner's delayed position y",
        fmi2_export::field!(u.y_r),
    )
    .unit("m");
    t.input(
        "vx_r",
        "Partner's delayed velocity x",
        fmi2_export::field!(u.vx_r),
    )
    .unit("m/s");
    t.input(
        "vy_r",
        "Partner's delayed velocity y",
        fmi2_export::field!(u.vy_r),
    )
    .unit("m/s");
    t.input(
        "V_r",
        "Partner's delayed ground speed (cancels in eqs. 18, 19; informational)",
        fmi2_export::field!(u.v_r),
    )
    .unit("m/s");
    t.input(
        "f_r",
        "Partner's delayed effort of its command (scalar port)",
        fmi2_export::field!(u.f_r),
    )
    .unit("N");
    t.input(
        "f_lat_r",
        "Partner's delayed lateral effort",
        fmi2_export::field!(u.f_lat_r),
    )
    .unit("N");
    t.input(
        "fx_r",
        "Partner's delayed effort vector x (2-D port)",
        fmi2_export::field!(u.fx_r),
    )
    .unit("N");
    t.input(
        "fy_r",
        "Partner's delayed effort vector y (2-D port)",
        fmi2_export::field!(u.fy_r),
    )
    .unit("N");
    t.input(
        "e_in_r",
        "Partner's cumulative input energy of the TDPN this vehicle consumes",
        fmi2_export::field!(u.e_in_r),
    )
    .unit("J");
    t.input(
        "epoch_r",
        "Partner's energy-account epoch",
        fmi2_export::field!(u.epoch_r),
    )
    .unit("1");
    t.input(
        "t_sent_r",
        "Send time of the partner's held packet",
        fmi2_export::field!(u.t_sent_r),
    )
    .unit("s");
    t.input(
        "valid_r",
        "The channel holds a packet (channel output valid)",
        fmi2_export::field!(u.valid_r),
    );
    t.input(
        "tdpa_on",
        "PO/PC acts (a rising edge starts a new energy epoch on both sides)",
        fmi2_export::field!(u.tdpa_on),
    );

    // ------------------------------------------------------------------ outputs: commands and packet
    t.output(
        "V_k_des",
        "Ground-speed command after the PC (v_land + v)",
        |m| m.y.v_k_des,
    )
    .unit("m/s");
    t.output("chi_des", "Course command", |m| m.y.chi_des)
        .unit("rad");
    t.output(
        "h_des",
        "Height command (landing state machine, aircraft side)",
        |m| m.y.h_des,
    )
    .unit("m");
    t.output(
        "h_dot_des",
        "Rate of the commanded height trajectory, fed forward by the aircraft's TECS (landing state \
        machine, aircraft side)",
        |m| m.y.h_dot_des,
    )
    .unit("m/s");
    t.output(
        "flare",
        "Flare mode command to the aircraft (phases FINAL and HOLD)",
        |m| m.y.flare,
    );
    t.output(
        "phase",
        "Landing phase: 0 APPROACH, 1 SYNC, 2 DESCENT, 3 FINAL, 4 RETRY, 5 LANDED, 6 HOLD, 7 \
        TOUCHDOWN",
        |m| m.y.phase,
    );
    t.output("n_retry", "Number of go-arounds", |m| m.y.n_retry);
    t.output("landed", "Landing phase LANDED", |m| m.y.landed);
    t.output(
        "e_in",
        "Packet: own cumulative input energy (eq. 6) of the TDPN this vehicle produces",
        |m| m.y.e_in,
    )
    .unit("J");
    t.output("epoch", "Packet: own energy-account epoch", |m| m.y.epoch)
        .unit("1");
    t.output(
        "f_pred",
        "Effort of the command sent, predicted from the vehicle's effort model (the packet carries the applied f_sent)",
        |m| m.y.f_pred,
    )
    .unit("N");
    t.output(
        "f_lat_pred",
        "Lateral effort of the command sent, predicted",
        |m| m.y.f_lat_pred,
    )
    .unit("N");
    t.output(
        "fx_pred",
        "Effort vector x of the command sent, predicted",
        |m| m.y.fx_pred,
    )
    .unit("N");
    t.output(
        "fy_pred",
        "Effort vector y of the command sent, predicted",
        |m| m.y.fy_pred,
    )
    .unit("N");
    // ------------------------------------------------------------------ outputs: diagnostics
    t.output(
        "x_rel_hat",
        "Extrapolated relative position x_g - x_a (eqs. 20, 21)",
        |m| m.y.x_rel_hat,
    )
    .unit("m");
    t.output(
        "y_rel_hat",
        "Extrapolated relative position y_g - y_a",
        |m| m.y.y_rel_hat,
    )
    .unit("m");
    t.output(
        "age",
        "Measured age of the held packet used in the extrapolation",
        |m| m.y.age,
    )
    .unit("s");
    t.output(
        "v_hat",
        "Ground-speed command before the PC (after Z_sat)",
        |m| m.y.v_hat,
    )
    .unit("m/s");
    t.output("chi_hat", "Course command before the PC", |m| m.y.chi_hat)
        .unit("rad");
    t.output("W", "Passivity observer, eq. 12/13", |m| m.y.w)
        .unit("J");
    t.output(
        "beta",
        "Adaptive damping of the PC: v = v_hat - beta f",
        |m| m.y.beta,
    )
    .unit("(m/s)/N");
    t.output(
        "lambda",
        "Effort ratio of the exact PC (1 = unmodified)",
        |m| m.y.lambda,
    )
    .unit("1");
    t.output(
        "E_in",
        "Received input energy of the consumed TDPN (held, this epoch)",
        |m| m.y.e_in_obs,
    )
    .unit("J");
    t.output(
        "E_out",
        "Output energy on the unmodified command, eq. 7",
        |m| m.y.e_out,
    )
    .unit("J");
    t.output(
        "E_out_sent",
        "Output energy of the commands sent, with their predicted effort",
        |m| m.y.e_out_sent,
    )
    .unit("J");
    t.output(
        "E_pc",
        "Energy dissipated by the PC, E_out - E_out_sent (eq. 17)",
        |m| m.y.e_pc,
    )
    .unit("J");
    t.output(
        "E0",
        "Initial storage of the consumed TDPN in this epoch (0 when budget = 0)",
        |m| m.y.e0,
    )
    .unit("J");
    t.output(
        "pc_active",
        "The PC modified the command at this step",
        |m| m.y.pc_active,
    );
    t.output(
        "margin",
        "Passivity margin from applied quantities: E_in - output energy of (applied effort, command \
        sent)",
        |m| m.y.margin,
    ).unit("J");
    t.output(
        "margin_pred",
        "Passivity margin from the predicted effort: E_in - E_out_sent",
        |m| m.y.margin_pred,
    )
    .unit("J");
    t.output("n_pc", "Steps with the PC active", |m| m.y.n_pc);
    t.output(
        "n_incomplete",
        "Steps where the PC could not meet its energy target (rounding level)",
        |m| m.y.n_incomplete,
    );
    t.output(
        "n_guard",
        "Steps where the PC acted with a vanishing effort |f| <= f_eps",
        |m| m.y.n_guard,
    );
    t.output(
        "n_resets",
        "Resets of the energy accounts (epoch changes)",
        |m| m.y.n_resets,
    );
    // Declared last so that every earlier value reference stays.
    t.parameter(
        "td_settle_rate",
        "Rate at which h_des goes on down once it has reached h_platform - h_final_below (TOUCHDOWN, \
        LANDED); 0 holds it at that aim point",
        fmi2_export::field!(p.landing.td_settle_rate),
    )
    .unit("m/s")
    .range(0.0, 5.0);
    // Declared last so that every earlier value reference stays.
    t.output(
        "f_sent",
        "Packet: effort the vehicle applied over the previous step (its f_applied, less f_trim in \
        deviation mode; 0 before the first of each epoch), for the partner's input energy (eq. 6)",
        |m| m.y.f_sent,
    )
    .unit("N");
    t.output(
        "f_lat_sent",
        "Packet: lateral effort the vehicle applied over the previous step",
        |m| m.y.f_lat_sent,
    )
    .unit("N");
    t.output(
        "fx_sent",
        "Packet: applied effort vector x of the previous step",
        |m| m.y.fx_sent,
    )
    .unit("N");
    t.output(
        "fy_sent",
        "Packet: applied effort vector y of the previous step",
        |m| m.y.fy_sent,
    )
    .unit("N");
    t.output(
        "e_err",
        "Effort error e the PC allowed for at this step (pessimistic power + e |v|): the larger of the \
        error measured on the recent commands and the gap between the model's effort at the held \
        command and the effort applied with it (0 when pc_safety = 0)",
        |m| m.y.e_err,
    )
    .unit("N");
    t.input(
        "v_applied",
        "Speed command the applied effort belongs to, echoed by the vehicle (V_k_des_applied): pairs \
        f_applied with its command in any master (in a Jacobi master the command of two steps ago); \
        negative: not connected, the command sent at the previous step",
        fmi2_export::field!(u.v_applied),
    )
    .unit("m/s")
    .range(-1.0, 1000.0);
    t.input(
        "chi_applied",
        "Course command the applied effort belongs to, echoed by the vehicle (chi_des_applied)",
        fmi2_export::field!(u.chi_applied),
    )
    .unit("rad");
    t.input(
        "t_cmd_hold",
        "Longest time the vehicle keeps a command it read in effect (the aircraft's autopilot period, \
        t_cmd_hold): the PC reserves the command's energy over it, rounded up to whole communication \
        steps; 0: the vehicle reads every command (one step)",
        fmi2_export::field!(u.t_cmd_hold),
    )
    .unit("s")
    .range(0.0, 60.0);
    t.output(
        "e_drift",
        "Effort drift d the PC allowed for at this step at the unmodified command (pessimistic power + \
        d |v|): the effort model's change over the last step, counted while the vehicle holds its \
        commands longer than a step (t_cmd_hold), since in a Jacobi master a command acts one step \
        after its model; 0 otherwise",
        |m| m.y.e_drift,
    )
    .unit("N");
    // Declared last so that every earlier value reference stays.
    t.parameter(
        "td_from_height",
        "At most once per approach, at the first touchdown commit that finds the aircraft below h_des \
        (where the flare left it), the ramp starts at the aircraft's height (false: from h_des, the \
        hold height)",
        fmi2_export::field!(p.landing.td_from_height),
    );
    // Declared last so that every earlier value reference stays.
    t.parameter(
        "w_floor",
        "Floor of the observer W that the PC keeps, out of the initial storage E0: it acts when the \
        predicted W would fall below min(w_floor, E0), so that a one-step misprediction of the applied \
        effort's energy smaller than that is paid from the floor, not from passivity (a lower tank \
        threshold; no effect with budget = 0)",
        fmi2_export::field!(p.w_floor),
    )
    .unit("J")
    .range(0.0, 1e6);
}
