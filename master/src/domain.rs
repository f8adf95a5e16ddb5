//! Pluggable domain summaries: an observer watches some variables after every step and reports
//! key/value lines at the end. The built-in one is the landing summary ([`crate::landing`]); a
//! library user can add others with [`crate::Simulation::add_observer`].

use std::fmt;

use crate::system::VarRef;

/// One reported value.
#[derive(Debug, Clone, PartialEq)]
pub enum ReportValue {
    Bool(bool),
    Int(i64),
    Real(f64),
    Text(String),
}

impl ReportValue {
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            ReportValue::Bool(b) => Some(if *b { 1.0 } else { 0.0 }),
            ReportValue::Int(i) => Some(*i as f64),
            ReportValue::Real(x) => Some(*x),
            ReportValue::Text(_) => None,
        }
    }

    pub fn to_json(&self) -> serde_json::Value {
        match self {
            ReportValue::Bool(b) => (*b).into(),
            ReportValue::Int(i) => (*i).into(),
            // Non-finite numbers have no JSON form: null.
            ReportValue::Real(x) => serde_json::Number::from_f64(*x)
                .map(serde_json::Value::Number)
                .unwrap_or(serde_json::Value::Null),
            ReportValue::Text(s) => s.clone().into(),
        }
    }
}

impl fmt::Display for ReportValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportValue::Bool(b) => f.write_str(if *b { "yes" } else { "no" }),
            ReportValue::Int(i) => write!(f, "{i}"),
            ReportValue::Real(x) => write!(f, "{}", crate::summary::fmt_g(*x)),
            ReportValue::Text(s) => f.write_str(s),
        }
    }
}

/// One line of a domain report.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportEntry {
    /// Machine key (`landing_time`).
    pub key: String,
    pub value: ReportValue,
    /// Unit for display ("s", "m", "" if none).
    pub unit: String,
    /// Where the value comes from (`ugv.t_td`), for display.
    pub source: String,
}

/// The report of one domain observer.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DomainReport {
    pub name: String,
    pub entries: Vec<ReportEntry>,
}

impl DomainReport {
    pub fn get(&self, key: &str) -> Option<&ReportValue> {
        self.entries.iter().find(|e| e.key == key).map(|e| &e.value)
    }

    pub fn push(&mut self, key: &str, value: ReportValue, unit: &str, source: &str) {
        self.entries.push(ReportEntry {
            key: key.to_string(),
            value,
            unit: unit.to_string(),
            source: source.to_string(),
        });
    }
}

/// A domain observer. The engine reads [`DomainObserver::variables`] after every step (numeric
/// values: Boolean as 0/1) and calls [`DomainObserver::observe`] with them in the same order, and
/// reads [`DomainObserver::final_variables`] once when the run is finished.
pub trait DomainObserver {
    fn name(&self) -> &str;
    /// Variables to watch after every step.
    fn variables(&self) -> Vec<VarRef>;
    /// Called after every step with the end time of the step and the values of `variables()`.
    fn observe(&mut self, t: f64, values: &[f64]);
    /// Variables of which only the value at the end of the run matters (latched results, counters):
    /// read once, by [`crate::Simulation::finish`] before the instances terminate, instead of
    /// after every step (each read is an FMI call per instance and type). Default: none.
    fn final_variables(&self) -> Vec<VarRef> {
        Vec::new()
    }
    /// Called once with the values of `final_variables()` after the last step taken.
    fn observe_final(&mut self, _values: &[f64]) {}
    /// The report, at the end of the run.
    fn report(&self) -> DomainReport;
}
