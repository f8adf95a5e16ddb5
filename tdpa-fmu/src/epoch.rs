//! Coordinated reset of both vehicles' energy accounts (`docs/tdpa-design.md` pitfall c;
//! `docs/tdpa-reduced-study.md` finding 6).
//!
//! A one-sided reset creates fake active energy, and an observer that ran while the PC was off carries
//! a deficit that makes the PC swing hard at switch-on. So a rising edge of `tdpa_on` starts a new
//! *epoch* of energy accounts, and the epoch travels in every packet:
//!
//! 1. Rising edge of the own `tdpa_on`: epoch := max(own epoch, largest partner epoch seen) + 1; reset
//!    the own accounts (E_in of the own port, the held E_in of the partner, E_out, E_PC).
//! 2. A packet whose epoch is larger than the own one: adopt it and reset the own accounts likewise.
//!    (The partner switched on; our accounts restart when we learn of it.)
//! 3. The observer uses a received E_in only if its packet's epoch equals the own epoch; packets of an
//!    older epoch are ignored (their E_in counts energy of accounts that no longer exist).
//!
//! Safety: each side's E_out counts from its own reset, each side's E_in from its own reset, and a
//! consumer credits only E_in of its own epoch. Between one side's reset and the arrival of the
//! partner's first packet of the new epoch the consumer holds E_in = 0, so the PC lets out no more than
//! the new epoch's initial storage E0 (none with the paper-literal `budget = 0`): conservative. Both sides reset (the initiator at once, the partner when the first
//! packet of the new epoch reaches it); if both switch on at the same time, both land on the same epoch
//! number. Packet loss only delays the partner's reset; a lost link makes the initiator passive.

use serde::{Deserialize, Serialize};

/// Epoch bookkeeping of one vehicle.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Epoch {
    /// Own epoch (goes out in every packet).
    pub epoch: i64,
    /// Largest epoch seen in a partner packet.
    pub partner_seen: i64,
    /// `tdpa_on` at the previous step.
    pub on_prev: bool,
    /// Number of resets of the own accounts.
    pub n_resets: u32,
}

impl Epoch {
    /// Start of the simulation: epoch 0 on both sides, `tdpa_on` as given (no edge at t = 0).
    pub fn new(tdpa_on: bool) -> Self {
        Epoch {
            epoch: 0,
            partner_seen: 0,
            on_prev: tdpa_on,
            n_resets: 0,
        }
    }

    /// One step: `packet_epoch` is the epoch of the newest partner packet (None before the first one).
    /// Returns true if the own accounts must be reset now.
    pub fn update(&mut self, tdpa_on: bool, packet_epoch: Option<i64>) -> bool {
        let mut reset = false;
        if let Some(e_r) = packet_epoch {
            self.partner_seen = self.partner_seen.max(e_r);
            if e_r > self.epoch {
                self.epoch = e_r;
                reset = true;
            }
        }
        if tdpa_on && !self.on_prev {
            self.epoch = self.epoch.max(self.partner_seen) + 1;
            reset = true;
        }
        self.on_prev = tdpa_on;
        if reset {
            self.n_resets += 1;
        }
        reset
    }

    /// May a received E_in of a packet with this epoch feed the observer?
    pub fn accepts(&self, packet_epoch: i64) -> bool {
        packet_epoch == self.epoch
    }
}

/// An epoch as carried in a Real packet lane: rounded, and NaN/inf mapped to "no epoch".
pub fn epoch_from_lane(x: f64) -> Option<i64> {
    (x.is_finite() && x.abs() < 1e15).then(|| x.round() as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two sides exchanging epochs over an ideal link with a delay of `d` steps.
    #[test]
    fn both_sides_reset_once_and_agree() {
        let mut a = Epoch::new(false);
        let mut g = Epoch::new(false);
        let d = 5usize;
        let mut a_sent: Vec<i64> = Vec::new();
        let mut g_sent: Vec<i64> = Vec::new();
        let (mut resets_a, mut resets_g) = (Vec::new(), Vec::new());
        for k in 0..40usize {
            let on_a = k >= 10;
            let on_g = k >= 12;
            let ra = a.update(on_a, (k >= d).then(|| g_sent[k - d]));
            let rg = g.update(on_g, (k >= d).then(|| a_sent[k - d]));
            if ra {
                resets_a.push(k);
            }
            if rg {
                resets_g.push(k);
            }
            a_sent.push(a.epoch);
            g_sent.push(g.epoch);
        }
        // A switches on at 10 (epoch 1), G at 12 (epoch max(0, 0) + 1 = 1 as it has not yet heard of A).
        assert_eq!(resets_a, vec![10]);
        assert_eq!(resets_g, vec![12]);
        assert_eq!(a.epoch, 1);
        assert_eq!(g.epoch, 1);
    }

    #[test]
    fn partner_initiated_epoch_is_adopted_after_the_delay_and_old_packets_ignored() {
        let mut a = Epoch::new(true);
        let mut g = Epoch::new(false);
        // G switches on alone at step 3; A hears of it through a packet 4 steps later.
        let mut g_sent = Vec::new();
        let mut reset_a_at = None;
        for k in 0..12usize {
            let rg = g.update(k >= 3, None);
            assert_eq!(rg, k == 3);
            g_sent.push(g.epoch);
            let pkt = (k >= 4).then(|| g_sent[k - 4]);
            if a.update(true, pkt) {
                reset_a_at = Some(k);
            }
            if let Some(e) = pkt {
                // A accepts E_in only of its own epoch.
                assert_eq!(a.accepts(e), e == a.epoch);
            }
        }
        assert_eq!(reset_a_at, Some(7));
        assert_eq!(a.epoch, 1);
        assert!(!a.accepts(0));
        // A later rising edge on A goes one epoch beyond everything seen.
        assert!(!a.update(false, Some(1)));
        assert!(a.update(true, Some(1)));
        assert_eq!(a.epoch, 2);
        assert_eq!(a.n_resets, 2);
    }

    #[test]
    fn lane_decoding() {
        assert_eq!(epoch_from_lane(3.0000001), Some(3));
        assert_eq!(epoch_from_lane(f64::NAN), None);
        assert_eq!(epoch_from_lane(f64::INFINITY), None);
    }
}
