//! Memory: the packet buffer is sized once at initialization and never grows, also over a long,
//! jittery, lossy run with a delay schedule; the 10 s bound holds exactly its packets in flight.

mod common;
use common::*;

use fmi2_export::Status;

#[test]
fn buffer_is_allocated_once_and_never_grows() {
    let (p, sigma, max_delay) = (0.02, 0.3, 10.0);
    let mut inst = channel(
        &[
            ("send_period", p),
            ("delay", 0.5),
            ("delay_step_time", 100.0),
            ("delay_after", 3.0),
            ("delay_step_time2", 200.0),
            ("delay_after2", 1.0),
            ("jitter", sigma),
            ("p_gb", 0.02),
            ("p_bg", 0.3),
            ("loss_good", 0.02),
            ("loss_bad", 0.9),
        ],
        &[("jitter_model", 1), ("loss_model", 1), ("seed", 9)],
    );
    // Capacity: ceil((max_delay + 4 sigma) / send_period) + 4 slack slots.
    let capacity = ((max_delay + 4.0 * sigma) / p).ceil() as usize + 4;
    let buf = &inst.model().link.in_flight;
    assert_eq!(buf.capacity(), capacity);
    assert_eq!(buf.allocated(), (capacity, capacity));
    let ptr = buf.storage_ptr();
    let state_len = |inst: &fmi2_export::Instance<channel_fmu::Channel>| {
        let s = inst.save_state();
        inst.serialize_state(&s).unwrap().len()
    };
    // Serialized size: fixed once the first packet is held (the held packet is an Option).
    let mut reference_len = None;
    let h = 0.01;
    let steps = 30_000; // 300 s
    let mut most_in_flight = 0;
    for m in 0..steps {
        let t = m as f64 * h;
        assert_eq!(inst.set("in_x", t), Status::Ok);
        assert_eq!(inst.do_step(t, h), Status::Ok);
        let o = observe(&mut inst, t + h);
        assert_conservation(&o);
        assert_eq!(o.n_overflow, 0);
        most_in_flight = most_in_flight.max(o.n_in_flight);
        let buf = &inst.model().link.in_flight;
        assert_eq!(buf.storage_ptr(), ptr, "buffer reallocated at {t}");
        assert_eq!(buf.allocated(), (capacity, capacity));
        if (m + 1) % 1000 == 0 {
            let len = state_len(&inst);
            assert_eq!(
                *reference_len.get_or_insert(len),
                len,
                "state size changed at {t}"
            );
        }
    }
    let state_len = reference_len.unwrap();
    // The 3 s segment at 50 Hz keeps about 150 packets in flight.
    eprintln!(
        "memory: capacity {capacity} slots, most in flight {most_in_flight}, state {state_len} bytes, sent {} lost {} out of order {}",
        inst.get_int("n_sent"),
        inst.get_int("n_lost"),
        inst.get_int("n_out_of_order")
    );
    assert!(most_in_flight as usize <= capacity);
    assert!(most_in_flight > 140, "the 3 s segment fills the buffer");
}

#[test]
fn ten_second_delay_keeps_exactly_its_packets_in_flight() {
    // At a communication point T > 10 s, the packets sent at T - 9.98 .. T - 0.02 are in flight: 499.
    let mut inst = channel(&[("delay", 10.0), ("send_period", 0.02)], &[]);
    let capacity = inst.model().link.in_flight.capacity();
    assert_eq!(capacity, 500 + 4);
    let obs = run_ramp(&mut inst, 0.0, 0.02, 1500);
    for o in obs.iter().filter(|o| o.t > 10.0 + 1e-9) {
        assert_eq!(o.n_in_flight, 499, "at {}", o.t);
        assert!((o.age - 10.0).abs() < 1e-9);
    }
    assert_eq!(obs.last().unwrap().n_overflow, 0);
}
