//! Reduced closed loop of the study in `docs/tdpa-reduced-study.md`, reusable: two TDPA endpoints, two links and two
//! first-order vehicles with affine effort models, plus an independent passivity check computed from
//! the *applied* efforts and flows (never from the TDPA's own observer).
//!
//! It depends on nothing but `fmi2_export::rng`, so the workspace `tests/` crate can include it with
//! `#[path = "../tdpa-fmu/tests/common/reduced.rs"] mod reduced;` and drive packaged FMUs by
//! implementing [`TdpaEndpoint`] (and, for the real channel FMU, [`Link`]).
//!
//! Step order at t_k (communication step `dt`):
//! 1. each link delivers the packets that arrived by t_k (the receiver holds the newest by send time);
//! 2. each TDPA gets its vehicle's state and effort model at t_k, the held packet and `tdpa_on`, and
//!    steps t_k -> t_k + dt; its outputs are the commands for [t_k, t_k + dt];
//! 3. on the send grid (every `send_every` steps) each link samples a packet: vehicle state at t_k and
//!    the TDPA's packet outputs (e_in, epoch, efforts) of step 2;
//! 4. each vehicle applies its command over [t_k, t_k + dt] (forward Euler), with the applied effort
//!    f = F0 + m (V_cmd - V)/tau, f_lat = (m/tau) V (chi_cmd - chi) evaluated at t_k.

use fmi2_export::rng::Rng;

