//! An input file (`--input-file`): a CSV table of input values over time, in the layout of the FMI
//! Cross-Check's `<Model>_in.csv` (first column the time, then one column per variable, header
//! names optionally in double quotes), played into the instances before every step and in
//! Initialization Mode.
//!
//! Values between rows follow FMPy's `Input` class (`fmpy.simulation.Input.interpolate`), so that
//! a run of our master and an FMPy run of the same FMU see the same inputs:
//! - a continuous Real is interpolated linearly between the rows around `t`; at a time given by two
//!   or more rows (an event) the last of them holds;
//! - a discrete Real, an Integer or a Boolean holds the last row at or before `t`;
//! - before the first row the first holds, after the last row the last.
//!
//! Times are compared with FMPy's `isclose` (relative 1e-9, absolute 1e-12).

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::instances::Instances;
use crate::manipulator::Manipulator;
use crate::system::{Causality, System, VarRef, Variability};
use crate::value::{Value, VarType};

/// FMPy's `isclose(a, b)`: `|a - b| <= max(1e-9 max(|a|, |b|), 1e-12)`.
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= (1e-9 * a.abs().max(b.abs())).max(1e-12)
}

/// One column of the table.
#[derive(Debug, Clone, PartialEq)]
struct Column {
    target: VarRef,
    ty: VarType,
    /// Linearly interpolated (a continuous Real), else held.
    continuous: bool,
    values: Vec<f64>,
}

/// A parsed input file, resolved against a system.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    path: PathBuf,
    time: Vec<f64>,
    columns: Vec<Column>,
}

/// Split one CSV line at commas, honouring double quotes (`""` is a quote inside a quoted field).
fn split_csv(line: &str) -> std::result::Result<Vec<String>, String> {
    let mut fields = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                cur.push('"');
            }
            ('"', true) => quoted = false,
            ('"', false) if cur.trim().is_empty() => {
                cur.clear();
                quoted = true;
            }
            (',', false) => fields.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    if quoted {
        return Err("an unterminated quoted field".to_string());
    }
    fields.push(cur);
    Ok(fields.into_iter().map(|f| f.trim().to_string()).collect())
}

/// A cell: a number, or `true`/`false`.
fn parse_cell(s: &str) -> Option<f64> {
    match s {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => s.parse::<f64>().ok(),
    }
}

impl InputTable {
    /// Read `path` and resolve its columns in `sys`. Every column must name an input or a tunable
    /// parameter that no connection drives; the time column must be finite and not decreasing.
    pub fn load(path: &Path, sys: &System) -> Result<InputTable> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::io(format!("cannot read the input file {label}"), &e))?;
        InputTable::parse(&text, &label, sys).map(|mut t| {
            t.path = path.to_path_buf();
            t
        })
    }

    /// [`InputTable::load`] of a text; `label` names it in messages.
    pub fn parse(text: &str, label: &str, sys: &System) -> Result<InputTable> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let Some((hl, header)) = lines.next() else {
            return Err(Error::syntax(format!(
                "input file {label}: empty (the first line names the columns: time, then variables)"
            )));
        };
        let names = split_csv(header)
            .map_err(|e| Error::syntax(format!("{label} line {}: {e}", hl + 1)))?;
        if names.len() < 2 {
            return Err(Error::syntax(format!(
                "{label} line {}: the header names no variable (time, then one column per variable)",
                hl + 1
            )));
        }
        let mut columns = Vec::new();
        for name in &names[1..] {
            let at = format!("{label} line {}: column '{name}'", hl + 1);
            let target = sys.resolve(name).map_err(|e| e.context(&at))?;
            let v = sys.var(target);
            let tunable =
                v.causality == Causality::Parameter && v.variability == Variability::Tunable;
            if v.causality != Causality::Input && !tunable {
                return Err(Error::system(format!(
                    "{at}: {} is {}; an input file drives inputs and tunable parameters",
                    sys.name_of(target),
                    v.kind()
                )));
            }
            if v.ty == VarType::String {
                return Err(Error::system(format!(
                    "{at}: {} is a String; an input file holds Real, Integer and Boolean values",
                    sys.name_of(target)
                )));
            }
            if let Some(c) = sys.driver_of(target) {
                return Err(Error::system(format!(
                    "{at}: {} is driven by the connection from {}; an input file drives only \
                     unconnected inputs",
                    sys.name_of(target),
                    sys.name_of(c.from)
                )));
            }
            if columns.iter().any(|c: &Column| c.target == target) {
                return Err(Error::system(format!(
                    "{at}: a second column for {}",
                    sys.name_of(target)
                )));
            }
            columns.push(Column {
                target,
                ty: v.ty,
                continuous: v.ty == VarType::Real && v.variability == Variability::Continuous,
                values: Vec::new(),
            });
        }
        let mut time: Vec<f64> = Vec::new();
        for (i, line) in lines {
            let at = format!("{label} line {}", i + 1);
            let cells = split_csv(line).map_err(|e| Error::syntax(format!("{at}: {e}")))?;
            if cells.len() != names.len() {
                return Err(Error::syntax(format!(
                    "{at}: {} values, the header names {} columns",
                    cells.len(),
                    names.len()
                )));
            }
            let mut row = Vec::with_capacity(cells.len());
            for (cell, name) in cells.iter().zip(&names) {
                match parse_cell(cell).filter(|x| x.is_finite()) {
                    Some(x) => row.push(x),
                    None => {
                        return Err(Error::syntax(format!(
                            "{at}: '{cell}' in column '{name}' is not a finite number"
                        )));
                    }
                }
            }
            if let Some(&prev) = time.last()
                && row[0] < prev
            {
                return Err(Error::syntax(format!(
                    "{at}: time {} is before the previous row's {prev} (times must not decrease)",
                    row[0]
                )));
            }
            time.push(row[0]);
            for (c, x) in columns.iter_mut().zip(&row[1..]) {
                c.values.push(*x);
            }
        }
        if time.is_empty() {
            return Err(Error::syntax(format!(
                "input file {label}: no rows after the header"
            )));
        }
        Ok(InputTable {
            path: PathBuf::from(label),
            time,
            columns,
        })
    }

    /// The variables it drives.
    pub fn targets(&self) -> impl Iterator<Item = VarRef> + '_ {
        self.columns.iter().map(|c| c.target)
    }

    /// The value of column `k` at `t` (FMPy's `Input.interpolate` with `after_event`).
    fn value_at(&self, k: usize, t: f64) -> f64 {
        let (ts, vs) = (&self.time, &self.columns[k].values);
        let n = ts.len();
        if n == 1 {
            return vs[0];
        }
        // First row at or after t (numpy's searchsorted, side "left").
        let i0 = ts.partition_point(|&ti| ti < t);
        if i0 == 0 {
            return vs[0];
        }
        if i0 == n {
            return vs[n - 1];
        }
        if !self.columns[k].continuous {
            let mut i = i0 - 1;
            while i + 1 < n && (ts[i + 1] < t || isclose(t, ts[i + 1])) {
                i += 1;
            }
            return vs[i];
        }
        if isclose(t, ts[i0]) && i0 < n - 1 && isclose(ts[i0], ts[i0 + 1]) {
            let mut i = i0;
            while i < n - 1 && isclose(ts[i], ts[i + 1]) {
                i += 1;
            }
            return vs[i];
        }
        let (t0, t1) = (ts[i0 - 1], ts[i0]);
        let w0 = (t1 - t) / (t1 - t0);
        let w1 = 1.0 - w0;
        w0 * vs[i0 - 1] + w1 * vs[i0]
    }

    /// The typed value of column `k` at `t`.
    fn typed_at(&self, k: usize, t: f64) -> Value {
        let x = self.value_at(k, t);
        match self.columns[k].ty {
            VarType::Integer => Value::Integer(x as i32),
            VarType::Boolean => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        }
    }

    /// Set every column's value at `t`.
    fn apply(&self, x: &mut Instances, t: f64) -> Result<()> {
        for (k, c) in self.columns.iter().enumerate() {
            let v = self.typed_at(k, t);
            let detail = format!(
                "({} = {v} at t = {t} s, from the input file {})",
                x.sys.var(c.target).name,
                self.path.display()
            );
            x.set_value(c.target, &v, &detail)?;
        }
        Ok(())
    }
}

