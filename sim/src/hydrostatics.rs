//! Hydrostatic restoring g(η), linearised in heave and pitch about the upright design
//! equilibrium, optionally nonlinear in roll (Fossen 2011 ch. 4; cybergalactic/MSS
//! `LIBRARY/modeling/Gmtrx.m`; models.md §2.3 and §4.5).
//!
//! ```text
//! g = [0, 0, G33·ζ + G35·θ, ρ·g·∇·GZ(φ), G53·ζ + G55·θ, 0]
//! G33 = ρ g A_wp,  G35 = G53 = −ρ g A_wp x_F,  G55 = ρ g ∇ GM_L + ρ g A_wp x_F²
//! GZ(φ) = GM_T sin φ                                     (linear)
//! GZ(φ) = sin φ (GM_T + ½ BM_T tan² φ)                   (wall-sided, to deck-edge immersion)
//! GZ(φ) = GZ_ws(φ_de)·sin φ / sin φ_de   for |φ| > φ_de  (placeholder beyond, models.md §4.5 [A])
//! ```
//! ζ is the vertical displacement of CO from its equilibrium (positive down).

use crate::linalg::Vec6;

/// How the roll restoring moment depends on heel.
#[derive(Clone, Debug, PartialEq)]
pub enum RollRestoring {
    /// GZ = GM_T·sin φ.
    Linear,
    /// Wall-sided formula valid to deck-edge immersion, then the sine-scaled placeholder.
    WallSided {
        /// Transverse metacentric radius BM_T [m].
        bm_t_m: f64,
        /// Deck-edge immersion angle φ_de [rad] (`f64::INFINITY` if the deck edge never immerses).
        deck_edge_rad: f64,
    },
}

/// Hydrostatic restoring coefficients of one vessel.
#[derive(Clone, Debug, PartialEq)]
pub struct Restoring {
    /// Heave stiffness G33 = ρ g A_wp [N/m].
    pub g33_n_m: f64,
    /// Heave–pitch coupling G35 = G53 = −ρ g A_wp x_F [N].
    pub g35_n: f64,
    /// Pitch stiffness G55 [N·m/rad].
    pub g55_nm: f64,
    /// Weight of displacement ρ·g·∇ [N].
    pub displacement_weight_n: f64,
    /// Transverse metacentric height GM_T [m].
    pub gm_t_m: f64,
    /// Roll restoring law.
    pub roll: RollRestoring,
}

impl Restoring {
    /// Righting lever GZ(φ) [m].
    pub fn righting_lever_m(&self, phi: f64) -> f64 {
        match self.roll {
            RollRestoring::Linear => self.gm_t_m * phi.sin(),
            RollRestoring::WallSided { bm_t_m, deck_edge_rad } => {
                let wall_sided = |f: f64| f.sin() * (self.gm_t_m + 0.5 * bm_t_m * f.tan().powi(2));
                if phi.abs() <= deck_edge_rad { wall_sided(phi) } else { wall_sided(deck_edge_rad) * phi.sin() / deck_edge_rad.sin() }
            }
        }
    }

    /// Roll stiffness at upright, G44 = ρ g ∇ GM_T [N·m/rad].
    pub fn g44_nm(&self) -> f64 {
        self.displacement_weight_n * self.gm_t_m
    }

    /// The restoring vector g(η) (left-hand side of the equations of motion).
    pub fn forces(&self, eta: &Vec6) -> Vec6 {
        let zeta = eta[2];
        let theta = eta[4];
        [
            0.0,
            0.0,
            self.g33_n_m * zeta + self.g35_n * theta,
            self.displacement_weight_n * self.righting_lever_m(eta[3]),
            self.g35_n * zeta + self.g55_nm * theta,
            0.0,
        ]
    }

    /// Potential energy of the restoring field [J] (used by the energy-conservation checks).
    /// Exact for the linear terms; the roll part integrates GZ numerically (Simpson, 64 panels).
    pub fn potential_energy_j(&self, eta: &Vec6) -> f64 {
        let (z, th) = (eta[2], eta[4]);
        let linear = 0.5 * self.g33_n_m * z * z + self.g35_n * z * th + 0.5 * self.g55_nm * th * th;
        let phi = eta[3];
        let n = 64;
        let h = phi / f64::from(n);
        let mut s = self.righting_lever_m(0.0) + self.righting_lever_m(phi);
        for i in 1..n {
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            s += w * self.righting_lever_m(h * f64::from(i));
        }
        linear + self.displacement_weight_n * s * h / 3.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tug_like() -> Restoring {
        Restoring {
            g33_n_m: 3.41e6,
            g35_n: 3.09e6,
            g55_nm: 2.10e8,
            displacement_weight_n: 1025.0 * 9.81 * 884.5,
            gm_t_m: 2.18,
            roll: RollRestoring::WallSided { bm_t_m: 4.32, deck_edge_rad: 12.6f64.to_radians() },
        }
    }

    #[test]
    fn wall_sided_gz_is_continuous_at_deck_edge() {
        let r = tug_like();
        let de = 12.6f64.to_radians();
        let a = r.righting_lever_m(de - 1e-9);
        let b = r.righting_lever_m(de + 1e-9);
        assert!((a - b).abs() < 1e-6);
        // Small angles: slope GM_T.
        assert!((r.righting_lever_m(1e-4) / 1e-4 - 2.18).abs() < 1e-6);
        // Odd in heel.
        assert!((r.righting_lever_m(0.3) + r.righting_lever_m(-0.3)).abs() < 1e-15);
    }

    #[test]
    fn restoring_is_the_gradient_of_the_potential() {
        let r = tug_like();
        let eta = [0.0, 0.0, 0.12, 0.25, 0.0, -0.01];
        let h = 1e-6;
        let g = r.forces(&eta);
        for dof in [2, 3, 4] {
            let mut a = eta;
            let mut b = eta;
            a[dof] += h;
            b[dof] -= h;
            let d = (r.potential_energy_j(&a) - r.potential_energy_j(&b)) / (2.0 * h);
            assert!((d - g[dof]).abs() < 1e-4 * g[dof].abs().max(1.0), "dof {dof}: {d} vs {}", g[dof]);
        }
    }
}
