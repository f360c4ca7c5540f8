//! Smooth switching functions shared by the hull and propulsor models.
//!
//! * `smoothstep` — the cubic 3s² − 2s³ used for the tanker's low-speed blend (models.md §3.7).
//! * `cosine_blend` — the half-cosine ramp between two angles used for the hull/propulsor
//!   interaction blend (models.md §5.2, thresholds 30°/60° from the seed paper §2.2.1) and for the
//!   tanker's large-drift blend (§3.7); `AngleBand` applies it to a velocity's angle, taking the
//!   angle only inside the ramp.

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
        0.5 * (1.0 - crate::trig::cos(std::f64::consts::PI * (x - lo) / (hi - lo)))
    }
}

/// A [`cosine_blend`] of the angle of a velocity (x, y) to the x axis, |atan2(y, x)|, from `lo`
/// to `hi` (0 ≤ lo < hi ≤ π): the angle is computed only inside the band. Outside it the blend
/// is constant and the velocity is compared with the band's edges by their cosines
/// (|β| ≤ lo ⇔ x ≥ |v| cos lo), which costs a multiplication instead of an `atan2`.
/// At an edge the two tests may round to different sides; the blend is then 0 or 1 to within
/// rounding either way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleBand {
    lo: f64,
    hi: f64,
    cos_lo: f64,
    cos_hi: f64,
}

impl AngleBand {
    /// The band from `lo` to `hi` [rad].
    pub fn new(lo: f64, hi: f64) -> Self {
        Self { lo, hi, cos_lo: lo.cos(), cos_hi: hi.cos() }
    }

    /// The blend at the velocity (x, y), whose magnitude is `speed` (≥ 0): 0 at and below `lo`,
    /// 1 at and beyond `hi`. A zero velocity is at angle 0.
    #[inline]
    pub fn weight(&self, x: f64, y: f64, speed: f64) -> f64 {
        if x >= speed * self.cos_lo {
            0.0
        } else if x <= speed * self.cos_hi {
            1.0
        } else {
            cosine_blend(crate::trig::atan2(y, x).abs(), self.lo, self.hi)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_angle_band_is_the_cosine_blend_of_the_velocity_angle() {
        let band = AngleBand::new(30f64.to_radians(), 60f64.to_radians());
        assert_eq!(band.weight(0.0, 0.0, 0.0), cosine_blend(0.0, band.lo, band.hi));
        for k in 0..=7200 {
            let beta = -std::f64::consts::PI + f64::from(k) * std::f64::consts::TAU / 7200.0;
            for speed in [1e-3, 1.0, 7.5] {
                let (x, y) = (speed * beta.cos(), speed * beta.sin());
                let s = x.hypot(y);
                let want = cosine_blend(crate::trig::atan2(y, x).abs(), band.lo, band.hi);
                let got = band.weight(x, y, s);
                assert!((got - want).abs() < 1e-12, "β {beta}, speed {speed}: {got} against {want}");
                // Inside the band the very same expression is evaluated.
                let a = crate::trig::atan2(y, x).abs();
                if a > band.lo + 1e-9 && a < band.hi - 1e-9 {
                    assert_eq!(got, want);
                }
            }
        }
    }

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
