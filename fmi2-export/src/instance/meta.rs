//! The per-model metadata shared by all instances of an FMU.

use std::collections::HashMap;

use crate::model::{BaseType, Causality, Kind, Model, Var, VarTable, Variability};

/// What the value functions check of a variable on every call, kept apart from the (large)
/// declarations so that a batch of references reads one small array (the hot path of every importer).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VarClass {
    pub base: BaseType,
    pub causality: Causality,
    pub variability: Variability,
}

/// Everything about a model that does not change between instances: the variable table, a name index,
/// the generated modelDescription.xml and its GUID.
pub struct Meta<M> {
    pub table: VarTable<M>,
    by_name: HashMap<&'static str, u32>,
    /// Per table index: base type, causality and variability.
    pub(crate) classes: Vec<VarClass>,
    /// Table indices of the Real outputs (checked for finiteness after every step).
    pub real_outputs: Vec<usize>,
    pub guid: String,
    pub xml: String,
}

impl<M: Model> Meta<M> {
    /// Build the table, check it (a malformed declaration is a programming error and panics here, which
    /// every model's description test exercises) and generate the model description.
    pub fn new() -> Self {
        let mut table = VarTable::default();
        M::variables(&mut table);
        crate::xml::check_table(&table).unwrap_or_else(|e| panic!("{}: {e}", M::INFO.name));
        let mut by_name = HashMap::new();
        by_name.insert("time", 0u32);
        for (i, v) in table.vars.iter().enumerate() {
            by_name.insert(v.name, i as u32 + 1);
        }
        let (xml, guid) = crate::xml::model_description::<M>(&table);
        let classes = table
            .vars
            .iter()
            .map(|v| VarClass {
                base: v.base_type(),
                causality: v.causality,
                variability: v.variability,
            })
            .collect();
        let real_outputs = table
            .vars
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                matches!(v.kind, Kind::Real { .. }) && v.causality == Causality::Output
            })
            .map(|(i, _)| i)
            .collect();
        Meta {
            table,
            by_name,
            classes,
            real_outputs,
            guid,
            xml,
        }
    }

    /// Base type, causality and variability behind a value reference (None for `time` and unknown
    /// references).
    pub fn class(&self, vr: u32) -> Option<VarClass> {
        if vr == 0 {
            None
        } else {
            self.classes.get(vr as usize - 1).copied()
        }
    }

    /// Value reference of a variable by name (`time` is 0).
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.by_name.get(name).copied()
    }

    /// The declaration behind a value reference (None for `time` and unknown references).
    pub fn var(&self, vr: u32) -> Option<&Var<M>> {
        if vr == 0 {
            None
        } else {
            self.table.vars.get(vr as usize - 1)
        }
    }

    /// A fresh model with every declared start value applied through its setter.
    pub fn start_model(&self) -> M {
        let mut m = M::default();
        for v in &self.table.vars {
            match &v.kind {
                Kind::Real {
                    set: Some(set),
                    start: Some(s),
                    ..
                } => set(&mut m, *s),
                Kind::Integer {
                    set: Some(set),
                    start: Some(s),
                    ..
                } => set(&mut m, *s),
                Kind::Boolean {
                    set: Some(set),
                    start: Some(s),
                    ..
                } => set(&mut m, *s),
                Kind::Str {
                    set: Some(set),
                    start: Some(s),
                    ..
                } => set(&mut m, s.clone()),
                _ => {}
            }
        }
        m
    }
}

impl<M: Model> Default for Meta<M> {
    fn default() -> Self {
        Self::new()
    }
}
