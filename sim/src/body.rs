//! The 6-DOF rigid body in still water shared by every vessel: mass and added-mass matrices,
//! hydrostatic restoring, linear heave/pitch damping, and the solution of
//! M·ν̇ = τ − C_RB(ν)ν − C_A,kept(ν)ν − D(ν)ν − g(η) (Fossen 2011; models.md §2.2–2.3, §3.8).
//!
//! The total mass matrix M = M_RB + M_A is constant, so its inverse is computed once.
//! Heave and pitch damping are linear, B_ii = 2·ζ_i·sqrt(G_ii·(M_ii + A_ii)) with ζ₃ = 0.2 and
//! ζ₅ = 0.3 by default (cybergalactic/MSS `Dmtrx.m` defaults, [S] in models.md §3.8).

use crate::hydrostatics::Restoring;
use crate::linalg::{Mat6, Vec6, add, inverse, is_symmetric_positive_definite, mul_vec};
use crate::rigid_body::{MassProperties, kirchhoff_coriolis};

/// The rigid-body part of a vessel model.
#[derive(Clone, Debug)]
pub struct Body6 {
    /// Mass, centre of gravity, radii of gyration.
    pub mass: MassProperties,
    /// Rigid-body mass matrix about CO.
    pub m_rb: Mat6,
    /// Added-mass matrix M_A.
    pub m_a: Mat6,
    /// (M_RB + M_A)⁻¹.
    pub m_inv: Mat6,
    /// Hydrostatic restoring.
    pub restoring: Restoring,
    /// Linear heave damping B33 [N·s/m].
    pub heave_damping: f64,
    /// Linear pitch damping B55 [N·m·s/rad].
    pub pitch_damping: f64,
}

/// Why a body could not be assembled.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BodyError {
    /// M_RB + M_A is not symmetric positive definite.
    #[error("the total mass matrix M_RB + M_A is not symmetric positive definite (check mass, gyradii and added mass)")]
    MassMatrixNotSpd,
}

impl Body6 {
    /// Assembles the body; `zeta_heave`, `zeta_pitch` are the linear damping ratios.
    pub fn new(mass: MassProperties, m_a: Mat6, restoring: Restoring, zeta_heave: f64, zeta_pitch: f64) -> Result<Self, BodyError> {
        let m_rb = mass.rigid_body_matrix();
        let m = add(&m_rb, &m_a);
        if !is_symmetric_positive_definite(&m) {
            return Err(BodyError::MassMatrixNotSpd);
        }
        let m_inv = inverse(&m).ok_or(BodyError::MassMatrixNotSpd)?;
        let heave_damping = 2.0 * zeta_heave * (restoring.g33_n_m * m[2][2]).max(0.0).sqrt();
        let pitch_damping = 2.0 * zeta_pitch * (restoring.g55_nm * m[4][4]).max(0.0).sqrt();
        Ok(Self { mass, m_rb, m_a, m_inv, restoring, heave_damping, pitch_damping })
    }

    /// Total mass matrix M_RB + M_A.
    pub fn total_mass_matrix(&self) -> Mat6 {
        add(&self.m_rb, &self.m_a)
    }

    /// ν̇ given the applied forces τ (hydrodynamic model, propulsion, towline, all about CO in the
    /// body frame) and the kept added-mass Coriolis term C_A,kept(ν)ν (vessel specific).
    pub fn acceleration(&self, eta: &Vec6, nu: &Vec6, tau: &Vec6, coriolis_added: &Vec6) -> Vec6 {
        let c_rb = kirchhoff_coriolis(&self.m_rb, nu);
        let g = self.restoring.forces(eta);
        let mut rhs = [0.0; 6];
        for i in 0..6 {
            rhs[i] = tau[i] - c_rb[i] - coriolis_added[i] - g[i];
        }
        rhs[2] -= self.heave_damping * nu[2];
        rhs[4] -= self.pitch_damping * nu[4];
        mul_vec(&self.m_inv, &rhs)
    }

    /// Kinetic energy ½·νᵀ(M_RB + M_A)ν [J].
    pub fn kinetic_energy_j(&self, nu: &Vec6) -> f64 {
        let mv = mul_vec(&self.total_mass_matrix(), nu);
        0.5 * mv.iter().zip(nu.iter()).map(|(a, b)| a * b).sum::<f64>()
    }
}
