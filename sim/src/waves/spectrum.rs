//! Wave spectra: one-sided S(ω) in m²·s/rad of the circular frequency ω [rad/s].
//!
//! All three are of the form S(ω) = A·ω⁻⁵·exp(−B·ω⁻⁴), the JONSWAP one multiplied by its peak
//! enhancement:
//!
//! * **Pierson–Moskowitz** in Hs and the peak period Tp (DNV-RP-C205 (2010) §3.5.5.1, eq.
//!   3.5.5.1-1; the project's environment reference §3.1):
//!   S_PM(ω) = (5/16)·Hs²·ω_p⁴·ω⁻⁵·exp(−(5/4)(ω_p/ω)⁴), ω_p = 2π/Tp. Its zeroth moment is
//!   exactly m0 = A/(4B) = Hs²/16 and its peak is at ω_p.
//! * **JONSWAP** (DNV-RP-C205 (2010) §3.5.5.1, eq. 3.5.5.1-2):
//!   S_J(ω) = A_γ·S_PM(ω)·γ^exp(−½((ω − ω_p)/(σ·ω_p))²), with σ = 0.07 for ω ≤ ω_p and 0.09 above,
//!   and the normalising factor A_γ = 1 − 0.287·ln γ. γ = 3.3 by default (the mean JONSWAP
//!   value, DNV §3.5.5.5). A_γ is an approximation: m0 is Hs²/16 within 0.25 % for γ in
//!   [1, 5] and 1.75 % low at γ = 7 (measured in the tests; Hs within 0.9 %), exactly so at
//!   γ = 1, where S_J = S_PM. The range of γ
//!   accepted is [1, 7] [A]: DNV's own recommendation for γ from Tp/√Hs spans [1, 5]
//!   ([`dnv_gamma`]), and measured JONSWAP seas rarely exceed 7.
//! * **ITTC (1978) two-parameter** spectrum, the Bretschneider form in Hs and the mean period
//!   T1 = 2π·m0/m1 (15th ITTC, 1978; the reference §3.1): A = 173·Hs²/T1⁴, B = 691/T1⁴. The
//!   command line's `--tp` is the **peak** period for every spectrum: for ITTC it is converted with
//!   T1 = 0.772·Tp, the relation of the Pierson–Moskowitz shape (DNV-RP-C205 §3.5.5.4); the
//!   peak then falls at Tp (within 0.04 %) and m0 = 173/2764·Hs², 0.14 % above Hs²/16 (the
//!   rounding of ITTC's constants).
//!
//! Moments are integrated numerically (composite Simpson in ln ω, [`Spectrum::moment`]); the
//! frequency range that holds a given fraction of m0 is [`Spectrum::energy_range`]; the peak
//! period of a measured spectrum, by fitting the family's shape, is [`fitted_peak_period`].

use std::f64::consts::PI;

use super::WaveError;
use crate::units::GRAVITY;

/// The JONSWAP width parameter below the peak, σ_a (DNV-RP-C205 §3.5.5.1).
pub const SIGMA_BELOW_PEAK: f64 = 0.07;
/// The JONSWAP width parameter above the peak, σ_b (DNV-RP-C205 §3.5.5.1).
pub const SIGMA_ABOVE_PEAK: f64 = 0.09;
/// The mean JONSWAP peak enhancement factor (DNV-RP-C205 §3.5.5.5).
pub const DEFAULT_GAMMA: f64 = 3.3;
/// The range of the peak enhancement factor accepted [A] (see the module doc).
pub const GAMMA_RANGE: (f64, f64) = (1.0, 7.0);
/// T1/Tp of the Pierson–Moskowitz shape (DNV-RP-C205 §3.5.5.4), used to give the ITTC spectrum
/// its mean period from a peak period.
pub const ITTC_T1_OVER_TP: f64 = 0.772;
/// The ITTC (1978) two-parameter spectrum's constants: A = 173·Hs²/T1⁴, B = 691/T1⁴.
pub const ITTC_A: f64 = 173.0;
/// See [`ITTC_A`].
pub const ITTC_B: f64 = 691.0;
/// Largest significant wave height accepted [m] [A] (the largest measured are near 20 m).
pub const MAX_HS_M: f64 = 30.0;
/// Largest peak period accepted [s] [A] (long swell reaches 25 s).
pub const MAX_TP_S: f64 = 40.0;

