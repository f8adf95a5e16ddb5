//! Delay: exact constant delay on a ramp, a communication step longer than the send period, a start
//! time other than 0, and the piecewise schedule (paper Fig. 11: 0 s until 5 s, then 2 s).

mod common;
use common::*;

/// Communication step and send period of the landing (controllers at 100 Hz, radio at 50 Hz).
const H: f64 = 0.01;
const P: f64 = 0.02;
const R: i64 = 2; // P / H

/// Newest packet visible at communication point T = (m + 1) H for a constant delay `d`: the largest
/// send index k with (a) k R <= m, sent in a step that started at or before T - H, and (b)
/// k R H + d <= T, arrived (delivery at the first communication point at or after the arrival).
/// In units of H; `None` before the first delivery.
fn expected_seq(m: i64, d_over_h: f64) -> Option<i64> {
    let by_send = m / R;
    let by_arrival = ((m + 1) as f64 - d_over_h + 1e-9).floor() as i64;
    let k = by_send.min(by_arrival.div_euclid(R));
    (k >= 0).then_some(k)
}

#[test]
fn constant_delay_on_a_ramp_is_exact() {
    // Delays below one step, not a multiple of the step, a multiple, and the 10 s bound.
    for d in [0.0, 0.005, 0.137, 0.5, 2.0, 10.0] {
        let mut inst = channel(&[("delay", d)], &[]);
        let n = 1500;
        let obs = run_ramp(&mut inst, 0.0, H, n);
        for (m, o) in obs.iter().enumerate() {
            assert_conservation(o);
            match expected_seq(m as i64, d / H) {
                None => {
                    assert!(!o.valid, "d = {d}: nothing can have arrived at {}", o.t);
                    assert_eq!((o.t_sent, o.x, o.n_delivered), (0.0, 0.0, 0));
                }
                Some(k) => {
                    assert!(o.valid);
                    let s = k as f64 * P;
                    assert!(
                        (o.t_sent - s).abs() < 1e-12,
                        "d = {d}, T = {}: t_sent {} != {s}",
                        o.t,
                        o.t_sent
                    );
                    // The lane carries the sender's input at the send instant (= the ramp value).
                    assert!(
                        (o.x - o.t_sent).abs() < 1e-12,
                        "d = {d}: out_x {} t_sent {}",
                        o.x,
                        o.t_sent
                    );
                    assert!((o.age - (o.t - o.t_sent)).abs() < 1e-12);
                    // The stated bound: delay <= age < delay + one step + one send period.
                    assert!(
                        o.age >= d - 1e-12 && o.age < d + H + P - 1e-12,
                        "d = {d}: age {}",
                        o.age
                    );
                    assert!(
                        o.age >= H - 1e-12,
                        "a packet is visible one step after it was sent at the earliest"
                    );
                    assert_eq!(
                        o.n_delivered as i64,
                        k + 1,
                        "every packet arrives, in order"
                    );
                    assert_eq!(o.n_out_of_order + o.n_lost, 0);
                }
            }
        }
        let last = obs.last().unwrap();
        eprintln!(
            "delay {d}: at T = {:.2}: t_sent {:.2}, age {:.3}, delivered {}, in flight {}",
            last.t, last.t_sent, last.age, last.n_delivered, last.n_in_flight
        );
    }
}

#[test]
fn long_communication_step_sends_each_due_instant_with_held_inputs() {
    // h = 0.05 s spans 2 or 3 send instants of 0.02 s. Each is stamped with its own send time and
    // carries the input of the step's start (the only value the sender knows). Units of 0.01 s.
    let d = 0.1;
    let h = 0.05;
    let mut inst = channel(&[("delay", d)], &[]);
    let obs = run_ramp(&mut inst, 0.0, h, 400);
    for (m, o) in obs.iter().enumerate() {
        assert_conservation(o);
        let t_end = 5 * (m as i64 + 1);
        // Sent in a step that started before T: 2k < T; arrived: 2k + 10 <= T.
        let k = ((t_end - 1) / 2).min((t_end - 10).div_euclid(2));
        if k < 0 {
            assert!(!o.valid);
            continue;
        }
        let s = 2 * k;
        let step_start = s / 5 * 5;
        assert!(
            (o.t_sent - s as f64 * 0.01).abs() < 1e-12,
            "T = {}: t_sent {}",
            o.t,
            o.t_sent
        );
        assert!(
            (o.x - step_start as f64 * 0.01).abs() < 1e-12,
            "T = {}: out_x {}",
            o.t,
            o.x
        );
        assert!(o.age >= d - 1e-12 && o.age < d + h + P);
        // 2.5 packets per step on average: sent = instants before T.
        assert_eq!(o.n_sent as i64, (t_end - 1) / 2 + 1);
    }
}

