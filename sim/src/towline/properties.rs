//! Towline properties read from a towline file (`assets/towlines/*.toml`): mass, weight in air
//! and in water, minimum breaking load, axial stiffness, the limits derived from them, and the
//! hydrodynamic coefficients of the lumped-mass model (models.md §6.6, §6.10, §8.3).

use crate::config::{Check, Table};

/// Which weight per unit length the quasi-static catenary uses (models.md §6.2: a single value
/// must be chosen for a line partly in air and partly in water).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WeightChoice {
    /// Weight in air (default: the line hangs mostly in air between high fairleads).
    Air,
    /// Submerged weight (negative for HMPE, which floats).
    Water,
}

/// Properties of one towline.
#[derive(Clone, Debug, PartialEq)]
pub struct LineProperties {
    /// Display name.
    pub name: String,
    /// Nominal diameter [m].
    pub diameter_m: f64,
    /// Mass per unit length [kg/m].
    pub mass_kg_m: f64,
    /// Weight in air per unit length [N/m].
    pub weight_air_n_m: f64,
    /// Weight in water per unit length [N/m] (negative: buoyant).
    pub weight_water_n_m: f64,
    /// Minimum breaking load [N].
    pub mbl_n: f64,
    /// Axial stiffness EA [N].
    pub ea_n: f64,
    /// Elongation at which the line is taken to part [-] (in addition to the MBL criterion).
    pub max_elongation: f64,
    /// Maximum design towline force T_design [N] (LR: MBL ≥ 2.5·T_design).
    pub design_force_n: f64,
    /// Safe working load [N].
    pub swl_n: f64,
    /// Fraction of MBL at which a warning is raised.
    pub warning_fraction: f64,
    /// Volumetric diameter over nominal (drag, displaced volume) [-].
    pub volumetric_diameter_ratio: f64,
    /// Normal drag coefficient on the volumetric diameter (in water).
    pub cd: f64,
    /// Axial drag coefficient.
    pub cd_axial: f64,
    /// Normal added-mass coefficient.
    pub ca: f64,
    /// Axial added-mass coefficient.
    pub ca_axial: f64,
    /// Default deployed length [m].
    pub default_length_m: f64,
}

impl LineProperties {
    /// The weight per unit length for a choice [N/m].
    pub fn weight(&self, choice: WeightChoice) -> f64 {
        match choice {
            WeightChoice::Air => self.weight_air_n_m,
            WeightChoice::Water => self.weight_water_n_m,
        }
    }

    /// Lumped-mass parameters with `segments` segments (models.md §6.10; in air Cd 1.2 and Ca 0 [A]).
    pub fn lumped_params(&self, segments: usize) -> super::lumped::LumpedParams {
        use super::lumped::{FluidCoefficients, LumpedParams};
        LumpedParams {
            segments,
            ea: self.ea_n,
            mass_per_length: self.mass_kg_m,
            diameter: self.volumetric_diameter_ratio * self.diameter_m,
            zeta_internal: 1.0,
            water: FluidCoefficients {
                density: crate::units::RHO_SEA_WATER,
                cd: self.cd,
                cd_axial: self.cd_axial,
                ca: self.ca,
                ca_axial: self.ca_axial,
            },
            air: FluidCoefficients { density: crate::units::RHO_AIR, cd: 1.2, cd_axial: self.cd_axial, ca: 0.0, ca_axial: 0.0 },
            gravity: crate::units::GRAVITY,
            dt_factor: 0.5,
        }
    }
}

/// Reads a towline file's root table.
pub fn read_line_properties(root: &Table<'_>) -> Option<LineProperties> {
    let t = root.table("towline")?;
    t.allow(&["material", "description", "construction"]);
    for k in ["material", "description", "construction"] {
        let _ = t.opt_string(k);
    }
    let name = t.string("name");
    let d = t.number("diameter_m", Check::Range(1e-3, 1.0));
    let m = t.number("mass_per_length_kg_m", Check::Range(1e-3, 1000.0));
    let wa = t.number("weight_in_air_n_m", Check::Range(1e-3, 1e4));
    let ww = t.number("weight_in_water_n_m", Check::Range(-1e4, 1e4));
    let mbl = t.number("mbl_n", Check::Range(1e3, 1e8));
    let ea = t.number("ea_n", Check::Range(1e4, 1e12));
    let elong = t.number("max_elongation", Check::Range(0.001, 1.0));
    let length = t.number("default_length_m", Check::Range(1.0, 5000.0));
    t.finish();
    let l = root.table("limits")?;
    let design_frac = l.number("design_force_fraction_of_mbl", Check::Range(0.01, 1.0));
    let swl = l.opt_number("swl_n", Check::Range(1e2, 1e8));
    let warn = l.number("warning_fraction_of_mbl", Check::Range(0.01, 1.0));
    l.finish();
    let h = root.table("hydrodynamics")?;
    let vd = h.number("volumetric_diameter_ratio", Check::Range(0.1, 2.0));
    let cd = h.number("drag_cd", Check::Range(0.0, 5.0));
    let cdax = h.number("axial_drag_cd", Check::Range(0.0, 5.0));
    let ca = h.number("added_mass_ca", Check::Range(0.0, 5.0));
    let caax = h.number("axial_added_mass_ca", Check::Range(0.0, 5.0));
    h.finish();
    let design = design_frac? * mbl?;
    Some(LineProperties {
        name: name?.to_string(),
        diameter_m: d?,
        mass_kg_m: m?,
        weight_air_n_m: wa?,
        weight_water_n_m: ww?,
        mbl_n: mbl?,
        ea_n: ea?,
        max_elongation: elong?,
        design_force_n: design,
        swl_n: swl.unwrap_or(design),
        warning_fraction: warn?,
        volumetric_diameter_ratio: vd?,
        cd: cd?,
        cd_axial: cdax?,
        ca: ca?,
        ca_axial: caax?,
        default_length_m: length?,
    })
}
