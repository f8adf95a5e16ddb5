//! Packets in flight: a fixed number of slots allocated once at initialization and never grown.
//!
//! Jitter and delay changes reorder arrivals, so this is not a FIFO. The packets sit in a calendar
//! queue (Brown, "Calendar queues: a fast O(1) priority queue implementation for the simulation event
//! set problem", CACM 31(10), 1988) over their arrival times: buckets one send period wide, each an
//! intrusive list through the slots, and a cursor that only moves forward with time (back only when a
//! packet arrives before every packet in flight, e.g. after a delay step down). A step inserts the
//! packets it sends and takes the arrivals it reaches in O(1) each, plus one bucket per send period of
//! time advanced: the cost of a step does not depend on the delay or on the buffer length (before: a
//! linear scan over every slot for each arrival and each free slot).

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

/// End of a slot list.
const NIL: u32 = u32::MAX;

/// Fixed-capacity set of packets in flight, ordered by arrival time (ties: the lower sequence number,
/// i.e. the older packet, first).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct InFlight {
    packets: Vec<Packet>,
    /// Absolute bucket index `floor((t_arrival - t0) / width)` of the packet in each occupied slot.
    bucket_of: Vec<u64>,
    /// Next slot in the same bucket list, or in the free list for a free slot.
    next: Vec<u32>,
    /// First slot of each bucket list; bucket `b` lives at `b % heads.len()` (several absolute buckets
    /// may share a list when a packet arrives more than `heads.len()` buckets ahead: the lists hold
    /// the absolute index, so that is correct, only slower).
    heads: Vec<u32>,
    /// First free slot.
    free: u32,
    /// No packet in flight is in an absolute bucket below this one.
    cursor: u64,
    /// Time origin and width of the buckets, s.
    t0: f64,
    width: f64,
    len: usize,
}

impl InFlight {
    /// All slots allocated now; nothing allocates later. Buckets `width` seconds wide from `t0` (the
    /// send grid: about one packet per bucket), as many as slots (the slots cover the longest delay,
    /// so do the buckets).
    pub fn new(capacity: usize, t0: f64, width: f64) -> Self {
        assert!(capacity < NIL as usize, "capacity {capacity} too large");
        let width = if width > 0.0 && width.is_finite() {
            width
        } else {
            1.0
        };
        InFlight {
            packets: vec![Packet::default(); capacity],
            bucket_of: vec![0; capacity],
            next: (1..=capacity as u32)
                .map(|i| if i as usize == capacity { NIL } else { i })
                .collect(),
            heads: vec![NIL; capacity.max(1)],
            free: if capacity > 0 { 0 } else { NIL },
            cursor: 0,
            t0,
            width,
            len: 0,
        }
    }

    /// Number of slots.
    pub fn capacity(&self) -> usize {
        self.packets.len()
    }