/// A TDPA instance as the harness sees it (in-process `Instance<Tdpa>` or a packaged FMU). Values go
/// in and out in batches (one call per step), by variable name.
pub trait TdpaEndpoint {
    fn set_reals(&mut self, names: &'static [&'static str], values: &[f64]);
    fn set_bool(&mut self, name: &'static str, v: bool);
    fn get_reals(&mut self, names: &'static [&'static str], out: &mut [f64]);
    fn get_bool(&mut self, name: &'static str) -> bool;
    fn get_int(&mut self, name: &'static str) -> i32;
    /// One communication step; panics (test failure) if the FMU does not return OK.
    fn step(&mut self, t: f64, dt: f64);
    fn get_real(&mut self, name: &'static str) -> f64;
}

/// Inputs set at every step: own vehicle, then the partner packet.
const IN_OWN: [&str; 15] = [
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
    "f_trim",
    "f_applied",
    "f_lat_applied",
    "h",
    "h_dot",
];
const IN_PKT: [&str; 12] = [
    "t_sent_r", "x_r", "y_r", "vx_r", "vy_r", "V_r", "f_r", "f_lat_r", "fx_r", "fy_r", "e_in_r",
    "epoch_r",
];
/// Outputs read at every step, in the order of [`Out`].
const OUT: [&str; 20] = [
    "V_k_des",
    "chi_des",
    "epoch",
    "e_in",
    "f_pred",
    "f_lat_pred",
    "fx_pred",
    "fy_pred",
    "margin",
    "v_hat",
    "beta",
    "x_rel_hat",
    "E_pc",
    "E_out",
    "E_in",
    "h_des",
    "f_sent",
    "f_lat_sent",
    "fx_sent",
    "fy_sent",
];

/// The outputs of one step.
#[derive(Debug, Clone, Copy, Default)]
struct Out {
    v_k_des: f64,
    chi_des: f64,
    epoch: f64,
    e_in: f64,
    f_pred: f64,
    f_lat_pred: f64,
    fx_pred: f64,
    fy_pred: f64,
    /// The packet's effort: what the vehicle applied over the previous step.
    f_sent: f64,
    f_lat_sent: f64,
    fx_sent: f64,
    fy_sent: f64,
    margin: f64,
    v_hat: f64,
    beta: f64,
    x_rel_hat: f64,
    e_pc: f64,
    e_out: f64,
    e_in_obs: f64,
    h_des: f64,
    pc_active: bool,
    landed: bool,
}

fn read_out<T: TdpaEndpoint>(tdpa: &mut T) -> Out {
    let mut v = [0.0; OUT.len()];
    tdpa.get_reals(&OUT, &mut v);
    Out {
        v_k_des: v[0],
        chi_des: v[1],
        epoch: v[2],
        e_in: v[3],
        f_pred: v[4],
        f_lat_pred: v[5],
        fx_pred: v[6],
        fy_pred: v[7],
        f_sent: v[16],
        f_lat_sent: v[17],
        fx_sent: v[18],
        fy_sent: v[19],
        margin: v[8],
        v_hat: v[9],
        beta: v[10],
        x_rel_hat: v[11],
        e_pc: v[12],
        e_out: v[13],
        e_in_obs: v[14],
        h_des: v[15],
        pc_active: tdpa.get_bool("pc_active"),
        landed: tdpa.get_bool("landed"),
    }
}

/// One radio packet (the channel's lanes), plus the harness's own recomputation of the sender's E_in.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Packet {
    pub t_sent: f64,
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub v: f64,
    pub f: f64,
    pub f_lat: f64,
    pub fx: f64,
    pub fy: f64,
    pub e_in: f64,
    pub epoch: f64,
    /// Harness-only: the sender's E_in as recomputed by the harness from applied quantities.
    pub e_in_true: f64,
}

/// One direction of the radio link.
pub trait Link {
    fn send(&mut self, t: f64, p: Packet);
    /// The newest packet (by send time) that arrived by `t`, if any.
    fn deliver(&mut self, t: f64) -> Option<Packet>;
}

/// In-test channel: delay schedule by send time, uniform jitter (reordering allowed), Bernoulli loss,
/// newest-packet hold (the channel model of `docs/channel-model.md`).
#[derive(Debug, Clone)]
pub struct DelayLine {
    pub delay: f64,
    /// (send time from which, delay): a delay step, e.g. the Fig. 11 case.
    pub delay_step: Option<(f64, f64)>,
    pub jitter: f64,
    pub loss: f64,
    pub rng: Rng,
    in_flight: Vec<(f64, Packet)>,
    held: Option<Packet>,
    pub n_out_of_order: usize,
}

impl DelayLine {
    pub fn new(delay: f64, jitter: f64, loss: f64, seed: u64) -> Self {
        DelayLine {
            delay,
            delay_step: None,
            jitter,
            loss,
            rng: Rng::new(seed),
            in_flight: Vec::new(),
            held: None,
            n_out_of_order: 0,
        }
    }
}

impl Link for DelayLine {
    fn send(&mut self, t: f64, p: Packet) {
        let j = self.jitter * (2.0 * self.rng.uniform() - 1.0);
        let lost = self.rng.uniform() < self.loss;
        if lost {
            return;
        }
        let d = match self.delay_step {
            Some((ts, d1)) if t >= ts - 1e-9 => d1,
            _ => self.delay,
        };
        self.in_flight.push((t + (d + j).max(0.0), p));
    }

    fn deliver(&mut self, t: f64) -> Option<Packet> {
        let mut i = 0;
        while i < self.in_flight.len() {
            if self.in_flight[i].0 <= t + 1e-9 {
                let (_, p) = self.in_flight.swap_remove(i);
                match self.held {
                    Some(h) if h.t_sent >= p.t_sent => self.n_out_of_order += 1,
                    _ => self.held = Some(p),
                }
            } else {
                i += 1;
            }
        }
        self.held
    }
}

/// First-order vehicle: ground speed and course follow their commands with time constant tau; the
/// effort is affine in the command (`docs/tdpa-reduced-study.md`, setup).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleParams {
    pub tau: f64,
    pub m: f64,
    pub f0: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    pub p: VehicleParams,
    pub x: f64,
    pub y: f64,
    pub v: f64,
    pub chi: f64,
    /// Held command (what the vehicle applies until the next one).
    pub v_cmd: f64,
    pub chi_cmd: f64,
    /// Lateral drift velocity (gust), m/s.
    pub w_y: f64,
    /// Effort applied in the last step (longitudinal, lateral), N, and the course at its start, rad.
    pub f_applied: f64,
    pub f_lat_applied: f64,
    pub chi_applied: f64,
    /// Height, m, and climb rate, m/s: a first-order height hold (tau 1 s, |h_dot| <= 3 m/s) on the
    /// aircraft's TDPA output h_des (the landing state machine).
    pub h: f64,
    pub h_dot: f64,
}

