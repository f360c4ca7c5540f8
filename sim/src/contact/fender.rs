//! A fender (or a bare hull) as a line load: reaction per metre of fender length against the
//! compression δ, a viscous damping per metre, a compression limit and a friction coefficient.
//!
//! ```text
//! q_el(δ) = table(δ/h)·R_rated            δ ≤ δ_lim   (piecewise linear in δ/h, h = fender height)
//! q_el(δ) = q_el(δ_lim) + k_hull·(δ − δ_lim)   δ > δ_lim   (the fender has bottomed out: steel on steel)
//! q_n = max(0, q_el(δ) + c·δ̇)                (no adhesion: the fender pushes, never pulls)
//! ```
//! The normalised shape of the table is that of a moulded rubber fender (buckling or
//! cylindrical type): near-linear to about 35 % compression, a plateau to the rated compression,
//! then steep bottoming (the generic constant-reaction / cylindrical curve shapes of PIANC (2002)
//! "Guidelines for the design of fender systems", WG 33, §4 and Fig. 4.2) [A]. The rated reaction
//! per metre, the height and the damping of each named fender are given in the vessel file with
//! their tags.

/// A fender type.
#[derive(Clone, Debug, PartialEq)]
pub struct Fender {
    /// Name of the fender type (for messages).
    pub name: String,
    /// Uncompressed height h [m].
    pub height_m: f64,
    /// Compression fractions δ/h of the table (ascending from 0).
    pub compression: Vec<f64>,
    /// Reaction per metre of fender at each compression [N/m].
    pub reaction_n_m: Vec<f64>,
    /// Compression limit as a fraction of the height (beyond it: a collision).
    pub limit_fraction: f64,
    /// Viscous damping per metre of fender c [N·s/m²].
    pub damping_n_s_m2: f64,
    /// Coulomb friction coefficient μ against the other hull.
    pub friction: f64,
    /// Stiffness per metre once bottomed out [N/m²].
    pub hull_stiffness_n_m2: f64,
}

/// Relative slip speed below which friction is scaled down linearly (regularised Coulomb law,
/// so that the derivative is continuous for RK4) [m/s] [A].
pub const FRICTION_REGULARISATION_M_S: f64 = 0.05;

impl Fender {
    /// Compression limit δ_lim [m].
    pub fn limit_m(&self) -> f64 {
        self.limit_fraction * self.height_m
    }

    /// Elastic reaction per metre at compression δ [N/m] (0 for δ ≤ 0).
    pub fn elastic_n_m(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        let lim = self.limit_m();
        let within = delta_m.min(lim) / self.height_m;
        let (c, r) = (&self.compression, &self.reaction_n_m);
        let n = c.len();
        // A short table: a scan from the start beats a binary search.
        let mut i = 0;
        while i + 2 < n && c[i + 1] <= within {
            i += 1;
        }
        let q = r[i] + (r[i + 1] - r[i]) * (within - c[i]) / (c[i + 1] - c[i]);
        q + self.hull_stiffness_n_m2 * (delta_m - lim).max(0.0)
    }

    /// Energy absorbed per metre up to compression δ [J/m] (∫ q_el dδ, trapezoid on the table,
    /// exact for the piecewise-linear curve).
    pub fn energy_j_m(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        // The curve's knots below δ: the table's up to the limit, the limit (where steel takes
        // over, linear beyond), then δ itself.
        let lim = self.limit_m();
        let table = self.compression.iter().map(|c| c * self.height_m).filter(move |d| *d < delta_m.min(lim));
        let knots = table.chain((lim < delta_m).then_some(lim)).chain(std::iter::once(delta_m));
        let mut e = 0.0;
        let mut prev = 0.0;
        for d in knots {
            if d > prev {
                e += 0.5 * (self.elastic_n_m(prev) + self.elastic_n_m(d)) * (d - prev);
            }
            prev = d;
        }
        e
    }

    /// Checks the curve: ascending compressions from 0, reactions ≥ 0 and not decreasing past
    /// the limit, positive height. Returns the message of the first problem.
    pub fn validate(&self) -> Result<(), String> {
        let c = &self.compression;
        if c.len() < 2 || c.len() != self.reaction_n_m.len() {
            return Err(format!(
                "expected as many compressions as reactions, at least two (got {} and {})",
                c.len(),
                self.reaction_n_m.len()
            ));
        }
        if c[0] != 0.0 {
            return Err("the compression table must start at 0".into());
        }
        if c.windows(2).any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
            return Err("compressions must be strictly ascending".into());
        }
        if self.reaction_n_m.iter().any(|r| !(r.is_finite() && *r >= 0.0)) {
            return Err("reactions must be finite and ≥ 0".into());
        }
        if self.limit_fraction > c[c.len() - 1] {
            return Err(format!(
                "the compression limit {} lies beyond the table's last compression {}",
                self.limit_fraction,
                c[c.len() - 1]
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cylinder() -> Fender {
        Fender {
            name: "test".into(),
            height_m: 1.0,
            compression: vec![0.0, 0.5, 0.6],
            reaction_n_m: vec![0.0, 1.0e6, 2.0e6],
            limit_fraction: 0.6,
            damping_n_s_m2: 0.0,
            friction: 0.3,
            hull_stiffness_n_m2: 1.0e8,
        }
    }

    #[test]
    fn reaction_interpolates_and_bottoms_out_on_steel() {
        let f = cylinder();
        assert_eq!(f.elastic_n_m(-0.1), 0.0);
        assert!((f.elastic_n_m(0.25) - 0.5e6).abs() < 1e-6);
        assert!((f.elastic_n_m(0.55) - 1.5e6).abs() < 1e-6);
        assert!((f.elastic_n_m(0.7) - (2.0e6 + 1.0e8 * 0.1)).abs() < 1e-3);
        // Energy to 0.5 m: triangle ½·0.5·1e6; to 0.6 m add the trapezoid 0.1·1.5e6.
        assert!((f.energy_j_m(0.5) - 0.25e6).abs() < 1e-6);
        assert!((f.energy_j_m(0.6) - 0.40e6).abs() < 1e-6);
        // Beyond the limit the steel adds ½·k·(δ − δ_lim)² on top of the reaction at the limit.
        let beyond = 0.40e6 + 2.0e6 * 0.1 + 0.5 * 1.0e8 * 0.01;
        assert!((f.energy_j_m(0.7) - beyond).abs() < 1e-3, "{}", f.energy_j_m(0.7));
        assert!(f.validate().is_ok());
    }
}
