//! Recorded results: the in-memory series and the CSV file.
//!
//! Time labelling: the row at time t holds the values *after* the communication step that ends at
//! t; the first row (t = start time) holds the values after initialization. Columns are `time` and
//! then `instance.variable`. Reals are written in Rust's shortest round-trip form (`{:?}`, exact),
//! Integers as integers and Booleans as 1/0, so that every column parses as a number.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::value::VarType;

/// Recorded time series, column-major. Integers and Booleans are stored as f64 (Boolean 1/0).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// `instance.variable` of each column.
    pub names: Vec<String>,
    pub types: Vec<VarType>,
    pub times: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

impl Series {
    pub fn new(names: Vec<String>, types: Vec<VarType>) -> Series {
        let columns = vec![Vec::new(); names.len()];
        Series {
            names,
            types,
            times: Vec::new(),
            columns,
        }
    }

    /// The column of `instance.variable`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// The value of a column in the row whose time is closest to `t`.
    pub fn at(&self, name: &str, t: f64) -> Option<f64> {
        let col = self.column(name)?;
        let i = self
            .times
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs()))?
            .0;
        col.get(i).copied()
    }

    pub fn len(&self) -> usize {
        self.times.len()
    }

    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    pub fn push(&mut self, t: f64, row: &[f64]) {
        self.times.push(t);
        for (c, v) in self.columns.iter_mut().zip(row) {
            c.push(*v);
        }
    }
}

/// Decimal places for the time column: enough to resolve the step size with six digits to spare,
/// so that `t0 + n h` prints as `0.07` and not `0.07000000000000001`.
pub fn time_decimals(h: f64) -> usize {
    let d = (-h.log10()).ceil();
    if d.is_finite() {
        (d.max(0.0) as usize + 6).min(17)
    } else {
        9
    }
}

/// Format a time with `decimals` places, trailing zeros removed.
pub fn format_time(t: f64, decimals: usize) -> String {
    let s = format!("{t:.decimals$}");
    if s.contains('.') {
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".to_string()
        } else {
            s.to_string()
        }
    } else {
        s
    }
}

/// Format one value of a column.
pub fn format_value(ty: VarType, v: f64) -> String {
    match ty {
        VarType::Real => format!("{v:?}"),
        _ => format!("{}", v as i64),
    }
}

/// A CSV results file, written row by row.
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    types: Vec<VarType>,
    decimals: usize,
    line: String,
}

impl CsvWriter {
    pub fn create(path: &Path, names: &[String], types: &[VarType], h: f64) -> Result<CsvWriter> {
        let file = File::create(path).map_err(|e| {
            Error::io(
                format!("cannot create the output file {}", path.display()),
                &e,
            )
        })?;
        let mut w = CsvWriter {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
            types: types.to_vec(),
            decimals: time_decimals(h),
            line: String::new(),
        };
        let mut header = String::from("time");
        for n in names {
            header.push(',');
            // Names with a comma or a quote are quoted (RFC 4180).
            if n.contains([',', '"']) {
                header.push('"');
                header.push_str(&n.replace('"', "\"\""));
                header.push('"');
            } else {
                header.push_str(n);
            }
        }
        header.push('\n');
        w.write(&header)?;
        Ok(w)
    }

    fn write(&mut self, s: &str) -> Result<()> {
        self.out
            .write_all(s.as_bytes())
            .map_err(|e| Error::io(format!("cannot write {}", self.path.display()), &e))
    }

    pub fn row(&mut self, t: f64, values: &[f64]) -> Result<()> {
        let mut line = std::mem::take(&mut self.line);
        line.clear();
        line.push_str(&format_time(t, self.decimals));
        for (ty, v) in self.types.iter().zip(values) {
            line.push(',');
            line.push_str(&format_value(*ty, *v));
        }
        line.push('\n');
        let r = self.write(&line);
        self.line = line;
        r
    }

    pub fn flush(&mut self) -> Result<()> {
        self.out
            .flush()
            .map_err(|e| Error::io(format!("cannot write {}", self.path.display()), &e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_formatting_hides_float_noise() {
        let d = time_decimals(0.01);
        assert_eq!(d, 8);
        assert_eq!(format_time(7.0 * 0.01, d), "0.07");
        assert_eq!(format_time(0.0, d), "0");
        assert_eq!(format_time(3.0 * 0.1, time_decimals(0.1)), "0.3");
        assert_eq!(format_time(12.0, d), "12");
        assert_eq!(format_time(1.0 + 0.125, time_decimals(0.125)), "1.125");
    }

    #[test]
    fn values_round_trip() {
        assert_eq!(format_value(VarType::Real, 0.1), "0.1");
        assert_eq!(format_value(VarType::Real, 1.0), "1.0");
        assert_eq!(format_value(VarType::Real, 1e-300), "1e-300");
        assert_eq!(format_value(VarType::Integer, 42.0), "42");
        assert_eq!(format_value(VarType::Boolean, 1.0), "1");
        let x = 0.1 + 0.2;
        assert_eq!(format_value(VarType::Real, x).parse::<f64>().unwrap(), x);
    }

    #[test]
    fn series_lookup() {
        let mut s = Series::new(vec!["a.x".into()], vec![VarType::Real]);
        s.push(0.0, &[1.0]);
        s.push(0.1, &[2.0]);
        assert_eq!(s.column("a.x"), Some(&[1.0, 2.0][..]));
        assert_eq!(s.at("a.x", 0.09), Some(2.0));
        assert_eq!(s.column("b.y"), None);
        assert_eq!(s.len(), 2);
    }
}
