//! Direct feedthrough as declared in `ModelStructure/Outputs`: at several operating points, each
//! input is changed alone and the outputs are read at the same communication point, without a step;
//! every output that moves must declare that input (`Var::depends_on`), and every declared
//! dependency must be seen to act at one of the points at least (no fictitious algebraic loops).

use aircraft_fmu::Aircraft;
use fmi2_export::{Instance, testing};

/// An instance flown for `steps` communication steps of 10 ms with the given Real parameters and
/// then the given Real and Boolean inputs written (one more step, so the law has acted on them).
fn point(
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    flags: &[(&str, bool)],
    steps: usize,
) -> Instance<Aircraft> {
    let mut inst = testing::init_with::<Aircraft>("feedthrough", params);
    for k in 0..steps {
        if k + 1 == steps {
            testing::set_all(&mut inst, inputs);
            for &(n, b) in flags {
                assert_eq!(inst.set_bool(n, b), fmi2_export::Status::Ok);
            }
        }
        testing::do_step(&mut inst, k as f64 * 0.01, 0.01);
    }
    inst
}

#[test]
fn every_output_declares_the_inputs_it_depends_on_directly() {
    testing::assert_feedthrough_declared(vec![
        ("steady flight", point(&[], &[], &[], 100)),
        (
            "speed-up, car flow field and a course change",
            point(
                &[],
                &[
                    ("V_k_des", 23.0),
                    ("chi_des", 0.1),
                    ("wind_car_x", 1.0),
                    ("wind_car_z", 0.5),
                ],
                &[],
                150,
            ),
        ),
        (
            "flare",
            point(
                &[],
                &[("h_des", 12.0), ("h_dot_des", -1.0)],
                &[("flare", true)],
                150,
            ),
        ),
        (
            // At 22 m/s with the envelope raised (the lower thrust bound then leaves its clamp with
            // the height command: the lower bound's slopes move with h_des).
            "flare at 22 m/s",
            point(
                &[("V_k0", 22.0), ("FW_AIRSPD_MAX", 28.0)],
                &[("V_k_des", 22.0), ("h_des", 12.0), ("h_dot_des", -1.0)],
                &[("flare", true)],
                150,
            ),
        ),
        (
            "mean wind and turbulence",
            point(
                &[("wind_x", -3.0), ("wind_y", 2.0)],
                &[("wind_car_y", 0.5)],
                &[],
                200,
            ),
        ),
        (
            "slow flight near the under-speed band",
            point(&[], &[("V_k_des", 15.5)], &[], 600),
        ),
    ]);
}
