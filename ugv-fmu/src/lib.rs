//! # ugv-fmu: ground vehicle with landing platform (FMI 2.0 Co-Simulation, model `Ugv`)
//!
//! A passenger car (BMW 320i geometry) carrying a 4 m x 5 m landing platform on its roof, as in the
//! DLR experiments behind the paper "Energy-Based Cooperative Control for Landing Fixed-Wing UAVs on
//! Mobile Platforms under Communication Delays" (Muskardin et al.), section II-B and IV-B:
//!
//! - [`longitudinal`]: road-load model with power/traction-limited drive, braking limit, drive lag;
//! - [`lateral`]: kinematic single-track model with steering-angle and -rate limits;
//! - [`speed_control`]: PI ground-speed control with feed-forward and anti-windup; its total force
//!   request is the model-based force estimate `f_est`, the effort of the ground side's energy port;
//! - [`course_control`]: P course control with a lateral-acceleration limit (`f_lat_est`);
//! - [`touchdown`]: the landing verdict (touchdown, landed, crashed, touchdown errors);
//! - [`params`]: parameters, defaults and cross-checks.
//!
//! Frame: runway-fixed, `x` along the runway, `y` to the right, `h` up; course from the runway axis
//! towards +y. See `README.md` for the variables table and the design notes.

#![deny(unsafe_code)]

pub mod course_control;
pub mod flow_field;
pub mod lateral;
pub mod longitudinal;
pub mod params;
pub mod speed_control;
pub mod touchdown;
mod variables;

use serde::{Deserialize, Serialize};

use fmi2_export::{Model, ModelError, ModelInfo, StepOutcome, VarTable};

use lateral::LatState;
use longitudinal::LongState;
use params::Params;
use speed_control::SpeedController;
use touchdown::{Aircraft, Judge, Limits, Platform, Relative};

/// Inputs as written by the importer (defaults: the FMU's start values).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Desired ground speed V_k,g^des, m/s.
    pub v_k_des: f64,
    /// Desired course, rad.
    pub chi_des: f64,
    /// Aircraft true state (x_a, y_a, h_a, h_dot_a, vx_a, vy_a), runway frame, m and m/s.
    pub ac: Aircraft,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            v_k_des: 20.0,
            chi_des: 0.0,
            // The aircraft 200 m behind at 20 m and 20 m/s until the first sample arrives.
            ac: Aircraft {
                x: -200.0,
                h: 20.0,
                vx: 20.0,
                ..Aircraft::default()
            },
        }
    }
}

/// Outputs, recomputed after every sub-step and whenever an input changes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub vx: f64,
    pub vy: f64,
    pub chi: f64,
    pub f_est: f64,
    pub df_est_dv: f64,
    pub f_est_applied: f64,
    pub f_lat_est: f64,
    pub df_lat_dchi: f64,
    pub f_lat_est_applied: f64,
    /// The speed and course commands `f_est_applied` and `f_lat_est_applied` belong to, m/s, rad.
    pub v_k_des_applied: f64,
    pub chi_des_applied: f64,
    pub a_x: f64,
    pub a_y: f64,
    pub rel: Relative,
}

/// The ground vehicle model.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Ugv {
    pub p: Params,
    pub u: Inputs,
    pub lon: LongState,
    pub lat: LatState,
    pub pi: SpeedController,
    pub judge: Judge,
    pub out: Outputs,
    /// Time of the current state, s.
    pub t_now: f64,
    /// Aircraft state at `t_sample`; propagated with its own velocity in between samples.
    ac_sample: Aircraft,
    t_sample: f64,
    /// The input `t_a`, the aircraft's `t_state` (fmi2_export::stamp).
    t_a: fmi2_export::stamp::InputStamp,
    /// An aircraft input was written since the last communication step began (a `t_a` then retimes
    /// the sample).
    ac_written: bool,
    /// The next sub-step is the first one of a communication step (set by `begin_step`, and by any
    /// input write) and records `f_est_applied`.
    inputs_new: bool,
    initialized: bool,
    /// tan(delta) and the slip angle of the last steering angle asked for (not part of the state).
    #[serde(skip)]
    slip_memo: std::cell::Cell<SlipMemo>,
}

/// The trigonometry of one steering angle: a sub-step asks for the same delta three times (course
/// at its start, the plant step, the platform at the end of the previous sub-step), and tan/atan
/// were a third of the model's cost. Keyed on the bits of delta, l_r and l_wb, so a hit returns the
/// values a fresh computation gives.
#[derive(Debug, Clone, Copy, Default)]
struct SlipMemo {
    delta: f64,
    l_r: f64,
    l_wb: f64,
    tan_delta: f64,
    beta: f64,
}

