//! Gusts: the longitudinal fluctuation of the wind speed about its mean, from a wind spectrum,
//! as a sum of harmonics with seeded random phases (the project's environment reference §1.8).
//!
//! **Spectra** (one-sided, S(f) in m²/s²/Hz, f in Hz):
//!
//! * **NPD (Frøya)**, ISO 19901-1 and DNV-RP-C205 (2010) §2.3.5 (the environment reference §1.8):
//!   `S(f) = 320·(U0/10)²·(z/10)^0.45 / (1 + f̃^n)^(5/(3n))`,
//!   `f̃ = 172·f·(z/10)^(2/3)·(U0/10)^(−3/4)`, n = 0.468, U0 the **1-hour mean** speed at 10 m
//!   [m/s], z the height [m]. Its variance, ∫₀^∞ S df = 320·(U0/10)^2.75·B(1/n, 2/(3n))/(172·n)
//!   = 1.055·(U0/10)^2.75 m²/s² at z = 10 m (σ_u = 1.87 m/s at 30 kn), is the NPD model's.
//! * **Harris** (Harris 1971), in the κ-normalised form of the environment reference §1.8, as
//!   DNV-RP-C205 (2010) §2.3.4 lists it among the wind spectra [U: the reference marks the form
//!   as to be verified, and it was not checked against the RP's text here]:
//!   `f·S(f)/(κ·U10²) = 4x/(2 + x²)^(5/6)`, x = L·f/U10, i.e. `S(f) = 4κ·L·U10/(2 + x²)^(5/6)`,
//!   with the length scale L = 1800 m [A] (Harris's value) and the surface drag coefficient
//!   κ = (0.4/ln(10/z0))² of the logarithmic profile, z0 = 0.001 m [A] (DNV-RP-C205 tabulates
//!   0.0001–0.01 m for the open sea with waves [U]): κ = 1.886·10⁻³. Its variance is
//!   ∫₀^∞ S df = 4κU10²·2^(−1/3)·√π·Γ(1/3)/(2Γ(5/6)) = 6.68·κ·U10² (σ_u = 0.112·U10, about
//!   2.6 friction velocities).
//!
//! **Height and averaging time.** The vessels' windage model (Blendermann, [`super`]) takes the
//! wind at 10 m, so the gusts are generated at z = 10 m, and the scenario's `speed_kn` is taken as
//! U0, the 1-hour mean at 10 m, which both spectra are written for. No averaging-time conversion
//! is applied [A]: a 10-minute or 1-minute mean must be converted to the hourly one before it is
//! given (ISO 19901-1: U(z, t) = U0·[1 + C ln(z/10)]·[1 − 0.41·I_u·ln(t/3600)]).
//!
//! **Discretisation.** u(t) = Σ_k a_k·cos(2π f_k t + φ_k), a_k = √(2·S(f_k)·Δf_k), N =
//! [`GUST_COMPONENTS`] = 200 components over [`GUST_F_LO_HZ`] = 1/3600 Hz to [`GUST_F_HI_HZ`] =
//! 0.5 Hz [A]:
//!
//! * the lower end is the 1-hour averaging period: slower changes belong to the mean itself, which
//!   the spectra describe the fluctuation about (3.9 % of the NPD variance at 30 kn lies below);
//! * the upper end: a gust of 0.5 Hz is U/f ≈ 30 m long at 30 kn, no longer than a tug, so it
//!   does not load a windage of tens of metres coherently, and it is quicker than a vessel's own
//!   motions (roll periods of several seconds and more). 12.6 % of the NPD point variance at
//!   30 kn lies above 0.5 Hz, which the model leaves out [A];
//! * log-spaced bins: the spectra spread their variance over three decades, about evenly in
//!   ln f (f·S(f) of NPD within a factor 2 from 10⁻³ to 0.5 Hz); equal bins in ln f give every
//!   decade the same resolution (a uniform 1/3600 Hz grid would need 1800 components). Component k takes a frequency drawn
//!   uniformly in ln f inside its bin (no two components commensurate, so a record does not repeat)
//!   and the bin width at that frequency, Δf_k = f_k·Δ(ln f), which makes Σ S(f_k)Δf_k an unbiased
//!   estimate of ∫S df over the band for any spectrum.
//!
//! Frequencies and phases come from streams 3 and 4 of the ChaCha8 generator of the wave field
//! ([`crate::waves::field`], whose sea uses streams 0–2), seeded with the scenario's `seed`: the
//! same seed gives the same gusts, bit for bit, on every machine, and a sea and a wind of the same
//! seed are independent.
//!
//! **Assumptions** [A]: the gust is along the mean wind (the direction is steady; the lateral and
//! vertical turbulence are left out) and the same at every point of the world (a function of time
//! only, no spatial coherence or advection: every vessel sees the same gust at the same time). The
//! gusty speed is U(t) = max(U_mean + u(t), 0).

