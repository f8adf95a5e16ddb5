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

/// A connection at run time: where its value comes from and goes to in the [`Exchange`].
struct Link {
    src: usize,
    src_slot: usize,
    dst: usize,
    dst_slot: usize,
    ty: VarType,
    linear: Option<(f64, f64)>,
    /// The manipulator's modifier of the destination input, if any (index into `modifiers`).
    modifier: Option<usize>,
}

impl Link {
    /// A Real copied unchanged.
    fn is_plain(&self) -> bool {
        self.ty == VarType::Real && self.linear.is_none() && self.modifier.is_none()
    }
}

/// A manipulator's modification of a variable (each event replaces the previous one, as in
/// libcosim's `override_variable` / `reset`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Modifier {
    None,
    Override(Value),
    Bias(f64),
}

impl Modifier {
    /// The modified value.
    pub(crate) fn apply(&self, v: Value) -> Value {
        match (self, v) {
            (Modifier::Override(o), _) => o.clone(),
            (Modifier::Bias(b), Value::Real(x)) => Value::Real(x + b),
            (Modifier::Bias(b), Value::Integer(i)) => {
                Value::Integer((f64::from(i) + b).round().clamp(-2.0e9, 2.0e9) as i32)
            }
            (_, v) => v,
        }
    }
}

/// The connection values of a system: every instance's connected outputs and inputs (one FMI call
/// per type and instance), the links between them with their linear transformations, and the
/// manipulators' modifiers of connected inputs. The algorithms move values only through it.
pub(crate) struct Exchange {
    outs: Vec<Typed>,
    ins: Vec<Typed>,
    /// Links into each instance.
    in_links: Vec<Vec<usize>>,
    /// Per instance, its links that copy a Real output unchanged (no linear transformation, no
    /// modifier), as (source instance, source slot, destination slot): nearly every link of the
    /// landing, copied in a tight loop without the general case's matches.
    plain: Vec<Vec<(usize, usize, usize)>>,
    /// Per instance, its other links (indices into `links`).
    general: Vec<Vec<usize>>,
    links: Vec<Link>,
    modifiers: Vec<Modifier>,
}

impl Exchange {
    pub(crate) fn new(sys: &System) -> Exchange {
        let n = sys.components.len();
        let mut outs: Vec<Typed> = (0..n).map(|_| Typed::default()).collect();
        let mut ins: Vec<Typed> = (0..n).map(|_| Typed::default()).collect();
        let mut in_links = vec![Vec::new(); n];
        let mut links = Vec::new();
        for c in &sys.connections {
            let (fv, tv) = (sys.var(c.from), sys.var(c.to));
            let o = &mut outs[c.from.comp];
            let src_slot = o.find(fv.ty, fv.vr).unwrap_or_else(|| o.push(fv.ty, fv.vr));
            let dst_slot = ins[c.to.comp].push(tv.ty, tv.vr);
            in_links[c.to.comp].push(links.len());
            links.push(Link {
                src: c.from.comp,
                src_slot,
                dst: c.to.comp,
                dst_slot,
                ty: c.ty,
                linear: c.linear,
                modifier: None,
            });
        }
        let mut x = Exchange {
            outs,
            ins,
            in_links,
            plain: Vec::new(),
            general: Vec::new(),
            links,
            modifiers: Vec::new(),
        };
        x.classify();
        x
    }

    /// Sort each instance's links into the plain copies and the others.
    fn classify(&mut self) {
        let links = &self.links;
        self.plain = self
            .in_links
            .iter()
            .map(|v| {
                v.iter()
                    .map(|&li| &links[li])
                    .filter(|l| l.is_plain())
                    .map(|l| (l.src, l.src_slot, l.dst_slot))
                    .collect()
            })
            .collect();
        self.general = self
            .in_links
            .iter()
            .map(|v| {
                v.iter()
                    .copied()
                    .filter(|&li| !links[li].is_plain())
                    .collect()
            })
            .collect();
    }

    /// Give the connected input `target` a modifier slot; `None` when no connection drives it (then
    /// a manipulator sets the variable itself).
    pub(crate) fn attach_modifier(&mut self, sys: &System, target: VarRef) -> Option<usize> {
        let l = sys.connections.iter().position(|c| c.to == target)?;
        let k = self.modifiers.len();
        self.modifiers.push(Modifier::None);
        self.links[l].modifier = Some(k);
        self.classify();
        Some(k)
    }

    pub(crate) fn set_modifier(&mut self, slot: usize, m: Modifier) {
        self.modifiers[slot] = m;
    }

    /// Read the connected outputs of `c`.
    pub(crate) fn get_outputs(&mut self, c: usize, fmu: &mut InstanceCS) -> FmiResult {
        self.outs[c].get(fmu)
    }

    /// Whether any connection drives an input of `c`.
    pub(crate) fn has_inputs(&self, c: usize) -> bool {
        !self.in_links[c].is_empty()
    }

    /// Set the inputs of `c` computed by [`Exchange::compute_inputs`] (the FMI calls only, apart
    /// so that `--profile` can time them without the master's own work).
    pub(crate) fn put_inputs(&self, c: usize, fmu: &mut InstanceCS) -> FmiResult {
        self.ins[c].set(fmu)
    }

    /// Compute the inputs of `c` from the newest outputs (transformations and modifiers applied)
    /// into its input values, without an FMI call.
    pub(crate) fn compute_inputs(&mut self, c: usize) {
        let Exchange {
            outs,
            ins,
            plain,
            general,
            links,
            modifiers,
            ..
        } = self;
        let dst = &mut ins[c].real;
        for &(s, src_slot, dst_slot) in &plain[c] {
            dst[dst_slot] = outs[s].real[src_slot];
        }
        for &li in &general[c] {
            let l = &links[li];
            let src = &outs[l.src];
            let dst = &mut ins[l.dst];
            let m = l.modifier.map(|m| &modifiers[m]);
            match l.ty {
                VarType::Real => {
                    let mut x = src.real[l.src_slot];
                    if let Some((f, o)) = l.linear {
                        x = f * x + o;
                    }
                    if let Some(m) = m
                        && let Value::Real(y) = m.apply(Value::Real(x))
                    {
                        x = y;
                    }
                    dst.real[l.dst_slot] = x;
                }
                VarType::Integer => {
                    let mut x = src.int[l.src_slot];
                    if let Some(m) = m
                        && let Value::Integer(y) = m.apply(Value::Integer(x))
                    {
                        x = y;
                    }
                    dst.int[l.dst_slot] = x;
                }
                VarType::Boolean => {
                    let mut x = src.boolean[l.src_slot];
                    if let Some(Modifier::Override(Value::Boolean(b))) = m {
                        x = i32::from(*b);
                    }
                    dst.boolean[l.dst_slot] = x;
                }
                VarType::String => {
                    dst.string[l.dst_slot] = match m {
                        Some(Modifier::Override(Value::String(s))) => {
                            CString::new(s.replace('\0', "")).unwrap_or_default()
                        }
                        _ => src.string[l.src_slot].clone(),
                    };
                }
            }
        }
    }
}