impl Ugv {
    /// (tan(delta), beta) of the present steering angle, as [`lateral::slip_angle`] computes them.
    fn slip(&self) -> (f64, f64) {
        let (d, p) = (self.lat.delta, &self.p);
        let m = self.slip_memo.get();
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        if same(m.delta, d) && same(m.l_r, p.l_r) && same(m.l_wb, p.l_wb) {
            return (m.tan_delta, m.beta);
        }
        let tan_delta = d.tan();
        let beta = lateral::slip_of_tan(p, tan_delta);
        self.slip_memo.set(SlipMemo {
            delta: d,
            l_r: p.l_r,
            l_wb: p.l_wb,
            tan_delta,
            beta,
        });
        (tan_delta, beta)
    }

    /// Course chi = psi + beta in (-pi, pi] ([`LatState::course`]).
    fn course(&self) -> f64 {
        lateral::wrap_pi(self.lat.psi + self.slip().1)
    }

    fn limits(&self) -> Limits {
        Limits {
            half_length: self.p.platform_half_length,
            half_width: self.p.platform_half_width,
            dx_max: self.p.dx_td_max,
            dy_max: self.p.dy_td_max,
            dvz_max: self.p.dvz_td_max,
            dvz_crash: self.p.dvz_crash,
            dvxy_max: self.p.dvxy_td_max,
        }
    }

    /// Platform surface height above the runway (flat road), m.
    pub fn h_platform(&self) -> f64 {
        self.p.platform_height
    }

    fn platform(&self) -> Platform {
        let chi = self.course();
        Platform {
            x: self.lat.x,
            y: self.lat.y,
            psi: self.lat.psi,
            vx: self.lon.v * chi.cos(),
            vy: self.lon.v * chi.sin(),
            h: self.h_platform(),
        }
    }

    /// The aircraft at time t: the last sample propagated with its velocity. The inputs are a physical
    /// contact sampled at communication points; holding the position for a step while the platform
    /// moves 0.2 m would make the relative position a saw-tooth, so it is extrapolated (first-order hold).
    fn aircraft_at(&self, t: f64) -> Aircraft {
        let a = self.ac_sample;
        let dt = t - self.t_sample;
        Aircraft {
            x: a.x + a.vx * dt,
            y: a.y + a.vy * dt,
            h: a.h + a.h_dot * dt,
            ..a
        }
    }

    /// Called by the aircraft-input setters before the new value is stored: move the sample to the
    /// present time, so that a partial update (e.g. only the velocity) keeps the propagated position.
    fn rebase_sample(&mut self) {
        if self.t_sample != self.t_now {
            self.ac_sample = self.aircraft_at(self.t_now);
            self.t_sample = self.t_now;
        }
        self.inputs_new = true;
    }

    /// The car's flow field at the aircraft now, runway axes (x, y, up), m/s; zero when off.
    fn car_wind(&self) -> [f64; 3] {
        if !self.p.flow.enabled {
            return [0.0; 3];
        }
        let (pl, ac) = (self.platform(), self.aircraft_at(self.t_now));
        let (s, c) = pl.psi.sin_cos();
        let (ex, ey) = (ac.x - pl.x, ac.y - pl.y);
        let r = [c * ex + s * ey, -s * ex + c * ey, ac.h];
        let v = flow_field::induced_velocity(&self.p.flow, r, self.lon.v);
        [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]]
    }

    fn relative_at(&self, t: f64) -> Relative {
        Relative::of(&self.platform(), &self.aircraft_at(t))
    }

    /// Initial state: steady straight driving at V_k0 on course chi0, integrator preset.
    fn set_initial_state(&mut self, t0: f64) {
        let p = self.p;
        self.lon = LongState::steady(&p, p.v_k0);
        self.lat = LatState {
            x: p.x0,
            y: p.y0,
            psi: lateral::wrap_pi(p.chi0),
            delta: 0.0,
        };
        self.pi = SpeedController::steady(&p, p.v_k0);
        self.t_now = t0;
        self.ac_sample = self.u.ac;
        self.t_sample = t0;
        self.judge = Judge::start(&self.limits(), t0, self.relative_at(t0));
        self.update_outputs(t0);
        self.out.f_est_applied = self.out.f_est;
        self.out.f_lat_est_applied = self.out.f_lat_est;
        self.out.v_k_des_applied = self.u.v_k_des;
        self.out.chi_des_applied = self.u.chi_des;
        self.inputs_new = true;
    }

    /// Outputs at time t from the present state and inputs.
    fn update_outputs(&mut self, t: f64) {
        let p = &self.p;
        let v = self.lon.v;
        let chi = self.course();
        let (tan_delta, beta) = self.slip();
        let o = &mut self.out;
        o.vx = v * chi.cos();
        o.vy = v * chi.sin();
        o.chi = chi;
        // Effort of the ground side's port and its exact slope (speed_control.rs).
        o.f_est = self.pi.request(p, v, self.u.v_k_des);
        o.df_est_dv = SpeedController::slope(p);
        o.f_lat_est = p.m_g * course_control::a_y_request(p, v, chi, self.u.chi_des);
        o.df_lat_dchi = p.m_g * course_control::a_y_slope(p, v);
        o.a_x = self.lon.accel(p);
        o.a_y = v * v * (beta.cos() * tan_delta / p.l_wb); // lateral::curvature
        let rel = self.relative_at(t);
        self.out.rel = rel;
    }
}

