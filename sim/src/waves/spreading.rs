//! Directional spreading of a short-crested sea: the cos-2s function of Longuet-Higgins,
//! Cartwright & Smith (1963), "Observations of the directional spectrum of sea waves using the
//! motions of a floating buoy" (Ocean Wave Spectra, Prentice-Hall), as Goda (2000), *Random
//! Seas and Design of Maritime Structures*, §2.3 uses it:
//!
//! D(θ) = G(s)·cos^2s((θ − θ̄)/2), θ − θ̄ in [−π, π], G(s) = Γ(s + 1) / (2√π·Γ(s + ½)),
//!
//! normalised so that ∫ D dθ = 1 over the circle (checked numerically in the tests). θ̄ is the
//! mean direction the waves travel; s sets the spread: its mean cosine is
//! E[cos(θ − θ̄)] = s/(s + 1). Goda's guide: s ≈ 10 for wind waves, 25 for swell of short decay
//! distance, 75 for long swell. The spreading is taken independent of frequency [A].
//!
//! Component directions are drawn by inverse transform sampling of D's cumulative, one
//! direction per frequency component (the "single-summation" model: each frequency carries one
//! direction, so the sea stays ergodic and no two components share a frequency), from
//! stratified quantiles (i + u_i)/N in a random order, so the N directions honour D however
//! few there are.

use std::f64::consts::PI;

/// Largest spreading exponent accepted [A] (beyond it the sea is long-crested in all but name).
pub const MAX_S: f64 = 1000.0;

/// Points of the cumulative table over [−π, π].
const TABLE_POINTS: usize = 8193;

/// ln Γ(x) for x ≥ ½, by the Lanczos approximation (g = 7, 9 terms; relative error below 10⁻¹⁴,
/// Press et al., *Numerical Recipes*, 3rd ed., §6.1, with Godfrey's coefficients).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    let x = x - 1.0;
    let mut sum = C[0];
    for (i, c) in C.iter().enumerate().skip(1) {
        sum += c / (x + i as f64);
    }
    let t = x + G + 0.5;
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + sum.ln()
}

/// A cos-2s spreading function with its cumulative, for sampling.
#[derive(Clone, Debug, PartialEq)]
pub struct Spreading {
    s: f64,
    /// ln G(s).
    ln_norm: f64,
    /// The cumulative of D at θ_j = −π + j·2π/(TABLE_POINTS − 1), from 0 to 1.
    cdf: Vec<f64>,
}

impl Spreading {
    /// The spreading of exponent `s` (0 < s ≤ [`MAX_S`]).
    pub fn new(s: f64) -> Result<Self, super::WaveError> {
        if !(s.is_finite() && s > 0.0 && s <= MAX_S) {
            return Err(super::WaveError::field("spreading_s", s, format!("a cos-2s spreading exponent above 0 and at most {MAX_S}")));
        }
        let ln_norm = ln_gamma(s + 1.0) - ln_gamma(s + 0.5) - (2.0 * PI.sqrt()).ln();
        let mut this = Self { s, ln_norm, cdf: Vec::with_capacity(TABLE_POINTS) };
        let h = 2.0 * PI / (TABLE_POINTS - 1) as f64;
        let mut acc = 0.0;
        let mut prev = this.density(-PI);
        this.cdf.push(0.0);
        for j in 1..TABLE_POINTS {
            let d = this.density(-PI + j as f64 * h);
            acc += 0.5 * (prev + d) * h;
            this.cdf.push(acc);
            prev = d;
        }
        // The trapezoid total is 1 to within the table's resolution; make the ends exact.
        let total = acc;
        for c in &mut this.cdf {
            *c /= total;
        }
        Ok(this)
    }

    /// The exponent s.
    pub fn s(&self) -> f64 {
        self.s
    }

    /// D at an angle `dtheta` [rad] from the mean direction [1/rad] (2π-periodic).
    pub fn density(&self, dtheta: f64) -> f64 {
        let c = (0.5 * dtheta).cos().abs();
        if c == 0.0 { 0.0 } else { (self.ln_norm + 2.0 * self.s * c.ln()).exp() }
    }

    /// The mean cosine E[cos(θ − θ̄)] = s/(s + 1).
    pub fn mean_cosine(&self) -> f64 {
        self.s / (self.s + 1.0)
    }

    /// The angle from the mean direction [rad] below which a fraction `u` in [0, 1] of the
    /// energy lies (the inverse of the cumulative, interpolated linearly in the table).
    pub fn quantile(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        let h = 2.0 * PI / (TABLE_POINTS - 1) as f64;
        // First index whose cumulative reaches u.
        let j = self.cdf.partition_point(|&c| c < u).clamp(1, TABLE_POINTS - 1);
        let (c0, c1) = (self.cdf[j - 1], self.cdf[j]);
        let frac = if c1 > c0 { (u - c0) / (c1 - c0) } else { 0.5 };
        -PI + (j as f64 - 1.0 + frac) * h
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let mut s = f(a) + f(b);
        for i in 1..n {
            s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn ln_gamma_matches_known_values() {
        for (x, g) in [(0.5, PI.sqrt()), (1.0, 1.0), (1.5, 0.5 * PI.sqrt()), (5.0, 24.0), (10.5, 1_133_278.388_948_785_4)] {
            assert!((ln_gamma(x) - f64::ln(g)).abs() < 1e-12, "Γ({x})");
        }
    }

    #[test]
    fn spreading_integrates_to_one_and_has_its_mean_cosine() {
        for s in [0.5, 1.0, 2.5, 10.0, 25.0, 75.0, 300.0, MAX_S] {
            let d = Spreading::new(s).unwrap();
            let total = simpson(|t| d.density(t), -PI, PI, 20_000);
            assert!((total - 1.0).abs() < 1e-9, "s {s}: ∫D = {total}");
            let mc = simpson(|t| t.cos() * d.density(t), -PI, PI, 20_000);
            assert!((mc - d.mean_cosine()).abs() < 1e-9, "s {s}: {mc}");
            // Symmetric about the mean direction, largest there.
            assert!((d.density(0.3) - d.density(-0.3)).abs() < 1e-15);
            assert!(d.density(0.0) > d.density(0.1));
        }
        // s = 1: D = (1 + cos θ)/(2π).
        let d = Spreading::new(1.0).unwrap();
        for t in [-3.0, -1.0, 0.0, 0.7, 2.0] {
            assert!((d.density(t) - (1.0 + f64::cos(t)) / (2.0 * PI)).abs() < 1e-14);
        }
    }

    #[test]
    fn quantiles_invert_the_cumulative() {
        let d = Spreading::new(10.0).unwrap();
        assert!(d.quantile(0.5).abs() < 1e-9);
        let wide = Spreading::new(1.0).unwrap();
        assert!((wide.quantile(0.0) + PI).abs() < 1e-9 && (wide.quantile(1.0) - PI).abs() < 1e-9);
        for u in [0.01, 0.1, 0.3, 0.77, 0.95] {
            let t = d.quantile(u);
            let c = simpson(|x| d.density(x), -PI, t, 20_000);
            assert!((c - u).abs() < 1e-6, "u {u}: F(Q(u)) = {c}");
            assert!((d.quantile(1.0 - u) + t).abs() < 1e-9, "symmetric");
        }
    }

    #[test]
    fn bad_exponents_are_refused() {
        for s in [0.0, -1.0, f64::NAN, MAX_S * 2.0] {
            assert!(Spreading::new(s).is_err(), "{s}");
        }
    }
}