impl Vehicle {
    pub fn new(p: VehicleParams, x: f64, y: f64, v: f64) -> Self {
        Vehicle {
            p,
            x,
            y,
            v,
            chi: 0.0,
            v_cmd: v,
            chi_cmd: 0.0,
            w_y: 0.0,
            f_applied: p.f0,
            f_lat_applied: 0.0,
            chi_applied: 0.0,
            h: 0.0,
            h_dot: 0.0,
        }
    }
    pub fn b(&self) -> f64 {
        self.p.m / self.p.tau
    }
    /// Effort of command (v_cmd, chi_cmd) at the present state.
    pub fn effort(&self, v_cmd: f64, chi_cmd: f64) -> (f64, f64) {
        let b = self.b();
        (
            self.p.f0 + b * (v_cmd - self.v),
            b * self.v * (chi_cmd - self.chi),
        )
    }
    pub fn vx(&self) -> f64 {
        self.v * self.chi.cos()
    }
    pub fn vy(&self) -> f64 {
        self.v * self.chi.sin() + self.w_y
    }
    /// Apply (v_cmd, chi_cmd) over dt; returns the applied efforts.
    pub fn step(&mut self, v_cmd: f64, chi_cmd: f64, dt: f64) -> (f64, f64) {
        let (fl, fn_) = self.effort(v_cmd, chi_cmd);
        self.v_cmd = v_cmd;
        self.chi_cmd = chi_cmd;
        self.f_applied = fl;
        self.f_lat_applied = fn_;
        self.chi_applied = self.chi;
        let (vx, vy) = (self.vx(), self.vy());
        self.x += dt * vx;
        self.y += dt * vy;
        self.v += dt * (fl - self.p.f0) / self.p.m;
        self.chi += dt * (chi_cmd - self.chi) / self.p.tau;
        (fl, fn_)
    }
}

/// An active element injected into the link: the receiver sees the partner's position relative to
/// itself amplified by `g_pos` and its velocity deviation from v_land by `g_vel` (negative = flipped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tamper {
    pub g_pos: f64,
    pub g_vel: f64,
}

