//! Jitter: per-packet delay statistics against the parameters, no arrival before the send time, and
//! reordering (jitter larger than the send period) with out-of-order drops.

mod common;
use common::*;

use fmi2_export::Status;

const H: f64 = 0.01;

/// For a channel whose packets never overtake each other (send period > the jitter spread), step
/// until `n_packets` were delivered; return each packet's exact delay (arrival - send, white-box) and
/// its latency as observed at communication points (first point showing it minus its send time).
fn per_packet_delays(
    inst: &mut fmi2_export::Instance<channel_fmu::Channel>,
    n_packets: usize,
) -> (Vec<f64>, Vec<f64>) {
    let (mut exact, mut observed) = (Vec::new(), Vec::new());
    let mut delivered = 0;
    let mut m = 0u64;
    while exact.len() < n_packets {
        let t = m as f64 * H;
        assert_eq!(inst.do_step(t, H), Status::Ok);
        m += 1;
        let o = observe(inst, m as f64 * H);
        assert_conservation(&o);
        if o.n_delivered > delivered {
            assert_eq!(
                o.n_delivered,
                delivered + 1,
                "one packet at a time at this send period"
            );
            delivered = o.n_delivered;
            let held = inst.model().link.held.expect("delivered");
            assert!(
                held.t_arrival >= held.t_sent,
                "packet arrived before it was sent"
            );
            // Visible at the first communication point at or after its arrival (times within the
            // comparison tolerance are the same instant) and after its send time.
            let tol = channel_fmu::time_tolerance(o.t);
            assert!(
                held.t_arrival <= o.t + tol,
                "shown before it arrived: {held:?} at {}",
                o.t
            );
            let prev = o.t - H;
            assert!(
                held.t_arrival > prev + tol || held.t_sent >= prev - tol,
                "shown later than the first point after its arrival: {held:?} at {}",
                o.t
            );
            exact.push(held.t_arrival - held.t_sent);
            observed.push(o.age);
        }
    }
    assert_eq!(inst.get_int("n_out_of_order"), 0);
    (exact, observed)
}

#[test]
fn uniform_jitter_statistics_match_the_parameters() {
    // Reference scenario R10: 0.5 s +- 0.1 s uniform. Packets 0.5 s apart cannot overtake.
    let (d, w, n) = (0.5, 0.1, 3000);
    let mut inst = channel(
        &[("delay", d), ("jitter", w), ("send_period", 0.5)],
        &[("seed", 7)],
    );
    let (exact, observed) = per_packet_delays(&mut inst, n);
    let (mean, std) = mean_std(&exact);
    let (lo, hi) = exact
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let sigma = w / 3f64.sqrt();
    eprintln!(
        "uniform: mean {mean:.5} std {std:.5} (expected {d}, {sigma:.5}), range [{lo:.4}, {hi:.4}]"
    );
    // 4 standard errors: mean sigma/sqrt(n) = 0.00105; std sigma*sqrt(0.8/(4n)) = 0.00047 (uniform
    // kurtosis 1.8).
    assert!((mean - d).abs() < 4.0 * sigma / (n as f64).sqrt());
    assert!((std - sigma).abs() < 4.0 * sigma * (0.8 / (4.0 * n as f64)).sqrt());
    assert!(lo >= d - w && hi <= d + w);
    // The support is covered: P(no sample within 0.005 of an edge) = 0.975^3000 = 1e-33.
    assert!(lo < d - w + 0.005 && hi > d + w - 0.005);
    // Observed at communication points: late by U[0, h) on top, so mean + h/2, std grows by h^2/12.
    let (omean, ostd) = mean_std(&observed);
    let osigma = (sigma * sigma + H * H / 12.0).sqrt();
    eprintln!("uniform observed age at delivery: mean {omean:.5} std {ostd:.5}");
    assert!((omean - (d + H / 2.0)).abs() < 4.0 * osigma / (n as f64).sqrt());
    assert!(
        observed
            .iter()
            .zip(&exact)
            .all(|(o, e)| *o >= e - 1e-9 && *o < e + H + 1e-9)
    );
}

#[test]
fn gaussian_jitter_statistics_match_the_parameters() {
    let (d, sigma, n) = (0.5, 0.05, 3000);
    let mut inst = channel(
        &[("delay", d), ("jitter", sigma), ("send_period", 0.5)],
        &[("jitter_model", 1), ("seed", 3)],
    );
    let (exact, _) = per_packet_delays(&mut inst, n);
    let (mean, std) = mean_std(&exact);
    let within_1sigma = exact.iter().filter(|&&x| (x - d).abs() < sigma).count() as f64 / n as f64;
    eprintln!(
        "gaussian: mean {mean:.5} std {std:.5} (expected {d}, {sigma}), within 1 sigma {within_1sigma:.4}"
    );
    // 4 standard errors: mean sigma/sqrt(n) = 0.00091; std sigma/sqrt(2n) = 0.00065; the 1-sigma
    // fraction 0.6827 binomial 0.0085. (Truncation at 4 sigma changes the std by 1e-3 relative.)
    assert!((mean - d).abs() < 4.0 * sigma / (n as f64).sqrt());
    assert!((std - sigma).abs() < 4.0 * sigma / (2.0 * n as f64).sqrt());
    assert!((within_1sigma - 0.682_689).abs() < 4.0 * (0.6827 * 0.3173 / n as f64).sqrt());
    assert!(
        exact.iter().all(|&x| (x - d).abs() <= 4.0 * sigma + 1e-12),
        "truncated at 4 sigma"
    );
}

