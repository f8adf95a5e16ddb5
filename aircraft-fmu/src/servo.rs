//! The elevator servo: an optional actuator model between the autopilot's elevator command and the
//! deflection the airframe sees (off by default: the elevator follows the command at each tick).
//!
//! A hobby or light-UAV digital servo is a position loop with a bandwidth of roughly 5-15 Hz and a
//! no-load speed of about 0.1 s per 60 deg (10 rad/s), slower under load; JSBSim models such surfaces
//! as a lag filter followed by a rate limit (`FGActuator`: `<lag>` and `<rate_limit>`). This module
//! does the same at the autopilot's sample rate: over one tick of length `T` the servo position
//! follows a held command `u` as the exact discretisation of the first-order lag `tau`, `d <- d +
//! (u - d)(1 - e^{-T/tau})`, and then moves by at most `rate T` ([`step`]). The airframe is held
//! over the tick at the mean of the positions at its start and end ([`held`]; exact for the
//! rate-limited ramp, and within 0.5 % of the command step of the lag's exact mean at `T/tau` =
//! 0.25), so the servo's lag is `tau` and not `tau - T/2`. `tau = 0` and `rate = 0` switch the two
//! parts off, and with both off the airframe sees the command itself.

/// The servo position after one tick of length `period` (s) from `prev` towards the command `cmd` (rad),
/// with the lag `tau` (s, 0: none) and the rate limit `rate` (rad/s, 0: none).
pub fn step(prev: f64, cmd: f64, period: f64, tau: f64, rate: f64) -> f64 {
    let mut d = cmd;
    if tau > 0.0 {
        d = prev + (cmd - prev) * -(-period / tau).exp_m1();
    }
    if rate > 0.0 {
        let max = rate * period;
        d = prev + (d - prev).clamp(-max, max);
    }
    d
}

/// The deflection the airframe is held at over a tick that moves the servo from `start` to `end`;
/// `on` is false when the servo is off (the command `end` itself).
pub fn held(start: f64, end: f64, on: bool) -> f64 {
    if on { 0.5 * (start + end) } else { end }
}

#[cfg(test)]
mod tests {
    use super::{held, step};

    #[test]
    fn off_follows_the_command() {
        assert_eq!(step(0.1, -0.2, 0.005, 0.0, 0.0), -0.2);
    }

    #[test]
    fn the_lag_reaches_63_percent_after_one_time_constant_at_any_tick() {
        for n in [1, 4, 20] {
            let (tau, t) = (0.02, 0.02 / n as f64);
            let mut d = 0.0;
            for _ in 0..n {
                d = step(d, 1.0, t, tau, 0.0);
            }
            assert!((d - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "{n}: {d}");
        }
    }

    #[test]
    fn the_held_deflection_is_the_ticks_mean() {
        // Off: the command. On: the mean of the lag's ends, within 0.5 % of the step u - d0 (here 1)
        // of the exact mean of u + (d0 - u) e^{-t/tau} over the tick at T/tau = 0.25.
        assert_eq!(held(0.1, -0.2, false), -0.2);
        let (tau, t) = (0.02, 0.005);
        let end = step(0.0, 1.0, t, tau, 0.0);
        let exact = 1.0 - tau / t * -(-t / tau).exp_m1();
        let mean = held(0.0, end, true);
        assert!((mean - exact).abs() < 0.005, "{mean} {exact}");
        // Holding the end instead would be off by far more (the half-tick lead).
        assert!((end - exact).abs() > 0.1, "{end} {exact}");
    }

    #[test]
    fn the_rate_limit_bounds_each_tick() {
        // 10 rad/s over 5 ms: 0.05 rad per tick, in both directions; a small step passes whole.
        assert!((step(0.0, 0.5, 0.005, 0.0, 10.0) - 0.05).abs() < 1e-15);
        assert!((step(0.0, -0.5, 0.005, 0.0, 10.0) + 0.05).abs() < 1e-15);
        assert_eq!(step(0.0, 0.01, 0.005, 0.0, 10.0), 0.01);
        // Lag first, then the limit.
        let lagged = 0.5 * -(-0.25f64).exp_m1();
        assert!(lagged > 0.05);
        assert!((step(0.0, 0.5, 0.005, 0.02, 10.0) - 0.05).abs() < 1e-15);
        assert!((step(0.0, 0.1, 0.005, 0.02, 10.0) - 0.1 * -(-0.25f64).exp_m1()).abs() < 1e-15);
    }
}
