//! Rigid-body mass matrix and the Kirchhoff form of the Coriolis–centripetal forces
//! (Fossen 2011 §3.3; models.md §2.2; equivalent to cybergalactic/MSS `LIBRARY/modeling/m2c.m`).
//!
//! ```text
//! M_RB = [ m·I3       −m·S(r_g) ]     I_o = I_g − m·S(r_g)²,  I_g = m·diag(k_xx², k_yy², k_zz²)
//!        [ m·S(r_g)    I_o      ]
//! [p1; p2] = M·ν,   C(ν)ν = [ ν2 × p1 ;  ν1 × p1 + ν2 × p2 ]      (any symmetric M)
//! ```
//! Products of inertia are neglected ([A], models.md §2.2).

use glam::{DMat3, DVec3};

use crate::linalg::{Mat6, Vec6, ZERO6, set_block, skew, split};

/// Mass, centre of gravity and radii of gyration of a vessel.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass m [kg].
    pub mass_kg: f64,
    /// Centre of gravity r_g in the body frame, relative to CO [m] (x fwd, y stbd, z down).
    pub cg_m: DVec3,
    /// Radii of gyration about G (k_xx, k_yy, k_zz) [m].
    pub gyradius_m: DVec3,
}

impl MassProperties {
    /// Inertia tensor about G, I_g = m·diag(k²) [kg·m²].
    pub fn inertia_about_g(&self) -> DMat3 {
        let k = self.gyradius_m;
        DMat3::from_diagonal(self.mass_kg * k * k)
    }

    /// Rigid-body mass matrix M_RB about CO.
    pub fn rigid_body_matrix(&self) -> Mat6 {
        let m = self.mass_kg;
        let s = skew(self.cg_m);
        let i_o = self.inertia_about_g() - (s * s) * m;
        let mut out = ZERO6;
        set_block(&mut out, 0, 0, &(DMat3::IDENTITY * m));
        set_block(&mut out, 0, 3, &(s * (-m)));
        set_block(&mut out, 3, 0, &(s * m));
        set_block(&mut out, 3, 3, &i_o);
        out
    }
}

/// Coriolis–centripetal force vector C(ν)·ν of a symmetric mass matrix, in Kirchhoff form.
/// The result is the left-hand-side term of M·ν̇ + C(ν)ν = τ.
pub fn kirchhoff_coriolis(m: &Mat6, nu: &Vec6) -> Vec6 {
    let p = crate::linalg::mul_vec(m, nu);
    let (p1, p2) = split(&p);
    let (nu1, nu2) = split(nu);
    let lin = nu2.cross(p1);
    let ang = nu1.cross(p1) + nu2.cross(p2);
    [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{is_symmetric_positive_definite, mul_vec};

    fn body() -> MassProperties {
        MassProperties { mass_kg: 3.2e8, cg_m: DVec3::new(11.2, 0.0, 2.2), gyradius_m: DVec3::new(23.2, 80.0, 80.0) }
    }

    #[test]
    fn rigid_body_matrix_is_spd() {
        assert!(is_symmetric_positive_definite(&body().rigid_body_matrix()));
    }

    #[test]
    fn coriolis_does_no_work() {
        let m = body().rigid_body_matrix();
        let mut seed = 0x1234_5678_u64;
        for _ in 0..100 {
            let mut nu = [0.0; 6];
            for x in &mut nu {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                *x = (seed as f64 / u64::MAX as f64 - 0.5) * 4.0;
            }
            let c = kirchhoff_coriolis(&m, &nu);
            let power: f64 = c.iter().zip(nu.iter()).map(|(a, b)| a * b).sum();
            let scale: f64 = mul_vec(&m, &nu).iter().map(|x| x.abs()).sum::<f64>() * 4.0;
            assert!(power.abs() < 1e-12 * scale, "{power}");
        }
    }

    /// With w = p = q = 0 the Kirchhoff form reduces to the MMG left-hand side
    /// (models.md §3.2): −m·v·r − x_G·m·r², m·u·r, x_G·m·u·r.
    #[test]
    fn reduces_to_mmg_terms_in_the_plane() {
        let b = body();
        let m = b.mass_kg;
        let xg = b.cg_m.x;
        let (u, v, r) = (7.0, -0.4, 0.01);
        let c = kirchhoff_coriolis(&b.rigid_body_matrix(), &[u, v, 0.0, 0.0, 0.0, r]);
        assert!((c[0] - (-m * v * r - xg * m * r * r)).abs() < 1e-6 * m);
        assert!((c[1] - m * u * r).abs() < 1e-6 * m);
        assert!((c[5] - xg * m * u * r).abs() < 1e-6 * m);
    }
}
