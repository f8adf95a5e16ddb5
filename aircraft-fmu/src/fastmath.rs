//! Arc tangent and arc sine in pure Rust (the fdlibm `s_atan.c` algorithm: argument reduction to
//! `|x| < 7/16` with the table `atan(0.5), atan(1), atan(1.5), pi/2` split in high and low parts, then
//! an 11-term odd polynomial). Error below 2 ulp over the whole range (tested against `std`).
//!
//! Why: glibc's correctly rounded `atan2` costs 40-50 ns and the hot path needs six per internal step
//! (angle of attack in every RK4 stage, roll, course); this version is several times faster and gives
//! the same bits on every platform, which keeps runs reproducible across C libraries.

use fmi2_export::ClampOrNan;

const ATANHI: [f64; 4] = [
    4.636_476_090_008_061e-1,
    std::f64::consts::FRAC_PI_4,
    9.827_937_232_473_29e-1,
    std::f64::consts::FRAC_PI_2,
];
const ATANLO: [f64; 4] = [
    2.269_877_745_296_168_7e-17,
    3.061_616_997_868_383e-17,
    1.390_331_103_123_099_8e-17,
    6.123_233_995_736_766e-17,
];
const AT: [f64; 11] = [
    3.333_333_333_333_293e-1,
    -1.999_999_999_987_648_3e-1,
    1.428_571_427_250_346_6e-1,
    -1.111_111_040_546_235_6e-1,
    9.090_887_133_436_507e-2,
    -7.691_876_205_044_83e-2,
    6.661_073_137_387_531e-2,
    -5.833_570_133_790_573e-2,
    4.976_877_994_615_932e-2,
    -3.653_157_274_421_691_6e-2,
    1.628_582_011_536_578_2e-2,
];

/// Arc tangent, rad.
#[inline]
pub fn atan(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let neg = x < 0.0;
    let mut a = x.abs();
    if a >= 7.378_697_629_483_821e19 {
        // 2^66: atan is pi/2 to double precision.
        let z = ATANHI[3] + ATANLO[3];
        return if neg { -z } else { z };
    }
    let id: i32;
    if a < 0.4375 {
        if a < 7.450_580_596_923_828e-9 {
            // 2^-27: atan(x) = x to double precision.
            return x;
        }
        id = -1;
    } else if a < 1.1875 {
        if a < 0.6875 {
            id = 0;
            a = (2.0 * a - 1.0) / (2.0 + a);
        } else {
            id = 1;
            a = (a - 1.0) / (a + 1.0);
        }
    } else if a < 2.4375 {
        id = 2;
        a = (a - 1.5) / (1.0 + 1.5 * a);
    } else {
        id = 3;
        a = -1.0 / a;
    }
    let z = a * a;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    if id < 0 {
        let r = a - a * (s1 + s2);
        return if neg { -r } else { r };
    }
    let i = id as usize;
    let r = ATANHI[i] - ((a * (s1 + s2) - ATANLO[i]) - a);
    if neg { -r } else { r }
}

/// Four-quadrant arc tangent of `y / x`, rad in [-pi, pi] (special values as `std`).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    if x > 0.0 {
        atan(y / x)
    } else if x < 0.0 {
        let a = atan(y / x);
        if y.is_sign_negative() { a - PI } else { a + PI }
    } else if y.is_nan() || x.is_nan() || y == 0.0 {
        y.atan2(x)
    } else if y > 0.0 {
        FRAC_PI_2
    } else {
        -FRAC_PI_2
    }
}

const PS: [f64; 6] = [
    1.666_666_666_666_666_6e-1,
    -3.255_658_186_224_009e-1,
    2.012_125_321_348_629_3e-1,
    -4.005_553_450_067_941e-2,
    7.915_349_942_898_145e-4,
    3.479_331_075_960_212e-5,
];
const QS: [f64; 4] = [
    -2.403_394_911_734_414,
    2.020_945_760_233_505_7,
    -6.882_839_716_054_533e-1,
    7.703_815_055_590_194e-2,
];

/// Arc sine for `x` in [-1, 1] (clamped), rad. For `|x| < 0.5` (sideslip, pitch in normal flight) the
/// fdlibm rational approximation `x + x R(x^2)`; otherwise `atan2(x, sqrt(1 - x^2))`.
#[inline]
pub fn asin(x: f64) -> f64 {
    let x = x.clamp_or_nan(-1.0, 1.0);
    if x.abs() < 0.5 {
        if x.abs() < 7.450_580_596_923_828e-9 {
            return x;
        }
        let t = x * x;
        let p = t * (PS[0] + t * (PS[1] + t * (PS[2] + t * (PS[3] + t * (PS[4] + t * PS[5])))));
        let q = 1.0 + t * (QS[0] + t * (QS[1] + t * (QS[2] + t * QS[3])));
        return x + x * (p / q);
    }
    atan2(x, ((1.0 - x) * (1.0 + x)).sqrt())
}

/// `alpha_ref + atan(x)` for the small `x = tan(alpha - alpha_ref)` of a nearby angle: the odd series to
/// `x^7` (error below `x^9/9`, i.e. below 1e-19 rad for `|x| < 0.01`). Returns `None` when `x` is not small.
#[inline]
pub fn near_angle(alpha_ref: f64, num: f64, den: f64) -> Option<f64> {
    if den > 0.0 && num.abs() < 0.01 * den {
        let x = num / den;
        let x2 = x * x;
        Some(alpha_ref + x * (1.0 - x2 * (1.0 / 3.0 - x2 * (0.2 - x2 * (1.0 / 7.0)))))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let m = a.abs().max(b.abs());
        (a - b).abs() / (m * f64::EPSILON)
    }

    #[test]
    fn atan_and_atan2_match_std_within_two_ulp() {
        let mut r = fmi2_export::rng::Rng::new(3);
        let mut worst: f64 = 0.0;
        for k in 0..200_000 {
            let scale = 10f64.powi((k % 12) - 6);
            let x = (r.uniform() * 2.0 - 1.0) * scale * 5.0;
            let y = (r.uniform() * 2.0 - 1.0) * scale;
            worst = worst.max(ulps(atan(x), x.atan()));
            worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
        for &(y, x) in &[
            (0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, 0.0),
            (1e300, 1e-300),
        ] {
            assert_eq!(atan2(y, x), f64::atan2(y, x), "{y} {x}");
        }
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(1e30), std::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn asin_matches_std() {
        for k in 0..=20000 {
            let x = -1.0 + k as f64 / 10000.0;
            assert!((asin(x) - x.asin()).abs() < 4e-16, "{x}");
            if x.abs() < 0.5 {
                assert!(ulps(asin(x), x.asin()) <= 2.0, "{x}");
            }
        }
        assert_eq!(asin(1e-12), 1e-12);
    }

    #[test]
    fn near_angle_matches_atan_for_small_differences() {
        let a_ref: f64 = 0.1;
        for &d in &[1e-9, -3e-6, 1e-4, -2e-3, 9e-3] {
            let a = a_ref + d;
            let (num, den) = (
                a.sin() * a_ref.cos() - a.cos() * a_ref.sin(),
                a.cos() * a_ref.cos() + a.sin() * a_ref.sin(),
            );
            let got = near_angle(a_ref, num, den).unwrap();
            assert!((got - a).abs() < 1e-16, "{d}: {}", got - a);
        }
        assert!(near_angle(0.0, 0.5, 1.0).is_none());
        assert!(near_angle(0.0, 0.0, -1.0).is_none());
    }
}
