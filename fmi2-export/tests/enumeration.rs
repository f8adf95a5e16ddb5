//! A mode selector declared as an FMI 2.0 Enumeration (`Var::enumeration`): the model description
//! defines the type and the variable refers to it; its values are read and written as Integers and
//! a value outside the items is refused. (The project's own FMUs keep their selectors Integer:
//! libcosim, through libcosimpy 0.0.6, lists no Enumeration variable, so an SSD binding of one would
//! be lost there.)

use fmi2_export::{
    Enumeration, Instance, Model, ModelError, ModelInfo, Status, StepOutcome, VarTable,
};
use serde::{Deserialize, Serialize};

static MODE: Enumeration = Enumeration {
    name: "Mode",
    description: "What the model does",
    items: &[("off", "Nothing"), ("on", "Something"), ("boost", "More")],
};

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Selector {
    mode: i32,
}

impl Model for Selector {
    const INFO: ModelInfo = ModelInfo {
        name: "Selector",
        description: "A model with one enumeration parameter",
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.1,
    };
    fn variables(t: &mut VarTable<Self>) {
        t.parameter("mode", "The mode", fmi2_export::field!(mode))
            .enumeration(&MODE);
        t.output("mode_out", "The mode, as an output", |m| m.mode)
            .enumeration(&MODE);
    }
    fn initialize(&mut self, _t0: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }
    fn step(&mut self, _t: f64, _dt: f64) -> Result<StepOutcome, ModelError> {
        Ok(StepOutcome::Continue)
    }
}

#[test]
fn an_enumeration_is_declared_once_and_used_as_an_integer() {
    let meta = fmi2_export::Meta::<Selector>::new();
    let xml = &meta.xml;
    assert_eq!(xml.matches("<SimpleType name=\"Mode\"").count(), 1, "{xml}");
    assert!(xml.contains("<Item name=\"off\" value=\"0\" description=\"Nothing\"/>"));
    assert!(xml.contains("<Item name=\"boost\" value=\"2\" description=\"More\"/>"));
    assert!(xml.contains("<Enumeration declaredType=\"Mode\" min=\"0\" max=\"2\" start=\"0\"/>"));
    // TypeDefinitions come after UnitDefinitions and before LogCategories (FMI 2.0 schema order).
    let (u, ty, l) = (
        xml.find("<UnitDefinitions>").unwrap(),
        xml.find("<TypeDefinitions>").unwrap(),
        xml.find("<LogCategories>").unwrap(),
    );
    assert!(u < ty && ty < l);

    let mut inst: Instance<Selector> = Instance::new("sel");
    assert_eq!(inst.set_int("mode", 2), Status::Ok);
    assert_eq!(
        inst.set_int("mode", 3),
        Status::Error,
        "beyond the last item"
    );
    assert_eq!(inst.get_int("mode"), 2, "the refused value changed nothing");
    assert_eq!(inst.init(0.0, None), Status::Ok);
    assert_eq!(inst.get_int("mode_out"), 2);
}
