//! The scenario's `[environment]` (calm by default): a current, uniform or a field on a grid read
//! from a CSV file (`current_field.rs`), in the dynamics as the velocity relative to the water in
//! every hydrodynamic term, and a wind, steady or gusty, whose
//! loads on each vessel's windage come from the relative wind over the ground (`world.rs`,
//! `wind.rs`, `wind/gusts.rs`).
//!
//! ```toml
//! [environment]
//! current = { speed_kn = 1.5, towards_deg = 120.0 }   # the set: the direction it flows towards
//! # or a field on a grid, in space and optionally time (the path relative to this file; the
//! # format in current_field.rs); either the field or speed_kn and towards_deg, not both
//! current = { field = "../environment/harbour_current.csv" }
//! wind = { speed_kn = 30.0, from_deg = 45.0 }         # 10 m height, mean; the direction it comes from
//! # or gusty: speed_kn the 1-hour mean at 10 m; gusts "none" (default), "npd" or "harris";
//! # seed an integer ≥ 0 (default 1)
//! wind = { speed_kn = 30.0, from_deg = 45.0, gusts = "npd", seed = 7 }
//! waves = { hs_m = 2.0, tp_s = 8.0, from_deg = 0.0, spectrum = "jonswap", gamma = 3.3, seed = 3 }
//! # spectrum "jonswap" (default), "pm" or "ittc"; optional spreading_s (cos-2s, short-crested)
//! # and components (default 100); the seed an integer ≥ 0 (default 1)
//! ```
//!
//! The waves move every vessel with its wave-frequency motion (`waves/motion.rs`), and the
//! towlines' ends with them.

use crate::config::{Check, Table};
use crate::wind::{GustConditions, GustSpectrum};

/// The seed of the gusts when none is given (as the waves').
pub const DEFAULT_GUST_SEED: u64 = 1;
/// The largest seed a file can give exactly (2⁵³ − 1: TOML numbers are read as f64).
const MAX_SEED: f64 = 9_007_199_254_740_991.0;

/// The environment of a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Environment {
    /// Uniform current: speed [m/s] and the direction it flows towards, NED [rad].
    pub current: Option<(f64, f64)>,
    /// A current field (`current = { field = "…" }`; then `current` is `None`).
    pub current_field: Option<std::sync::Arc<crate::current_field::CurrentField>>,
    /// Wind: mean speed at 10 m [m/s] (with gusts, the 1-hour mean) and the direction it comes
    /// from, NED [rad].
    pub wind: Option<(f64, f64)>,
    /// The gusts about the mean wind (`None`: steady).
    pub gusts: Option<GustConditions>,
    /// The sea (`None`: calm water).
    pub waves: Option<crate::waves::WaveConditions>,
}

impl Environment {
    /// The uniform current's velocity in NED [m/s] (zero in calm water, and with a field: see
    /// [`Environment::current_model`]).
    pub fn current_ned(&self) -> glam::DVec3 {
        self.current.map_or(glam::DVec3::ZERO, |(v, towards)| glam::DVec3::new(v * towards.cos(), v * towards.sin(), 0.0))
    }

    /// The current for the world: the field if there is one, else the uniform current.
    pub fn current_model(&self) -> crate::current_field::Current {
        match &self.current_field {
            Some(f) => crate::current_field::Current::Field(f.clone()),
            None => crate::current_field::Current::Uniform(self.current_ned()),
        }
    }
}

/// The `field` of `current = { field = "…" }`: the CSV file named relative to the scenario,
/// read and checked (its problems reported with its own lines and columns, and a pointer here).
fn read_current_field(c: &Table<'_>) -> Option<std::sync::Arc<crate::current_field::CurrentField>> {
    let rel = c.string("field")?;
    let path = c.document().resolve(rel);
    if let Err(e) = std::fs::metadata(&path) {
        c.report(
            "field",
            format!(
                "cannot read the current field {rel} (looked for {}: {e}): expected a CSV file north_m,east_m,speed_kn,towards_deg[,t_s], its path relative to this file",
                path.display()
            ),
        );
        return None;
    }
    match crate::current_field::CurrentField::read(&path) {
        Ok(f) => Some(std::sync::Arc::new(f)),
        Err(p) => {
            c.report("field", format!("the current field {rel} has {} problem(s), listed with their lines", p.0.len()));
            c.diagnostics().extend(p);
            None
        }
    }
}

