//! Getting and setting variable values through the variable table (FMI 2.0 section 2.1.7), once
//! for all value types.

use std::sync::Arc;

use super::{Instance, State, Status};
use crate::model::{BaseType, Causality, Kind, Model, Var, Variability};
use crate::state_machine::Function;

impl<M: Model> Instance<M> {
    fn lookup(&mut self, function: &str, vr: u32, expected: BaseType) -> Result<usize, Status> {
        match self.meta.class(vr) {
            Some(c) if c.base == expected => Ok(vr as usize - 1),
            None => {
                let msg = if vr == 0 && expected == BaseType::Real {
                    format!("{function}: value reference 0 is the independent variable time")
                } else {
                    format!("{function}: unknown value reference {vr}")
                };
                Err(self.fail(Status::Error, &msg))
            }
            Some(c) => {
                let name = self.meta.table.vars[vr as usize - 1].name;
                let msg = format!(
                    "{function}: value reference {vr} ({name}) is of type {}, not {}",
                    c.base.as_str(),
                    expected.as_str()
                );
                Err(self.fail(Status::Error, &msg))
            }
        }
    }

    /// May variable `idx` be set in the current state?
    fn check_settable(&mut self, function: &str, idx: usize) -> Result<(), Status> {
        let c = self.meta.classes[idx];
        let settable_kind = matches!(c.causality, Causality::Input | Causality::Parameter);
        // The state itself was checked on entry (`LEGAL_STATES`); after initialization a fixed parameter
        // keeps its value (FMI 2.0 section 2.2.7, variability "fixed").
        let fixed_now = self.state == State::StepComplete
            && c.causality == Causality::Parameter
            && c.variability == Variability::Fixed;
        if settable_kind && !fixed_now {
            return Ok(());
        }
        let name = self.meta.table.vars[idx].name;
        let msg = if !settable_kind {
            format!(
                "{function}: {name} has causality {} and cannot be set",
                c.causality.as_str()
            )
        } else {
            format!("{function}: fixed parameter {name} cannot be set after initialization")
        };
        Err(self.fail(Status::Error, &msg))
    }

    fn check_lengths(&mut self, function: &str, n_vr: usize, n_val: usize) -> Result<(), Status> {
        if n_vr != n_val {
            let msg = format!("{function}: {n_vr} value references but {n_val} values");
            return Err(self.fail(Status::Error, &msg));
        }
        Ok(())
    }

    /// Bring outputs up to date before a read. In initialization mode the outputs are those of a
    /// trial initialization of a copy of the model with the present parameters and inputs, so that an
    /// importer that propagates initial values (libcosim, our master) sees the initial state (a trimmed
    /// aircraft at its start position) rather than default zeros. The model itself is initialized only
    /// by `fmi2ExitInitializationMode`.
    fn refresh(&mut self) {
        match self.state {
            State::InitializationMode if self.dirty || self.init_view.is_none() => {
                let mut trial = self.model.clone();
                let ok = trial.initialize(self.start_time).is_ok();
                self.init_view = ok.then_some(trial);
                self.dirty = false;
            }
            State::StepComplete if self.dirty => {
                self.model.calculate(self.time);
                self.dirty = false;
            }
            _ => {}
        }
    }