    /// Packets in flight.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn bucket(&self, t_arrival: f64) -> u64 {
        // Arrivals are never before t0 (the first send); the cast saturates at 0 and at u64::MAX.
        ((t_arrival - self.t0) / self.width).floor() as u64
    }

    /// Store a packet. False when every slot is taken: the packet is not stored (the caller drops and
    /// counts it).
    #[must_use]
    pub fn insert(&mut self, p: Packet) -> bool {
        if self.free == NIL {
            return false;
        }
        let i = self.free as usize;
        self.free = self.next[i];
        let b = self.bucket(p.t_arrival);
        if self.len == 0 || b < self.cursor {
            self.cursor = b;
        }
        let h = (b % self.heads.len() as u64) as usize;
        self.packets[i] = p;
        self.bucket_of[i] = b;
        self.next[i] = self.heads[h];
        self.heads[h] = i as u32;
        self.len += 1;
        true
    }

    /// Slot and arrival time of the earliest arrival (ties: the lower sequence number). Moves the cursor
    /// forward over empty buckets (amortised O(1) per bucket of time).
    pub fn earliest(&mut self) -> Option<(usize, f64)> {
        if self.len == 0 {
            return None;
        }
        let mut scanned = 0;
        loop {
            if scanned == self.heads.len() {
                // A whole turn of the calendar without a packet of the cursor's own bucket: the next
                // arrival is more than one turn ahead. Jump to it (a walk over every list, rare: only
                // when the packets in flight are sparse and far apart).
                self.cursor = self.min_bucket();
                scanned = 0;
            }
            let b = self.cursor;
            let mut best: Option<(usize, f64, u64)> = None;
            let mut i = self.heads[(b % self.heads.len() as u64) as usize];
            while i != NIL {
                let k = i as usize;
                if self.bucket_of[k] == b {
                    let (a, seq) = (self.packets[k].t_arrival, self.packets[k].seq);
                    if best.is_none_or(|(_, ba, bs)| a < ba || (a == ba && seq < bs)) {
                        best = Some((k, a, seq));
                    }
                }
                i = self.next[k];
            }
            if let Some((k, a, _)) = best {
                return Some((k, a));
            }
            self.cursor += 1;
            scanned += 1;
        }
    }

    /// Smallest absolute bucket of the packets in flight (`u64::MAX` when there are none).
    fn min_bucket(&self) -> u64 {
        let mut m = u64::MAX;
        for &h in &self.heads {
            let mut i = h;
            while i != NIL {
                m = m.min(self.bucket_of[i as usize]);
                i = self.next[i as usize];
            }
        }
        m
    }

    /// Remove the packet of slot `i`, which must be occupied (a free slot gives None).
    pub fn take(&mut self, i: usize) -> Option<Packet> {
        if i >= self.capacity() {
            return None;
        }
        // Unlink from its bucket list; a slot not found there is free.
        let h = (self.bucket_of[i] % self.heads.len() as u64) as usize;
        let mut prev = NIL;
        let mut j = self.heads[h];
        while j != NIL && j as usize != i {
            prev = j;
            j = self.next[j as usize];
        }
        if j == NIL || self.len == 0 {
            return None;
        }
        let after = self.next[i];
        if prev == NIL {
            self.heads[h] = after;
        } else {
            self.next[prev as usize] = after;
        }
        self.next[i] = self.free;
        self.free = i as u32;
        self.len -= 1;
        Some(self.packets[i])
    }

    /// The structure's invariants (checked when a serialized state is restored): every slot on
    /// exactly one list, the bucket lists holding their own buckets at or after the cursor, the count.
    pub fn check(&self) -> Result<(), String> {
        let n = self.capacity();
        if *self == InFlight::default() {
            // Not initialized yet.
            return Ok(());
        }
        if self.bucket_of.len() != n || self.next.len() != n || self.heads.len() != n.max(1) {
            return Err("in-flight buffer: slot arrays of different lengths".into());
        }
        if !(self.width > 0.0 && self.width.is_finite() && self.t0.is_finite()) {
            return Err("in-flight buffer: bad bucket grid".into());
        }
        let mut seen = vec![false; n];
        let mut visit = |i: u32| -> Result<(), String> {
            match seen.get_mut(i as usize) {
                Some(s) if !*s => {
                    *s = true;
                    Ok(())
                }
                _ => Err(format!(
                    "in-flight buffer: slot {i} out of range or on two lists"
                )),
            }
        };
        let mut occupied = 0;
        for (h, &first) in self.heads.iter().enumerate() {
            let mut i = first;
            while i != NIL {
                visit(i)?;
                let k = i as usize;
                let b = self.bucket_of[k];
                if (b % self.heads.len() as u64) as usize != h
                    || b < self.cursor
                    || b != self.bucket(self.packets[k].t_arrival)
                {
                    return Err(format!("in-flight buffer: slot {k} in the wrong bucket"));
                }
                occupied += 1;
                i = self.next[k];
            }
        }
        let mut i = self.free;
        while i != NIL {
            visit(i)?;
            i = self.next[i as usize];
        }
        if occupied != self.len || seen.iter().any(|s| !s) {
            return Err("in-flight buffer: slots lost or miscounted".into());
        }
        Ok(())
    }

    /// Address of the slot storage: unchanged for the whole run proves that nothing reallocated.
    pub fn storage_ptr(&self) -> (*const u32, *const Packet) {
        (self.heads.as_ptr(), self.packets.as_ptr())
    }

    /// Allocated capacity of the bucket heads and of the packet slots (equal to `capacity()` by
    /// construction).
    pub fn allocated(&self) -> (usize, usize) {
        (self.heads.capacity(), self.packets.capacity())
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
        let mut b = InFlight::new(3, 0.0, 0.5);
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

    #[test]
    fn calendar_order_equals_a_full_sort_under_jitter_and_delay_steps() {
        // Sends on a 0.02 s grid with delays that jump between 0.05 and 3 s plus +-0.3 s jitter, and a
        // clock that takes every arrival up to its time: the order taken equals (arrival, seq) sorted
        // over everything in flight, and the invariants hold throughout.
        let mut rng = fmi2_export::rng::Rng::new(7);
        let (period, cap) = (0.02, 200);
        let mut b = InFlight::new(cap, 0.0, period);
        let mut reference: Vec<(f64, u64)> = Vec::new();
        let mut taken = 0;
        for k in 0..20_000u64 {
            let t = k as f64 * period;
            let delay = if (k / 500) % 2 == 0 { 3.0 } else { 0.05 };
            let a = t + (delay + 0.3 * (2.0 * rng.uniform() - 1.0)).max(0.0);
            let inserted = b.insert(pkt(k, a));
            assert_eq!(inserted, reference.len() < cap);
            if inserted {
                reference.push((a, k));
            }
            while let Some((i, a)) = b.earliest().filter(|&(_, a)| a <= t + period) {
                let p = b.take(i).unwrap();
                let j = (0..reference.len())
                    .min_by(|&x, &y| reference[x].partial_cmp(&reference[y]).unwrap())
                    .unwrap();
                assert_eq!((a, p.seq), reference.swap_remove(j));
                taken += 1;
            }
            assert_eq!(b.len(), reference.len());
            if k % 997 == 0 {
                b.check().unwrap();
            }
        }
        assert!(taken > 19_000, "{taken}");
        b.check().unwrap();
    }
}
