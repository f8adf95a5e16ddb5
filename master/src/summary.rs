//! The end-of-run summary: a generic part (stop reason, steps, wall time, speed) and the domain
//! reports. Printed by the CLI and written as JSON with `--summary-json`.

use std::fmt;
use std::path::PathBuf;

use crate::domain::DomainReport;
use crate::options::OrderSource;
use crate::profile::FmiProfile;

/// Why the run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StopReason {
    /// The stop time was reached.
    StopTime,
    /// One or more `--stop-when` conditions held after a step.
    Condition,
    /// The run was stopped early by its user ([`crate::Simulation::stop_early`], such as the CLI's
    /// `--timeout`); the text says why.
    Interrupted(String),
    /// An FMU ended the simulation: its `fmi2DoStep` returned `fmi2Discard` with
    /// `fmi2Terminated = true` (FMI 2.0 section 4.2.3), as FMPy ends a run then.
    Terminated(Ended),
}

/// The FMU that ended a run, when and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Ended {
    pub instance: String,
    /// Its `fmi2LastSuccessfulTime`, s.
    pub time: f64,
    /// What it logged with the Discard (empty when nothing).
    pub why: String,
}

/// A stop condition that fired.
#[derive(Debug, Clone, PartialEq)]
pub struct Fired {
    pub condition: String,
    pub time: f64,
    pub step: u64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub system: String,
    /// The algorithm's name (`gauss-seidel`, `jacobi`).
    pub algorithm: String,
    /// The Gauss-Seidel order, instance names (Jacobi uses it for the initial propagation only).
    pub order: Vec<String>,
    /// Where the order comes from.
    pub order_source: OrderSource,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    /// Simulation time at the end of the run, s.
    pub end_time: f64,
    pub steps: u64,
    pub stop_reason: StopReason,
    pub fired: Vec<Fired>,
    pub events_applied: usize,
    /// Wall time of instantiation and initialization, s.
    pub init_wall_time: f64,
    /// Wall time of the stepping loop (with recording), s.
    pub wall_time: f64,
    /// Communication steps per wall-clock second.
    pub steps_per_second: f64,
    /// Simulated time per wall-clock time.
    pub real_time_factor: f64,
    pub rows_written: usize,
    pub output_file: Option<PathBuf>,
    pub domain: Vec<DomainReport>,
    /// The time inside the FMI calls of the steps (`--profile` only).
    pub fmi_profile: Option<FmiProfile>,
}

/// Compact number formatting for people (`42.37`, `1.2e-9`, `7964`).
/// A number for a message, exact and short: Rust's `Display` ("0", "0.01", "-0.1") unless it is
/// longer than 24 characters (1e-300 written out has 300 digits), then the shortest round-trip
/// form with an exponent (`Debug`: "1e-300", "1e300").
pub fn fmt_exact(x: f64) -> String {
    let d = format!("{x}");
    if d.len() <= 24 { d } else { format!("{x:?}") }
}

pub fn fmt_g(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let a = x.abs();
    if (1e-4..1e7).contains(&a) {
        // About six significant digits.
        let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{x:.4e}")
    }
}

fn num(x: f64) -> serde_json::Value {
    serde_json::Number::from_f64(x)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null)
}

impl Summary {
    /// A domain value by report name and key.
    pub fn domain_value(&self, report: &str, key: &str) -> Option<&crate::domain::ReportValue> {
        self.domain
            .iter()
            .find(|r| r.name == report)
            .and_then(|r| r.get(key))
    }

