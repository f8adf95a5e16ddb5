//! [`Link`] backed by an in-process instance of the channel FMU (`channel-fmu`, the same code as
//! `Channel.fmu`), so that the reduced closed loop runs through the real channel: two channel
//! instances, this FMU twice.
//!
//! Timing: the harness calls `deliver(t_k)` before the TDPAs step and `send(t_k, p)` after them. The
//! channel's `fmi2DoStep(t_k, dt)` samples the inputs set before it (the packet of `t_k`) at the send
//! instants in `[t_k, t_k + dt)`, so `deliver(t_{k+1})` is what steps the channel from `t_k` with the
//! packet `send(t_k, p)` set. A packet with delay `d > 0` becomes visible at the first communication
//! point at or after `t_sent + d`: the same instant as the in-test delay line, so with a constant
//! delay and no jitter or loss both links give bitwise the same run.

use fmi2_export::{Instance, Sink, Status};

use super::reduced::{Config, Link, Packet};
use channel_fmu::Channel;

/// Lanes in packet order: in_<lane> / out_<lane>. The 2-D effort vector rides in `aux1`, `aux2` (as
/// `fx`, `fy` do in the landing system), the harness's own E_in recomputation in the spare `aux3`.
const LANES: [&str; 12] = [
    "x", "y", "vx", "vy", "V", "f", "f_lat", "e_in", "epoch", "aux1", "aux2", "aux3",
];

pub struct ChannelLink {
    pub inst: Instance<Channel>,
    dt: f64,
    /// Communication steps the channel has made.
    m: u64,
    in_vrs: Vec<u32>,
    out_vrs: Vec<u32>,
    t_sent_vr: u32,
}

impl ChannelLink {
    /// A channel with the configuration's send period (`send_every` steps), jitter (uniform), loss
    /// (Bernoulli) and delay step, one-way delay `delay` and its own `seed`.
    pub fn new(name: &str, cfg: &Config, delay: f64, seed: i32) -> Self {
        let mut inst = Instance::with_meta(
            channel_fmu::__fmi2_meta(),
            name,
            Sink::Memory(Vec::new()),
            false,
        );
        let send_period = cfg.dt * cfg.send_every as f64;
        for (n, v) in [
            ("send_period", send_period),
            ("delay", delay),
            ("jitter", cfg.jitter),
            ("loss", cfg.loss),
        ] {
            assert_eq!(inst.set(n, v), Status::Ok, "{name}.{n} = {v}");
        }
        if let Some((t_step, d_after)) = cfg.delay_step {
            assert_eq!(inst.set("delay_step_time", t_step), Status::Ok);
            assert_eq!(inst.set("delay_after", d_after), Status::Ok);
        }
        assert_eq!(inst.set_int("jitter_model", 0), Status::Ok);
        assert_eq!(inst.set_int("loss_model", 0), Status::Ok);
        assert_eq!(inst.set_int("seed", seed), Status::Ok);
        assert_eq!(
            inst.init(0.0, None),
            Status::Ok,
            "{name}: {:?}",
            inst.logs()
        );
        let meta = inst.meta().clone();
        let vr = |n: String| meta.vr(&n).unwrap_or_else(|| panic!("channel has no {n}"));
        ChannelLink {
            in_vrs: LANES.iter().map(|l| vr(format!("in_{l}"))).collect(),
            out_vrs: LANES.iter().map(|l| vr(format!("out_{l}"))).collect(),
            t_sent_vr: vr("t_sent".into()),
            inst,
            dt: cfg.dt,
            m: 0,
        }
    }

    fn time(&self) -> f64 {
        self.m as f64 * self.dt
    }
}

impl Link for ChannelLink {
    fn send(&mut self, t: f64, p: Packet) {
        assert!(
            (t - self.time()).abs() < 1e-9,
            "send at {t} but the channel is at {}",
            self.time()
        );
        let lanes = [
            p.x,
            p.y,
            p.vx,
            p.vy,
            p.v,
            p.f,
            p.f_lat,
            p.e_in,
            p.epoch,
            p.fx,
            p.fy,
            p.e_in_true,
        ];
        assert_eq!(self.inst.set_real(&self.in_vrs, &lanes), Status::Ok);
    }

    fn deliver(&mut self, t: f64) -> Option<Packet> {
        while self.time() < t - 1e-9 {
            let tc = self.time();
            let s = self.inst.do_step(tc, self.dt);
            assert_eq!(
                s,
                Status::Ok,
                "channel step at {tc}: {:?}",
                self.inst.logs()
            );
            self.m += 1;
        }
        if !self.inst.get_bool("valid") {
            return None;
        }
        let mut l = [0.0; 12];
        assert_eq!(self.inst.get_real(&self.out_vrs, &mut l), Status::Ok);
        let mut ts = [0.0];
        assert_eq!(self.inst.get_real(&[self.t_sent_vr], &mut ts), Status::Ok);
        Some(Packet {
            t_sent: ts[0],
            x: l[0],
            y: l[1],
            vx: l[2],
            vy: l[3],
            v: l[4],
            f: l[5],
            f_lat: l[6],
            e_in: l[7],
            epoch: l[8],
            fx: l[9],
            fy: l[10],
            e_in_true: l[11],
        })
    }
}