/// The spectral families.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpectrumKind {
    /// JONSWAP with a peak enhancement factor γ.
    Jonswap,
    /// Pierson–Moskowitz in Hs and Tp.
    PiersonMoskowitz,
    /// ITTC (1978) two-parameter (Bretschneider in Hs and T1 = 0.772·Tp).
    Ittc,
}

impl SpectrumKind {
    /// The names a file or the command line uses.
    pub const NAMES: [&'static str; 3] = ["jonswap", "pm", "ittc"];

    /// The short name (`jonswap`, `pm`, `ittc`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Jonswap => "jonswap",
            Self::PiersonMoskowitz => "pm",
            Self::Ittc => "ittc",
        }
    }

    /// The kind of a short name, if it is one.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "jonswap" => Some(Self::Jonswap),
            "pm" => Some(Self::PiersonMoskowitz),
            "ittc" => Some(Self::Ittc),
            _ => None,
        }
    }

    /// The full name with its source, for output.
    pub fn title(self) -> &'static str {
        match self {
            Self::Jonswap => "JONSWAP (DNV-RP-C205)",
            Self::PiersonMoskowitz => "Pierson-Moskowitz (DNV-RP-C205)",
            Self::Ittc => "ITTC 1978 two-parameter",
        }
    }
}

/// A wave spectrum, its parameters checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum {
    kind: SpectrumKind,
    hs_m: f64,
    tp_s: f64,
    gamma: f64,
    /// A of A·ω⁻⁵·exp(−B·ω⁻⁴) [m²·rad⁴/s⁴], A_γ included for JONSWAP.
    a: f64,
    /// B [rad⁴/s⁴].
    b: f64,
    /// The peak frequency [rad/s].
    omega_p: f64,
}

impl Spectrum {
    /// A spectrum of `kind` for the significant wave height `hs_m` [m] and the peak period
    /// `tp_s` [s]; `gamma` is JONSWAP's peak enhancement factor and must be 1 for the others
    /// (their shape is JONSWAP's at γ = 1).
    pub fn new(kind: SpectrumKind, hs_m: f64, tp_s: f64, gamma: f64) -> Result<Self, WaveError> {
        if !(hs_m.is_finite() && hs_m > 0.0 && hs_m <= MAX_HS_M) {
            return Err(WaveError::field("hs_m", hs_m, format!("a significant wave height above 0 m and at most {MAX_HS_M} m")));
        }
        if !(tp_s.is_finite() && tp_s > 0.0 && tp_s <= MAX_TP_S) {
            return Err(WaveError::field("tp_s", tp_s, format!("a peak period above 0 s and at most {MAX_TP_S} s")));
        }
        let (lo, hi) = GAMMA_RANGE;
        match kind {
            SpectrumKind::Jonswap if !(gamma.is_finite() && (lo..=hi).contains(&gamma)) => {
                return Err(WaveError::field("gamma", gamma, format!("a JONSWAP peak enhancement factor in [{lo}, {hi}]")));
            }
            SpectrumKind::PiersonMoskowitz | SpectrumKind::Ittc if gamma != 1.0 => {
                return Err(WaveError::field("gamma", gamma, "no gamma: it applies to the JONSWAP spectrum only".to_string()));
            }
            _ => {}
        }
        let (a, b, omega_p) = match kind {
            SpectrumKind::Jonswap | SpectrumKind::PiersonMoskowitz => {
                let wp = 2.0 * PI / tp_s;
                let a_gamma = 1.0 - 0.287 * gamma.ln();
                (a_gamma * 5.0 / 16.0 * hs_m * hs_m * wp.powi(4), 1.25 * wp.powi(4), wp)
            }
            SpectrumKind::Ittc => {
                let t1 = ITTC_T1_OVER_TP * tp_s;
                let (a, b) = (ITTC_A * hs_m * hs_m / t1.powi(4), ITTC_B / t1.powi(4));
                // dS/dω = 0 at ω⁴ = 4B/5.
                (a, b, (0.8 * b).powf(0.25))
            }
        };
        Ok(Self { kind, hs_m, tp_s, gamma, a, b, omega_p })
    }