    /// The model whose outputs a read returns (see [`Instance::refresh`]).
    fn view(&self) -> &M {
        match (&self.init_view, self.state) {
            (Some(v), State::InitializationMode) => v,
            _ => &self.model,
        }
    }

    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString` (FMI 2.0 section 2.1.7): the
    /// whole batch is checked first, so a refused value leaves every variable as it was.
    pub fn set_values<T: ScalarValue>(&mut self, vrs: &[u32], values: &[T]) -> Status {
        let f = T::SET.name();
        if let Err(s) = self.require(T::SET) {
            return s;
        }
        if let Err(s) = self.check_lengths(f, vrs.len(), values.len()) {
            return s;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            let i = match self.lookup(f, vr, T::BASE) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(f, i) {
                return s;
            }
            if let Some(msg) = T::refusal(&self.meta.table.vars[i], value) {
                return self.fail(Status::Error, &format!("{f}: {msg}"));
            }
        }
        // Every reference was found above, so its table index is vr - 1 (`lookup`); no list of
        // indices is kept (an allocation per call on the hot path of every importer).
        let meta = Arc::clone(&self.meta);
        for (&vr, value) in vrs.iter().zip(values) {
            if let Some((_, Some(set))) = T::accessors(&meta.table.vars[vr as usize - 1].kind) {
                set(&mut self.model, value.clone());
            }
        }
        self.dirty = true;
        Status::Ok
    }

    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString` (FMI 2.0 section 2.1.7), with
    /// the outputs brought up to date first.
    pub fn get_values<T: ScalarValue>(&mut self, vrs: &[u32], values: &mut [T]) -> Status {
        let f = T::GET.name();
        if let Err(s) = self.require(T::GET) {
            return s;
        }
        if let Err(s) = self.check_lengths(f, vrs.len(), values.len()) {
            return s;
        }
        self.refresh();
        for (k, &vr) in vrs.iter().enumerate() {
            if vr == 0
                && let Some(t) = T::time(self.time)
            {
                values[k] = t;
                continue;
            }
            let i = match self.lookup(f, vr, T::BASE) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Some((get, _)) = T::accessors(&self.meta.table.vars[i].kind) {
                values[k] = get(self.view());
            }
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values(vrs, values)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values(vrs, values)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        self.set_values(vrs, values)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Status {
        self.set_values(vrs, values)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        self.get_values(vrs, values)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        self.get_values(vrs, values)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        self.get_values(vrs, values)
    }

    pub fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Status {
        self.get_values(vrs, values)
    }

    // ---------------------------------------------------------------- by-name conveniences

    fn vr_or_panic(&self, name: &str) -> u32 {
        self.meta
            .vr(name)
            .unwrap_or_else(|| panic!("{} has no variable named {name}", M::INFO.name))
    }

    /// Set a Real by name (panics on an unknown name: for tests and tools).
    pub fn set(&mut self, name: &str, value: f64) -> Status {
        let vr = self.vr_or_panic(name);
        self.set_real(&[vr], &[value])
    }

    /// Read a Real by name (panics on an unknown name or a refused read).
    pub fn get(&mut self, name: &str) -> f64 {
        let vr = self.vr_or_panic(name);
        let mut v = [0.0];
        let s = self.get_real(&[vr], &mut v);
        assert!(s <= Status::Warning, "get({name}) returned {s:?}");
        v[0]
    }

    pub fn set_int(&mut self, name: &str, value: i32) -> Status {
        let vr = self.vr_or_panic(name);
        self.set_integer(&[vr], &[value])
    }

    pub fn get_int(&mut self, name: &str) -> i32 {
        let vr = self.vr_or_panic(name);
        let mut v = [0];
        let s = self.get_integer(&[vr], &mut v);
        assert!(s <= Status::Warning, "get_int({name}) returned {s:?}");
        v[0]
    }

    pub fn set_bool(&mut self, name: &str, value: bool) -> Status {
        let vr = self.vr_or_panic(name);
        self.set_boolean(&[vr], &[value])
    }

    pub fn get_bool(&mut self, name: &str) -> bool {
        let vr = self.vr_or_panic(name);
        let mut v = [false];
        let s = self.get_boolean(&[vr], &mut v);
        assert!(s <= Status::Warning, "get_bool({name}) returned {s:?}");
        v[0]
    }
}

/// The read and write accessors of a variable of one value type.
type Accessors<'a, M, T> = (
    &'a (dyn Fn(&M) -> T + Send + Sync),
    Option<&'a (dyn Fn(&mut M, T) + Send + Sync)>,
);

/// A value type of `fmi2Get*` / `fmi2Set*`: `f64` (Real), `i32` (Integer), `bool` (Boolean) and
/// `String` (String). [`Instance::get_values`] and [`Instance::set_values`] are written once over it.
pub trait ScalarValue: Clone {
    /// The base type of the variables it reads and writes.
    const BASE: BaseType;
    /// The functions that read and write it.
    const GET: Function;
    const SET: Function;
    /// The accessors of a variable, if it is of this type.
    fn accessors<M>(kind: &Kind<M>) -> Option<Accessors<'_, M, Self>>;
    /// The value of reference 0 (the independent variable time), if it is read as this type.
    fn time(_t: f64) -> Option<Self> {
        None
    }
    /// Why `value` cannot be set for `var` (not finite, out of its range, not positive), or `None` if
    /// it can.
    fn refusal<M>(_var: &Var<M>, _value: &Self) -> Option<String> {
        None
    }
}

impl ScalarValue for f64 {
    const BASE: BaseType = BaseType::Real;
    const GET: Function = Function::GetReal;
    const SET: Function = Function::SetReal;
    fn accessors<M>(kind: &Kind<M>) -> Option<Accessors<'_, M, f64>> {
        match kind {
            Kind::Real { get, set, .. } => Some((get, set.as_deref().map(|s| s as _))),
            _ => None,
        }
    }
    fn time(t: f64) -> Option<f64> {
        Some(t)
    }
    fn refusal<M>(v: &Var<M>, &value: &f64) -> Option<String> {
        let name = v.name;
        if !value.is_finite() {
            return Some(format!(
                "non-finite value {value} for {name} refused; {name} keeps its value"
            ));
        }
        if let Kind::Real {
            min,
            max,
            unit,
            positive,
            ..
        } = &v.kind
            && v.causality == Causality::Parameter
        {
            let (lo, hi) = (
                min.unwrap_or(f64::NEG_INFINITY),
                max.unwrap_or(f64::INFINITY),
            );
            if value < lo || value > hi {
                return Some(format!(
                    "parameter {name} = {value} {unit} is outside its range [{lo}, {hi}]; {name} keeps its value"
                ));
            }
            // Positivity (`Var::positive`): a rule of its own, since FMI's `min` is inclusive.
            if *positive && value <= 0.0 {
                return Some(format!(
                    "parameter {name} = {value} {unit} must be > 0; {name} keeps its value"
                ));
            }
        }
        None
    }
}

