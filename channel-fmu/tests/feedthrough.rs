//! Direct feedthrough as declared in `ModelStructure/Outputs`: no output of the Channel FMU depends on
//! an input of the same instant (outputs change only in `fmi2DoStep`), so every output declares
//! `dependencies=""`. At each operating point every input is changed alone and the outputs are read
//! at the same communication point, without a step (`fmi2_export::testing::assert_feedthrough_declared`).

use channel_fmu::Channel;
use fmi2_export::testing;

#[test]
fn no_output_depends_directly_on_an_input() {
    testing::assert_feedthrough_declared(vec![
        (
            "at start",
            testing::stepped::<Channel>("feedthrough", &[], 0, 0.01),
        ),
        (
            "after 2 s",
            testing::stepped::<Channel>("feedthrough", &[], 200, 0.01),
        ),
    ]);
}