    /// Pierson–Moskowitz in Hs [m] and Tp [s].
    pub fn pierson_moskowitz(hs_m: f64, tp_s: f64) -> Result<Self, WaveError> {
        Self::new(SpectrumKind::PiersonMoskowitz, hs_m, tp_s, 1.0)
    }

    /// JONSWAP in Hs [m], Tp [s] and γ.
    pub fn jonswap(hs_m: f64, tp_s: f64, gamma: f64) -> Result<Self, WaveError> {
        Self::new(SpectrumKind::Jonswap, hs_m, tp_s, gamma)
    }

    /// ITTC in Hs [m] and the peak period Tp [s] (T1 = 0.772·Tp).
    pub fn ittc(hs_m: f64, tp_s: f64) -> Result<Self, WaveError> {
        Self::new(SpectrumKind::Ittc, hs_m, tp_s, 1.0)
    }

    /// The family.
    pub fn kind(&self) -> SpectrumKind {
        self.kind
    }

    /// The significant wave height asked for [m].
    pub fn hs_m(&self) -> f64 {
        self.hs_m
    }

    /// The peak period asked for [s].
    pub fn tp_s(&self) -> f64 {
        self.tp_s
    }

    /// JONSWAP's γ (1 for the Pierson–Moskowitz-shaped spectra).
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The ITTC spectrum's mean period T1 [s] (`None` for the others).
    pub fn ittc_t1_s(&self) -> Option<f64> {
        (self.kind == SpectrumKind::Ittc).then_some(ITTC_T1_OVER_TP * self.tp_s)
    }

    /// The frequency of the spectrum's peak [rad/s]: 2π/Tp for PM and JONSWAP, (4B/5)^¼ for ITTC.
    pub fn peak_omega(&self) -> f64 {
        self.omega_p
    }

    /// The spectral density S(ω) [m²·s/rad] (0 for ω ≤ 0).
    pub fn density(&self, omega: f64) -> f64 {
        if omega.is_nan() || omega <= 0.0 {
            return 0.0;
        }
        let inv4 = 1.0 / (omega * omega * omega * omega);
        let base = self.a * inv4 / omega * (-self.b * inv4).exp();
        if self.kind != SpectrumKind::Jonswap || self.gamma == 1.0 {
            return base;
        }
        let sigma = if omega <= self.omega_p { SIGMA_BELOW_PEAK } else { SIGMA_ABOVE_PEAK };
        let r = (omega - self.omega_p) / (sigma * self.omega_p);
        base * self.gamma.powf((-0.5 * r * r).exp())
    }

    /// The closed-form m0 = A/(4B) [m²] of the A·ω⁻⁵·exp(−Bω⁻⁴) form (JONSWAP: of its
    /// Pierson–Moskowitz part times A_γ, which the peak enhancement does not keep exactly).
    pub fn m0_closed_form(&self) -> f64 {
        self.a / (4.0 * self.b)
    }

    /// The spectral moment m_n = ∫ ωⁿ S(ω) dω over (0, ∞) [m²·(rad/s)ⁿ], numerically (the
    /// range ω_p/30 … 300·ω_p, which leaves out less than 10⁻⁹ of m0).
    pub fn moment(&self, n: i32) -> f64 {
        self.moment_between(n, self.omega_p / 30.0, 300.0 * self.omega_p)
    }

