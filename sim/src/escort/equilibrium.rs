//! Direct equilibrium of the tug behind the restrained ship (models.md §7.1, "static
//! alternative"): Newton on the six steady force balances M·ν̇ = 0 of the tug moving with the
//! ship, unknowns the tug's pose (x, y, z, φ, θ, ψ); the shafts sit at their steady governed
//! speed for the local inflow. Jacobian by central differences, backtracking line search on the
//! scaled residual; continuation along a sweep by starting from the previous equilibrium.

use nalgebra::{Matrix6, Vector6};

use super::rig::{EscortRig, LineSolution, MimicCommand};
use crate::towline::catenary::CatenarySolution;

/// Solver settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonOptions {
    /// Converged when every scaled residual (force / bollard pull, moment / (bollard pull·L)) is
    /// below this. 1e-6 is about 1 N for a 100 t tug, far above the round-off of the catenary
    /// (solved to 1e-9 m, i.e. ~0.2 N on a taut HMPE line) and far below anything physical.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Give up at this iteration if the residual has not fallen below `stall_ratio` times its
    /// starting value (the guess is not in a basin of attraction).
    pub stall_iteration: usize,
    /// See `stall_iteration`.
    pub stall_ratio: f64,
    /// Damping increases (×4 each) tried before a step is given up: 25 reach μ ≈ 1e-4·4²⁴,
    /// enough for a gradient step of millimetres where a stiff line is nearly taut (HMPE: the
    /// tension grows from 2 t to 130 t over half a metre of tug motion there).
    pub damping_tries: usize,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self { tolerance: 1e-6, max_iterations: 60, stall_iteration: 20, stall_ratio: 1e-2, damping_tries: 25 }
    }
}

/// A converged equilibrium pose and its line.
#[derive(Clone, Copy, Debug)]
pub struct Equilibrium {
    /// Tug pose η = [x, y, z, φ, θ, ψ] (ship at the origin, heading north).
    pub eta: [f64; 6],
    /// The line at the equilibrium.
    pub line: LineSolution,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final scaled residual (max norm).
    pub residual: f64,
}

/// Why no equilibrium was found from a guess.
#[derive(Clone, Debug, PartialEq)]
pub struct NoEquilibrium {
    /// Iterations made.
    pub iterations: usize,
    /// Scaled residual where the solver stopped.
    pub residual: f64,
    /// The pose where it stopped.
    pub eta: [f64; 6],
}

/// Finite-difference steps for the pose [m, m, m, rad, rad, rad].
const STEPS: [f64; 6] = [1e-3, 1e-3, 1e-4, 1e-5, 1e-5, 1e-5];

fn scales(rig: &EscortRig) -> [f64; 6] {
    let f = rig.bollard_pull_n.max(1.0);
    let l = rig.tug.particulars.lwl_m;
    [f, f, f, f * l, f * l, f * l]
}

fn scaled(r: &[f64; 6], s: &[f64; 6]) -> Vector6<f64> {
    Vector6::from_fn(|i, _| r[i] / s[i])
}

/// The scaled residual (max norm) at pose `eta`: how far the pose is from an equilibrium, in the
/// solver's own units; `None` where the line has no solution.
pub fn scaled_residual_norm(rig: &EscortRig, cmd: &MimicCommand, eta: &[f64; 6]) -> Option<f64> {
    let (r, _) = rig.residual(&rig.tug_for(cmd), eta, None)?;
    Some(scaled(&r, &scales(rig)).amax())
}

