//! Small numerical tools of the propeller models: a bracketing root finder, polynomials in J,
//! the cubic-Hermite bridge segment, a C¹ smoothstep ramp and a central difference.
//!
//! * Root finder: scan `[x_lo, x_hi]` in fixed steps for the first sign change, then bisect
//!   the bracket to machine precision. It cannot diverge and finds the *first* zero crossing,
//!   which is what the open-water constructions need (J_0 where K_T = 0, the J where K_Q = 0).
//! * Cubic Hermite on `[x0, x1]` (models.md §5.5 step 4):
//!   `p(t) = h00(t) y0 + h10(t) h m0 + h01(t) y1 + h11(t) h m1`, `t = (x − x0)/h`, `h = x1 − x0`,
//!   with `h00 = 2t³ − 3t² + 1`, `h10 = t³ − 2t² + t`, `h01 = −2t³ + 3t²`, `h11 = t³ − t²`.
//!   It reproduces value and slope at both ends.

/// Finds the first zero crossing of `f` in `[x_lo, x_hi]`.
///
/// The interval is scanned in steps of at most `step` (> 0); the first sub-interval whose ends
/// have opposite signs (or an end where `f` is exactly zero) is bisected until its width is
/// below `1e-14·max(1, |x|)`. Returns `None` if no sign change is found or `f` is not finite
/// at a scanned point.
pub fn first_root<F: Fn(f64) -> f64>(f: F, x_lo: f64, x_hi: f64, step: f64) -> Option<f64> {
    if !(x_lo.is_finite() && x_hi.is_finite() && step > 0.0 && x_hi > x_lo) {
        return None;
    }
    let f_lo = f(x_lo);
    if !f_lo.is_finite() {
        return None;
    }
    if f_lo == 0.0 {
        return Some(x_lo);
    }
    let steps = ((x_hi - x_lo) / step).ceil().max(1.0);
    let dx = (x_hi - x_lo) / steps;
    let mut a = x_lo;
    let mut fa = f_lo;
    let mut i = 1.0;
    while i <= steps {
        let b = if i == steps { x_hi } else { x_lo + i * dx };
        let fb = f(b);
        if !fb.is_finite() {
            return None;
        }
        if fb == 0.0 {
            return Some(b);
        }
        if (fa < 0.0) != (fb < 0.0) {
            return Some(bisect(&f, a, fa, b));
        }
        a = b;
        fa = fb;
        i += 1.0;
    }
    None
}

/// Bisects a bracket `[a, b]` with `f(a) = fa` and a sign change inside.
fn bisect<F: Fn(f64) -> f64>(f: &F, mut a: f64, mut fa: f64, mut b: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (b - a).abs() <= 1e-14 * m.abs().max(1.0) {
            return m;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fa < 0.0) == (fm < 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// Central difference `(f(x + h) − f(x − h)) / (2h)`.
pub fn central_difference<F: Fn(f64) -> f64>(f: F, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}

/// Polynomial `p(x) = SUM_i c_i x^i` with real coefficients in ascending order.
#[derive(Debug, Clone, PartialEq)]
pub struct Polynomial {
    coeffs: Vec<f64>,
}

impl Polynomial {
    /// Polynomial with ascending coefficients `c_0, c_1, …` (an empty slice is p = 0).
    pub fn new(coeffs: &[f64]) -> Self {
        Self { coeffs: coeffs.to_vec() }
    }

    /// Ascending coefficients.
    pub fn coefficients(&self) -> &[f64] {
        &self.coeffs
    }

    /// Value at `x` (Horner).
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        self.coeffs.iter().rev().fold(0.0, |acc, &c| acc * x + c)
    }

    /// Derivative `dp/dx` at `x`.
    pub fn slope(&self, x: f64) -> f64 {
        self.coeffs.iter().enumerate().skip(1).rev().fold(0.0, |acc, (i, &c)| acc * x + i as f64 * c)
    }
}

/// Cubic smoothstep: 0 for `s ≤ 0`, 1 for `s ≥ 1`, `3s² − 2s³` between (C¹, zero end slopes).
pub fn smoothstep(s: f64) -> f64 {
    if s <= 0.0 {
        0.0
    } else if s >= 1.0 {
        1.0
    } else {
        s * s * (3.0 - 2.0 * s)
    }
}

/// Cubic Hermite segment on `[x0, x1]`, stored as a cubic in `t = (x − x0)/(x1 − x0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HermiteSegment {
    /// Left end of the segment.
    pub x0: f64,
    /// Right end of the segment.
    pub x1: f64,
    /// `1/(x1 − x0)`.
    inv_h: f64,
    /// Coefficients of `p(t) = c[0] + c[1] t + c[2] t² + c[3] t³`.
    c: [f64; 4],
}