    /// ∫ ωⁿ S(ω) dω over [lo, hi] [m²·(rad/s)ⁿ], composite Simpson in ln ω.
    pub fn moment_between(&self, n: i32, lo: f64, hi: f64) -> f64 {
        if !(lo > 0.0 && hi > lo) {
            return 0.0;
        }
        // The peak enhancement has a kink in its second derivative at ω_p: split there.
        if lo < self.omega_p && self.omega_p < hi {
            return self.moment_between(n, lo, self.omega_p) + self.moment_between(n, self.omega_p, hi);
        }
        let intervals = 4000;
        let (u0, u1) = (lo.ln(), hi.ln());
        let h = (u1 - u0) / f64::from(intervals);
        // ∫ f(ω) dω = ∫ f(e^u)·e^u du.
        let f = |u: f64| {
            let w = u.exp();
            w.powi(n) * self.density(w) * w
        };
        let mut sum = f(u0) + f(u1);
        for i in 1..intervals {
            sum += f(u0 + f64::from(i) * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        sum * h / 3.0
    }

    /// The mean period T1 = 2π·m0/m1 [s].
    pub fn mean_period_s(&self) -> f64 {
        2.0 * PI * self.moment(0) / self.moment(1)
    }

    /// The mean zero-crossing period Tz = 2π·√(m0/m2) [s].
    pub fn zero_crossing_period_s(&self) -> f64 {
        2.0 * PI * (self.moment(0) / self.moment(2)).sqrt()
    }

    /// The shortest frequency interval [ω_lo, ω_hi] [rad/s] that holds at least `fraction` of
    /// m0 (for these one-peaked spectra, the interval where S exceeds a level).
    pub fn energy_range(&self, fraction: f64) -> (f64, f64) {
        let fraction = fraction.clamp(0.5, 0.999_999);
        let wp = self.omega_p;
        // A fine uniform grid around the peak; the level is found on it, the interval then
        // checked with the accurate integral and widened where the grid fell short.
        let (g0, g1, cells) = (0.1 * wp, 20.0 * wp, 40_000usize);
        let step = (g1 - g0) / cells as f64;
        let values: Vec<f64> = (0..=cells).map(|i| self.density(g0 + i as f64 * step)).collect();
        let total: f64 = values.iter().sum();
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|&i, &j| values[j].total_cmp(&values[i]));
        let (mut lo, mut hi, mut mass) = (order[0], order[0], 0.0);
        for &i in &order {
            mass += values[i];
            lo = lo.min(i);
            hi = hi.max(i);
            if mass >= fraction * total {
                break;
            }
        }
        let m0 = self.moment(0);
        let at = |i: usize| g0 + i as f64 * step;
        while self.moment_between(0, at(lo), at(hi)) < fraction * m0 && (lo > 0 || hi < cells) {
            if lo > 0 && (hi == cells || values[lo - 1] >= values[hi + 1]) {
                lo -= 1;
            } else {
                hi += 1;
            }
        }
        (at(lo), at(hi))
    }
}

/// The peak period Tp [s] of the member of a spectral family (`kind`, with its `gamma`) that
/// best fits a spectrum estimate, given as points (ω [rad/s], S [m²·s/rad]): least squares on
/// ln S over the points above 5 % of the estimate's largest value, Hs (an additive constant of
/// ln S) and ω_p free, γ held. `None` with fewer than three usable points.
///
/// A measured spectrum of a flat-topped sea (Pierson–Moskowitz) drops by only 3 % within ±5 %
/// of its peak, so its highest bin wanders with the ripple of the estimate; the fit uses the
/// whole peak region and its flanks [A].
pub fn fitted_peak_period(kind: SpectrumKind, gamma: f64, estimate: &[(f64, f64)]) -> Option<f64> {
    let (w_max, s_max) = estimate.iter().copied().filter(|&(w, s)| w > 0.0 && s.is_finite()).max_by(|a, b| a.1.total_cmp(&b.1))?;
    if s_max <= 0.0 {
        return None;
    }
    let points: Vec<(f64, f64)> = estimate.iter().filter(|&&(w, s)| w > 0.0 && s > 0.05 * s_max).map(|&(w, s)| (w, s.ln())).collect();
    if points.len() < 3 {
        return None;
    }
    let ln_gamma = if kind == SpectrumKind::Jonswap { gamma.ln() } else { 0.0 };
    // The residual sum of squares with the best constant, for a peak frequency wp.
    let misfit = |wp: f64| {
        let (mut n, mut sum, mut sum2) = (0.0, 0.0, 0.0);
        for &(w, ln_s) in &points {
            let sigma = if w <= wp { SIGMA_BELOW_PEAK } else { SIGMA_ABOVE_PEAK };
            let r = (w - wp) / (sigma * wp);
            let shape = -5.0 * w.ln() - 1.25 * (wp / w).powi(4) + ln_gamma * (-0.5 * r * r).exp();
            let d = ln_s - shape;
            n += 1.0;
            sum += d;
            sum2 += d * d;
        }
        sum2 - sum * sum / n
    };
    // A scan over 0.6 … 1.6 of the highest point's frequency, then golden-section refinement.
    let steps = 2000;
    let at = |j: usize| w_max * (0.6 + j as f64 / steps as f64);
    let best = (0..=steps).min_by(|&a, &b| misfit(at(a)).total_cmp(&misfit(at(b))))?;
    let (mut a, mut b) = (at(best.saturating_sub(1)), at((best + 1).min(steps)));
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (c, d) = (b - phi * (b - a), a + phi * (b - a));
        if misfit(c) < misfit(d) {
            b = d;
        } else {
            a = c;
        }
    }
    Some(2.0 * PI / (0.5 * (a + b)))
}

