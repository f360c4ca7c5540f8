//! The wave field: a sum of N linear deep-water components, one field for the whole world.
//!
//! **Discretisation.** The spectrum's shortest frequency interval [ω_lo, ω_hi] that holds
//! [`ENERGY_FRACTION`] = 99.5 % of m0 [A] is cut into N equal bins of width Δω; component i
//! takes a frequency ω_i drawn uniformly inside its bin, so that no two components are
//! commensurate and a record does not repeat at 2π/Δω (the reference §3.1), the amplitude
//! a_i = √(2·S(ω_i)·Δω) (deterministic amplitudes) and a phase φ_i uniform in [0, 2π). N = 100
//! by default [A] (the reference: 50–200 components "cost almost nothing"). The frequencies, the
//! phases and the directions come from three streams (0, 1, 2) of one ChaCha8 generator seeded
//! with `seed`: the same seed gives the same sea, bit for bit, on every machine, and switching
//! the spreading on or off leaves the frequencies and phases as they were.
//!
//! **Direction.** A long-crested sea travels towards β̄ = from + 180° (nautical, clockwise from
//! north); a short-crested one gives component i the direction β_i = β̄ + θ_i, θ_i drawn from the
//! cos-2s spreading ([`super::spreading`]).
//!
//! **Field** (Airy, deep water [A]: k_i = ω_i²/g). With the phase
//! ψ_i = ω_i·t − k_i·(x·cos β_i + y·sin β_i) + φ_i, at a point (x, y) of the NED frame and a
//! depth d = z ≥ 0 below the still water level:
//!
//! * elevation (up) η = Σ a_i cos ψ_i; slope ∂η/∂x = Σ a_i k_i cos β_i sin ψ_i, likewise in y;
//! * velocity: horizontal a_i ω_i e^(−k_i d) cos ψ_i along (cos β_i, sin β_i), downward
//!   a_i ω_i e^(−k_i d) sin ψ_i (so that at the surface it is −∂η/∂t);
//! * acceleration (local, linear): horizontal −a_i ω_i² e^(−k_i d) sin ψ_i along the
//!   direction, downward a_i ω_i² e^(−k_i d) cos ψ_i.
//!
//! A point above the still water level (z < 0, in a crest) takes the kinematics of the still
//! water level (constant extrapolation of linear theory) [A].
//!
//! Each component's k_i, direction cosines and products are computed once; an evaluation is one
//! `sin_cos` per component (and one `exp` for the kinematics below the surface) and allocates
//! nothing.

use std::f64::consts::PI;

use glam::{DVec2, DVec3};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::WaveError;
use super::spectrum::{DEFAULT_GAMMA, Spectrum, SpectrumKind, deep_water_wave_number};
use super::spreading::Spreading;

/// Components of a sea by default [A].
pub const DEFAULT_COMPONENTS: usize = 100;
/// Most components accepted [A] (the cost is linear in N).
pub const MAX_COMPONENTS: usize = 20_000;
/// The fraction of m0 the discretised frequency range holds [A].
pub const ENERGY_FRACTION: f64 = 0.995;

/// What a sea is made from: the spectrum and its parameters, the direction, the number of
/// components and the seed (the scenario's `waves` table, the `tugsim waves` options).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveConditions {
    /// The spectral family.
    pub spectrum: SpectrumKind,
    /// Significant wave height Hs = 4√m0 [m].
    pub hs_m: f64,
    /// Peak period Tp [s] (for ITTC, T1 = 0.772·Tp).
    pub tp_s: f64,
    /// JONSWAP's peak enhancement factor; `None` takes 3.3 (1 for the other families).
    pub gamma: Option<f64>,
    /// The direction the waves come from [deg], nautical (0 north, 90 east).
    pub from_deg: f64,
    /// The cos-2s spreading exponent of a short-crested sea; `None` for long-crested.
    pub spreading_s: Option<f64>,
    /// Number of components N.
    pub components: usize,
    /// Seed of the frequencies, phases and directions.
    pub seed: u64,
}

