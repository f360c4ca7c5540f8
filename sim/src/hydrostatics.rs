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
//! GZ(φ) = sign φ · GZ_table(|φ|)                         (tabulated over 0–180°, e.g. the tug's
//!                                                         section-integrated curve, `tug::gz`)
//! ```
//! The tabulated curve is a cubic Hermite interpolant (C¹) of equally spaced values with
//! finite-difference slopes and the slope GM_T at upright; its potential ∫₀^φ GZ dφ is integrated
//! exactly per interval, so the roll restoring stays the gradient of the potential.
//! ζ is the vertical displacement of CO from its equilibrium (positive down).

use std::sync::Arc;

use crate::linalg::Vec6;

/// A righting-arm curve tabulated at equal heel steps from 0 to its last heel, odd in φ, held at
/// its end value beyond.
#[derive(Clone, Debug, PartialEq)]
pub struct GzTable {
    step_rad: f64,
    gz_m: Vec<f64>,
    slope_m: Vec<f64>,
    integral_m_rad: Vec<f64>,
}

impl GzTable {
    /// A table from GZ values at heels 0, h, 2h, … [m] and the upright slope GM_T [m/rad].
    /// The value at 0 is taken as 0 (odd curve). Needs at least two values and h > 0.
    pub fn new(step_rad: f64, mut gz_m: Vec<f64>, gm_t_m: f64) -> Self {
        let h = if step_rad > 0.0 { step_rad } else { 1.0 };
        if gz_m.len() < 2 {
            gz_m.resize(2, 0.0);
        }
        gz_m[0] = 0.0;
        let n = gz_m.len();
        let mut slope = vec![0.0; n];
        slope[0] = gm_t_m;
        for k in 1..n - 1 {
            slope[k] = (gz_m[k + 1] - gz_m[k - 1]) / (2.0 * h);
        }
        slope[n - 1] = (gz_m[n - 1] - gz_m[n - 2]) / h;
        let mut integral = vec![0.0; n];
        for k in 1..n {
            // ∫ of the Hermite cubic over one interval: h (y0 + y1)/2 + h² (m0 − m1)/12.
            integral[k] = integral[k - 1] + h * 0.5 * (gz_m[k - 1] + gz_m[k]) + h * h * (slope[k - 1] - slope[k]) / 12.0;
        }
        Self { step_rad: h, gz_m, slope_m: slope, integral_m_rad: integral }
    }

    /// Largest tabulated heel [rad].
    pub fn end_rad(&self) -> f64 {
        self.step_rad * (self.gz_m.len() - 1) as f64
    }

    fn locate(&self, a: f64) -> (usize, f64) {
        let n = self.gz_m.len();
        let i = ((a / self.step_rad).floor() as usize).min(n - 2);
        (i, (a - i as f64 * self.step_rad) / self.step_rad)
    }

    /// GZ(φ) [m], odd in φ.
    pub fn gz_m(&self, phi: f64) -> f64 {
        let a = phi.abs();
        let v = if a >= self.end_rad() {
            self.gz_m[self.gz_m.len() - 1]
        } else {
            let (i, t) = self.locate(a);
            let h = self.step_rad;
            let (t2, t3) = (t * t, t * t * t);
            (2.0 * t3 - 3.0 * t2 + 1.0) * self.gz_m[i]
                + (t3 - 2.0 * t2 + t) * h * self.slope_m[i]
                + (-2.0 * t3 + 3.0 * t2) * self.gz_m[i + 1]
                + (t3 - t2) * h * self.slope_m[i + 1]
        };
        if phi < 0.0 { -v } else { v }
    }

    /// ∫₀^φ GZ dφ [m·rad], even in φ (exact for the interpolant).
    pub fn integral_m_rad(&self, phi: f64) -> f64 {
        let a = phi.abs();
        let n = self.gz_m.len();
        if a >= self.end_rad() {
            return self.integral_m_rad[n - 1] + self.gz_m[n - 1] * (a - self.end_rad());
        }
        let (i, t) = self.locate(a);
        let h = self.step_rad;
        let (t2, t3, t4) = (t * t, t * t * t, t * t * t * t);
        self.integral_m_rad[i]
            + h * ((0.5 * t4 - t3 + t) * self.gz_m[i]
                + (0.25 * t4 - 2.0 * t3 / 3.0 + 0.5 * t2) * h * self.slope_m[i]
                + (-0.5 * t4 + t3) * self.gz_m[i + 1]
                + (0.25 * t4 - t3 / 3.0) * h * self.slope_m[i + 1])
    }
}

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
    /// A tabulated curve over the whole heel range (the tug's section-integrated GZ).
    Tabulated(Arc<GzTable>),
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
        match &self.roll {
            RollRestoring::Linear => self.gm_t_m * phi.sin(),
            RollRestoring::Tabulated(t) => t.gz_m(phi),
            &RollRestoring::WallSided { bm_t_m, deck_edge_rad } => {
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
    /// Exact for the linear terms and for a tabulated roll curve; otherwise the roll part
    /// integrates GZ numerically (Simpson, 64 panels).
    pub fn potential_energy_j(&self, eta: &Vec6) -> f64 {
        let (z, th) = (eta[2], eta[4]);
        let linear = 0.5 * self.g33_n_m * z * z + self.g35_n * z * th + 0.5 * self.g55_nm * th * th;
        let phi = eta[3];
        if let RollRestoring::Tabulated(t) = &self.roll {
            return linear + self.displacement_weight_n * t.integral_m_rad(phi);
        }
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

    fn tabulated() -> Restoring {
        let r = tug_like();
        let h = 0.5f64.to_radians();
        let gz: Vec<f64> = (0..=360).map(|k| r.righting_lever_m(k as f64 * h) * (1.0 - k as f64 / 360.0)).collect();
        Restoring { roll: RollRestoring::Tabulated(Arc::new(GzTable::new(h, gz, r.gm_t_m))), ..r }
    }

    #[test]
    fn tabulated_gz_interpolates_is_odd_and_has_the_upright_slope() {
        let r = tabulated();
        let w = tug_like();
        assert!((r.righting_lever_m(1e-5) / 1e-5 - 2.18).abs() < 1e-3);
        assert!((r.righting_lever_m(0.2) + r.righting_lever_m(-0.2)).abs() < 1e-15);
        // Between knots, close to the curve it was sampled from (C¹ cubic).
        let phi = 0.123;
        let want = w.righting_lever_m(phi) * (1.0 - phi / std::f64::consts::PI);
        assert!((r.righting_lever_m(phi) - want).abs() < 1e-4, "{} vs {want}", r.righting_lever_m(phi));
        // Held beyond the end.
        assert_eq!(r.righting_lever_m(4.0), r.righting_lever_m(std::f64::consts::PI));
    }

    #[test]
    fn tabulated_restoring_is_the_gradient_of_the_potential() {
        let r = tabulated();
        let h = 1e-6;
        for phi in [-2.0, -0.7, 0.0, 0.1, 0.2185, 0.9, 3.0, 3.3] {
            let eta = [0.0, 0.0, 0.0, phi, 0.0, 0.0];
            let mut a = eta;
            let mut b = eta;
            a[3] += h;
            b[3] -= h;
            let d = (r.potential_energy_j(&a) - r.potential_energy_j(&b)) / (2.0 * h);
            let g = r.forces(&eta)[3];
            assert!((d - g).abs() < 1e-5 * r.g44_nm(), "φ {phi}: {d} vs {g}");
        }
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