/// Levenberg–Marquardt-damped Newton from `guess`: the Gauss–Newton step
/// (JᵀJ + μ·diag(JᵀJ))·Δ = −Jᵀr with μ lowered after each successful step and raised after
/// each rejected one, so that it is a plain Newton step near the solution and a short
/// gradient step far from it; steps clipped to 10 m in the plane, 1 m in heave, 0.3 rad.
pub fn solve_equilibrium(rig: &EscortRig, cmd: &MimicCommand, guess: [f64; 6], opts: &NewtonOptions) -> Result<Equilibrium, NoEquilibrium> {
    let s = scales(rig);
    let tug = rig.tug_for(cmd);
    let mut eta = guess;
    let fail = |eta: [f64; 6], it: usize, res: f64| NoEquilibrium { iterations: it, residual: res, eta };
    let Some((r0, line0)) = rig.residual(&tug, &eta, None) else { return Err(fail(eta, 0, f64::INFINITY)) };
    let mut warm: Option<CatenarySolution> = Some(line0.catenary);
    let mut f = scaled(&r0, &s);
    let mut line = line0;
    let mut mu = 1e-4;
    let limit = [10.0, 10.0, 1.0, 0.3, 0.3, 0.3];
    let mut jac = Matrix6::<f64>::zeros();
    let mut fresh = false;
    let mut since_fd = usize::MAX;
    let start_norm = f.amax();
    for it in 0..opts.max_iterations {
        let norm = f.amax();
        if norm < opts.tolerance {
            return Ok(Equilibrium { eta, line, iterations: it, residual: norm });
        }
        // Stalling far from a root: this guess is not in a basin of attraction.
        if it == opts.stall_iteration && norm > opts.stall_ratio * start_norm.max(opts.tolerance) {
            return Err(fail(eta, it, norm));
        }
        // A finite-difference Jacobian at the start and every few iterations (or after a rejected
        // Broyden step); rank-one Broyden updates in between (one residual per iteration).
        if since_fd >= 6 {
            for j in 0..6 {
                let mut a = eta;
                let mut b = eta;
                a[j] += STEPS[j];
                b[j] -= STEPS[j];
                let (Some((ra, _)), Some((rb, _))) = (rig.residual(&tug, &a, warm.as_ref()), rig.residual(&tug, &b, warm.as_ref())) else {
                    return Err(fail(eta, it, norm));
                };
                let col = (scaled(&ra, &s) - scaled(&rb, &s)) / (2.0 * STEPS[j]);
                jac.set_column(j, &col);
            }
            fresh = true;
            since_fd = 0;
        }
        let jt = jac.transpose();
        let a = jt * jac;
        let g = jt * f;
        let d_max = (0..6).map(|i| a[(i, i)]).fold(0.0_f64, f64::max).max(1e-300);
        let sq = f.norm_squared();
        let mut accepted = false;
        for _ in 0..opts.damping_tries {
            let mut damped = a;
            for i in 0..6 {
                damped[(i, i)] += mu * a[(i, i)].max(1e-12 * d_max);
            }
            let Some(mut step) = damped.lu().solve(&(-g)) else {
                mu *= 4.0;
                continue;
            };
            let mut scale = 1.0_f64;
            for j in 0..6 {
                if step[j].abs() * scale > limit[j] {
                    scale = limit[j] / step[j].abs();
                }
            }
            step *= scale;
            let mut trial = eta;
            for j in 0..6 {
                trial[j] += step[j];
            }
            if let Some((rt, lt)) = rig.residual(&tug, &trial, warm.as_ref()) {
                let ft = scaled(&rt, &s);
                if ft.norm_squared() < sq {
                    // Broyden update of the Jacobian with the step just taken.
                    let df = ft - f;
                    let sn = step.norm_squared();
                    if sn > 0.0 {
                        jac += (df - jac * step) * step.transpose() / sn;
                    }
                    since_fd += 1;
                    fresh = false;
                    eta = trial;
                    f = ft;
                    line = lt;
                    warm = Some(lt.catenary);
                    mu = (mu / 5.0).max(1e-10);
                    accepted = true;
                    break;
                }
            }
            mu *= 4.0;
        }
        if !accepted {
            if fresh {
                return Err(fail(eta, it, norm));
            }
            // The updated Jacobian misled the step: recompute it before giving up.
            since_fd = usize::MAX;
        }
    }
    let norm = f.amax();
    if norm < opts.tolerance {
        Ok(Equilibrium { eta, line, iterations: opts.max_iterations, residual: norm })
    } else {
        Err(fail(eta, opts.max_iterations, norm))
    }
}