impl WaveConditions {
    /// A long-crested sea from the north of `hs_m` and `tp_s` with the defaults (γ 3.3 for
    /// JONSWAP, 100 components, seed 1).
    pub fn new(spectrum: SpectrumKind, hs_m: f64, tp_s: f64) -> Self {
        Self { spectrum, hs_m, tp_s, gamma: None, from_deg: 0.0, spreading_s: None, components: DEFAULT_COMPONENTS, seed: 1 }
    }

    /// The peak enhancement factor in force.
    pub fn gamma_or_default(&self) -> f64 {
        match (self.spectrum, self.gamma) {
            (_, Some(g)) => g,
            (SpectrumKind::Jonswap, None) => DEFAULT_GAMMA,
            (_, None) => 1.0,
        }
    }
}

/// One wave component, with its precomputed terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveComponent {
    /// Circular frequency ω [rad/s].
    pub omega: f64,
    /// Wave number k = ω²/g [rad/m].
    pub k: f64,
    /// Amplitude a [m].
    pub amplitude_m: f64,
    /// Phase φ [rad].
    pub phase: f64,
    /// The direction the component travels towards, β [rad], clockwise from north.
    pub direction: f64,
    /// k·cos β [rad/m].
    pub kx: f64,
    /// k·sin β [rad/m].
    pub ky: f64,
    /// a·ω [m/s].
    pub a_omega: f64,
}

impl WaveComponent {
    /// The phase ψ = ω·t − k·(x cos β + y sin β) + φ at (x, y) [m] and time t [s].
    #[inline]
    pub fn phase_at(&self, x: f64, y: f64, t: f64) -> f64 {
        self.omega * t - (self.kx * x + self.ky * y) + self.phase
    }

    /// The frequency at which a point moving at `velocity_ned` [m/s] (horizontal) meets this
    /// component, ω_e = ω − k·U·cos μ [rad/s].
    #[inline]
    pub fn encounter_frequency(&self, velocity_ned: DVec2) -> f64 {
        self.omega - (self.kx * velocity_ned.x + self.ky * velocity_ned.y)
    }
}

/// The sea at a point and time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WaveSample {
    /// Elevation of the surface above the still water level η [m] (positive up: the surface
    /// is at z = −η).
    pub elevation_m: f64,
    /// Slope of the surface (∂η/∂x, ∂η/∂y) in the NED frame [m/m].
    pub slope: DVec2,
    /// Water particle velocity in the NED frame [m/s] (z down).
    pub velocity_ned_m_s: DVec3,
    /// Water particle acceleration in the NED frame [m/s²] (z down).
    pub acceleration_ned_m_s2: DVec3,
}

impl WaveSample {
    /// The unit normal of the surface, pointing out of the water (up: its z is negative).
    pub fn surface_normal_ned(&self) -> DVec3 {
        DVec3::new(-self.slope.x, -self.slope.y, -1.0).normalize()
    }
}

/// A realised linear sea: its conditions, spectrum and components.
#[derive(Clone, Debug, PartialEq)]
pub struct WaveField {
    conditions: Option<WaveConditions>,
    spectrum: Option<Spectrum>,
    omega_range: (f64, f64),
    components: Vec<WaveComponent>,
}

/// A uniform number in [0, 1) from 53 random bits.
pub(crate) fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// Stream `n` of the ChaCha8 generator seeded with `seed` (the sea's 0–2, the gusts' 3–4).
pub(crate) fn stream(seed: u64, n: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(n);
    rng
}

impl WaveField {
    /// Calm water: no components, η = 0 everywhere.
    pub fn calm() -> Self {
        Self { conditions: None, spectrum: None, omega_range: (0.0, 0.0), components: Vec::new() }
    }