/// Reads the optional `[environment]` table.
pub fn read_environment(root: &Table<'_>) -> Environment {
    let Some(env) = root.opt_table("environment") else { return Environment::default() };
    let waves = env.opt_table("waves").and_then(read_waves);
    let mut current_field = None;
    let current = env.opt_table("current").and_then(|c| {
        if c.contains("field") {
            for key in ["speed_kn", "towards_deg"] {
                if c.contains(key) {
                    c.report(key, format!("give either field or speed_kn and towards_deg, not both ({key} is for a uniform current)"));
                    c.allow(&[key]);
                }
            }
            current_field = read_current_field(&c);
            c.finish();
            return None;
        }
        let speed = c.number("speed_kn", Check::Range(0.0, 10.0));
        let towards = c.number("towards_deg", Check::Range(-360.0, 360.0));
        c.finish();
        Some((crate::units::kn_to_m_s(speed?), towards?.to_radians()))
    });
    let mut gusts = None;
    let wind = env.opt_table("wind").and_then(|w| {
        let speed = w.number("speed_kn", Check::Range(0.0, 150.0));
        let from = w.number("from_deg", Check::Range(-360.0, 360.0));
        let spectrum = w.choice("gusts", &["none", "npd", "harris"], Some("none"));
        let seed = w.opt_number("seed", Check::Range(0.0, MAX_SEED));
        let seed = match seed {
            Some(s) if s.fract() != 0.0 => {
                w.report("seed", format!("expected a whole number ≥ 0 (the gusts' random phases), got {s}"));
                None
            }
            Some(s) => Some(s as u64),
            None => Some(DEFAULT_GUST_SEED),
        };
        if spectrum == Some("none") && w.contains("seed") {
            w.report("seed", "a seed is for the gusts: give gusts = \"npd\" or \"harris\", or remove the seed");
        }
        gusts = match (spectrum.and_then(GustSpectrum::from_name), seed) {
            (Some(spectrum), Some(seed)) => Some(GustConditions { spectrum, seed }),
            _ => None,
        };
        w.finish();
        Some((crate::units::kn_to_m_s(speed?), from?.to_radians()))
    });
    env.finish();
    Environment { current, current_field, wind, gusts, waves }
}

/// The `waves` table: the sea's spectrum, height, period, direction, spreading, components and
/// seed, checked as the sea is built from them.
fn read_waves(w: Table<'_>) -> Option<crate::waves::WaveConditions> {
    use crate::waves::{DEFAULT_COMPONENTS, MAX_COMPONENTS, SpectrumKind, WaveConditions, WaveError, WaveField};
    let hs = w.number("hs_m", Check::Range(0.0, 20.0));
    let tp = w.number("tp_s", Check::Range(1.0, 30.0));
    let from = w.number_or("from_deg", 0.0, Check::Range(-360.0, 360.0));
    let spectrum = w.choice("spectrum", &SpectrumKind::NAMES, Some("jonswap")).and_then(SpectrumKind::from_name);
    let gamma = w.opt_number("gamma", Check::Range(1.0, 10.0));
    let spreading_s = w.opt_number("spreading_s", Check::Range(0.0, 100.0));
    let components = w.number_or("components", DEFAULT_COMPONENTS as f64, Check::Range(1.0, MAX_COMPONENTS as f64));
    let seed = w.opt_number("seed", Check::Range(0.0, MAX_SEED));
    if seed.is_some_and(|s| s.fract() != 0.0) {
        w.report("seed", "expected a whole number ≥ 0 (the sea's random phases)");
        return None;
    }
    if components.fract() != 0.0 {
        w.report("components", "expected a whole number of wave components");
        return None;
    }
    if gamma.is_some() && spectrum != Some(SpectrumKind::Jonswap) {
        w.report("gamma", "the peak enhancement γ is a JONSWAP parameter: give spectrum = \"jonswap\" or remove gamma");
    }
    let c = WaveConditions {
        spectrum: spectrum?,
        hs_m: hs?,
        tp_s: tp?,
        gamma,
        from_deg: from,
        spreading_s,
        components: components as usize,
        seed: seed.map_or(DEFAULT_GUST_SEED, |s| s as u64),
    };
    let built = WaveField::new(&c);
    if let Err(WaveError::Field { field, value, expected }) = &built {
        w.report(field, format!("{value}: expected {expected}"));
    }
    w.finish();
    built.ok().map(|_| c)
}
