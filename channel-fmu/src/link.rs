//! One direction of the radio link, independent of FMI: a sender that samples its lanes on a fixed send
//! grid, packets in flight with their own delay, jitter and loss, and a receiver that keeps the newest
//! packet by send time (`docs/tdpa-design.md` pitfall c; `docs/channel-model.md`).
//!
//! Time inside a communication step is exact: sends happen at t0 + k * send_period and arrivals at
//! t_sent + delay + jitter, processed in time order. Only what is OBSERVED is quantised: the receiver's
//! held packet is read at communication points, so a packet shows up at the first communication point
//! at or after its arrival that is later than its send time (the outputs at the send instant were
//! already read: no direct feedthrough). `t_sent` and `age` carry the exact staleness for the extrapolation of paper
//! eqs. 20 and 21.

use fmi2_export::rng::Rng;
use serde::{Deserialize, Serialize};

use crate::buffer::{InFlight, Packet};
use crate::delay::{DelaySchedule, Jitter, packet_delay};
use crate::lanes::N_LANES;
use crate::loss::{Blackouts, LossModel, LossProcess};
use crate::time_tolerance;

/// Slots beyond the bound of packets in flight (floating-point ties at the edges of the bound).
pub const CAPACITY_SLACK: usize = 4;

/// Largest buffer accepted (about 32 MB at 160 bytes per slot).
pub const MAX_CAPACITY: usize = 200_000;

/// Fixed configuration, checked by the FMU's `initialize`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LinkConfig {
    /// Start time: the first packet is sent here, s.
    pub t0: f64,
    /// Send period, s (> 0).
    pub send_period: f64,
    pub schedule: DelaySchedule,
    pub jitter: Jitter,
    pub loss: LossModel,
    pub blackouts: Blackouts,
    /// `link_up` needs an arrival within this time, s.
    pub link_timeout: f64,
    /// Bound of every nominal delay, s: sizes the buffer.
    pub max_delay: f64,
}

impl LinkConfig {
    /// Slots needed: at most floor(D / send_period) + 1 packets are in flight at any instant when every
    /// packet's delay is at most D = max_delay + jitter margin (the receiver takes arrivals out in time
    /// order inside a step, so the communication step size does not enter), plus [`CAPACITY_SLACK`].
    pub fn capacity(&self) -> f64 {
        ((self.max_delay + self.jitter.margin()) / self.send_period).ceil() + CAPACITY_SLACK as f64
    }
}

/// Packet counters. Every sent packet ends in exactly one of the other five:
/// sent = delivered + lost + out_of_order + overflow + in flight.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    pub sent: u64,
    /// Arrived and newer than the held packet: became the held packet.
    pub delivered: u64,
    /// Dropped by the loss model or a blackout (decided and counted at send time).
    pub lost: u64,
    /// Arrived older than the held packet: dropped at arrival.
    pub out_of_order: u64,
    /// Dropped at send time because the buffer was full (cannot happen with a checked configuration).
    pub overflow: u64,
}

/// Sender, packets in flight and receiver of one direction.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Link {
    pub cfg: LinkConfig,
    /// Index k of the next send instant t0 + k * send_period.
    next_seq: u64,
    /// Jitter draws; a separate stream from the loss draws so that changing one model keeps the other's
    /// sequence for the same seed.
    rng_jitter: Rng,
    rng_loss: Rng,
    loss: LossProcess,
    pub in_flight: InFlight,
    /// Newest packet by send time received so far.
    pub held: Option<Packet>,
    /// Exact arrival time of the last packet that reached the receiver (held or out of order), s.
    pub last_arrival: Option<f64>,
    pub counters: Counters,
}

impl Link {
    /// A link with its buffer allocated for `capacity` slots (see [`LinkConfig::capacity`]).
    pub fn new(cfg: LinkConfig, seed: i32, capacity: usize) -> Self {
        // Two streams per seed, both fixed by the 32 bits of the seed.
        let base = (seed as u32 as u64) << 32;
        Link {
            cfg,
            next_seq: 0,
            rng_jitter: Rng::new(base | 1),
            rng_loss: Rng::new(base | 2),
            loss: LossProcess::new(cfg.loss),
            in_flight: InFlight::new(capacity, cfg.t0, cfg.send_period),
            held: None,
            last_arrival: None,
            counters: Counters::default(),
        }
    }