impl HermiteSegment {
    /// Builds the cubic with value `y0`, slope `m0` (per unit of `x`) at `x0` and value `y1`,
    /// slope `m1` at `x1`. Returns `None` unless `x1 > x0` and all inputs are finite.
    pub fn new(x0: f64, x1: f64, y0: f64, m0: f64, y1: f64, m1: f64) -> Option<Self> {
        let all_finite = [x0, x1, y0, m0, y1, m1].iter().all(|v| v.is_finite());
        if !all_finite || x1 <= x0 {
            return None;
        }
        let h = x1 - x0;
        let (d0, d1) = (h * m0, h * m1);
        // Expand the Hermite basis into monomials of t.
        let c = [y0, d0, -3.0 * y0 - 2.0 * d0 + 3.0 * y1 - d1, 2.0 * y0 + d0 - 2.0 * y1 + d1];
        Some(Self { x0, x1, inv_h: 1.0 / h, c })
    }

    /// Value at `x` (the cubic is extrapolated outside `[x0, x1]`).
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        let t = (x - self.x0) * self.inv_h;
        self.c[0] + t * (self.c[1] + t * (self.c[2] + t * self.c[3]))
    }

    /// Slope `dp/dx` at `x`.
    pub fn slope(&self, x: f64) -> f64 {
        let t = (x - self.x0) * self.inv_h;
        (self.c[1] + t * (2.0 * self.c[2] + 3.0 * t * self.c[3])) * self.inv_h
    }
}

/// Helpers shared by the tests of the propeller modules.
#[cfg(test)]
pub mod test_util {
    /// Second-order one-sided derivatives `(left, right)` of `f` at `x` with step `h`.
    pub fn one_sided_slopes<F: Fn(f64) -> f64>(f: F, x: f64, h: f64) -> (f64, f64) {
        let (xl, xr) = (x - 1e-12, x + 1e-12);
        let left = (3.0 * f(xl) - 4.0 * f(xl - h) + f(xl - 2.0 * h)) / (2.0 * h);
        let right = (-3.0 * f(xr) + 4.0 * f(xr + h) - f(xr + 2.0 * h)) / (2.0 * h);
        (left, right)
    }