/// Declare a Real input of the aircraft's state, read with `get` and written with `put`; its setter
/// also marks a new aircraft sample.
fn aircraft_input(
    t: &mut VarTable<Ugv>,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    get: fn(&Aircraft) -> f64,
    put: fn(&mut Aircraft, f64),
) {
    t.input(
        name,
        description,
        (
            move |m: &Ugv| get(&m.u.ac),
            move |m: &mut Ugv, v| {
                m.rebase_sample();
                put(&mut m.u.ac, v);
                put(&mut m.ac_sample, v);
                m.ac_written = true;
            },
        ),
    )
    .unit(unit);
}

impl Model for Ugv {
    const INFO: ModelInfo = ModelInfo {
        name: "Ugv",
        description: "Car with roof landing platform: road-load longitudinal and kinematic single-track lateral model, PI speed and P course control, model-based force estimate, touchdown verdict",
        start_time: 0.0,
        stop_time: 60.0,
        step_size: 0.01,
    };

    fn variables(t: &mut VarTable<Self>) {
        variables::declare(t);
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.p.validate().map_err(ModelError::new)?;
        self.set_initial_state(start_time);
        self.initialized = true;
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        self.p.validate()
    }

    fn max_step(&self) -> f64 {
        self.p.dt_internal
    }

    fn begin_step(&mut self, t: f64, h: f64) {
        self.inputs_new = true;
        // The aircraft's inputs written for this step hold at the aircraft's own time when it is
        // connected (`t_a`: t + h from a Gauss-Seidel master that stepped the aircraft first, t from
        // a Jacobi one), else at the time of their write.
        let stamp = self.t_a.take("t_a", t, h);
        if let Some(t_a) = stamp
            && std::mem::take(&mut self.ac_written)
        {
            self.t_sample = t_a;
        }
        self.ac_written = false;
    }

    fn step(&mut self, t: f64, dt: f64) -> Result<StepOutcome, ModelError> {
        let p = self.p;
        let v = self.lon.v;
        let chi = self.course();
        let (tan_delta, beta) = self.slip();
        // Controllers at the state at the start of the sub-step, inputs held.
        let f_req = self.pi.request(&p, v, self.u.v_k_des);
        let f_sat = longitudinal::saturate(&p, v, f_req);
        let a_y_req = course_control::a_y_request(&p, v, chi, self.u.chi_des);
        if self.inputs_new {
            self.out.f_est_applied = f_req;
            self.out.f_lat_est_applied = p.m_g * a_y_req;
            self.out.v_k_des_applied = self.u.v_k_des;
            self.out.chi_des_applied = self.u.chi_des;
            self.inputs_new = false;
        }
        let delta_cmd = course_control::steering_command(&p, v, a_y_req);
        // Plant and integrator.
        self.pi.step(&p, v, self.u.v_k_des, f_req, f_sat, dt);
        self.lon.step(&p, f_sat, dt);
        self.lat
            .step_with_slip(&p, v, self.lon.v, delta_cmd, dt, tan_delta, beta);
        let t1 = t + dt;
        self.t_now = t1;
        let limits = self.limits();
        let rel = self.relative_at(t1);
        self.judge.observe(&limits, t1, dt, rel);
        Ok(StepOutcome::Continue)
    }

    fn take_warning(&mut self) -> Option<String> {
        self.t_a.take_warning()
    }

    /// The outputs once per communication step, at the end of its last sub-step (`t_now`, the same
    /// value the sub-step used, so they are the bits an update after every sub-step gave): nothing
    /// within a step reads them, and computing them after each of the ten 1 ms sub-steps was about
    /// half of the model's cost (13 trigonometric calls each).
    fn end_step(&mut self, _t: f64) {
        self.update_outputs(self.t_now);
    }

    fn calculate(&mut self, t: f64) {
        if self.initialized {
            self.update_outputs(t);
        } else {
            // Initialization mode: show the state the current parameters would start from.
            self.set_initial_state(t);
        }
    }
}

fmi2_export::export_fmu!(Ugv);