    /// Send instant k, s: computed from k, never accumulated, so the grid does not drift.
    pub fn send_time(&self, seq: u64) -> f64 {
        self.cfg.t0 + seq as f64 * self.cfg.send_period
    }

    /// Advance from `t` to `t + dt` with the sender's lanes held at `lanes` (their values at `t`).
    ///
    /// Send instants s with s < t + dt (less the tolerance) are sent in this step, all with `lanes`:
    /// the sender's inputs are held over the step, so a step that spans several send instants sends
    /// the same lanes several times, each stamped with its own send time. The instant at t + dt itself
    /// belongs to the next step, which has the sender's values at that time. Arrivals up to t + dt are
    /// taken in time order (an arrival at the same time as a send first).
    pub fn advance(&mut self, t: f64, dt: f64, lanes: &[f64; N_LANES]) {
        let t_end = t + dt;
        let tol = time_tolerance(t_end);
        loop {
            let s_next = self.send_time(self.next_seq);
            let send_due = s_next < t_end - tol;
            let arrival = self.in_flight.earliest().filter(|&(_, a)| a <= t_end + tol);
            match arrival {
                Some((slot, a)) if !send_due || a <= s_next => self.receive(slot),
                _ if send_due => self.send(s_next, lanes),
                _ => break,
            }
        }
    }

    fn send(&mut self, t_sent: f64, lanes: &[f64; N_LANES]) {
        let seq = self.next_seq;
        self.next_seq += 1;
        self.counters.sent += 1;
        // Fixed draws per packet (one jitter sample, one loss decision), whatever happens next.
        let d = packet_delay(
            &self.cfg.schedule,
            &self.cfg.jitter,
            t_sent,
            &mut self.rng_jitter,
        );
        let t_arrival = t_sent + d;
        let lost = self.loss.lost(&mut self.rng_loss);
        if lost || self.cfg.blackouts.hits(t_sent, t_arrival) {
            self.counters.lost += 1;
            return;
        }
        let p = Packet {
            seq,
            t_sent,
            t_arrival,
            lanes: *lanes,
        };
        if !self.in_flight.insert(p) {
            self.counters.overflow += 1;
        }
    }

    fn receive(&mut self, slot: usize) {
        let Some(p) = self.in_flight.take(slot) else {
            return;
        };
        self.last_arrival = Some(p.t_arrival);
        match self.held {
            Some(h) if p.seq < h.seq => self.counters.out_of_order += 1,
            _ => {
                self.held = Some(p);
                self.counters.delivered += 1;
            }
        }
    }

    /// Link-up flag at time `t`: a packet arrived within `link_timeout` and no blackout is active.
    pub fn link_up(&self, t: f64) -> bool {
        let recent = self
            .last_arrival
            .is_some_and(|a| t - a <= self.cfg.link_timeout + time_tolerance(t));
        recent && !self.cfg.blackouts.active(t)
    }