    /// The sea of `conditions`, every parameter checked.
    pub fn new(conditions: &WaveConditions) -> Result<Self, WaveError> {
        let c = conditions;
        let spectrum = Spectrum::new(c.spectrum, c.hs_m, c.tp_s, c.gamma_or_default())?;
        if !(1..=MAX_COMPONENTS).contains(&c.components) {
            return Err(WaveError::field(
                "components",
                c.components as f64,
                format!("a number of wave components in 1 ..= {MAX_COMPONENTS}"),
            ));
        }
        if !(c.from_deg.is_finite() && c.from_deg.abs() <= 360.0) {
            return Err(WaveError::field("from_deg", c.from_deg, "a direction the waves come from in [-360, 360] degrees".to_string()));
        }
        let spreading = c.spreading_s.map(Spreading::new).transpose()?;
        let n = c.components;
        let (lo, hi) = spectrum.energy_range(ENERGY_FRACTION);
        let d_omega = (hi - lo) / n as f64;
        let (mut freq_rng, mut phase_rng, mut dir_rng) = (stream(c.seed, 0), stream(c.seed, 1), stream(c.seed, 2));
        let mean_direction = (c.from_deg + 180.0).to_radians();
        // Stratified direction quantiles in a random order (Fisher–Yates).
        let mut strata: Vec<usize> = (0..n).collect();
        if spreading.is_some() {
            for i in (1..n).rev() {
                let j = ((unit(&mut dir_rng) * (i + 1) as f64) as usize).min(i);
                strata.swap(i, j);
            }
        }
        let components = (0..n)
            .map(|i| {
                let omega = lo + (i as f64 + unit(&mut freq_rng)) * d_omega;
                let phase = 2.0 * PI * unit(&mut phase_rng);
                let direction = match &spreading {
                    Some(d) => mean_direction + d.quantile((strata[i] as f64 + unit(&mut dir_rng)) / n as f64),
                    None => mean_direction,
                };
                let amplitude_m = (2.0 * spectrum.density(omega) * d_omega).sqrt();
                let k = deep_water_wave_number(omega);
                let (sin_b, cos_b) = direction.sin_cos();
                WaveComponent { omega, k, amplitude_m, phase, direction, kx: k * cos_b, ky: k * sin_b, a_omega: amplitude_m * omega }
            })
            .collect();
        Ok(Self { conditions: Some(*c), spectrum: Some(spectrum), omega_range: (lo, hi), components })
    }

    /// True for calm water.
    pub fn is_calm(&self) -> bool {
        self.components.is_empty()
    }

    /// The conditions it was made from (`None` for calm water).
    pub fn conditions(&self) -> Option<&WaveConditions> {
        self.conditions.as_ref()
    }

    /// The target spectrum (`None` for calm water).
    pub fn spectrum(&self) -> Option<&Spectrum> {
        self.spectrum.as_ref()
    }

    /// The discretised frequency range [ω_lo, ω_hi] [rad/s].
    pub fn omega_range(&self) -> (f64, f64) {
        self.omega_range
    }

    /// The components.
    pub fn components(&self) -> &[WaveComponent] {
        &self.components
    }

    /// The variance of the discretised sea, Σ a_i²/2 [m²].
    pub fn m0(&self) -> f64 {
        self.components.iter().map(|c| 0.5 * c.amplitude_m * c.amplitude_m).sum()
    }