use std::f64::consts::PI;

use crate::waves::field::{stream, unit};
use wide::f64x4;

/// Number of gust components [A].
pub const GUST_COMPONENTS: usize = 200;
/// Lowest frequency of the gusts: the 1-hour averaging period [Hz] [A].
pub const GUST_F_LO_HZ: f64 = 1.0 / 3600.0;
/// Highest frequency of the gusts [Hz] [A].
pub const GUST_F_HI_HZ: f64 = 0.5;
/// Height the gusts are generated at, that of the windage model's wind [m].
pub const REFERENCE_HEIGHT_M: f64 = 10.0;
/// NPD spectral exponent n (ISO 19901-1, DNV-RP-C205 §2.3.5).
pub const NPD_N: f64 = 0.468;
/// Harris length scale L [m] [A] (Harris 1971).
pub const HARRIS_LENGTH_M: f64 = 1800.0;
/// Sea-surface roughness length z0 for Harris's drag coefficient [m] [A] (DNV-RP-C205 tabulates
/// 0.0001–0.01 m for the open sea with waves [U]).
pub const HARRIS_ROUGHNESS_M: f64 = 0.001;
/// von Kármán's constant of the logarithmic profile.
const VON_KARMAN: f64 = 0.4;
/// ChaCha8 streams of the gust frequencies and phases (the waves use 0–2).
const FREQUENCY_STREAM: u64 = 3;
const PHASE_STREAM: u64 = 4;

/// The NPD (Frøya) spectrum S(f) [m²/s²/Hz] at frequency `f_hz` for the 1-hour mean speed
/// `u0_m_s` at 10 m and the height `z_m` (ISO 19901-1, DNV-RP-C205 §2.3.5).
pub fn npd_density(f_hz: f64, u0_m_s: f64, z_m: f64) -> f64 {
    if u0_m_s <= 0.0 || f_hz < 0.0 {
        return 0.0;
    }
    let u = u0_m_s / 10.0;
    let zr = z_m / 10.0;
    let f_tilde = 172.0 * f_hz * zr.powf(2.0 / 3.0) * u.powf(-0.75);
    320.0 * u * u * zr.powf(0.45) / (1.0 + f_tilde.powf(NPD_N)).powf(5.0 / (3.0 * NPD_N))
}

/// Harris's surface drag coefficient κ = (0.4/ln(10/z0))² for [`HARRIS_ROUGHNESS_M`].
pub fn harris_kappa() -> f64 {
    (VON_KARMAN / (REFERENCE_HEIGHT_M / HARRIS_ROUGHNESS_M).ln()).powi(2)
}

/// The Harris spectrum S(f) [m²/s²/Hz] at frequency `f_hz` for the mean speed `u10_m_s` at 10 m
/// (Harris 1971; DNV-RP-C205 §2.3.4), with [`HARRIS_LENGTH_M`] and [`harris_kappa`].
pub fn harris_density(f_hz: f64, u10_m_s: f64) -> f64 {
    if u10_m_s <= 0.0 || f_hz < 0.0 {
        return 0.0;
    }
    let x = HARRIS_LENGTH_M * f_hz / u10_m_s;
    4.0 * harris_kappa() * HARRIS_LENGTH_M * u10_m_s / (2.0 + x * x).powf(5.0 / 6.0)
}

/// The gust spectrum.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GustSpectrum {
    /// NPD (Frøya), the offshore standard's (`gusts = "npd"`).
    Npd,
    /// Harris (`gusts = "harris"`).
    Harris,
}

impl GustSpectrum {
    /// The name in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            GustSpectrum::Npd => "npd",
            GustSpectrum::Harris => "harris",
        }
    }

    /// The spectrum of the name in a scenario file (`None` for an unknown name).
    pub fn from_name(name: &str) -> Option<Self> {
        [GustSpectrum::Npd, GustSpectrum::Harris].into_iter().find(|s| s.name() == name)
    }

    /// S(f) [m²/s²/Hz] at 10 m for the 1-hour mean speed `mean_m_s` at 10 m.
    pub fn density(self, f_hz: f64, mean_m_s: f64) -> f64 {
        match self {
            GustSpectrum::Npd => npd_density(f_hz, mean_m_s, REFERENCE_HEIGHT_M),
            GustSpectrum::Harris => harris_density(f_hz, mean_m_s),
        }
    }
}