/// DNV-RP-C205 (2010) §3.5.5.5's peak enhancement factor for a sea state: 5 for
/// Tp/√Hs ≤ 3.6, exp(5.75 − 1.15·Tp/√Hs) up to 5, 1 beyond (Hs in m, Tp in s). JONSWAP is
/// "a reasonable model" for 3.6 < Tp/√Hs < 5.
pub fn dnv_gamma(hs_m: f64, tp_s: f64) -> f64 {
    let k = tp_s / hs_m.sqrt();
    if k <= 3.6 {
        5.0
    } else if k < 5.0 {
        (5.75 - 1.15 * k).exp()
    } else {
        1.0
    }
}

/// The deep-water wave number k = ω²/g [rad/m] [A: deep water].
pub fn deep_water_wave_number(omega: f64) -> f64 {
    omega * omega / GRAVITY
}

/// The encounter frequency ω_e = ω − k·U·cos μ [rad/s] of a wave of frequency `omega` [rad/s]
/// for a vessel at `speed_m_s` [m/s] whose velocity makes the angle `mu_rad` with the
/// direction the wave travels (μ = 0 following seas, π head seas; the reference §3.1 after MSS
/// `encounter.m`), deep water. Negative in following seas faster than the waves.
pub fn encounter_frequency(omega: f64, speed_m_s: f64, mu_rad: f64) -> f64 {
    omega - deep_water_wave_number(omega) * speed_m_s * mu_rad.cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spectra() -> Vec<Spectrum> {
        let mut v = Vec::new();
        for (hs, tp) in [(0.5, 4.0), (2.0, 8.0), (3.0, 10.0), (6.0, 14.0)] {
            v.push(Spectrum::pierson_moskowitz(hs, tp).unwrap());
            v.push(Spectrum::ittc(hs, tp).unwrap());
            for g in [1.0, 2.0, DEFAULT_GAMMA, 5.0, 7.0] {
                v.push(Spectrum::jonswap(hs, tp, g).unwrap());
            }
        }
        v
    }

    #[test]
    fn m0_is_hs_squared_over_16() {
        let mut worst_jonswap: f64 = 0.0;
        for s in spectra() {
            let nominal = s.hs_m() * s.hs_m() / 16.0;
            let m0 = s.moment(0);
            let err = m0 / nominal - 1.0;
            match s.kind() {
                // Exact: the numerical integral against the closed form.
                SpectrumKind::PiersonMoskowitz => assert!(err.abs() < 1e-9, "{s:?}: {err}"),
                SpectrumKind::Ittc => {
                    assert!((m0 / s.m0_closed_form() - 1.0).abs() < 1e-9, "{s:?}");
                    assert!((s.m0_closed_form() / nominal - 173.0 * 16.0 / (4.0 * 691.0)).abs() < 1e-12);
                    assert!(err.abs() < 0.002, "ITTC constants round m0 to within 0.2 %: {err}");
                }
                SpectrumKind::Jonswap => {
                    worst_jonswap = worst_jonswap.max(err.abs());
                    // Measured: 0.25 % up to γ = 5, −1.75 % at γ = 7.
                    let tol = if s.gamma() <= 5.0 { 0.003 } else { 0.02 };
                    assert!(err.abs() < tol, "A_γ normalises JONSWAP to within {tol}: γ {} {err}", s.gamma());
                }
            }
        }
        assert!(worst_jonswap > 1e-4, "A_γ is an approximation, not exact: {worst_jonswap}");
    }

    #[test]
    fn jonswap_with_gamma_one_is_pierson_moskowitz() {
        let (j, p) = (Spectrum::jonswap(2.5, 9.0, 1.0).unwrap(), Spectrum::pierson_moskowitz(2.5, 9.0).unwrap());
        for i in 1..400 {
            let w = 0.01 * f64::from(i);
            assert!((j.density(w) - p.density(w)).abs() <= 1e-15 * p.density(w).max(1e-300), "ω {w}");
        }
    }

    #[test]
    fn the_peak_is_at_omega_p() {
        for s in spectra() {
            let wp = s.peak_omega();
            let (mut best, mut at) = (0.0, 0.0);
            for i in 0..200_000 {
                let w = wp * (0.5 + 1e-5 * f64::from(i));
                let d = s.density(w);
                if d > best {
                    (best, at) = (d, w);
                }
            }
            assert!((at / wp - 1.0).abs() < 2e-5, "{s:?}: peak at {at}, ω_p {wp}");
            // And ω_p is 2π/Tp, for ITTC through T1 = 0.772 Tp (rounded constants).
            let tol = if s.kind() == SpectrumKind::Ittc { 5e-4 } else { 1e-12 };
            assert!((2.0 * PI / wp / s.tp_s() - 1.0).abs() < tol, "{s:?}");
        }
    }

    #[test]
    fn ittc_mean_period_is_t1_and_pm_periods_follow_dnv() {
        let s = Spectrum::ittc(2.0, 9.0).unwrap();
        let t1 = s.ittc_t1_s().unwrap();
        assert!((s.mean_period_s() / t1 - 1.0).abs() < 2e-3, "{} vs {t1}", s.mean_period_s());
        // DNV-RP-C205 §3.5.5.4 for PM: T1 = 0.772 Tp, Tz = 0.710 Tp.
        let p = Spectrum::pierson_moskowitz(2.0, 9.0).unwrap();
        assert!((p.mean_period_s() / 9.0 - 0.772).abs() < 1e-3);
        assert!((p.zero_crossing_period_s() / 9.0 - 0.710).abs() < 1e-3);
        // JONSWAP: the same section's fits in γ, T1/Tp = 0.7303 + 0.04936γ − 0.006556γ² +
        // 0.0003610γ³ and Tz/Tp = 0.6673 + 0.05037γ − 0.006230γ² + 0.0003341γ³.
        for g in [1.0, 2.0, 3.3, 5.0, 7.0] {
            let j = Spectrum::jonswap(2.0, 9.0, g).unwrap();
            let t1 = 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g;
            let tz = 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g;
            assert!((j.mean_period_s() / 9.0 - t1).abs() < 3e-3, "γ {g}: T1/Tp {} vs {t1}", j.mean_period_s() / 9.0);
            assert!((j.zero_crossing_period_s() / 9.0 - tz).abs() < 3e-3, "γ {g}: Tz/Tp {} vs {tz}", j.zero_crossing_period_s() / 9.0);
        }
    }

    #[test]
    fn the_energy_range_holds_the_fraction_and_is_shortest() {
        for s in spectra() {
            let (lo, hi) = s.energy_range(0.995);
            let m0 = s.moment(0);
            let inside = s.moment_between(0, lo, hi) / m0;
            assert!((0.995..0.9965).contains(&inside), "{s:?}: {inside}");
            // The shortest interval: S is (nearly) equal at its ends.
            let (a, b) = (s.density(lo), s.density(hi));
            assert!((a / b - 1.0).abs() < 0.05, "{s:?}: S(lo) {a}, S(hi) {b}");
            assert!(lo < s.peak_omega() && s.peak_omega() < hi);
        }
        // PM's closed-form cumulative exp(−1.25 (ω_p/ω)⁴) checks the integral itself.
        let p = Spectrum::pierson_moskowitz(2.0, 8.0).unwrap();
        let (lo, hi) = p.energy_range(0.995);
        let cdf = |w: f64| (-1.25 * (p.peak_omega() / w).powi(4)).exp();
        assert!(((cdf(hi) - cdf(lo)) - p.moment_between(0, lo, hi) / p.moment(0)).abs() < 1e-9);
    }

    #[test]
    fn the_fitted_peak_period_recovers_the_family_s_peak() {
        for s in spectra() {
            let exact: Vec<(f64, f64)> = (1..400).map(|i| 0.01 * f64::from(i)).map(|w| (w, 3.7 * s.density(w))).collect();
            let tp = fitted_peak_period(s.kind(), s.gamma(), &exact).unwrap();
            assert!((tp / (2.0 * PI / s.peak_omega()) - 1.0).abs() < 1e-6, "{s:?}: {tp}");
            // A ±15 % ripple on every point moves it by less than 1 %.
            let rippled: Vec<(f64, f64)> =
                exact.iter().enumerate().map(|(i, &(w, d))| (w, d * (1.0 + 0.15 * (f64::from(i as u32) * 2.399).sin()))).collect();
            let tp = fitted_peak_period(s.kind(), s.gamma(), &rippled).unwrap();
            assert!((tp / (2.0 * PI / s.peak_omega()) - 1.0).abs() < 0.01, "{s:?}: {tp}");
        }
        assert_eq!(fitted_peak_period(SpectrumKind::Jonswap, 3.3, &[(1.0, 1.0), (2.0, 0.0)]), None);
        assert_eq!(fitted_peak_period(SpectrumKind::Jonswap, 3.3, &[]), None);
    }

    #[test]
    fn bad_parameters_name_the_field() {
        for (kind, hs, tp, g, field) in [
            (SpectrumKind::Jonswap, 0.0, 8.0, 3.3, "hs_m"),
            (SpectrumKind::Jonswap, -1.0, 8.0, 3.3, "hs_m"),
            (SpectrumKind::PiersonMoskowitz, f64::NAN, 8.0, 1.0, "hs_m"),
            (SpectrumKind::Ittc, 2.0, 0.0, 1.0, "tp_s"),
            (SpectrumKind::Jonswap, 2.0, f64::INFINITY, 3.3, "tp_s"),
            (SpectrumKind::Jonswap, 2.0, 8.0, 0.5, "gamma"),
            (SpectrumKind::Jonswap, 2.0, 8.0, 7.5, "gamma"),
            (SpectrumKind::PiersonMoskowitz, 2.0, 8.0, 3.3, "gamma"),
        ] {
            match Spectrum::new(kind, hs, tp, g) {
                Err(WaveError::Field { field: f, .. }) => assert_eq!(f, field),
                other => panic!("{kind:?} {hs} {tp} {g}: {other:?}"),
            }
        }
    }

    #[test]
    fn dnv_gamma_and_encounter_frequency() {
        assert_eq!(dnv_gamma(4.0, 6.0), 5.0);
        assert_eq!(dnv_gamma(1.0, 12.0), 1.0);
        let k = 4.2;
        assert!((dnv_gamma(1.0, k) - (5.75f64 - 1.15 * k).exp()).abs() < 1e-12);
        // Head seas raise the frequency, following seas lower it, beam seas leave it.
        let w = 0.8;
        let k = deep_water_wave_number(w);
        assert!((encounter_frequency(w, 5.0, PI) - (w + 5.0 * k)).abs() < 1e-12);
        assert!((encounter_frequency(w, 5.0, 0.0) - (w - 5.0 * k)).abs() < 1e-12);
        assert!((encounter_frequency(w, 5.0, 0.5 * PI) - w).abs() < 1e-12);
        // A vessel running before the sea at the phase speed g/ω rides one crest.
        assert!(encounter_frequency(w, GRAVITY / w, 0.0).abs() < 1e-12);
    }
}
