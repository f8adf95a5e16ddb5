//! Direct feedthrough as declared in `ModelStructure/Outputs`: at each operating point every input
//! is changed alone and the outputs are read at the same communication point, without a step
//! (`fmi2_export::testing::assert_feedthrough_declared`).

use fmi2_export::{Instance, testing};
use ugv_fmu::Ugv;

/// An instance driven for `steps` communication steps of 10 ms with the given Real inputs written
/// before the first step.
fn point(inputs: &[(&str, f64)], steps: usize) -> Instance<Ugv> {
    let mut inst = testing::init_with::<Ugv>("feedthrough", &[]);
    testing::set_all(&mut inst, inputs);
    for k in 0..steps {
        testing::do_step(&mut inst, k as f64 * 0.01, 0.01);
    }
    inst
}

#[test]
fn every_output_declares_the_inputs_it_depends_on_directly() {
    testing::assert_feedthrough_declared(vec![
        ("straight driving, aircraft behind", point(&[], 100)),
        (
            "in a turn with the aircraft over the platform",
            point(
                &[("chi_des", 0.4), ("x_a", 18.0), ("y_a", 0.3), ("h_a", 1.5)],
                300,
            ),
        ),
    ]);
}
