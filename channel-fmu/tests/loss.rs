//! Loss: Bernoulli rate, Gilbert-Elliott burst lengths, blackout windows and the link-up flag.

mod common;
use common::*;

use fmi2_export::Status;

const H: f64 = 0.01;

/// With send period = step and zero delay every step sends exactly one packet; return, per packet,
/// whether it was lost (the step's increment of n_lost).
fn loss_sequence(inst: &mut fmi2_export::Instance<channel_fmu::Channel>, n: usize) -> Vec<bool> {
    let mut lost = Vec::with_capacity(n);
    let mut prev = 0;
    for m in 0..n {
        let t = m as f64 * H;
        assert_eq!(inst.do_step(t, H), Status::Ok);
        let o = observe(inst, (m + 1) as f64 * H);
        assert_conservation(&o);
        assert_eq!(o.n_sent as usize, m + 1);
        assert!(o.n_lost - prev <= 1);
        lost.push(o.n_lost > prev);
        prev = o.n_lost;
    }
    lost
}

/// Lengths of the runs of `true`.
fn runs(x: &[bool], value: bool) -> Vec<usize> {
    let mut out = Vec::new();
    let mut len = 0;
    for &b in x {
        if b == value {
            len += 1;
        } else if len > 0 {
            out.push(len);
            len = 0;
        }
    }
    if len > 0 {
        out.push(len);
    }
    out
}

#[test]
fn bernoulli_loss_rate_matches_the_parameter() {
    for (loss, seed) in [(0.1, 1), (0.3, 2)] {
        let n = 20_000;
        let mut inst = channel(&[("loss", loss), ("send_period", H)], &[("seed", seed)]);
        let seq = loss_sequence(&mut inst, n);
        let rate = seq.iter().filter(|&&b| b).count() as f64 / n as f64;
        let tol = 4.0 * (loss * (1.0 - loss) / n as f64).sqrt();
        // Independent losses: loss runs are geometric with mean 1/(1 - loss).
        let bursts = runs(&seq, true);
        let mean_burst = bursts.iter().sum::<usize>() as f64 / bursts.len() as f64;
        let burst_sd = loss.sqrt() / (1.0 - loss);
        eprintln!(
            "bernoulli {loss}: rate {rate:.4} (4 sigma {tol:.4}), mean loss run {mean_burst:.3}"
        );
        assert!((rate - loss).abs() < tol, "loss rate {rate} vs {loss}");
        assert!(
            (mean_burst - 1.0 / (1.0 - loss)).abs() < 4.0 * burst_sd / (bursts.len() as f64).sqrt()
        );
        // Lost packets never reach the receiver: delivered = sent - lost.
        assert_eq!(
            inst.get_int("n_delivered"),
            inst.get_int("n_sent") - inst.get_int("n_lost")
        );
    }
}

#[test]
fn gilbert_elliott_bursts_have_mean_length_one_over_p_bg() {
    let (p_gb, p_bg) = (0.05, 0.25);
    let n = 40_000;
    let mut inst = channel(
        &[
            ("send_period", H),
            ("p_gb", p_gb),
            ("p_bg", p_bg),
            ("loss_good", 0.0),
            ("loss_bad", 1.0),
        ],
        &[("loss_model", 1), ("seed", 4)],
    );
    let seq = loss_sequence(&mut inst, n);
    let bursts = runs(&seq, true);
    let nb = bursts.len() as f64;
    let mean_burst = bursts.iter().sum::<usize>() as f64 / nb;
    let ones = bursts.iter().filter(|&&l| l == 1).count() as f64 / nb;
    let gaps = runs(&seq, false);
    let mean_gap = gaps.iter().sum::<usize>() as f64 / gaps.len() as f64;
    let rate = seq.iter().filter(|&&b| b).count() as f64 / n as f64;
    eprintln!(
        "gilbert-elliott: {} bursts, mean {mean_burst:.3} (1/p_bg = {}), P(len 1) {ones:.3}, mean gap {mean_gap:.2} (1/p_gb = {}), loss rate {rate:.4}",
        bursts.len(),
        1.0 / p_bg,
        1.0 / p_gb
    );
    // Burst lengths are geometric(p_bg): sd sqrt(1 - p_bg)/p_bg = 3.46; 4 standard errors.
    let sd = (1.0 - p_bg).sqrt() / p_bg;
    assert!((mean_burst - 1.0 / p_bg).abs() < 4.0 * sd / nb.sqrt());
    assert!((ones - p_bg).abs() < 4.0 * (p_bg * (1.0 - p_bg) / nb).sqrt());
    let sd_gap = (1.0 - p_gb).sqrt() / p_gb;
    assert!((mean_gap - 1.0 / p_gb).abs() < 4.0 * sd_gap / (gaps.len() as f64).sqrt());
    // Long-run rate p_gb/(p_gb + p_bg) = 1/6; Markov-chain variance pi_g pi_b (1+l)/(1-l)/n with
    // l = 1 - p_gb - p_bg = 0.7: sigma 0.0044.
    let pi_b = p_gb / (p_gb + p_bg);
    let l = 1.0 - p_gb - p_bg;
    let sigma = (pi_b * (1.0 - pi_b) * (1.0 + l) / (1.0 - l) / n as f64).sqrt();
    assert!((rate - pi_b).abs() < 4.0 * sigma);
    // Bursts are what distinguishes it from Bernoulli at the same rate (mean run 1.2 there).
    assert!(mean_burst > 3.0);
}

