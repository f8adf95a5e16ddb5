//! Stop conditions (`--stop-when`): `instance.flag` (a Boolean that is true) or a comparison
//! `instance.variable OP literal` with OP one of `>`, `<`, `>=`, `<=`, `==`, `!=`.

use std::fmt;

use crate::error::{Error, Result};
use crate::system::{System, VarRef};
use crate::value::{Value, VarType};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Gt,
    Lt,
    Ge,
    Le,
    Eq,
    Ne,
}

impl Op {
    pub fn as_str(self) -> &'static str {
        match self {
            Op::Gt => ">",
            Op::Lt => "<",
            Op::Ge => ">=",
            Op::Le => "<=",
            Op::Eq => "==",
            Op::Ne => "!=",
        }
    }
    fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Op::Gt => a > b,
            Op::Lt => a < b,
            Op::Ge => a >= b,
            Op::Le => a <= b,
            Op::Eq => a == b,
            Op::Ne => a != b,
        }
    }
}

/// A parsed, resolved stop condition.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// The text as given.
    pub text: String,
    pub var: VarRef,
    pub op: Op,
    /// The literal, numeric (Boolean as 0/1).
    pub rhs: f64,
}

impl Condition {
    /// Parse and resolve against a system.
    pub fn parse(text: &str, sys: &System) -> Result<Condition> {
        let ctx = format!("--stop-when '{text}'");
        // Two-character operators first.
        let ops = [
            (">=", Op::Ge),
            ("<=", Op::Le),
            ("==", Op::Eq),
            ("!=", Op::Ne),
            (">", Op::Gt),
            ("<", Op::Lt),
        ];
        let found = ops
            .iter()
            .filter_map(|(s, op)| text.find(s).map(|i| (i, *s, *op)))
            .min_by_key(|(i, s, _)| (*i, std::cmp::Reverse(s.len())));
        let (name, op, lit) = match found {
            Some((i, s, op)) => (&text[..i], op, Some(&text[i + s.len()..])),
            None => (text, Op::Eq, None),
        };
        let var = sys.resolve(name.trim()).map_err(|e| e.context(&ctx))?;
        let v = sys.var(var);
        let full = sys.name_of(var);
        let rhs = match (lit, v.ty) {
            (None, VarType::Boolean) => 1.0,
            (None, t) => {
                return Err(Error::system(format!(
                    "{ctx}: {full} is {t}; a bare name needs a Boolean variable, otherwise compare it \
                     (e.g. '{full}>0')"
                )));
            }
            (Some(_), VarType::String) => {
                return Err(Error::system(format!(
                    "{ctx}: {full} is a String; only Real, Integer and Boolean can be compared"
                )));
            }
            (Some(l), t) => {
                let x = Value::parse(t, l, &full)
                    .map_err(|e| e.context(&ctx))?
                    .as_f64()
                    .unwrap_or(0.0);
                if t == VarType::Boolean && !matches!(op, Op::Eq | Op::Ne) {
                    return Err(Error::system(format!(
                        "{ctx}: {full} is Boolean; use == or !="
                    )));
                }
                x
            }
        };
        Ok(Condition {
            text: text.to_string(),
            var,
            op,
            rhs,
        })
    }

    /// Does the condition hold for the variable's current value?
    pub fn holds(&self, value: f64) -> bool {
        self.op.holds(value, self.rhs)
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ops_compare() {
        assert!(Op::Gt.holds(2.0, 1.0) && !Op::Gt.holds(1.0, 1.0));
        assert!(Op::Ge.holds(1.0, 1.0) && Op::Le.holds(1.0, 1.0));
        assert!(Op::Lt.holds(0.0, 1.0) && Op::Ne.holds(0.0, 1.0));
        assert!(Op::Eq.holds(1.0, 1.0));
    }
}