/// Reduced-loop configuration (defaults = the setup of `docs/tdpa-reduced-study.md`).
#[derive(Debug, Clone)]
pub struct Config {
    pub dt: f64,
    pub send_every: usize,
    pub t_end: f64,
    pub delay_ag: f64,
    pub delay_ga: f64,
    /// Delay step (send time, one-way delay after) applied to both directions.
    pub delay_step: Option<(f64, f64)>,
    pub jitter: f64,
    pub loss: f64,
    pub seed: u64,
    /// Time from which `tdpa_on` is true on the aircraft / ground side (None: never) ...
    pub on_a: Option<f64>,
    pub on_g: Option<f64>,
    /// ... except in this window (start, end), where it is false again.
    pub off_a: Option<(f64, f64)>,
    pub off_g: Option<(f64, f64)>,
    pub port: i32,
    pub effort_mode: i32,
    pub v_land: f64,
    pub aircraft: VehicleParams,
    pub ground: VehicleParams,
    pub x0_a: f64,
    pub y0_a: f64,
    pub x0_g: f64,
    pub y0_g: f64,
    pub v0_a: f64,
    pub v0_g: f64,
    pub tamper_a: Option<Tamper>,
    pub tamper_g: Option<Tamper>,
    /// Lateral velocity pulse on the aircraft (start, duration, m/s).
    pub gust: Option<(f64, f64, f64)>,
    /// Scale of the aircraft's effort (the effort model published to the TDPA), for invariance tests.
    pub effort_scale_a: f64,
    pub effort_scale_g: f64,
    /// Extra TDPA parameters (name, value), set on both instances before initialization.
    pub params: Vec<(&'static str, f64)>,
    /// Start of the "late" window for the amplitude metrics, s.
    pub t_late: f64,
    /// Initial aircraft height, m (default: h_platform 1.5 m + h_app 15 m).
    pub h0_a: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            dt: 0.01,
            send_every: 2,
            t_end: 120.0,
            delay_ag: 0.0,
            delay_ga: 0.0,
            delay_step: None,
            jitter: 0.0,
            loss: 0.0,
            seed: 1,
            on_a: None,
            on_g: None,
            off_a: None,
            off_g: None,
            port: 1,
            effort_mode: 0,
            v_land: 20.0,
            aircraft: VehicleParams {
                tau: 2.0,
                m: 11.0,
                f0: 12.0,
            },
            ground: VehicleParams {
                tau: 1.0,
                m: 1650.0,
                f0: 490.0,
            },
            x0_a: 0.0,
            y0_a: -10.0,
            x0_g: 200.0,
            y0_g: 0.0,
            v0_a: 20.0,
            v0_g: 20.0,
            tamper_a: None,
            tamper_g: None,
            gust: None,
            effort_scale_a: 1.0,
            effort_scale_g: 1.0,
            // 5.8 limits the commands by Z_sat only (no separate synchronisation authority).
            params: vec![("dv_x_max", 50.0), ("dv_y_max", 50.0)],
            t_late: 60.0,
            h0_a: 16.5,
        }
    }
}

/// Per-step record.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    pub t: Vec<f64>,
    pub x_rel: Vec<f64>,
    pub y_rel: Vec<f64>,
    pub v_cmd_a: Vec<f64>,
    pub v_cmd_g: Vec<f64>,
    pub v_hat_a: Vec<f64>,
    pub v_hat_g: Vec<f64>,
    pub beta_a: Vec<f64>,
    pub beta_g: Vec<f64>,
    pub pc_a: Vec<bool>,
    pub pc_g: Vec<bool>,
    /// Harness passivity margins (E_in received - E_out applied) of the TDPN consumed by a / g.
    pub margin_a: Vec<f64>,
    pub margin_g: Vec<f64>,
    pub x_rel_hat_a: Vec<f64>,
    pub v_a: Vec<f64>,
    pub v_g: Vec<f64>,
    /// Epoch, E_out (eq. 7) and received E_in outputs of each TDPA.
    pub epoch_a: Vec<f64>,
    pub epoch_g: Vec<f64>,
    pub e_out_a: Vec<f64>,
    pub e_out_g: Vec<f64>,
    pub e_in_obs_a: Vec<f64>,
    pub e_in_obs_g: Vec<f64>,
}

/// Summary of a run.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// First time from which |p_rel| < 1 m holds for 5 s.
    pub t_conv: Option<f64>,
    /// Largest |x_rel|, |y_rel| after t_late.
    pub late_x: f64,
    pub late_y: f64,
    /// Largest |p_rel| over the whole run.
    pub max_d: f64,
    /// Smallest harness passivity margin while the consumer's PC is on, per consumer side, J
    /// (infinite if the PC is never on).
    pub min_margin_a: f64,
    pub min_margin_g: f64,
    /// Smallest margin relative to the energy scale of its TDPN (margin / max(1, E_in)).
    pub min_rel_margin: f64,
    /// Largest |TDPA e_in - harness E_in| relative to max(1, E_in).
    pub e_in_mismatch: f64,
    /// Largest |f_pred - applied effort| relative to max(1, |f|).
    pub effort_mismatch: f64,
    /// Smallest of the TDPA's own `margin` outputs (from f_applied), J.
    pub min_fmu_margin: f64,
    pub pc_duty_a: f64,
    pub pc_duty_g: f64,
    /// RMS of V_cmd about its mean after t_late (aircraft, ground), m/s.
    pub rms_vcmd_a: f64,
    pub rms_vcmd_g: f64,
    pub mean_v_a_late: f64,
    pub n_incomplete: i32,
    pub n_resets_a: i32,
    pub n_resets_g: i32,
    pub e_pc_a: f64,
    pub e_pc_g: f64,
    pub final_d: f64,
    /// Time the aircraft's landing state machine reached LANDED, and its retries.
    pub t_land: Option<f64>,
    pub n_retry: i32,
    /// Along-track and lateral touchdown errors (true relative position at t_land), m.
    pub touchdown: (f64, f64),
    /// Largest received E_in (harness), J: the energy scale of the rounding allowance.
    pub max_e_in: f64,
}