#[test]
fn blackout_windows_deliver_nothing_and_drop_the_link() {
    // 0.3 s delay at 100 Hz sends; window 1 [5.005, 7.005) s, window 2 [12.005, 12.505) s. A packet is
    // lost when its flight [sent, arrival] touches a window: window 1 loses the packets sent 4.71 ..
    // 7.00 s (230), window 2 those sent 11.71 .. 12.50 s (80).
    let mut inst = channel(
        &[
            ("delay", 0.3),
            ("send_period", H),
            ("blackout_start", 5.005),
            ("blackout_duration", 2.0),
            ("blackout_start2", 12.005),
            ("blackout_duration2", 0.5),
            ("link_timeout", 0.5),
        ],
        &[],
    );
    let obs = run_ramp(&mut inst, 0.0, H, 1500);
    let at = |t: f64| obs[(t / H).round() as usize - 1];
    // Expected losses by brute force over the send grid (units of 0.01 s, window edges at .5).
    let hit = |k: i64, start: f64, end: f64| (k as f64) < end && (k + 30) as f64 >= start;
    let expected_lost = (0..1500)
        .filter(|&k| hit(k, 500.5, 700.5) || hit(k, 1200.5, 1250.5))
        .count() as i32;
    assert_eq!(expected_lost, 310);
    assert_eq!(obs.last().unwrap().n_lost, expected_lost);
    // Up before, the last packet before the window (sent 4.70 s) arrives at 5.00 s.
    assert!(at(4.99).link_up && at(5.0).link_up);
    assert!((at(5.0).t_sent - 4.7).abs() < 1e-12);
    // Nothing delivered from 5.00 s until the first packet sent after the window (7.01 s) arrives at
    // 7.31 s; link down during the window and after it until that arrival (timeout 0.5 s).
    let frozen = at(5.0);
    for o in obs.iter().filter(|o| o.t > 5.0 + 1e-9 && o.t < 7.31 - 1e-9) {
        assert_eq!(
            o.n_delivered, frozen.n_delivered,
            "delivery at {} during the blackout",
            o.t
        );
        assert_eq!(o.t_sent, frozen.t_sent);
        assert!(!o.link_up, "link_up at {}", o.t);
        assert!((o.age - (o.t - 4.7)).abs() < 1e-9, "age keeps growing");
    }
    assert!(at(7.31).link_up);
    assert!((at(7.31).t_sent - 7.01).abs() < 1e-12);
    assert!((at(7.31).x - 7.01).abs() < 1e-12);
    // Window 2: shorter than the delay + timeout. Last packet before it sent 11.70 s arrives 12.00 s;
    // link_up is false while the window is active although the timeout has not expired.
    assert!(at(12.0).link_up);
    for o in obs.iter().filter(|o| o.t > 12.005 && o.t < 12.505) {
        assert!(!o.link_up, "blackout active at {}", o.t);
    }
    // When window 2 ends (12.505 s) the timeout has expired too (last arrival 12.00 s + 0.5 s <
    // 12.51 s), so the link comes back with the next arrival: sent 12.51 s, arrives 12.81 s.
    assert!(!at(12.51).link_up);
    assert!(at(12.81).link_up);
    assert!((at(12.81).t_sent - 12.51).abs() < 1e-12);
    for o in &obs {
        assert_conservation(o);
    }
    eprintln!(
        "blackout: lost {} packets, link down {:.2} s in window 1",
        expected_lost,
        7.31 - 5.01
    );
}
