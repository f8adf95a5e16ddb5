//! Value exchange with FMU instances: value references grouped by type, so that reading or
//! writing a set of variables of one instance is one FMI call per base type.

use std::ffi::CString;

use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};

use crate::system::{System, VarRef};
use crate::value::{Value, VarType};

/// Value references and values of one instance, by type (one FMI call per type).
#[derive(Default)]
pub(crate) struct Typed {
    pub(crate) real_vr: Vec<u32>,
    pub(crate) real: Vec<f64>,
    pub(crate) int_vr: Vec<u32>,
    pub(crate) int: Vec<i32>,
    pub(crate) bool_vr: Vec<u32>,
    pub(crate) boolean: Vec<i32>,
    pub(crate) str_vr: Vec<u32>,
    pub(crate) string: Vec<CString>,
}

pub(crate) type FmiResult = std::result::Result<(), (&'static str, Fmi2Error)>;

pub(crate) fn ok(r: std::result::Result<Fmi2Res, Fmi2Error>, f: &'static str) -> FmiResult {
    match r {
        Ok(Fmi2Res::OK) | Ok(Fmi2Res::Warning) => Ok(()),
        // Pending is only for asynchronous FMUs, which are not supported; report it as an error.
        Ok(Fmi2Res::Pending) => Err((f, Fmi2Error::Error)),
        Err(e) => Err((f, e)),
    }
}

impl Typed {
    /// Add a variable; returns its slot within its type.
    pub(crate) fn push(&mut self, ty: VarType, vr: u32) -> usize {
        match ty {
            VarType::Real => {
                self.real_vr.push(vr);
                self.real.push(0.0);
                self.real.len() - 1
            }
            VarType::Integer => {
                self.int_vr.push(vr);
                self.int.push(0);
                self.int.len() - 1
            }
            VarType::Boolean => {
                self.bool_vr.push(vr);
                self.boolean.push(0);
                self.boolean.len() - 1
            }
            VarType::String => {
                self.str_vr.push(vr);
                self.string.push(CString::default());
                self.string.len() - 1
            }
        }
    }

    pub(crate) fn find(&self, ty: VarType, vr: u32) -> Option<usize> {
        let v = match ty {
            VarType::Real => &self.real_vr,
            VarType::Integer => &self.int_vr,
            VarType::Boolean => &self.bool_vr,
            VarType::String => &self.str_vr,
        };
        v.iter().position(|&x| x == vr)
    }

    pub(crate) fn get(&mut self, fmu: &mut InstanceCS) -> FmiResult {
        if !self.real_vr.is_empty() {
            ok(fmu.get_real(&self.real_vr, &mut self.real), "fmi2GetReal")?;
        }
        if !self.int_vr.is_empty() {
            ok(
                fmu.get_integer(&self.int_vr, &mut self.int),
                "fmi2GetInteger",
            )?;
        }
        if !self.bool_vr.is_empty() {
            ok(
                fmu.get_boolean(&self.bool_vr, &mut self.boolean),
                "fmi2GetBoolean",
            )?;
        }
        if !self.str_vr.is_empty() {
            fmu.get_string(&self.str_vr, &mut self.string)
                .map_err(|e| ("fmi2GetString", e))?;
        }
        Ok(())
    }

    pub(crate) fn set(&self, fmu: &mut InstanceCS) -> FmiResult {
        if !self.real_vr.is_empty() {
            ok(fmu.set_real(&self.real_vr, &self.real), "fmi2SetReal")?;
        }
        if !self.int_vr.is_empty() {
            ok(fmu.set_integer(&self.int_vr, &self.int), "fmi2SetInteger")?;
        }
        if !self.bool_vr.is_empty() {
            ok(
                fmu.set_boolean(&self.bool_vr, &self.boolean),
                "fmi2SetBoolean",
            )?;
        }
        if !self.str_vr.is_empty() {
            fmu.set_string(&self.str_vr, &self.string)
                .map_err(|e| ("fmi2SetString", e))?;
        }
        Ok(())
    }

    /// Numeric value of a slot (Boolean 0/1, String NaN).
    pub(crate) fn num(&self, ty: VarType, slot: usize) -> f64 {
        match ty {
            VarType::Real => self.real[slot],
            VarType::Integer => f64::from(self.int[slot]),
            VarType::Boolean => f64::from(u8::from(self.boolean[slot] != 0)),
            VarType::String => f64::NAN,
        }
    }

    pub(crate) fn value(&self, ty: VarType, slot: usize) -> Value {
        match ty {
            VarType::Real => Value::Real(self.real[slot]),
            VarType::Integer => Value::Integer(self.int[slot]),
            VarType::Boolean => Value::Boolean(self.boolean[slot] != 0),
            VarType::String => Value::String(self.string[slot].to_string_lossy().into_owned()),
        }
    }
}

/// A set of variables read together (grouped per instance and type).
#[derive(Default)]
pub(crate) struct Probe {
    pub(crate) per: Vec<(usize, Typed)>,
    pub(crate) map: Vec<(usize, VarType, usize)>,
    pub(crate) values: Vec<f64>,
}

impl Probe {
    pub(crate) fn new(sys: &System, vars: &[VarRef]) -> Probe {
        let mut p = Probe::default();
        for &r in vars {
            let v = sys.var(r);
            let k = match p.per.iter().position(|(c, _)| *c == r.comp) {
                Some(k) => k,
                None => {
                    p.per.push((r.comp, Typed::default()));
                    p.per.len() - 1
                }
            };
            let t = &mut p.per[k].1;
            let slot = t.find(v.ty, v.vr).unwrap_or_else(|| t.push(v.ty, v.vr));
            p.map.push((k, v.ty, slot));
        }
        p.values = vec![0.0; vars.len()];
        p
    }
}