#[test]
fn start_time_other_than_zero_starts_the_send_grid_there() {
    let t0 = 100.0;
    let mut inst = channel_at(t0, &[("delay", 0.137)], &[]);
    assert_eq!(inst.get("t_sent"), t0);
    assert_eq!(inst.get("age"), 0.0);
    let obs = run_ramp(&mut inst, t0, H, 300);
    for (m, o) in obs.iter().enumerate() {
        match expected_seq(m as i64, 0.137 / H) {
            None => assert!(!o.valid && o.t_sent == t0 && (o.age - (o.t - t0)).abs() < 1e-9),
            Some(k) => {
                assert!((o.t_sent - (t0 + k as f64 * P)).abs() < 1e-9);
                assert!((o.x - o.t_sent).abs() < 1e-9);
            }
        }
    }
}

/// Nominal delay of the schedule used below, in units of H: 0 until 5 s, 2 s from 5 s, 0.51 s from 10 s
/// (by send time).
fn schedule_delay_units(send_units: i64) -> i64 {
    if send_units < 500 {
        0
    } else if send_units < 1000 {
        200
    } else {
        51
    }
}

#[test]
fn delay_schedule_steps_at_its_breakpoints() {
    let mut inst = channel(
        &[
            ("delay", 0.0),
            ("delay_step_time", 5.0),
            ("delay_after", 2.0),
            ("delay_step_time2", 10.0),
            ("delay_after2", 0.51),
        ],
        &[],
    );
    let n = 1500usize;
    let mut obs = Vec::new();
    for m in 0..n {
        let t = m as f64 * H;
        assert_eq!(inst.set("in_x", t), fmi2_export::Status::Ok);
        assert_eq!(inst.do_step(t, H), fmi2_export::Status::Ok);
        let o = observe(&mut inst, (m + 1) as f64 * H);
        let dn = inst.get("delay_nominal");
        obs.push((o, dn));
    }
    // Reference by brute force over every packet (units of H): packet k is sent at 2k, arrives at
    // 2k + D(2k); the receiver shows the newest arrived packet; a packet is out of order when a newer
    // one arrived strictly before it (no ties with these delays: arrivals 2k and 2k + 200 are even,
    // 2k + 51 odd, and the two even families never meet).
    let mut ooo_expected = 0;
    let packets: Vec<(i64, i64)> = (0..(n as i64) / 2)
        .map(|k| (k, 2 * k + schedule_delay_units(2 * k)))
        .collect();
    for &(k, a) in &packets {
        if packets
            .iter()
            .any(|&(j, aj)| j > k && aj < a && aj <= n as i64)
            && a <= n as i64
        {
            ooo_expected += 1;
        }
    }
    let mut prev_sent = f64::NEG_INFINITY;
    for (m, (o, dn)) in obs.iter().enumerate() {
        let t_units = m as i64 + 1;
        let newest = packets
            .iter()
            .filter(|&&(k, a)| 2 * k <= m as i64 && a <= t_units)
            .map(|&(k, _)| k)
            .max()
            .expect("packet 0 arrives at once");
        assert!(
            (o.t_sent - newest as f64 * P).abs() < 1e-12,
            "T = {}: t_sent {} expected {}",
            o.t,
            o.t_sent,
            newest as f64 * P
        );
        assert!((o.x - o.t_sent).abs() < 1e-12);
        assert!(o.t_sent >= prev_sent, "held t_sent must never go back");
        prev_sent = o.t_sent;
        assert_conservation(o);
        let expected_dn = schedule_delay_units(t_units) as f64 * H;
        assert!(
            (dn - expected_dn).abs() < 1e-12,
            "delay_nominal at {}: {dn}",
            o.t
        );
    }
    // Increase at 5 s: the last packet before it (4.98 s) is held until the first 2 s packet (sent at
    // 5.00) arrives at 7.00, so the age climbs to 2.02 s.
    let at = |t: f64| obs[(t / H).round() as usize - 1].0;
    assert!((at(6.99).t_sent - 4.98).abs() < 1e-12);
    assert!((at(6.99).age - 2.01).abs() < 1e-9);
    assert!((at(7.0).t_sent - 5.0).abs() < 1e-12);
    // Decrease at 10 s: the packet sent at 10.00 arrives at 10.51 and overtakes the 2 s packets sent
    // after 8.51 s; those 74 (8.52 .. 9.98 s) arrive later and are dropped as out of order.
    assert!((at(10.5).t_sent - 8.5).abs() < 1e-12);
    assert!((at(10.51).t_sent - 10.0).abs() < 1e-12);
    assert_eq!(ooo_expected, 74);
    let last = obs.last().unwrap().0;
    assert_eq!(last.n_out_of_order, ooo_expected);
    assert_eq!(last.n_lost, 0);
    eprintln!(
        "schedule: age at 6.99 s = {:.3}, out of order after the decrease = {}",
        at(6.99).age,
        last.n_out_of_order
    );
}