/// Harness side state: vehicle, TDPA, the link it receives from, and the energy recomputation.
struct Side {
    veh: Vehicle,
    scale: f64,
    on_at: Option<f64>,
    off: Option<(f64, f64)>,
    /// Recomputed E_in of the TDPN this side produces.
    e_in_true: f64,
    /// Recomputed E_out (applied) of the TDPN this side consumes.
    e_out_app: f64,
    /// Largest recomputed E_in received in the own epoch.
    e_in_recv: f64,
    epoch: f64,
    held: Option<Packet>,
}

fn side_inputs<T: TdpaEndpoint>(
    tdpa: &mut T,
    s: &Side,
    t: f64,
    v_land: f64,
    tamper: Option<Tamper>,
) {
    let v = &s.veh;
    // Effort model published by the vehicle: effort of the held command at the present state.
    let (f, f_lat) = v.effort(v.v_cmd, v.chi_cmd);
    let b = v.b();
    tdpa.set_reals(
        &IN_OWN,
        &[
            v.x,
            v.y,
            v.vx(),
            v.vy(),
            v.v,
            v.chi,
            s.scale * f,
            s.scale * b,
            s.scale * f_lat,
            s.scale * b * v.v,
            s.scale * v.p.f0,
            s.scale * v.f_applied,
            s.scale * v.f_lat_applied,
            v.h,
            v.h_dot,
        ],
    );
    tdpa.set_bool("tdpa_on", is_on(s.on_at, s.off, t));
    match s.held {
        Some(p) => {
            let (mut x, mut y, mut vx, mut vy) = (p.x, p.y, p.vx, p.vy);
            if let Some(tm) = tamper {
                x = v.x + tm.g_pos * (x - v.x);
                y = v.y + tm.g_pos * (y - v.y);
                vx = v_land + tm.g_vel * (vx - v_land);
                vy *= tm.g_vel;
            }
            tdpa.set_bool("valid_r", true);
            tdpa.set_reals(
                &IN_PKT,
                &[
                    p.t_sent, x, y, vx, vy, p.v, p.f, p.f_lat, p.fx, p.fy, p.e_in, p.epoch,
                ],
            );
        }
        None => tdpa.set_bool("valid_r", false),
    }
}

/// `tdpa_on` at time t of a schedule (switch-on time, optional off window).
pub fn is_on(on: Option<f64>, off: Option<(f64, f64)>, t: f64) -> bool {
    let after_on = on.is_some_and(|t_on| t >= t_on - 1e-9);
    let in_off = off.is_some_and(|(a, b)| t >= a - 1e-9 && t < b - 1e-9);
    after_on && !in_off
}

/// Power of the last step at the output port: the effort the vehicle applied (minus the trim effort
/// in deviation mode) times the flow of the command it applied.
fn applied_power(port: i32, veh: &Vehicle, scale: f64, v_land: f64, dev: bool) -> f64 {
    let trim = if dev { veh.p.f0 } else { 0.0 };
    let (fl, fn_) = (scale * (veh.f_applied - trim), scale * veh.f_lat_applied);
    if port == 0 {
        fl * (veh.v_cmd - v_land)
    } else {
        // Effort vector along / across the actual course at the start of the step.
        let (s, c) = veh.chi_applied.sin_cos();
        let f = [fl * c - fn_ * s, fl * s + fn_ * c];
        let u = [
            veh.v_cmd * veh.chi_cmd.cos() - v_land,
            veh.v_cmd * veh.chi_cmd.sin(),
        ];
        f[0] * u[0] + f[1] * u[1]
    }
}

