//! Direct feedthrough as declared in `ModelStructure/Outputs`: no output of the Tdpa FMU depends on
//! an input of the same instant (outputs change only in `fmi2DoStep`), so every output declares
//! `dependencies=""`. At each operating point every input is changed alone and the outputs are read
//! at the same communication point, without a step (`fmi2_export::testing::assert_feedthrough_declared`).

use fmi2_export::{Instance, testing};
use tdpa_fmu::Tdpa;

/// An instance stepped `steps` times by 10 ms.
fn point(steps: usize) -> Instance<Tdpa> {
    let mut inst = testing::init_with::<Tdpa>("feedthrough", &[]);
    for k in 0..steps {
        testing::do_step(&mut inst, k as f64 * 0.01, 0.01);
    }
    inst
}

#[test]
fn no_output_depends_directly_on_an_input() {
    testing::assert_feedthrough_declared(vec![("at start", point(0)), ("after 2 s", point(200))]);
}
