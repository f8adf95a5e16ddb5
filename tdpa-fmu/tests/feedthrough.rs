//! Direct feedthrough as declared in `ModelStructure/Outputs`: no output of the Tdpa FMU depends on
//! an input of the same instant (outputs change only in `fmi2DoStep`), so every output declares
//! `dependencies=""`. At each operating point every input is changed alone and the outputs are read
//! at the same communication point, without a step (`fmi2_export::testing::assert_feedthrough_declared`).

use fmi2_export::testing;
use tdpa_fmu::Tdpa;

#[test]
fn no_output_depends_directly_on_an_input() {
    testing::assert_feedthrough_declared(vec![
        (
            "at start",
            testing::stepped::<Tdpa>("feedthrough", &[], 0, 0.01),
        ),
        (
            "after 2 s",
            testing::stepped::<Tdpa>("feedthrough", &[], 200, 0.01),
        ),
    ]);
}
