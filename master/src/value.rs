//! FMI 2.0 base types and values, and parsing of values given as text (`--set`, SSV files).

use std::fmt;

use crate::error::{Error, Result};

/// The FMI 2.0 base type of a variable. Enumerations are not supported by the master.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        })
    }
}

/// A value of one of the four base types.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// Numeric view (Boolean as 0/1); `None` for strings.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            Value::Integer(i) => Some(f64::from(*i)),
            Value::Boolean(b) => Some(if *b { 1.0 } else { 0.0 }),
            Value::String(_) => None,
        }
    }

    /// Parse `text` as a value of type `ty`. Real: any finite float; Integer: a 32-bit integer;
    /// Boolean: `true`/`false`/`1`/`0`; String: the text itself. `what` names the variable in errors.
    pub fn parse(ty: VarType, text: &str, what: &str) -> Result<Value> {
        let t = text.trim();
        let bad = |expect: &str| {
            Error::system(format!(
                "type mismatch: {what} is {ty}, and '{text}' is not {expect}"
            ))
        };
        match ty {
            VarType::Real => match t.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Value::Real(x)),
                _ => Err(bad("a finite number")),
            },
            VarType::Integer => t
                .parse::<i32>()
                .map(Value::Integer)
                .map_err(|_| bad("a 32-bit integer")),
            VarType::Boolean => match t {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                _ => Err(bad("true, false, 1 or 0")),
            },
            VarType::String => Ok(Value::String(text.to_string())),
        }
    }

    /// Convert a value to the variable's type where that loses nothing (Integer to Real); any other
    /// difference is a type mismatch.
    pub fn coerce(self, ty: VarType, what: &str) -> Result<Value> {
        match (self, ty) {
            (Value::Integer(i), VarType::Real) => Ok(Value::Real(f64::from(i))),
            (v, t) if v.var_type() == t => Ok(v),
            (v, t) => Err(Error::system(format!(
                "type mismatch: {what} is {t}, but the value {v} is {}",
                v.var_type()
            ))),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{}", crate::summary::fmt_exact(*x)),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "\"{s}\""),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_each_type() {
        assert_eq!(
            Value::parse(VarType::Real, " 1.5e-3 ", "a.x").unwrap(),
            Value::Real(0.0015)
        );
        assert_eq!(
            Value::parse(VarType::Integer, "-7", "a.n").unwrap(),
            Value::Integer(-7)
        );
        for (t, b) in [("true", true), ("1", true), ("false", false), ("0", false)] {
            assert_eq!(
                Value::parse(VarType::Boolean, t, "a.on").unwrap(),
                Value::Boolean(b)
            );
        }
        assert_eq!(
            Value::parse(VarType::String, "hello world", "a.s").unwrap(),
            Value::String("hello world".into())
        );
    }

    #[test]
    fn refuses_mismatches_naming_the_variable() {
        let e = Value::parse(VarType::Boolean, "abc", "x.flag").unwrap_err();
        assert_eq!(
            e.message,
            "type mismatch: x.flag is Boolean, and 'abc' is not true, false, 1 or 0"
        );
        let e = Value::parse(VarType::Integer, "1.5", "x.n").unwrap_err();
        assert!(e.message.contains("x.n is Integer"), "{}", e.message);
        let e = Value::parse(VarType::Real, "nan", "x.r").unwrap_err();
        assert!(e.message.contains("a finite number"), "{}", e.message);
        assert!(Value::parse(VarType::Real, "inf", "x.r").is_err());
        assert!(Value::parse(VarType::Integer, "3000000000", "x.n").is_err());
    }

    #[test]
    fn coerce_widens_integer_to_real_only() {
        assert_eq!(
            Value::Integer(3).coerce(VarType::Real, "a.x").unwrap(),
            Value::Real(3.0)
        );
        assert!(Value::Real(3.0).coerce(VarType::Integer, "a.n").is_err());
        assert!(Value::Boolean(true).coerce(VarType::Real, "a.x").is_err());
    }
}
