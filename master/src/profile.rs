//! Opt-in timing of the FMI calls of the stepping loop (`--profile`, [`crate::Options::profile`]).
//!
//! It answers one question: how much of the loop's wall time is spent inside the FMUs, so that
//! the master's own cost (the loop's wall time minus this "floor") can be stated. The time inside
//! every `fmi2DoStep` (per instance), every `fmi2Get*` and `fmi2Set*` of the connections and every
//! read of the observers (stop conditions, landing report, recorder) is summed with
//! [`std::time::Instant`]. Only the steps are timed, not the initialization, because the summary's
//! `wall_time_s` covers the steps only.
//!
//! When the option is off there is no profile object at all: the instances test one `Option` per
//! call (a branch that is always predicted) and read no clock, so an unprofiled run costs what it
//! did before. A profiled run reads the clock twice per call (about 20-50 ns each); the
//! benchmark therefore takes the master's wall time from an unprofiled run and the floor from a
//! profiled one.

use std::time::{Duration, Instant};

/// What kind of FMI call is being timed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CallKind {
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2Get*` of the connected outputs.
    Get,
    /// `fmi2Set*` of the connected inputs.
    Set,
    /// `fmi2Get*` of the observers' variables.
    Observe,
}

/// The median time of an empty timed interval (two clock reads), the bias of every timed call.
fn clock_overhead() -> Duration {
    let mut d: Vec<Duration> = (0..1001)
        .map(|_| {
            let s = Instant::now();
            std::hint::black_box(());
            s.elapsed()
        })
        .collect();
    d.sort_unstable();
    d[d.len() / 2]
}

/// Accumulated time inside the FMI calls of each instance, by call kind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FmiProfile {
    /// Instance names, SSD order (the index of the other vectors).
    pub instances: Vec<String>,
    pub do_step: Vec<Duration>,
    pub get: Vec<Duration>,
    pub set: Vec<Duration>,
    pub observe: Vec<Duration>,
    /// Number of timed calls (all kinds).
    pub calls: u64,
    /// Number of timed calls of the floor's kinds (doStep, connection get and set).
    pub floor_calls: u64,
    /// The time an empty timed interval measures on this machine (the median of 1001 at the
    /// start of the run): every timed call includes it once, so a floor corrected for the
    /// instrumentation is `floor - floor_calls * clock_overhead`.
    pub clock_overhead: Duration,
}

impl FmiProfile {
    pub(crate) fn new(instances: Vec<String>) -> FmiProfile {
        let n = instances.len();
        FmiProfile {
            instances,
            do_step: vec![Duration::ZERO; n],
            get: vec![Duration::ZERO; n],
            set: vec![Duration::ZERO; n],
            observe: vec![Duration::ZERO; n],
            calls: 0,
            floor_calls: 0,
            clock_overhead: clock_overhead(),
        }
    }

    /// Run `f` (one FMI call, or one group of calls of one kind) and add its wall time.
    #[inline]
    pub(crate) fn time<R>(&mut self, c: usize, kind: CallKind, f: impl FnOnce() -> R) -> R {
        let start = Instant::now();
        let r = f();
        let d = start.elapsed();
        let slot = match kind {
            CallKind::DoStep => &mut self.do_step[c],
            CallKind::Get => &mut self.get[c],
            CallKind::Set => &mut self.set[c],
            CallKind::Observe => &mut self.observe[c],
        };
        *slot += d;
        self.calls += 1;
        self.floor_calls += u64::from(kind != CallKind::Observe);
        r
    }

    fn sum(v: &[Duration]) -> f64 {
        v.iter().map(Duration::as_secs_f64).sum()
    }

    /// The floor as the benchmark defines it: every `fmi2DoStep` and every get and set of the
    /// connections, s (the observers' reads are reported apart: they depend on what is observed).
    pub fn floor(&self) -> f64 {
        Self::sum(&self.do_step) + Self::sum(&self.get) + Self::sum(&self.set)
    }

    /// Time in the observers' reads, s.
    pub fn observe_total(&self) -> f64 {
        Self::sum(&self.observe)
    }

    pub fn to_json(&self) -> serde_json::Value {
        let per = |v: &[Duration]| {
            let m: serde_json::Map<String, serde_json::Value> = self
                .instances
                .iter()
                .zip(v)
                .map(|(n, d)| (n.clone(), serde_json::json!(d.as_secs_f64())))
                .collect();
            serde_json::Value::Object(m)
        };
        serde_json::json!({
            "do_step_s": per(&self.do_step),
            "get_s": per(&self.get),
            "set_s": per(&self.set),
            "observer_get_s": per(&self.observe),
            "do_step_total_s": Self::sum(&self.do_step),
            "get_total_s": Self::sum(&self.get),
            "set_total_s": Self::sum(&self.set),
            "observer_get_total_s": self.observe_total(),
            "floor_s": self.floor(),
            "calls": self.calls,
            "floor_calls": self.floor_calls,
            "clock_overhead_per_call_s": self.clock_overhead.as_secs_f64(),
        })
    }
}