impl Manipulator for InputTable {
    fn initializing(&mut self, x: &mut Instances, t0: f64) -> Result<()> {
        self.apply(x, t0)
    }

    fn step_commencing(&mut self, x: &mut Instances, t: f64) -> Result<()> {
        self.apply(x, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(time: Vec<f64>, values: Vec<f64>, continuous: bool) -> InputTable {
        InputTable {
            path: PathBuf::from("t.csv"),
            time,
            columns: vec![Column {
                target: VarRef { comp: 0, var: 0 },
                ty: VarType::Real,
                continuous,
                values,
            }],
        }
    }

    #[test]
    fn continuous_values_follow_fmpy() {
        // FMPy's docstring example: a step at t = 0.5 given by two rows.
        let t = table(vec![0.0, 0.5, 0.5, 1.0], vec![0.0, 0.0, 0.1, 1.0], true);
        assert_eq!(
            t.value_at(0, -1.0),
            0.0,
            "before the first row the first holds"
        );
        assert_eq!(t.value_at(0, 0.25), 0.0);
        assert_eq!(t.value_at(0, 0.5), 0.1, "at an event the value after it");
        assert!((t.value_at(0, 0.75) - 0.55).abs() < 1e-15);
        assert_eq!(t.value_at(0, 1.0), 1.0);
        assert_eq!(t.value_at(0, 2.0), 1.0, "after the last row the last holds");
        let r = table(vec![0.0, 1.0], vec![2.0, 4.0], true);
        assert_eq!(r.value_at(0, 0.25), 2.5);
        // At a row's time the row's value exactly (w0 = 0), as FMPy gives it.
        let g = table(vec![0.0, 0.05, 0.1], vec![1.0, 3.0, 7.0], true);
        assert_eq!(g.value_at(0, 0.05), 3.0);
        assert_eq!(g.value_at(0, 2.0 * 0.05), 7.0);
    }

    #[test]
    fn discrete_values_hold_the_last_row() {
        let t = table(vec![0.0, 0.5, 0.5, 1.0], vec![0.0, 0.0, 1.0, 0.0], false);
        assert_eq!(t.value_at(0, 0.49), 0.0);
        assert_eq!(t.value_at(0, 0.5), 1.0);
        assert_eq!(t.value_at(0, 0.5 - 1e-13), 1.0, "isclose to the event time");
        assert_eq!(t.value_at(0, 0.99), 1.0);
        assert_eq!(t.value_at(0, 1.0), 0.0);
    }

    #[test]
    fn csv_fields_and_cells() {
        assert_eq!(
            split_csv(r#""time", "a""b",c"#).unwrap(),
            vec!["time", "a\"b", "c"]
        );
        assert!(split_csv(r#""time,a"#).is_err());
        assert_eq!(parse_cell("true"), Some(1.0));
        assert_eq!(parse_cell("1e-3"), Some(1e-3));
        assert_eq!(parse_cell("x"), None);
    }
}
