//! Packets in flight: a fixed number of slots allocated once at initialization and never grown.
//!
//! Jitter reorders arrivals, so this is not a FIFO: each slot holds one packet and its arrival time, and
//! the next arrival is found by a linear scan over the compact arrival-time array (a few hundred f64 for
//! the default 10 s bound at 50 Hz, a few kB: cheaper than keeping a heap in order).

use serde::{Deserialize, Serialize};

use crate::lanes::N_LANES;

/// One packet: the sender's lanes, sampled at `t_sent`, arriving at `t_arrival`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Packet {
    /// Sequence number: send instant k of the grid t0 + k * send_period. Orders packets exactly.
    pub seq: u64,
    /// Send time, s.
    pub t_sent: f64,
    /// Arrival time at the receiver (exact, not rounded to a communication point), s.
    pub t_arrival: f64,
    pub lanes: [f64; N_LANES],
}

/// Marks a free slot in the arrival-time array.
const FREE: f64 = f64::INFINITY;

/// Fixed-capacity set of packets in flight.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct InFlight {
    /// Arrival time per slot, [`FREE`] when the slot is empty.
    arrival: Vec<f64>,
    packets: Vec<Packet>,
    len: usize,
}

impl InFlight {
    /// All slots allocated now; nothing allocates later.
    pub fn with_capacity(capacity: usize) -> Self {
        InFlight {
            arrival: vec![FREE; capacity],
            packets: vec![Packet::default(); capacity],
            len: 0,
        }
    }

    /// Number of slots.
    pub fn capacity(&self) -> usize {
        self.arrival.len()
    }

    /// Packets in flight.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Store a packet. False when every slot is taken: the packet is not stored (the caller drops and
    /// counts it).
    #[must_use]
    pub fn insert(&mut self, p: Packet) -> bool {
        if self.len == self.capacity() {
            return false;
        }
        match self.arrival.iter().position(|&a| a == FREE) {
            Some(i) => {
                self.arrival[i] = p.t_arrival;
                self.packets[i] = p;
                self.len += 1;
                true
            }
            None => false,
        }
    }

    /// Slot and arrival time of the earliest arrival (ties: the lowest slot, deterministic).
    pub fn earliest(&self) -> Option<(usize, f64)> {
        if self.len == 0 {
            return None;
        }
        let mut best: Option<(usize, f64)> = None;
        for (i, &a) in self.arrival.iter().enumerate() {
            if a != FREE && best.is_none_or(|(_, b)| a < b) {
                best = Some((i, a));
            }
        }
        best
    }

    /// Remove the packet of slot `i`, which must be occupied (a free slot gives None).
    pub fn take(&mut self, i: usize) -> Option<Packet> {
        if i >= self.capacity() || self.arrival[i] == FREE {
            return None;
        }
        self.arrival[i] = FREE;
        self.len -= 1;
        Some(self.packets[i])
    }

    /// Address of the slot storage: unchanged for the whole run proves that nothing reallocated.
    pub fn storage_ptr(&self) -> (*const f64, *const Packet) {
        (self.arrival.as_ptr(), self.packets.as_ptr())
    }

    /// Allocated capacity of both slot vectors (equal to `capacity()` by construction).
    pub fn allocated(&self) -> (usize, usize) {
        (self.arrival.capacity(), self.packets.capacity())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pkt(seq: u64, t_arrival: f64) -> Packet {
        Packet {
            seq,
            t_sent: 0.0,
            t_arrival,
            lanes: [seq as f64; N_LANES],
        }
    }

    #[test]
    fn earliest_arrival_first_and_overflow_handed_back() {
        let mut b = InFlight::with_capacity(3);
        assert!(b.earliest().is_none());
        assert!(b.insert(pkt(0, 2.0)));
        assert!(b.insert(pkt(1, 1.0)));
        assert!(b.insert(pkt(2, 1.5)));
        assert_eq!(b.len(), 3);
        assert!(!b.insert(pkt(3, 0.5)), "full: refused");
        assert_eq!(b.len(), 3);
        let order: Vec<u64> = std::iter::from_fn(|| {
            let (i, _) = b.earliest()?;
            b.take(i).map(|p| p.seq)
        })
        .collect();
        assert_eq!(order, vec![1, 2, 0]);
        assert!(b.is_empty());
        assert_eq!(b.take(0), None);
        assert_eq!(b.allocated(), (3, 3));
    }
}