/// What the gusts are made from: the spectrum and the seed (the scenario's `wind` table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GustConditions {
    /// The spectrum.
    pub spectrum: GustSpectrum,
    /// Seed of the frequencies and phases.
    pub seed: u64,
}

/// One harmonic of the gusts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GustComponent {
    /// Frequency f_k [Hz].
    pub f_hz: f64,
    /// Width of its bin at f_k, Δf_k = f_k·Δ(ln f) [Hz].
    pub df_hz: f64,
    /// Amplitude a_k = √(2·S(f_k)·Δf_k) [m/s].
    pub amplitude_m_s: f64,
    /// Phase φ_k [rad], uniform in [0, 2π).
    pub phase_rad: f64,
    omega: f64,
}

/// The gusts of one mean wind: u(t) = Σ a_k cos(2π f_k t + φ_k).
#[derive(Clone, Debug, PartialEq)]
pub struct Gusts {
    conditions: GustConditions,
    mean_m_s: f64,
    components: Vec<GustComponent>,
    /// The phases carried from step to step by [`Self::stage_speeds_m_s`].
    carried: Option<Carried>,
}

/// Each component's (sin, cos) of its phase at `t`, and of its advance over half a step `dt/2`,
/// exact at `anchored_at` and carried by rotation since, four components to an entry (vector
/// lanes: multiplications and additions only, summed in a fixed order), with the fluctuation at
/// `t` they give.
#[derive(Clone, Debug, PartialEq)]
struct Carried {
    t: f64,
    dt: f64,
    anchored_at: f64,
    amplitude: Vec<f64x4>,
    sin: Vec<f64x4>,
    cos: Vec<f64x4>,
    sin_half: Vec<f64x4>,
    cos_half: Vec<f64x4>,
    fluctuation: f64,
}

impl Carried {
    /// The phases of `components` at `t` and their advance over `dt/2`.
    fn anchored(components: &[GustComponent], t: f64, dt: f64) -> Self {
        let lanes = |f: &dyn Fn(&GustComponent) -> f64| -> Vec<f64x4> {
            components.chunks(4).map(|c| f64x4::new(std::array::from_fn(|l| c.get(l).map_or(0.0, f)))).collect()
        };
        let cos = lanes(&|c| (c.omega * t + c.phase_rad).cos());
        let amplitude = lanes(&|c| c.amplitude_m_s);
        let fluctuation = lane_total(amplitude.iter().zip(&cos).fold(f64x4::ZERO, |u, (&a, &c)| u + a * c));
        Self {
            t,
            dt,
            anchored_at: t,
            sin: lanes(&|c| (c.omega * t + c.phase_rad).sin()),
            cos,
            sin_half: lanes(&|c| (0.5 * c.omega * dt).sin()),
            cos_half: lanes(&|c| (0.5 * c.omega * dt).cos()),
            amplitude,
            fluctuation,
        }
    }

    /// The fluctuation at t + dt/2 and t + dt, the phases carried to t + dt.
    fn advance(&mut self) -> [f64; 2] {
        let (mut u1, mut u2) = (f64x4::ZERO, f64x4::ZERO);
        let phases = self.sin.iter_mut().zip(self.cos.iter_mut());
        let steps = self.sin_half.iter().zip(&self.cos_half);
        for (((s, c), (&sh, &ch)), &a) in phases.zip(steps).zip(&self.amplitude) {
            let (s0, c0) = (*s, *c);
            let (s1, c1) = (s0 * ch + c0 * sh, c0 * ch - s0 * sh);
            let (s2, c2) = (s1 * ch + c1 * sh, c1 * ch - s1 * sh);
            u1 += a * c1;
            u2 += a * c2;
            (*s, *c) = (s2, c2);
        }
        self.t += self.dt;
        self.fluctuation = lane_total(u2);
        [lane_total(u1), self.fluctuation]
    }
}

/// The sum of a vector's lanes in a fixed order.
fn lane_total(v: f64x4) -> f64 {
    let v = v.to_array();
    (v[0] + v[1]) + (v[2] + v[3])
}

/// Interval at which the carried gust phases are computed afresh [s] [A]: the rotation's
/// round-off grows by some 10⁻¹⁶ a step, 10⁻¹³ over a minute.
const REANCHOR_S: f64 = 60.0;