    /// The elevation η (up) at (x, y) [m] of the NED frame and time t [s] [m].
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude_m * c.phase_at(x, y, t).cos()).sum()
    }

    /// The elevation [m] and the slope (∂η/∂x, ∂η/∂y) at (x, y) and t.
    pub fn elevation_and_slope(&self, x: f64, y: f64, t: f64) -> (f64, DVec2) {
        let (mut eta, mut sx, mut sy) = (0.0, 0.0, 0.0);
        for c in &self.components {
            let (s, co) = c.phase_at(x, y, t).sin_cos();
            eta += c.amplitude_m * co;
            sx += c.amplitude_m * c.kx * s;
            sy += c.amplitude_m * c.ky * s;
        }
        (eta, DVec2::new(sx, sy))
    }

    /// Everything at once: the elevation and slope above `point_ned` (its x, y) and the particle
    /// velocity and acceleration at its depth (its z, down; taken as 0 above the still water
    /// level), at time t [s].
    pub fn sample(&self, point_ned: DVec3, t: f64) -> WaveSample {
        let depth = point_ned.z.max(0.0);
        let mut out = WaveSample::default();
        let (mut sx, mut sy) = (0.0, 0.0);
        let (mut vh_x, mut vh_y, mut vz, mut ah_x, mut ah_y, mut az) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for c in &self.components {
            let (s, co) = c.phase_at(point_ned.x, point_ned.y, t).sin_cos();
            out.elevation_m += c.amplitude_m * co;
            sx += c.amplitude_m * c.kx * s;
            sy += c.amplitude_m * c.ky * s;
            let decay = if depth > 0.0 { (-c.k * depth).exp() } else { 1.0 };
            // a ω e^(−kd) (cos β, sin β) = (a ω / k) e^(−kd) (kx, ky).
            let v = c.a_omega * decay / c.k;
            vh_x += v * c.kx * co;
            vh_y += v * c.ky * co;
            vz += c.a_omega * decay * s;
            let aw = v * c.omega;
            ah_x -= aw * c.kx * s;
            ah_y -= aw * c.ky * s;
            az += c.a_omega * c.omega * decay * co;
        }
        out.slope = DVec2::new(sx, sy);
        out.velocity_ned_m_s = DVec3::new(vh_x, vh_y, vz);
        out.acceleration_ned_m_s2 = DVec3::new(ah_x, ah_y, az);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::GRAVITY;

    fn jonswap(seed: u64) -> WaveConditions {
        WaveConditions { seed, ..WaveConditions::new(SpectrumKind::Jonswap, 2.0, 8.0) }
    }

    /// Realised Hs of the elevation at (x, y) over `duration_s` sampled at 0.5 s.
    fn record_hs(f: &WaveField, x: f64, y: f64, duration_s: f64) -> f64 {
        let n = (duration_s / 0.5) as usize;
        let eta: Vec<f64> = (0..n).map(|i| f.elevation(x, y, i as f64 * 0.5)).collect();
        let mean = eta.iter().sum::<f64>() / n as f64;
        4.0 * (eta.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n as f64).sqrt()
    }

    #[test]
    fn components_fill_equal_bins_with_the_spectrum_s_energy() {
        let f = WaveField::new(&jonswap(7)).unwrap();
        let (lo, hi) = f.omega_range();
        let n = f.components().len();
        assert_eq!(n, DEFAULT_COMPONENTS);
        let dw = (hi - lo) / n as f64;
        let s = f.spectrum().unwrap();
        for (i, c) in f.components().iter().enumerate() {
            assert!(c.omega >= lo + i as f64 * dw && c.omega < lo + (i + 1) as f64 * dw, "component {i} outside its bin");
            assert!((c.amplitude_m - (2.0 * s.density(c.omega) * dw).sqrt()).abs() < 1e-15);
            assert!((0.0..2.0 * PI).contains(&c.phase));
        }
        // Σ a²/2 estimates the 99.5 % of m0 the range holds (one sample a bin).
        let m0 = s.moment(0);
        assert!((f.m0() / (ENERGY_FRACTION * m0) - 1.0).abs() < 0.02, "{} vs {m0}", f.m0());
        // Frequencies are not on a grid: the spacings differ.
        let gaps: Vec<f64> = f.components().windows(2).map(|w| w[1].omega - w[0].omega).collect();
        assert!(gaps.iter().any(|g| (g - dw).abs() > 0.1 * dw));
    }

    #[test]
    fn deep_water_dispersion_and_the_crests_travel_away_from_where_they_come_from() {
        for c in WaveField::new(&jonswap(3)).unwrap().components() {
            assert!((c.k - c.omega * c.omega / GRAVITY).abs() < 1e-15 * c.k);
        }
        // One component from the north-east: its crests move south-west at c = g/ω.
        let cond = WaveConditions { components: 1, from_deg: 45.0, ..jonswap(3) };
        let f = WaveField::new(&cond).unwrap();
        let w = f.components()[0].omega;
        let celerity = GRAVITY / w;
        let towards = DVec2::new(-1.0, -1.0).normalize();
        for (x, y, t) in [(0.0, 0.0, 0.0), (130.0, -40.0, 17.3), (-500.0, 900.0, 1234.5)] {
            let tau = 6.1;
            let moved = DVec2::new(x, y) + towards * celerity * tau;
            let (a, b) = (f.elevation(x, y, t), f.elevation(moved.x, moved.y, t + tau));
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
        // And not where a sea from the opposite side would have carried it.
        let (x, y, t, tau) = (10.0, 20.0, 3.0, 1.7);
        let wrong = DVec2::new(x, y) - towards * celerity * tau;
        assert!((f.elevation(x, y, t) - f.elevation(wrong.x, wrong.y, t + tau)).abs() > 1e-3);
    }

    #[test]
    fn a_long_crested_sea_is_constant_along_its_crests_and_a_short_crested_one_is_not() {
        for from_deg in [0.0, 30.0, 90.0, 200.0] {
            let f = WaveField::new(&WaveConditions { from_deg, ..jonswap(11) }).unwrap();
            let beta = f64::to_radians(from_deg + 180.0);
            let along_crest = DVec2::new(-beta.sin(), beta.cos());
            for (x, y, t) in [(0.0, 0.0, 0.0), (37.0, -12.0, 95.5), (-300.0, 410.0, 3600.0)] {
                let eta = f.elevation(x, y, t);
                for d in [5.0, 50.0, 500.0, -320.0] {
                    let p = DVec2::new(x, y) + along_crest * d;
                    assert!((f.elevation(p.x, p.y, t) - eta).abs() < 1e-9, "from {from_deg}: moved {d} m along the crest");
                }
            }
        }
        let short = WaveField::new(&WaveConditions { spreading_s: Some(10.0), ..jonswap(11) }).unwrap();
        let (a, b) = (short.elevation(0.0, 0.0, 50.0), short.elevation(200.0, 0.0, 50.0));
        let (c, d) = (short.elevation(0.0, 0.0, 50.0), short.elevation(0.0, 200.0, 50.0));
        assert!((a - b).abs() > 1e-3 || (c - d).abs() > 1e-3);
    }

    #[test]
    fn short_crested_directions_honour_the_spreading() {
        for s in [2.0, 10.0, 75.0] {
            let cond = WaveConditions { spreading_s: Some(s), components: 400, from_deg: 120.0, ..jonswap(5) };
            let f = WaveField::new(&cond).unwrap();
            let mean = f64::to_radians(300.0);
            let cs: Vec<f64> = f.components().iter().map(|c| (c.direction - mean).cos()).collect();
            let mean_cos = cs.iter().sum::<f64>() / cs.len() as f64;
            let d = Spreading::new(s).unwrap();
            assert!((mean_cos - d.mean_cosine()).abs() < 2e-3, "s {s}: {mean_cos} vs {}", d.mean_cosine());
            // Symmetric about the mean direction.
            let sin_mean = f.components().iter().map(|c| (c.direction - mean).sin()).sum::<f64>() / cs.len() as f64;
            assert!(sin_mean.abs() < 5e-3, "s {s}: {sin_mean}");
            // The energy-weighted spread too (directions are assigned to frequencies at random).
            let e: f64 = f.components().iter().map(|c| c.amplitude_m.powi(2)).sum();
            let ew = f.components().iter().map(|c| c.amplitude_m.powi(2) * (c.direction - mean).cos()).sum::<f64>() / e;
            assert!((ew - d.mean_cosine()).abs() < 0.05 * (1.0 - d.mean_cosine()) + 0.01, "s {s}: {ew}");
        }
        // The spreading leaves the frequencies and phases of the long-crested sea.
        let long = WaveField::new(&jonswap(5)).unwrap();
        let short = WaveField::new(&WaveConditions { spreading_s: Some(10.0), ..jonswap(5) }).unwrap();
        for (a, b) in long.components().iter().zip(short.components()) {
            assert_eq!((a.omega.to_bits(), a.phase.to_bits()), (b.omega.to_bits(), b.phase.to_bits()));
        }
    }

    #[test]
    fn the_slope_and_the_kinematics_agree_with_finite_differences() {
        let f = WaveField::new(&WaveConditions { spreading_s: Some(8.0), from_deg: 35.0, ..jonswap(2) }).unwrap();
        let h = 1e-3;
        for (x, y, z, t) in [(0.0, 0.0, 0.0, 10.0), (55.0, -23.0, 3.0, 777.7), (-410.0, 96.0, 12.5, 4000.0)] {
            let s = f.sample(DVec3::new(x, y, z), t);
            // Slope = ∇η.
            let gx = (f.elevation(x + h, y, t) - f.elevation(x - h, y, t)) / (2.0 * h);
            let gy = (f.elevation(x, y + h, t) - f.elevation(x, y - h, t)) / (2.0 * h);
            assert!((s.slope.x - gx).abs() < 1e-7 && (s.slope.y - gy).abs() < 1e-7, "{:?} vs ({gx}, {gy})", s.slope);
            let (eta, slope) = f.elevation_and_slope(x, y, t);
            assert!((eta - s.elevation_m).abs() < 1e-12 && (slope - s.slope).length() < 1e-12);
            assert!((eta - f.elevation(x, y, t)).abs() < 1e-12);
            // The acceleration is ∂v/∂t.
            let (vp, vm) = (f.sample(DVec3::new(x, y, z), t + h).velocity_ned_m_s, f.sample(DVec3::new(x, y, z), t - h).velocity_ned_m_s);
            let dvdt = (vp - vm) / (2.0 * h);
            assert!((dvdt - s.acceleration_ned_m_s2).length() < 1e-6, "{dvdt} vs {}", s.acceleration_ned_m_s2);
            // The flow is incompressible: ∂u/∂x + ∂v/∂y + ∂w/∂z = 0 (z down), below the surface.
            let zc = z + 1.0;
            let vel = |dx: f64, dy: f64, dz: f64| f.sample(DVec3::new(x + dx, y + dy, zc + dz), t).velocity_ned_m_s;
            let div = (vel(h, 0.0, 0.0).x - vel(-h, 0.0, 0.0).x + vel(0.0, h, 0.0).y - vel(0.0, -h, 0.0).y + vel(0.0, 0.0, h).z
                - vel(0.0, 0.0, -h).z)
                / (2.0 * h);
            assert!(div.abs() < 1e-7, "div v = {div}");
            // At the surface the water moves down as the surface falls: w = −∂η/∂t.
            let ht = 1e-4;
            let detadt = (f.elevation(x, y, t + ht) - f.elevation(x, y, t - ht)) / (2.0 * ht);
            let w0 = f.sample(DVec3::new(x, y, 0.0), t).velocity_ned_m_s.z;
            assert!((w0 + detadt).abs() < 1e-8, "{w0} vs {}", -detadt);
        }
        // The motion decays as e^(−kd): one component, 1/k down, e⁻¹ of the surface's.
        let one = WaveField::new(&WaveConditions { components: 1, ..jonswap(2) }).unwrap();
        let k = one.components()[0].k;
        let speed = |z: f64| {
            let s = one.sample(DVec3::new(0.0, 0.0, z), 3.0);
            s.velocity_ned_m_s.length()
        };
        assert!((speed(1.0 / k) / speed(0.0) - (-1.0f64).exp()).abs() < 1e-12);
        assert!((speed(0.0) - one.components()[0].a_omega).abs() < 1e-12, "circular orbits of radius a at the surface");
        assert_eq!(speed(-1.0), speed(0.0), "above the still water level the kinematics are the surface's");
        // The normal points up and leans away from the slope.
        let s = f.sample(DVec3::ZERO, 10.0);
        let n = s.surface_normal_ned();
        assert!(n.z < 0.0 && (n.length() - 1.0).abs() < 1e-12 && n.x * s.slope.x <= 0.0);
    }

    #[test]
    fn identical_seeds_give_identical_seas_and_different_seeds_differ() {
        for spreading_s in [None, Some(15.0)] {
            let a = WaveField::new(&WaveConditions { spreading_s, ..jonswap(42) }).unwrap();
            let b = WaveField::new(&WaveConditions { spreading_s, ..jonswap(42) }).unwrap();
            let c = WaveField::new(&WaveConditions { spreading_s, ..jonswap(43) }).unwrap();
            assert_eq!(a, b);
            for t in [0.0, 1.5, 99.0, 10_000.0] {
                assert_eq!(a.elevation(12.0, -7.0, t).to_bits(), b.elevation(12.0, -7.0, t).to_bits());
                assert_eq!(a.sample(DVec3::new(1.0, 2.0, 3.0), t), b.sample(DVec3::new(1.0, 2.0, 3.0), t));
            }
            let differ =
                (0..100).filter(|&i| (a.elevation(0.0, 0.0, f64::from(i)) - c.elevation(0.0, 0.0, f64::from(i))).abs() > 1e-3).count();
            assert!(differ > 90, "{differ}");
        }
    }

    #[test]
    fn a_three_hour_record_has_the_requested_hs() {
        for kind in [SpectrumKind::Jonswap, SpectrumKind::PiersonMoskowitz, SpectrumKind::Ittc] {
            for seed in [1, 2, 3] {
                let cond = WaveConditions { seed, ..WaveConditions::new(kind, 2.5, 9.0) };
                let f = WaveField::new(&cond).unwrap();
                let hs = record_hs(&f, 0.0, 0.0, 10_800.0);
                assert!((hs / 2.5 - 1.0).abs() < 0.05, "{kind:?} seed {seed}: Hs {hs}");
                // The same at another point of the same sea.
                let there = record_hs(&f, 800.0, -300.0, 10_800.0);
                assert!((there / 2.5 - 1.0).abs() < 0.05, "{kind:?} seed {seed}: Hs {there} at (800, -300)");
            }
        }
    }

    #[test]
    fn encounter_frequencies_follow_the_heading() {
        let f = WaveField::new(&WaveConditions { from_deg: 0.0, ..jonswap(9) }).unwrap();
        let c = f.components()[40];
        let u = 5.0;
        // Heading north into a sea from the north: head seas, ω_e = ω + kU.
        assert!((c.encounter_frequency(DVec2::new(u, 0.0)) - (c.omega + c.k * u)).abs() < 1e-12);
        assert!((c.encounter_frequency(DVec2::new(-u, 0.0)) - (c.omega - c.k * u)).abs() < 1e-12);
        assert!((c.encounter_frequency(DVec2::new(0.0, u)) - c.omega).abs() < 1e-12);
        // The helper agrees: the vessel's course makes μ = π with waves going south.
        assert!((c.encounter_frequency(DVec2::new(u, 0.0)) - super::super::encounter_frequency(c.omega, u, PI)).abs() < 1e-12);
    }

    #[test]
    fn bad_conditions_name_the_field_and_calm_water_is_flat() {
        for (cond, field) in [
            (WaveConditions { components: 0, ..jonswap(1) }, "components"),
            (WaveConditions { components: MAX_COMPONENTS + 1, ..jonswap(1) }, "components"),
            (WaveConditions { from_deg: f64::NAN, ..jonswap(1) }, "from_deg"),
            (WaveConditions { spreading_s: Some(0.0), ..jonswap(1) }, "spreading_s"),
            (WaveConditions { gamma: Some(9.0), ..jonswap(1) }, "gamma"),
            (WaveConditions { hs_m: 0.0, ..jonswap(1) }, "hs_m"),
        ] {
            match WaveField::new(&cond) {
                Err(WaveError::Field { field: f, .. }) => assert_eq!(f, field),
                other => panic!("{cond:?}: {other:?}"),
            }
        }
        let calm = WaveField::calm();
        assert!(
            calm.is_calm() && calm.elevation(1.0, 2.0, 3.0) == 0.0 && calm.sample(DVec3::new(1.0, 2.0, 3.0), 4.0) == WaveSample::default()
        );
    }
}
