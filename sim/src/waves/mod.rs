//! Linear (Airy) waves: one wave field for the whole world, sampled at every body's position so
//! that all vessels, and both ends of a towline, see the same coherent sea (the project's
//! environment reference §3.1).
//!
//! * [`spectrum`]: Pierson–Moskowitz, JONSWAP (DNV-RP-C205 (2010) §3.5.5) and ITTC (1978)
//!   spectra S(ω);
//! * [`spreading`]: the cos-2s directional spreading of a short-crested sea;
//! * [`motion`]: the vessels' first-order wave-frequency motions (RAOs, superposed on the
//!   manoeuvring motion);
//! * [`drift`]: the mean second-order drift forces on the hulls;
//! * [`field`]: the discretisation into N components with seeded random phases and the
//!   [`WaveField`]: elevation, slope, and particle velocity and acceleration at a point and
//!   depth, deep water.
//!
//! Conventions: the earth frame is NED (x north, y east, z down), its origin on the still-water
//! surface. Wave directions are nautical and "coming from": `from_deg` = 0 is a sea from the
//! north, travelling south; 90 from the east. The elevation η is positive **up**, so the free
//! surface lies at z = −η in the z-down frame, and a point at depth d below the still water
//! level has z = +d.

pub mod drift;
pub mod field;
pub mod motion;
pub mod spectrum;
pub mod spreading;
pub mod superposition;

pub use field::{DEFAULT_COMPONENTS, ENERGY_FRACTION, MAX_COMPONENTS, WaveComponent, WaveConditions, WaveField, WaveSample};
pub use spectrum::{Spectrum, SpectrumKind, deep_water_wave_number, encounter_frequency, fitted_peak_period};
pub use spreading::Spreading;

/// A wave parameter out of its range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WaveError {
    /// `field` (named as in a scenario's `waves` table) has `value`, not what was `expected`.
    #[error("{field} = {value}: expected {expected}")]
    Field {
        /// The parameter's name (`hs_m`, `tp_s`, `gamma`, `from_deg`, `spreading_s`, `components`).
        field: &'static str,
        /// The value given.
        value: f64,
        /// What was expected, in words.
        expected: String,
    },
}

impl WaveError {
    fn field(field: &'static str, value: f64, expected: String) -> Self {
        Self::Field { field, value, expected }
    }
}
