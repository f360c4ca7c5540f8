//! Smooth switching functions shared by the hull and propulsor models.
//!
//! * `smoothstep` — the cubic 3s² − 2s³ used for the tanker's low-speed blend (models.md §3.7).
//! * `cosine_blend` — the half-cosine ramp between two angles used for the hull/propulsor
//!   interaction blend (models.md §5.2, thresholds 30°/60° from the seed paper §2.2.1) and for the
//!   tanker's large-drift blend (§3.7).

/// Cubic smoothstep: 0 for `s ≤ 0`, 1 for `s ≥ 1`, `3s² − 2s³` between (C¹ at both ends).
pub fn smoothstep(s: f64) -> f64 {
    if s <= 0.0 {
        0.0
    } else if s >= 1.0 {
        1.0
    } else {
        s * s * (3.0 - 2.0 * s)
    }
}

/// Half-cosine ramp of `x` from `lo` (value 0) to `hi` (value 1): `0.5·(1 − cos(π(x − lo)/(hi − lo)))`.
/// Constant outside the interval. C¹ continuous.
pub fn cosine_blend(x: f64, lo: f64, hi: f64) -> f64 {
    if x <= lo {
        0.0
    } else if x >= hi {
        1.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * (x - lo) / (hi - lo)).cos())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothstep_ends_and_midpoint() {
        assert_eq!(smoothstep(-1.0), 0.0);
        assert_eq!(smoothstep(2.0), 1.0);
        assert!((smoothstep(0.5) - 0.5).abs() < 1e-15);
        // C1: slope at the ends vanishes.
        let h = 1e-6;
        assert!((smoothstep(h) - smoothstep(0.0)) / h < 1e-5);
        assert!((smoothstep(1.0) - smoothstep(1.0 - h)) / h < 1e-5);
    }

    #[test]
    fn cosine_blend_is_monotone_and_symmetric() {
        let (lo, hi) = (30f64.to_radians(), 60f64.to_radians());
        assert_eq!(cosine_blend(0.0, lo, hi), 0.0);
        assert_eq!(cosine_blend(1.2, lo, hi), 1.0);
        assert!((cosine_blend(45f64.to_radians(), lo, hi) - 0.5).abs() < 1e-12);
        let mut prev = 0.0;
        for i in 0..=100 {
            let x = lo + (hi - lo) * f64::from(i) / 100.0;
            let b = cosine_blend(x, lo, hi);
            assert!(b >= prev - 1e-15);
            prev = b;
        }
    }
}