impl Gusts {
    /// The gusts of `conditions` about the 1-hour mean speed `mean_m_s` at 10 m (none below or
    /// at zero). The frequencies and phases depend on the seed only; the amplitudes on the
    /// spectrum at this mean.
    pub fn new(conditions: GustConditions, mean_m_s: f64) -> Self {
        let mean = if mean_m_s.is_finite() { mean_m_s.max(0.0) } else { 0.0 };
        let n = GUST_COMPONENTS;
        let ln_lo = GUST_F_LO_HZ.ln();
        let d_ln = (GUST_F_HI_HZ.ln() - ln_lo) / n as f64;
        let (mut freq_rng, mut phase_rng) = (stream(conditions.seed, FREQUENCY_STREAM), stream(conditions.seed, PHASE_STREAM));
        let components = (0..n)
            .map(|k| {
                let f_hz = (ln_lo + (k as f64 + unit(&mut freq_rng)) * d_ln).exp();
                let phase_rad = 2.0 * PI * unit(&mut phase_rng);
                let df_hz = f_hz * d_ln;
                let amplitude_m_s = (2.0 * conditions.spectrum.density(f_hz, mean) * df_hz).sqrt();
                GustComponent { f_hz, df_hz, amplitude_m_s, phase_rad, omega: 2.0 * PI * f_hz }
            })
            .collect();
        Self { conditions, mean_m_s: mean, components, carried: None }
    }

    /// What they were made from.
    pub fn conditions(&self) -> GustConditions {
        self.conditions
    }

    /// The mean speed they are about [m/s].
    pub fn mean_m_s(&self) -> f64 {
        self.mean_m_s
    }

    /// The components.
    pub fn components(&self) -> &[GustComponent] {
        &self.components
    }

    /// The variance of the discretised gusts, Σ a_k²/2 [m²/s²].
    pub fn variance(&self) -> f64 {
        self.components.iter().map(|c| 0.5 * c.amplitude_m_s * c.amplitude_m_s).sum()
    }

    /// The fluctuation u(t) at time `t_s` [m/s].
    pub fn fluctuation_m_s(&self, t_s: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude_m_s * (c.omega * t_s + c.phase_rad).cos()).sum()
    }

    /// The gusty speed U(t) = max(U_mean + u(t), 0) at time `t_s` [m/s].
    pub fn speed_m_s(&self, t_s: f64) -> f64 {
        (self.mean_m_s + self.fluctuation_m_s(t_s)).max(0.0)
    }

    /// U(t) at a Runge–Kutta step's stage times t0, t0 + dt/2 and t0 + dt. Called step after
    /// step, it carries each component's phase from one step's end to the next by a rotation
    /// through half a step (computed once), recomputing the phases exactly every
    /// [`REANCHOR_S`] and whenever the steps do not follow on: the values of
    /// [`Self::speed_m_s`] to round-off, with no trigonometry in the steps between.
    pub fn stage_speeds_m_s(&mut self, t0: f64, dt: f64) -> [f64; 3] {
        let follows = self.carried.as_ref().is_some_and(|c| (c.t - t0).abs() < 1e-9 && c.dt == dt && t0 - c.anchored_at < REANCHOR_S);
        if !follows {
            self.carried = Some(Carried::anchored(&self.components, t0, dt));
        }
        let Some(carried) = self.carried.as_mut() else { return [self.mean_m_s.max(0.0); 3] };
        let u0 = carried.fluctuation;
        let [u1, u2] = carried.advance();
        [u0, u1, u2].map(|v| (self.mean_m_s + v).max(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_components_fill_their_log_bins_and_the_spectra_vanish_in_calm_air() {
        let g = Gusts::new(GustConditions { spectrum: GustSpectrum::Npd, seed: 3 }, 15.0);
        let d_ln = (GUST_F_HI_HZ / GUST_F_LO_HZ).ln() / GUST_COMPONENTS as f64;
        for (k, c) in g.components().iter().enumerate() {
            let lo = GUST_F_LO_HZ * (k as f64 * d_ln).exp();
            assert!(c.f_hz >= lo && c.f_hz < lo * d_ln.exp(), "component {k} at {} Hz outside its bin", c.f_hz);
            assert!((0.0..2.0 * PI).contains(&c.phase_rad));
        }
        assert_eq!(npd_density(0.01, 0.0, 10.0), 0.0);
        assert_eq!(harris_density(0.01, 0.0), 0.0);
        let calm = Gusts::new(GustConditions { spectrum: GustSpectrum::Harris, seed: 3 }, 0.0);
        assert_eq!(calm.variance(), 0.0);
        assert_eq!(calm.speed_m_s(12.3), 0.0);
    }

    #[test]
    fn names_round_trip() {
        for s in [GustSpectrum::Npd, GustSpectrum::Harris] {
            assert_eq!(GustSpectrum::from_name(s.name()), Some(s));
        }
        assert_eq!(GustSpectrum::from_name("davenport"), None);
    }
}