/// Input power at the producer: partner's delayed effort (packet it holds) times own measured flow.
fn input_power(port: i32, veh: &Vehicle, held: &Option<Packet>, v_land: f64) -> f64 {
    match held {
        None => 0.0,
        Some(p) => {
            if port == 0 {
                p.f * (veh.v - v_land)
            } else {
                p.fx * (veh.vx() - v_land) + p.fy * veh.vy()
            }
        }
    }
}

/// Run the reduced loop. `tdpa_a`, `tdpa_g`: endpoints configured (side, port, parameters) and
/// initialised by `make`; links as given.
pub fn run<T: TdpaEndpoint, L: Link>(
    cfg: &Config,
    tdpa_a: &mut T,
    tdpa_g: &mut T,
    link_ag: &mut L,
    link_ga: &mut L,
) -> (Summary, Trace) {
    let n = (cfg.t_end / cfg.dt).round() as usize;
    let v_land = cfg.v_land;
    let dev = cfg.effort_mode == 1;
    let mut a = Side {
        veh: Vehicle::new(cfg.aircraft, cfg.x0_a, cfg.y0_a, cfg.v0_a),
        scale: cfg.effort_scale_a,
        on_at: cfg.on_a,
        off: cfg.off_a,
        e_in_true: 0.0,
        e_out_app: 0.0,
        e_in_recv: 0.0,
        epoch: 0.0,
        held: None,
    };
    let mut g = Side {
        veh: Vehicle::new(cfg.ground, cfg.x0_g, cfg.y0_g, cfg.v0_g),
        scale: cfg.effort_scale_g,
        on_at: cfg.on_g,
        off: cfg.off_g,
        ..a
    };
    g.veh = Vehicle::new(cfg.ground, cfg.x0_g, cfg.y0_g, cfg.v0_g);
    a.veh.h = cfg.h0_a;
    // The vehicles hold the TDPA's initial (neutral) command.
    a.veh.v_cmd = tdpa_a.get_real("V_k_des");
    a.veh.chi_cmd = tdpa_a.get_real("chi_des");
    g.veh.v_cmd = tdpa_g.get_real("V_k_des");
    g.veh.chi_cmd = tdpa_g.get_real("chi_des");
    let mut tr = Trace::default();
    let mut sm = Summary {
        min_margin_a: f64::INFINITY,
        min_margin_g: f64::INFINITY,
        min_rel_margin: f64::INFINITY,
        min_fmu_margin: f64::INFINITY,
        ..Default::default()
    };
    let (mut n_pc_a, mut n_pc_g) = (0usize, 0usize);
    let mut e_pc = (0.0, 0.0);
    for k in 0..n {
        let t = k as f64 * cfg.dt;
        // Gust on the aircraft.
        a.veh.w_y = match cfg.gust {
            Some((t0, d, w)) if t >= t0 && t < t0 + d => w,
            _ => 0.0,
        };
        // 1. deliveries
        a.held = link_ga.deliver(t);
        g.held = link_ag.deliver(t);
        // 2. TDPA steps
        side_inputs(tdpa_a, &a, t, v_land, cfg.tamper_a);
        side_inputs(tdpa_g, &g, t, v_land, cfg.tamper_g);
        tdpa_a.step(t, cfg.dt);
        tdpa_g.step(t, cfg.dt);
        let out_a = read_out(tdpa_a);
        let out_g = read_out(tdpa_g);
        let cmd_a = (out_a.v_k_des, out_a.chi_des);
        let cmd_g = (out_g.v_k_des, out_g.chi_des);
        // Harness energy recomputation (independent of the TDPA's observer).
        for (side, out) in [(&mut a, &out_a), (&mut g, &out_g)] {
            let ep = out.epoch;
            if ep != side.epoch {
                side.epoch = ep;
                side.e_in_true = 0.0;
                side.e_out_app = 0.0;
                side.e_in_recv = 0.0;
            }
            let p_in = input_power(cfg.port, &side.veh, &side.held, v_land);
            if p_in > 0.0 {
                side.e_in_true += cfg.dt * p_in;
            }
            if let Some(p) = side.held
                && p.epoch == side.epoch
            {
                side.e_in_recv = side.e_in_recv.max(p.e_in_true);
            }
            let e_in_fmu = out.e_in;
            let mism = (e_in_fmu - side.e_in_true).abs() / side.e_in_true.abs().max(1.0);
            sm.e_in_mismatch = sm.e_in_mismatch.max(mism);
        }
        // 3. packets
        if k % cfg.send_every == 0 {
            for (side, out, link) in [
                (&a, &out_a, &mut *link_ag as &mut L),
                (&g, &out_g, &mut *link_ga as &mut L),
            ] {
                let v = &side.veh;
                let p = Packet {
                    t_sent: t,
                    x: v.x,
                    y: v.y,
                    vx: v.vx(),
                    vy: v.vy(),
                    v: v.v,
                    f: out.f_sent,
                    f_lat: out.f_lat_sent,
                    fx: out.fx_sent,
                    fy: out.fy_sent,
                    e_in: out.e_in,
                    epoch: out.epoch,
                    e_in_true: side.e_in_true,
                };
                link.send(t, p);
            }
        }
        // Exact PC check: the effort the TDPA predicted for its command equals the vehicle's.
        for (side, out, cmd) in [(&a, &out_a, cmd_a), (&g, &out_g, cmd_g)] {
            let (fl, _) = side.veh.effort(cmd.0, cmd.1);
            let fl = side.scale * (fl - if dev { side.veh.p.f0 } else { 0.0 });
            let fp = out.f_pred;
            let mism = (fp - fl).abs() / fl.abs().max(1.0);
            sm.effort_mismatch = sm.effort_mismatch.max(mism);
        }
        // 4. vehicles (the aircraft's height follows h_des; after LANDED it rides on the platform)
        if out_a.landed && sm.t_land.is_none() {
            sm.t_land = Some(t);
            sm.touchdown = (g.veh.x - a.veh.x, g.veh.y - a.veh.y);
        }
        a.veh.h_dot = ((out_a.h_des - a.veh.h) / 1.0).clamp(-3.0, 3.0);
        a.veh.h += cfg.dt * a.veh.h_dot;
        a.veh.step(cmd_a.0, cmd_a.1, cfg.dt);
        g.veh.step(cmd_g.0, cmd_g.1, cfg.dt);
        // Applied output energy of the consumed TDPN (positive parts, eq. 7 on applied pairs).
        for side in [&mut a, &mut g] {
            let p = applied_power(cfg.port, &side.veh, side.scale, v_land, dev);
            if p > 0.0 {
                side.e_out_app += cfg.dt * p;
            }
        }
        // Passivity is only claimed while the consumer's PC is on (the accounts restart at switch-on).
        sm.max_e_in = sm.max_e_in.max(a.e_in_recv).max(g.e_in_recv);
        let ma = a.e_in_recv - a.e_out_app;
        let mg = g.e_in_recv - g.e_out_app;
        if is_on(cfg.on_a, cfg.off_a, t) {
            sm.min_margin_a = sm.min_margin_a.min(ma);
            sm.min_rel_margin = sm.min_rel_margin.min(ma / a.e_in_recv.max(1.0));
            sm.min_fmu_margin = sm.min_fmu_margin.min(out_a.margin);
        }
        if is_on(cfg.on_g, cfg.off_g, t) {
            sm.min_margin_g = sm.min_margin_g.min(mg);
            sm.min_rel_margin = sm.min_rel_margin.min(mg / g.e_in_recv.max(1.0));
            sm.min_fmu_margin = sm.min_fmu_margin.min(out_g.margin);
        }
        let (pa, pg) = (out_a.pc_active, out_g.pc_active);
        n_pc_a += pa as usize;
        n_pc_g += pg as usize;
        let x_rel = g.veh.x - a.veh.x;
        let y_rel = g.veh.y - a.veh.y;
        tr.t.push(t + cfg.dt);
        tr.x_rel.push(x_rel);
        tr.y_rel.push(y_rel);
        tr.v_cmd_a.push(cmd_a.0);
        tr.v_cmd_g.push(cmd_g.0);
        tr.v_hat_a.push(out_a.v_hat);
        tr.v_hat_g.push(out_g.v_hat);
        tr.beta_a.push(out_a.beta);
        tr.beta_g.push(out_g.beta);
        tr.pc_a.push(pa);
        tr.pc_g.push(pg);
        tr.margin_a.push(ma);
        tr.margin_g.push(mg);
        tr.x_rel_hat_a.push(out_a.x_rel_hat);
        tr.epoch_a.push(out_a.epoch);
        tr.epoch_g.push(out_g.epoch);
        tr.e_out_a.push(out_a.e_out);
        tr.e_out_g.push(out_g.e_out);
        tr.e_in_obs_a.push(out_a.e_in_obs);
        tr.e_in_obs_g.push(out_g.e_in_obs);
        e_pc = (out_a.e_pc, out_g.e_pc);
        tr.v_a.push(a.veh.v);
        tr.v_g.push(g.veh.v);
        sm.max_d = sm.max_d.max(x_rel.hypot(y_rel));
    }
    // Metrics.
    let dts = cfg.dt;
    let hold = (5.0 / dts).round() as usize;
    let d: Vec<f64> = tr
        .x_rel
        .iter()
        .zip(&tr.y_rel)
        .map(|(x, y)| x.hypot(*y))
        .collect();
    // last index where d >= 1
    let last_bad = d.iter().rposition(|&v| v >= 1.0);
    sm.t_conv = match last_bad {
        None => Some(0.0),
        Some(i) if i + 1 + hold <= d.len() => Some(tr.t[i]),
        _ => None,
    };
    let late: Vec<usize> = (0..tr.t.len()).filter(|&i| tr.t[i] >= cfg.t_late).collect();
    sm.late_x = late.iter().map(|&i| tr.x_rel[i].abs()).fold(0.0, f64::max);
    sm.late_y = late.iter().map(|&i| tr.y_rel[i].abs()).fold(0.0, f64::max);
    let rms = |v: &Vec<f64>| {
        if late.is_empty() {
            return 0.0;
        }
        let m = late.iter().map(|&i| v[i]).sum::<f64>() / late.len() as f64;
        (late.iter().map(|&i| (v[i] - m).powi(2)).sum::<f64>() / late.len() as f64).sqrt()
    };
    sm.rms_vcmd_a = rms(&tr.v_cmd_a);
    sm.rms_vcmd_g = rms(&tr.v_cmd_g);
    sm.mean_v_a_late = if late.is_empty() {
        0.0
    } else {
        late.iter().map(|&i| tr.v_a[i]).sum::<f64>() / late.len() as f64
    };
    sm.pc_duty_a = n_pc_a as f64 / n.max(1) as f64;
    sm.pc_duty_g = n_pc_g as f64 / n.max(1) as f64;
    sm.n_incomplete = tdpa_a.get_int("n_incomplete") + tdpa_g.get_int("n_incomplete");
    sm.n_resets_a = tdpa_a.get_int("n_resets");
    sm.n_resets_g = tdpa_g.get_int("n_resets");
    (sm.e_pc_a, sm.e_pc_g) = e_pc;
    sm.final_d = *d.last().unwrap_or(&0.0);
    sm.n_retry = tdpa_a.get_int("n_retry");
    (sm, tr)
}
