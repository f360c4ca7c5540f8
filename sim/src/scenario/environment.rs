//! The scenario's `[environment]` (calm by default): a uniform current, in the dynamics as the
//! velocity relative to the water in every hydrodynamic term, and a steady wind, whose loads on
//! each vessel's windage come from the relative wind over the ground (`world.rs`, `wind.rs`).
//!
//! ```toml
//! [environment]
//! current = { speed_kn = 1.5, towards_deg = 120.0 }   # the set: the direction it flows towards
//! wind = { speed_kn = 30.0, from_deg = 45.0 }         # 10 m height, mean; the direction it comes from
//! ```
//!
//! Gusts and waves are not yet in the dynamics: a `gusts` or `waves` entry is refused with that
//! said, rather than silently ignored.

use crate::config::{Check, Table};

/// The environment of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Environment {
    /// Uniform current: speed [m/s] and the direction it flows towards, NED [rad].
    pub current: Option<(f64, f64)>,
    /// Steady wind: speed [m/s] and the direction it comes from, NED [rad].
    pub wind: Option<(f64, f64)>,
}

impl Environment {
    /// The current's velocity in NED [m/s] (zero in calm water).
    pub fn current_ned(&self) -> glam::DVec3 {
        self.current.map_or(glam::DVec3::ZERO, |(v, towards)| glam::DVec3::new(v * towards.cos(), v * towards.sin(), 0.0))
    }
}

/// Reads the optional `[environment]` table.
pub fn read_environment(root: &Table<'_>) -> Environment {
    let Some(env) = root.opt_table("environment") else { return Environment::default() };
    for key in ["waves"] {
        if env.contains(key) {
            env.report(key, format!("{key} is not yet in the dynamics (a uniform current and a steady wind are); remove it"));
            env.allow(&[key]);
        }
    }
    let current = env.opt_table("current").and_then(|c| {
        let speed = c.number("speed_kn", Check::Range(0.0, 10.0));
        let towards = c.number("towards_deg", Check::Range(-360.0, 360.0));
        c.finish();
        Some((crate::units::kn_to_m_s(speed?), towards?.to_radians()))
    });
    let wind = env.opt_table("wind").and_then(|w| {
        if w.contains("gusts") {
            w.report("gusts", "gusts are not yet in the dynamics (the wind is steady); remove it");
            w.allow(&["gusts", "seed"]);
        }
        let speed = w.number("speed_kn", Check::Range(0.0, 150.0));
        let from = w.number("from_deg", Check::Range(-360.0, 360.0));
        w.finish();
        Some((crate::units::kn_to_m_s(speed?), from?.to_radians()))
    });
    env.finish();
    Environment { current, wind }
}