    /// Packets in flight.
    pub fn in_flight_len(&self) -> usize {
        self.in_flight.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delay::JitterModel;
    use crate::loss::N_BLACKOUTS;

    fn cfg(send_period: f64, delay: f64) -> LinkConfig {
        LinkConfig {
            t0: 0.0,
            send_period,
            schedule: DelaySchedule {
                delay,
                steps: [(1e9, delay); 3],
            },
            jitter: Jitter::default(),
            loss: LossModel::default(),
            blackouts: Blackouts {
                windows: [(0.0, 0.0); N_BLACKOUTS],
            },
            link_timeout: 0.5,
            max_delay: 10.0,
        }
    }

    fn new_link(c: LinkConfig) -> Link {
        let cap = c.capacity() as usize;
        Link::new(c, 1, cap)
    }

    #[test]
    fn zero_delay_packet_visible_one_step_later() {
        let mut l = new_link(cfg(0.01, 0.0));
        let mut lanes = [0.0; N_LANES];
        lanes[0] = 7.0;
        l.advance(0.0, 0.01, &lanes);
        let h = l.held.unwrap();
        assert_eq!(
            (h.seq, h.t_sent, h.t_arrival, h.lanes[0]),
            (0, 0.0, 0.0, 7.0)
        );
        assert_eq!(l.counters.sent, 1);
    }

    #[test]
    fn one_long_step_sends_each_due_instant_and_takes_arrivals_in_time_order() {
        // A single 1 s step with 0.02 s sends and 0.1 s delay: instants 0 .. 0.98 are sent (50), those
        // sent up to 0.9 arrive within the step (46); at most 6 are ever in flight at once.
        let c = cfg(0.02, 0.1);
        let mut l = Link::new(c, 1, 6);
        l.advance(0.0, 1.0, &[1.0; N_LANES]);
        assert_eq!(l.counters.sent, 50);
        assert_eq!(l.counters.delivered, 46);
        assert_eq!(l.counters.overflow, 0);
        assert_eq!(l.in_flight_len(), 4);
        assert!((l.held.unwrap().t_sent - 0.9).abs() < 1e-12);
    }

    #[test]
    fn a_full_buffer_drops_and_counts_the_new_packet() {
        // Deliberately undersized: 2 slots for a 0.105 s delay at 0.02 s sends, which needs 6. The
        // buffer never grows; the excess is dropped at send time and counted; every packet is
        // accounted for. Each stored packet holds its slot for 0.105 s, so 2 slots store at most
        // 2 * ceil(1 / 0.105) = 20 packets in 1 s (plus 2 still in flight): at least 28 of the 50
        // sends overflow.
        let mut l = Link::new(cfg(0.02, 0.105), 1, 2);
        for m in 0..50 {
            l.advance(m as f64 * 0.02, 0.02, &[0.0; N_LANES]);
            assert!(l.in_flight_len() <= 2);
            assert_eq!(l.in_flight.allocated(), (2, 2));
        }
        let c = l.counters;
        assert_eq!(c.sent, 50);
        assert!(c.overflow >= 28, "overflow {}", c.overflow);
        assert_eq!((c.lost, c.out_of_order), (0, 0));
        assert_eq!(c.sent, c.delivered + c.overflow + l.in_flight_len() as u64);
    }

    #[test]
    fn gaussian_jitter_clipped_delay_has_the_half_normal_mean() {
        // delay 0, sigma 0.05, packets 1 s apart (no reordering): every delay is max(0, N(0, sigma))
        // (truncated at 4 sigma); its mean is sigma / sqrt(2 pi) = 0.019947 s and half of them are 0.
        let mut c = cfg(1.0, 0.0);
        c.jitter = Jitter {
            model: JitterModel::Gaussian,
            amplitude: 0.05,
        };
        let mut l = new_link(c);
        let n = 20_000u64;
        let (mut sum, mut zeros, mut seen) = (0.0, 0u64, 0u64);
        for k in 0..n {
            l.advance(k as f64, 1.0, &[0.0; N_LANES]);
            let h = l.held.unwrap();
            assert_eq!(h.seq, k);
            let d = h.t_arrival - h.t_sent;
            assert!(d >= 0.0, "packet {k} arrived {d} s before it was sent");
            sum += d;
            zeros += (d == 0.0) as u64;
            seen += 1;
        }
        assert_eq!(seen, n);
        let mean = sum / n as f64;
        // Std of max(0, Z sigma): sigma sqrt(1/2 - 1/(2 pi)) = 0.02921; standard error of the mean
        // 0.000207; 4 sigma.
        assert!(
            (mean - 0.019947).abs() < 0.00083,
            "mean clipped delay {mean}"
        );
        // Binomial(0.5): standard error 0.0035; 4 sigma.
        assert!((zeros as f64 / n as f64 - 0.5).abs() < 0.014);
    }

    #[test]
    fn newest_by_send_time_wins_against_late_old_arrivals() {
        let mut l = new_link(cfg(0.02, 0.5));
        let mut lanes = [0.0; N_LANES];
        // Hand-built reordering: packet 1 arrives before packet 0.
        assert!(l.in_flight.insert(Packet {
            seq: 0,
            t_sent: 0.0,
            t_arrival: 0.3,
            lanes,
        }));
        lanes[0] = 1.0;
        assert!(l.in_flight.insert(Packet {
            seq: 1,
            t_sent: 0.02,
            t_arrival: 0.1,
            lanes,
        }));
        l.next_seq = 1000; // next send at 20 s: none in this step
        l.advance(0.0, 1.0, &lanes);
        assert_eq!(l.held.unwrap().seq, 1);
        assert_eq!(l.counters.delivered, 1);
        assert_eq!(l.counters.out_of_order, 1);
    }
}
