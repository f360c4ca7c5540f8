//! Linear stability of an escort equilibrium: eigenvalues of the linearised tug dynamics
//! (12 rigid-body states, η relative to the frame moving with the ship and ν) about the
//! equilibrium, the shafts following quasi-statically; and the static stiffness (the force
//! balances' derivatives with respect to the pose) for static stability (cf. Bernitsas &
//! Kekridis 1986, cited by the seed paper). Jacobians by central differences, eigenvalues by
//! the real Schur decomposition.

use nalgebra::{DMatrix, Matrix6, Schur};

use super::rig::{EscortRig, MimicCommand};
use crate::kinematics::eta_dot;
use crate::tug::Tug;

/// Stability of one equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// Eigenvalues (re, im) of the 12×12 linearised dynamics [1/s].
    pub eigenvalues: Vec<(f64, f64)>,
    /// Largest real part [1/s] (> 0: dynamically unstable).
    pub max_growth_rate: f64,
    /// Period of the mode with the largest real part [s] (∞ if it is not oscillatory).
    pub critical_mode_period_s: f64,
    /// All eigenvalues of the static stiffness ∂F/∂η have negative real parts.
    pub statically_stable: bool,
}

impl Stability {
    /// True when no eigenvalue has a positive real part (beyond round-off).
    pub fn dynamically_stable(&self) -> bool {
        self.max_growth_rate <= 1e-6
    }
}

/// ż = f(z) of the 12 rigid states relative to the frame moving with the ship.
fn rigid_rate(rig: &EscortRig, tug: &Tug, z: &[f64; 12]) -> Option<[f64; 12]> {
    let eta = [z[0], z[1], z[2], z[3], z[4], z[5]];
    let nu = [z[6], z[7], z[8], z[9], z[10], z[11]];
    let x = rig.tug_state(tug, &eta, &nu);
    let line = rig.line(&eta, None)?;
    let tau = rig.external_wrench(&x, &line);
    let mut dx = vec![0.0; x.len()];
    tug.derivative(&x, &tau, &mut dx);
    let ed = eta_dot(&eta, &nu);
    let mut out = [0.0; 12];
    out[..6].copy_from_slice(&ed);
    out[6..].copy_from_slice(&dx[6..12]);
    out[0] -= rig.speed_m_s;
    Some(out)
}

fn eigen(m: DMatrix<f64>) -> Option<Vec<(f64, f64)>> {
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let schur = Schur::try_new(m, 1e-12, 10_000)?;
    Some(schur.complex_eigenvalues().iter().map(|c| (c.re, c.im)).collect())
}

/// Stability of the equilibrium pose `eta` (None if a Jacobian could not be evaluated).
pub fn stability(rig: &EscortRig, cmd: &MimicCommand, eta: &[f64; 6]) -> Option<Stability> {
    let tug = rig.tug_for(cmd);
    let nu = rig.steady_velocity(eta);
    let mut z0 = [0.0; 12];
    z0[..6].copy_from_slice(eta);
    z0[6..].copy_from_slice(&nu);
    let steps = [1e-3, 1e-3, 1e-4, 1e-5, 1e-5, 1e-5, 1e-4, 1e-4, 1e-4, 1e-6, 1e-6, 1e-6];
    let mut a = DMatrix::<f64>::zeros(12, 12);
    for j in 0..12 {
        let mut p = z0;
        let mut m = z0;
        p[j] += steps[j];
        m[j] -= steps[j];
        let (fp, fm) = (rigid_rate(rig, &tug, &p)?, rigid_rate(rig, &tug, &m)?);
        for i in 0..12 {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * steps[j]);
        }
    }
    let eigenvalues = eigen(a)?;
    let (re, im) = eigenvalues.iter().copied().max_by(|x, y| x.0.total_cmp(&y.0))?;
    // Static stiffness with the tug moving with the ship (ν follows the pose).
    let mut k = Matrix6::<f64>::zeros();
    for j in 0..6 {
        let mut p = *eta;
        let mut m = *eta;
        p[j] += steps[j];
        m[j] -= steps[j];
        let (rp, _) = rig.residual(&tug, &p, None)?;
        let (rm, _) = rig.residual(&tug, &m, None)?;
        for i in 0..6 {
            k[(i, j)] = (rp[i] - rm[i]) / (2.0 * steps[j]);
        }
    }
    let stiff = eigen(DMatrix::from_column_slice(6, 6, k.as_slice()))?;
    Some(Stability {
        eigenvalues,
        max_growth_rate: re,
        critical_mode_period_s: if im.abs() > 1e-9 { std::f64::consts::TAU / im.abs() } else { f64::INFINITY },
        statically_stable: stiff.iter().all(|(r, _)| *r < 0.0),
    })
}