impl ScalarValue for i32 {
    const BASE: BaseType = BaseType::Integer;
    const GET: Function = Function::GetInteger;
    const SET: Function = Function::SetInteger;
    fn accessors<M>(kind: &Kind<M>) -> Option<Accessors<'_, M, i32>> {
        match kind {
            Kind::Integer { get, set, .. } => Some((get, set.as_deref().map(|s| s as _))),
            _ => None,
        }
    }
    fn refusal<M>(v: &Var<M>, &value: &i32) -> Option<String> {
        let Kind::Integer { min, max, .. } = &v.kind else {
            return None;
        };
        let (lo, hi) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
        if lo <= value && value <= hi {
            return None;
        }
        let what = if v.causality == Causality::Parameter {
            "parameter "
        } else {
            ""
        };
        Some(format!(
            "{what}{} = {value} is outside its range [{lo}, {hi}]; {} keeps its value",
            v.name, v.name
        ))
    }
}

impl ScalarValue for bool {
    const BASE: BaseType = BaseType::Boolean;
    const GET: Function = Function::GetBoolean;
    const SET: Function = Function::SetBoolean;
    fn accessors<M>(kind: &Kind<M>) -> Option<Accessors<'_, M, bool>> {
        match kind {
            Kind::Boolean { get, set, .. } => Some((get, set.as_deref().map(|s| s as _))),
            _ => None,
        }
    }
}

impl ScalarValue for String {
    const BASE: BaseType = BaseType::String;
    const GET: Function = Function::GetString;
    const SET: Function = Function::SetString;
    fn accessors<M>(kind: &Kind<M>) -> Option<Accessors<'_, M, String>> {
        match kind {
            Kind::Str { get, set, .. } => Some((get, set.as_deref().map(|s| s as _))),
            _ => None,
        }
    }
}
