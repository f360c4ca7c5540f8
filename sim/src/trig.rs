//! Sine, cosine, tangent and the two-argument arctangent for the equations of motion: the
//! FreeBSD/musl kernels of the `libm` crate.
//!
//! Two reasons to use them rather than the system library's `sin_cos`:
//! * **The same bits on every processor.** The system library chooses its implementation at run
//!   time by the processor's features (an FMA variant on newer x86 processors, another without),
//!   and the variants may differ in the last bit; these kernels use only additions and
//!   multiplications, which Rust never fuses, so a run's outputs do not depend on the machine.
//! * **Cost.** The rotation matrices of every vessel, towline end and drive take several sines
//!   and cosines per derivative evaluation, and every drive's four-quadrant curves an
//!   arctangent and a tangent; the system library's versions save and restore the
//!   floating-point environment on every call. Measured on the two-tug escort (instructions per
//!   step, `callgrind`): the sines and cosines 19.1 k with the system library, 14.7 k with these.
//!
//! Accuracy: below 1 ulp (the kernels' documented bound), as the system library's; the tests
//! compare the two.

/// `(sin x, cos x)` [x in radians].
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `cos x` [x in radians].
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `atan2(y, x)` [rad], in [−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `tan x` [x in radians].
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[cfg(test)]
mod tests {
    use super::{atan2, cos, sin_cos, tan};

    fn close(a: f64, b: f64) -> bool {
        // Each within 1 ulp of the exact value: within 2 of each other.
        (a - b).abs() <= 2.0 * f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
    }

    #[test]
    fn the_arctangent_tangent_and_cosine_agree_with_the_system_library_and_keep_signs() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let a = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 20.0;
            let b = (((seed >> 3) & 0xffff) as f64 / 65536.0 - 0.5) * 20.0;
            assert!(close(atan2(a, b), a.atan2(b)), "atan2({a}, {b})");
            let t = a * 0.15;
            assert!(close(tan(t), t.tan()), "tan {t}");
            assert!(close(cos(a), a.cos()), "cos {a}");
        }
        // The quadrants and signed zeros that the four-quadrant propeller curves rely on.
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(atan2(-0.0, -1.0), -std::f64::consts::PI);
        assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }

    #[test]
    fn sines_and_cosines_agree_with_the_system_library_and_keep_the_identities() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let x = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2e3;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(close(s, s0), "sin {x}: {s} against {s0}");
            assert!(close(c, c0), "cos {x}: {c} against {c0}");
            assert!((s * s + c * c - 1.0).abs() < 4.0 * f64::EPSILON, "{x}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
        // Odd and even.
        for x in [1e-9, 0.3, 1.7, 40.0, 1e5] {
            let ((s, c), (sm, cm)) = (sin_cos(x), sin_cos(-x));
            assert_eq!((sm, cm), (-s, c), "{x}");
        }
    }
}
