//! Seeded random catenary cases over the domain the solver is specified for (issue ranges of the
//! property test: L 10–300 m, chord 0.1–1.2 L, h within ±0.5 L and the chord, |W| 5–500 N/m of
//! either sign, EA 10⁶–10¹⁰ N; and the extended domain, EA up to 10²⁰ N and |W| down to 10⁻⁹ N/m),
//! shared by the property test, the criterion benchmark and
//! `tugsim bench`, so that all three speak of the same set. The generator is splitmix64
//! (Steele, Lea & Flood 2014): small, deterministic, and the same on every platform.

use super::catenary::CatenaryInput;

/// splitmix64 pseudo-random numbers.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in [lo, hi), lo > 0.
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }
}

/// A line of length `length` whose ends are `chord` apart with B `height` above A.
pub fn case_from_chord(chord: f64, height: f64, length: f64, weight: f64, ea: f64) -> CatenaryInput {
    CatenaryInput { span: (chord * chord - height * height).max(0.0).sqrt(), height, length, weight, ea }
}

/// One random case over the specified domain.
pub fn property_case(rng: &mut SplitMix64) -> CatenaryInput {
    ranged_case(rng, (1e6, 1e10), (5.0, 500.0))
}

/// One random case over the extended domain: the geometry of [`property_case`] with EA 10⁶–10²⁰ N
/// and |W| 10⁻⁹–500 N/m (both log-uniform, W of either sign): stiff and nearly weightless lines.
pub fn extended_case(rng: &mut SplitMix64) -> CatenaryInput {
    ranged_case(rng, (1e6, 1e20), (1e-9, 500.0))
}

fn ranged_case(rng: &mut SplitMix64, ea: (f64, f64), w: (f64, f64)) -> CatenaryInput {
    let length = rng.range(10.0, 300.0);
    let chord = rng.range(0.1, 1.2) * length;
    let hmax = (0.5 * length).min(chord);
    let height = rng.range(-hmax, hmax);
    let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
    let weight = sign * rng.log_range(w.0, w.1);
    let ea = rng.log_range(ea.0, ea.1);
    case_from_chord(chord, height, length, weight, ea)
}