#[test]
fn jitter_never_makes_a_packet_arrive_before_it_was_sent() {
    // Zero nominal delay with sigma = 0.05 s: about half the draws are negative and are clipped to 0.
    let n = 2000;
    let mut inst = channel(
        &[("delay", 0.0), ("jitter", 0.05), ("send_period", 0.5)],
        &[("jitter_model", 1), ("seed", 5)],
    );
    let (exact, observed) = per_packet_delays(&mut inst, n);
    let zeros = exact.iter().filter(|&&x| x == 0.0).count() as f64 / n as f64;
    let min_age = observed.iter().cloned().fold(f64::MAX, f64::min);
    eprintln!("clipped fraction {zeros:.4}, smallest age at delivery {min_age}");
    assert!(exact.iter().all(|&x| x >= 0.0));
    // Binomial(0.5) standard error 0.0112; 4 sigma.
    assert!((zeros - 0.5).abs() < 0.045);
    // A clipped packet is sent at a step's start and is shown one step later, never earlier.
    assert!((min_age - H).abs() < 1e-9);
    // Mean of max(0, N(0, sigma)) = sigma/sqrt(2 pi) = 0.019947; its std 0.02921 -> 4 SE 0.0026.
    let (mean, _) = mean_std(&exact);
    assert!(
        (mean - 0.05 / (2.0 * std::f64::consts::PI).sqrt()).abs()
            < 4.0 * 0.02921 / (n as f64).sqrt()
    );
}

/// P(a packet is overtaken) for uniform jitter on [-w, w] and send period p, no loss: packet 0 with
/// jitter x is dropped unless every later packet m (jitter J_m, sent m p later) arrives after it,
/// i.e. J_m > x - m p. Midpoint rule over x.
fn overtaken_probability(w: f64, p: f64) -> f64 {
    let n = 200_000;
    let mut kept = 0.0;
    for i in 0..n {
        let x = -w + (i as f64 + 0.5) * 2.0 * w / n as f64;
        let mut prod = 1.0;
        let mut m = 1;
        while x - m as f64 * p > -w {
            prod *= ((w - (x - m as f64 * p)) / (2.0 * w)).clamp(0.0, 1.0);
            m += 1;
        }
        kept += prod;
    }
    1.0 - kept / n as f64
}

#[test]
fn reordering_drops_older_packets_and_counts_them() {
    // 0.5 s +- 0.1 s at 50 Hz: the jitter spread (0.2 s) is 10 send periods, packets overtake often.
    let (w, p) = (0.1, 0.02);
    let mut inst = channel(
        &[("delay", 0.5), ("jitter", w), ("send_period", p)],
        &[("seed", 11)],
    );
    let steps = 50_000; // 1000 s, 50 000 packets
    let h = p;
    let batch = 1000; // steps per batch (20 s)
    let (mut batch_fracs, mut prev) = (Vec::new(), (0, 0));
    let mut prev_t_sent = f64::NEG_INFINITY;
    let mut last = None;
    for m in 0..steps {
        let t = m as f64 * h;
        assert_eq!(inst.set("in_x", t), Status::Ok);
        assert_eq!(inst.do_step(t, h), Status::Ok);
        let o = observe(&mut inst, (m + 1) as f64 * h);
        assert_conservation(&o);
        if o.valid {
            assert!(o.t_sent >= prev_t_sent, "held t_sent went back at {}", o.t);
            assert!(
                (o.x - o.t_sent).abs() < 1e-9,
                "lanes belong to the held packet"
            );
            prev_t_sent = o.t_sent;
        }
        if (m + 1) % batch == 0 {
            // Fraction of the packets that reached the receiver in this batch that were out of order.
            let arrived = (o.n_delivered + o.n_out_of_order) - (prev.0 + prev.1);
            batch_fracs.push((o.n_out_of_order - prev.1) as f64 / arrived as f64);
            prev = (o.n_delivered, o.n_out_of_order);
        }
        last = Some(o);
    }
    let o = last.unwrap();
    let frac = o.n_out_of_order as f64 / (o.n_delivered + o.n_out_of_order) as f64;
    let expected = overtaken_probability(w, p);
    // Standard error from batch means (drops of neighbours are correlated, so not binomial).
    let (_, bstd) = mean_std(&batch_fracs);
    let se = bstd / (batch_fracs.len() as f64).sqrt();
    eprintln!(
        "reordering: out of order {frac:.4} of arrivals (expected {expected:.4}, SE {se:.4}), n = {}",
        o.n_out_of_order
    );
    assert!(se < 0.005, "batch standard error {se} unexpectedly large");
    assert!((frac - expected).abs() < 4.0 * se);
    assert_eq!(o.n_lost + o.n_overflow, 0);
}