    /// Scans one full turn of a 2π-periodic `f` in steps of `step_deg` (wrapping across
    /// 0 = 360°) and returns the worst ratio `|Δ_i| / (max(|Δ_{i−1}|, |Δ_{i+1}|) + 1e-9)` of a
    /// step to its neighbours, with the angle [deg] where it occurs. A continuous curve gives
    /// about 1; a jump gives a large ratio.
    pub fn jump_scan<F: Fn(f64) -> f64>(f: F, step_deg: f64) -> (f64, f64) {
        let n = (360.0 / step_deg).round() as i64;
        let h = step_deg.to_radians();
        let vals: Vec<f64> = (-2..=n + 2).map(|i| f(i as f64 * h)).collect();
        let d: Vec<f64> = vals.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
        let mut worst = (0.0, 0.0);
        for i in 1..d.len() - 1 {
            let r = d[i] / (d[i - 1].max(d[i + 1]) + 1e-9);
            if r > worst.0 {
                worst = (r, (i as f64 - 1.5) * step_deg);
            }
        }
        worst
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_root_finds_the_first_crossing() {
        // sin has zeros at pi, 2pi: the first one above 0.5 must be returned.
        let r = first_root(f64::sin, 0.5, 10.0, 0.1).unwrap();
        assert!((r - std::f64::consts::PI).abs() < 1e-13, "{r}");
        // Quadratic root of the MMG K_T polynomial (J_0 = 0.768 in models.md 3.4).
        let r = first_root(|j| 0.2931 - 0.2753 * j - 0.1385 * j * j, 0.0, 3.0, 0.01).unwrap();
        let exact = (-(-0.2753) - (0.2753f64.powi(2) + 4.0 * 0.1385 * 0.2931).sqrt()) / (2.0 * -0.1385);
        assert!((r - exact).abs() < 1e-12, "{r} vs {exact}");
        assert!((r - 0.768).abs() < 5e-4);
    }

    #[test]
    fn first_root_reports_absence() {
        assert!(first_root(|x| x * x + 1.0, 0.0, 5.0, 0.01).is_none());
        assert!(first_root(|_| f64::NAN, 0.0, 5.0, 0.01).is_none());
        assert!(first_root(|x| x, 1.0, 0.0, 0.01).is_none());
        assert_eq!(first_root(|x| x, 0.0, 1.0, 0.1), Some(0.0));
    }

    #[test]
    fn hermite_matches_end_values_and_slopes() {
        let s = HermiteSegment::new(0.3, 0.8, 1.5, -2.0, -0.25, 0.7).unwrap();
        assert!((s.value(0.3) - 1.5).abs() < 1e-14);
        assert!((s.value(0.8) + 0.25).abs() < 1e-14);
        assert!((s.slope(0.3) + 2.0).abs() < 1e-12);
        assert!((s.slope(0.8) - 0.7).abs() < 1e-12);
        // Slope agrees with a central difference of the value.
        let x = 0.55;
        let fd = central_difference(|x| s.value(x), x, 1e-6);
        assert!((fd - s.slope(x)).abs() < 1e-8);
        // A cubic is reproduced exactly.
        let f = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x - 3.0 * x * x * x;
        let df = |x: f64| -2.0 + x - 9.0 * x * x;
        let s = HermiteSegment::new(-1.0, 2.0, f(-1.0), df(-1.0), f(2.0), df(2.0)).unwrap();
        assert!((s.value(0.7) - f(0.7)).abs() < 1e-12);
        assert!(HermiteSegment::new(1.0, 1.0, 0.0, 0.0, 0.0, 0.0).is_none());
        assert!(HermiteSegment::new(0.0, 1.0, f64::NAN, 0.0, 0.0, 0.0).is_none());
    }

    #[test]
    fn polynomial_horner() {
        let p = Polynomial::new(&[1.0, -2.0, 0.5, 3.0]);
        let x: f64 = 0.7;
        assert!((p.value(x) - (1.0 - 2.0 * x + 0.5 * x * x + 3.0 * x.powi(3))).abs() < 1e-14);
        assert!((p.slope(x) - (-2.0 + x + 9.0 * x * x)).abs() < 1e-14);
        assert_eq!(Polynomial::new(&[]).value(2.0), 0.0);
        assert_eq!(Polynomial::new(&[4.0]).slope(2.0), 0.0);
    }

    #[test]
    fn smoothstep_is_c1() {
        assert_eq!(smoothstep(-0.1), 0.0);
        assert_eq!(smoothstep(1.1), 1.0);
        assert!((smoothstep(0.5) - 0.5).abs() < 1e-15);
        let h = 1e-7;
        assert!(smoothstep(h) / h < 1e-6);
        assert!((1.0 - smoothstep(1.0 - h)) / h < 1e-6);
    }
}