    /// Machine-readable form (`--summary-json`).
    pub fn to_json(&self) -> serde_json::Value {
        let mut domain = serde_json::Map::new();
        for r in &self.domain {
            let mut m = serde_json::Map::new();
            for e in &r.entries {
                m.insert(e.key.clone(), e.value.to_json());
            }
            domain.insert(r.name.clone(), serde_json::Value::Object(m));
        }
        let interrupted = match &self.stop_reason {
            StopReason::Interrupted(why) => Some(why.clone()),
            _ => None,
        };
        let terminated = match &self.stop_reason {
            StopReason::Terminated(e) => Some(serde_json::json!({
                "instance": e.instance, "time": num(e.time), "message": e.why
            })),
            _ => None,
        };
        let mut v = serde_json::json!({
            "system": self.system,
            "algorithm": self.algorithm,
            "order": self.order,
            "order_source": self.order_source.as_str(),
            "start_time": num(self.start_time),
            "stop_time": num(self.stop_time),
            "step_size": num(self.step_size),
            "end_time": num(self.end_time),
            "steps": self.steps,
            "stop_reason": match self.stop_reason {
                StopReason::StopTime => "stop_time",
                StopReason::Condition => "condition",
                StopReason::Interrupted(_) => "interrupted",
                StopReason::Terminated(_) => "terminated",
            },
            "interrupted": interrupted,
            "terminated": terminated,
            "fired": self.fired.iter().map(|f| serde_json::json!({
                "condition": f.condition, "time": num(f.time), "step": f.step
            })).collect::<Vec<_>>(),
            "events_applied": self.events_applied,
            "init_wall_time_s": num(self.init_wall_time),
            "wall_time_s": num(self.wall_time),
            "steps_per_s": num(self.steps_per_second),
            "real_time_factor": num(self.real_time_factor),
            "rows_written": self.rows_written,
            "output_file": self.output_file.as_ref().map(|p| p.display().to_string()),
            "domain": domain,
        });
        // Only with --profile, so that the JSON of an ordinary run is unchanged.
        if let (Some(p), Some(m)) = (&self.fmi_profile, v.as_object_mut()) {
            m.insert("fmi_profile".to_string(), p.to_json());
        }
        v
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "system            {}", self.system)?;
        writeln!(
            f,
            "algorithm         {}, step {} s, t = {} .. {} s",
            self.algorithm,
            fmt_g(self.step_size),
            fmt_g(self.start_time),
            fmt_g(self.stop_time)
        )?;
        writeln!(
            f,
            "order             {} ({}{})",
            self.order.join(" -> "),
            self.order_source.describe(),
            if self.algorithm == "jacobi" {
                "; Jacobi uses it for the initial propagation only"
            } else {
                ""
            }
        )?;
        match &self.stop_reason {
            StopReason::StopTime => writeln!(
                f,
                "stop reason       stop time {} s reached",
                fmt_g(self.end_time)
            )?,
            StopReason::Condition => {
                for c in &self.fired {
                    writeln!(
                        f,
                        "stop reason       '{}' at t = {} s (step {})",
                        c.condition,
                        fmt_g(c.time),
                        c.step
                    )?;
                }
            }
            StopReason::Interrupted(why) => writeln!(
                f,
                "stop reason       interrupted at t = {} s: {why}",
                fmt_g(self.end_time)
            )?,
            StopReason::Terminated(e) => writeln!(
                f,
                "stop reason       instance '{}' ended the simulation at t = {} s{}",
                e.instance,
                fmt_g(e.time),
                if e.why.is_empty() {
                    String::new()
                } else {
                    format!(": {}", e.why)
                }
            )?,
        }
        writeln!(f, "steps             {}", self.steps)?;
        if self.events_applied > 0 {
            writeln!(f, "scenario events   {}", self.events_applied)?;
        }
        writeln!(
            f,
            "wall time         {} s (initialization {} s)",
            fmt_g(self.wall_time),
            fmt_g(self.init_wall_time)
        )?;
        writeln!(
            f,
            "steps/s           {}",
            fmt_g(self.steps_per_second.round())
        )?;
        writeln!(f, "real-time factor  {}", fmt_g(self.real_time_factor))?;
        if let Some(p) = &self.fmi_profile {
            let floor = p.floor();
            writeln!(
                f,
                "inside FMI calls  {} s of the steps' {} s ({}%; doStep, connection get/set), observer reads {} s",
                fmt_g(floor),
                fmt_g(self.wall_time),
                fmt_g(if self.wall_time > 0.0 {
                    100.0 * floor / self.wall_time
                } else {
                    0.0
                }),
                fmt_g(p.observe_total())
            )?;
            for (i, name) in p.instances.iter().enumerate() {
                writeln!(
                    f,
                    "  {:<16} doStep {} s, get {} s, set {} s",
                    name,
                    fmt_g(p.do_step[i].as_secs_f64()),
                    fmt_g(p.get[i].as_secs_f64()),
                    fmt_g(p.set[i].as_secs_f64())
                )?;
            }
        }
        if let Some(p) = &self.output_file {
            writeln!(
                f,
                "output            {} ({} rows)",
                p.display(),
                self.rows_written
            )?;
        }
        for r in &self.domain {
            writeln!(f, "{}:", r.name)?;
            for e in &r.entries {
                let unit = if e.unit.is_empty() || e.unit == "1" {
                    String::new()
                } else {
                    format!(" {}", e.unit)
                };
                writeln!(f, "  {:<22} {}{}   ({})", e.key, e.value, unit, e.source)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmt_g_is_compact() {
        assert_eq!(fmt_g(42.37), "42.37");
        assert_eq!(fmt_g(0.0), "0");
        assert_eq!(fmt_g(7964.0), "7964");
        assert_eq!(fmt_g(1.2e-9), "1.2000e-9");
        assert_eq!(fmt_g(-0.5), "-0.5");
        assert_eq!(fmt_g(911.078717), "911.079");
        assert_eq!(fmt_g(0.000553), "0.000553");
    }
}
