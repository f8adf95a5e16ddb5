//! The ground vehicle's time stamp `t_g`: it reads back what was written, it does not change the
//! free flight (only the carried phase extrapolates the car's position), and a stamp that is not
//! within one communication step of the model time is ignored with one warning.

mod common;
use common::{has_log, init_with};
use fmi2_export::Status;

const H: f64 = 0.01;

#[test]
fn a_stamp_within_the_step_is_accepted_and_reads_back() {
    let mut a = init_with(&[]);
    let mut b = init_with(&[]);
    for k in 0..50 {
        let t = k as f64 * H;
        // a: the car's stamp of the step's end (the car stepped first); b: no stamp.
        a.set("t_g", t + H);
        assert_eq!(a.get("t_g"), t + H);
        assert_eq!(a.do_step(t, H), Status::Ok);
        assert_eq!(b.do_step(t, H), Status::Ok);
    }
    for v in ["x", "y", "h", "V_k"] {
        assert_eq!(
            a.get(v),
            b.get(v),
            "{v}: free flight does not use the stamp"
        );
    }
}

#[test]
fn a_stamp_far_from_the_model_time_is_ignored_with_one_warning() {
    let mut a = init_with(&[]);
    assert_eq!(a.do_step(0.0, H), Status::Ok);
    a.set("t_g", 5.0);
    assert_eq!(a.do_step(H, H), Status::Warning);
    assert!(
        has_log(
            &a,
            "input t_g ignored, its inputs taken at the time of their write (warned once): time stamp 5 s is not within one communication step"
        ),
        "{:?}",
        fmi2_export::testing::log_tail(&a)
    );
    a.set("t_g", 5.0);
    assert_eq!(a.do_step(2.0 * H, H), Status::Ok, "warned once");
}
