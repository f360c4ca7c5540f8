//! The escort polar: equilibria of the mimic over a sweep of azimuth (both units together) and
//! propeller speed, by the direct solver with continuation along the sweep, and the envelope of
//! steering and braking force the paper's Fig. 6 shows (models.md §7.1).

use super::equilibrium::{NewtonOptions, solve_equilibrium};
use super::point::{EscortPoint, Method};
use super::rig::{EscortRig, MimicCommand};
use super::stability::stability;
use crate::towline::catenary::{CatenaryInput, solve};
use crate::units::TONNE_FORCE;

/// The sweep: every azimuth at every propeller speed.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarSpec {
    /// Azimuths of both units [deg] (direction of thrust: 0 ahead, + to starboard).
    pub azimuths_deg: Vec<f64>,
    /// Propeller-speed set-points [rpm].
    pub propeller_rpms: Vec<f64>,
}

/// The envelope of a polar (over the points of the escort capability).
#[derive(Clone, Debug, PartialEq)]
pub struct PolarSummary {
    /// Model bollard pull [t].
    pub bollard_pull_t: f64,
    /// Largest |steering force| [t].
    pub max_steering_force_t: f64,
    /// Azimuth at that point [deg].
    pub azimuth_at_max_steering_deg: f64,
    /// Propeller speed at that point [rpm].
    pub rpm_at_max_steering: f64,
    /// Largest braking force [t].
    pub max_braking_force_t: f64,
    /// Azimuth at that point [deg].
    pub azimuth_at_max_braking_deg: f64,
    /// Propeller speed at that point [rpm].
    pub rpm_at_max_braking: f64,
    /// Points evaluated.
    pub points: usize,
    /// Points with an equilibrium.
    pub converged: usize,
    /// Points in the escort capability.
    pub capability: usize,
    /// Equilibria that are dynamically unstable.
    pub unstable: usize,
    /// Equilibria beyond deck-edge immersion.
    pub beyond_deck_edge: usize,
    /// Equilibria beyond the downflooding angle (never in the capability).
    pub beyond_downflooding: usize,
}

/// Horizontal span between the towing points at which the line's horizontal tension is
/// `target_n`, with the tug's towing point at its height for an upright tug (bisection; a stiff
/// line is slack a metre short of its length and at full load a few decimetres beyond it).
fn span_at_tension(rig: &EscortRig, target_n: f64) -> f64 {
    let height = rig.ship_point_ned().z - rig.tug_towing_point.z;
    let tension = |span: f64| {
        let input = CatenaryInput { span, height, length: rig.line_length_m, weight: rig.line_weight_n_m, ea: rig.line.ea_n };
        solve(&input, None).map_or(f64::NAN, |c| c.horizontal_tension)
    };
    let (mut lo, mut hi) = (0.5 * rig.line_length_m, 1.2 * rig.line_length_m);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        // A failed solve (NaN) counts as too stretched.
        if tension(mid) < target_n { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// Multi-start guesses (line bearing off astern, tug heading relative to the ship) [deg] for
/// a positive azimuth, most often successful first (counted over four tugs at 8–12 kn); a
/// negative azimuth uses their mirror images.
const GUESS_BEARING_HEADING_DEG: [(f64, f64); 26] = [
    (40.0, 0.0),
    (60.0, 0.0),
    (40.0, -30.0),
    (20.0, 0.0),
    (20.0, -60.0),
    (60.0, -30.0),
    (0.0, -60.0),
    (20.0, -30.0),
    (75.0, 0.0),
    (40.0, -60.0),
    (75.0, -30.0),
    (60.0, -60.0),
    (0.0, -30.0),
    (0.0, 0.0),
    (-20.0, -60.0),
    (40.0, 30.0),
    (60.0, 30.0),
    (75.0, 30.0),
    (75.0, -60.0),
    (20.0, 30.0),
    (0.0, 30.0),
    (0.0, 60.0),
    (20.0, 60.0),
    (40.0, 60.0),
    (60.0, 60.0),
    (75.0, 60.0),
];

/// Guesses on the quarters and astern, with the line at half the bollard pull (where the tension
/// of an escorting tug lies; a guess on a slack or over-stretched line is far from any basin of
/// the stiff line's equilibria), used when the sweep has nothing to continue from.
fn fallback_guesses(rig: &EscortRig, cmd: &MimicCommand) -> Vec<[f64; 6]> {
    let a = rig.ship_point_ned();
    let r = span_at_tension(rig, 0.5 * rig.bollard_pull_n);
    let tp = rig.tug_towing_point;
    let mirror = if cmd.azimuth_rad < 0.0 { -1.0 } else { 1.0 };
    GUESS_BEARING_HEADING_DEG
        .iter()
        .map(|&(bearing_deg, heading_deg)| {
            let b: f64 = f64::to_radians(180.0 + mirror * bearing_deg);
            let h: f64 = f64::to_radians(mirror * heading_deg);
            let pb = (a.x + r * b.cos(), a.y + r * b.sin());
            let (c, s) = (h.cos(), h.sin());
            [pb.0 - (c * tp.x - s * tp.y), pb.1 - (s * tp.x + c * tp.y), 0.0, 0.0, 0.0, h]
        })
        .collect()
}

/// Multi-start guesses are dropped when, after this many iterations, the residual has not fallen
/// below `STALL_RATIO` of its start.
const STALL_ITERATION: usize = 8;
/// See [`STALL_ITERATION`].
const STALL_RATIO: f64 = 0.3;

/// Describes an equilibrium if it lies on the physically meaningful branch (line taut, tug abaft).
fn accept(rig: &EscortRig, cmd: &MimicCommand, eta: &[f64; 6], line: &super::rig::LineSolution) -> Option<EscortPoint> {
    let nu = rig.steady_velocity(eta);
    let stab = stability(rig, cmd, eta);
    let p = EscortPoint::describe(rig, cmd, eta, &nu, line, stab.as_ref(), Method::Direct);
    (p.line_taut && p.abaft).then_some(p)
}

/// Solves one point from the given guesses, else (no guess at all) by multi-start from the
/// fallback guesses; returns the point and the pose.
pub fn direct_point(rig: &EscortRig, cmd: &MimicCommand, guesses: &[[f64; 6]]) -> (EscortPoint, Option<[f64; 6]>) {
    let full = NewtonOptions::default();
    // Cold starts get a short budget: a guess that is not in the basin shows it within a few steps.
    let short = NewtonOptions { max_iterations: 30, stall_iteration: STALL_ITERATION, stall_ratio: STALL_RATIO, damping_tries: 12, ..full };
    let mut tried: Vec<([f64; 6], NewtonOptions)> = guesses.iter().map(|g| (*g, full)).collect();
    if guesses.is_empty() {
        tried.extend(fallback_guesses(rig, cmd).into_iter().map(|g| (g, short)));
    }
    for (g, opts) in tried {
        if let Ok(eq) = solve_equilibrium(rig, cmd, g, &opts)
            && let Some(p) = accept(rig, cmd, &eq.eta, &eq.line)
        {
            return (p, Some(eq.eta));
        }
    }
    (EscortPoint::none(cmd, Method::Direct), None)
}

/// A solved point of the sweep: its command and the tug's pose.
type Seed = (MimicCommand, [f64; 6]);

/// Smallest fraction of the way from a seed to a target that continuation steps by.
const MIN_CONTINUATION_STEP: f64 = 1.0 / 8.0;

/// Natural-parameter continuation from `seed` to `target`: the command is moved by the largest
/// fraction of the remaining way that converges from the last equilibrium (halved after a failure
/// down to [`MIN_CONTINUATION_STEP`], doubled after a success), so that sparse sweeps follow the
/// branch as well as dense ones.
fn continue_to(rig: &EscortRig, seed: &Seed, target: &MimicCommand) -> Option<(EscortPoint, [f64; 6])> {
    let opts = NewtonOptions::default();
    let (from, mut eta) = *seed;
    let lerp = |t: f64| MimicCommand {
        azimuth_rad: from.azimuth_rad + t * (target.azimuth_rad - from.azimuth_rad),
        propeller_rpm: from.propeller_rpm + t * (target.propeller_rpm - from.propeller_rpm),
    };
    let (mut done, mut step) = (0.0_f64, 1.0_f64);
    loop {
        let t = (done + step).min(1.0);
        match solve_equilibrium(rig, &lerp(t), eta, &opts) {
            Ok(eq) if t >= 1.0 => return accept(rig, target, &eq.eta, &eq.line).map(|p| (p, eq.eta)),
            Ok(eq) => {
                eta = eq.eta;
                done = t;
                step = (2.0 * step).min(1.0 - done);
            }
            Err(_) => {
                step *= 0.5;
                if step < MIN_CONTINUATION_STEP * (1.0 - 1e-9) {
                    return None;
                }
            }
        }
    }
}

/// The solved point nearest in azimuth to index `k` in a row of the sweep.
fn nearest_solved(row: &[Option<Seed>], k: usize) -> Option<Seed> {
    (0..row.len()).filter_map(|j| row[j].map(|seed| (j.abs_diff(k), seed))).min_by_key(|(d, _)| *d).map(|(_, seed)| seed)
}

/// Failed multi-starts per row at the edges of the continuation before the row is left as it is.
const FRONTIER_FAILURES: usize = 2;

/// Sweep commands tried by multi-start for the anchor of the continuation.
const ANCHOR_CANDIDATES: usize = 8;

/// The anchor of the sweep's continuation: a statically stable equilibrium found by multi-start,
/// trying the sweep's commands from those most likely to have one (azimuth nearest the beam,
/// propeller speed nearest the middle of the sweep's range) outward; failing that, an unstable one.
fn find_anchor(rig: &EscortRig, spec: &PolarSpec) -> Option<Seed> {
    let (lo, hi) = spec.propeller_rpms.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| (a.min(*r), b.max(*r)));
    let span = (hi - lo).max(1.0);
    let mid = 0.5 * (lo + hi);
    let mut candidates: Vec<(f64, MimicCommand)> = spec
        .propeller_rpms
        .iter()
        .flat_map(|&rpm| spec.azimuths_deg.iter().map(move |&az| MimicCommand { azimuth_rad: az.to_radians(), propeller_rpm: rpm }))
        .map(|c| ((c.azimuth_rad.abs().to_degrees() - 90.0).abs() / 90.0 + (c.propeller_rpm - mid).abs() / span, c))
        .collect();
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut unstable = None;
    for (_, cmd) in candidates.into_iter().take(ANCHOR_CANDIDATES) {
        match direct_point(rig, &cmd, &[]) {
            (p, Some(eta)) if p.statically_stable => return Some((cmd, eta)),
            (_, Some(eta)) => unstable = unstable.or(Some((cmd, eta))),
            _ => {}
        }
    }
    unstable
}

/// The whole polar by the direct solver. `progress(done, total)` is called after each row.
///
/// Continuation in two directions: each rpm row is swept up in azimuth from the previous azimuth
/// (secant predictor first) and from the previous rpm's solution at the same azimuth, then down
/// again to fill the points the upward sweep missed (folds of the equilibrium branch are
/// approached from both sides). A point with no neighbour solved continues from the nearest solved
/// point of its row or of the previous row, else from the anchor: one statically stable
/// equilibrium of the sweep found by multi-start before it begins. Then multi-start just beyond
/// the edges of each row's solved points, where a branch the continuation cannot follow (a jump
/// of the tug to the other side, a fold) may begin; each success is swept again.
pub fn direct_polar(rig: &EscortRig, spec: &PolarSpec, progress: &mut dyn FnMut(usize, usize)) -> Vec<EscortPoint> {
    let n_az = spec.azimuths_deg.len();
    let total = n_az * spec.propeller_rpms.len();
    let mut out: Vec<EscortPoint> = Vec::with_capacity(total);
    let mut previous_row: Vec<Option<Seed>> = vec![None; n_az];
    let anchor = find_anchor(rig, spec);
    for &rpm in &spec.propeller_rpms {
        let cmd = |k: usize| MimicCommand { azimuth_rad: spec.azimuths_deg[k].to_radians(), propeller_rpm: rpm };
        let mut row: Vec<Option<Seed>> = vec![None; n_az];
        let mut points: Vec<EscortPoint> = (0..n_az).map(|k| EscortPoint::none(&cmd(k), Method::Direct)).collect();
        // `neighbour` and `second` are the solutions one and two sweep steps away.
        let solve_at =
            |k: usize, neighbour: Option<Seed>, second: Option<Seed>, row: &mut Vec<Option<Seed>>, points: &mut Vec<EscortPoint>| {
                if row[k].is_some() {
                    return;
                }
                let target = cmd(k);
                let mut found: Option<EscortPoint> = None;
                let mut eta_found = None;
                // Secant predictor: a single solve from the extrapolated pose.
                if let (Some((_, a)), Some((_, b))) = (neighbour, second) {
                    let predicted: [f64; 6] = std::array::from_fn(|i| 2.0 * a[i] - b[i]);
                    if let (p, Some(eta)) = direct_point(rig, &target, &[predicted]) {
                        (found, eta_found) = (Some(p), Some(eta));
                    }
                }
                let mut seeds: Vec<Seed> = [neighbour, previous_row[k]].into_iter().flatten().collect();
                if seeds.is_empty() {
                    seeds.extend([nearest_solved(row, k), nearest_solved(&previous_row, k)].into_iter().flatten());
                }
                if seeds.is_empty() {
                    seeds.extend(anchor);
                }
                for seed in &seeds {
                    if found.is_some() {
                        break;
                    }
                    if let Some((p, eta)) = continue_to(rig, seed, &target) {
                        (found, eta_found) = (Some(p), Some(eta));
                    }
                }
                if let (Some(p), Some(eta)) = (found, eta_found) {
                    row[k] = Some((target, eta));
                    points[k] = p;
                }
            };
        let sweep = |row: &mut Vec<Option<Seed>>, points: &mut Vec<EscortPoint>| {
            for k in 0..n_az {
                let neighbour = if k > 0 { row[k - 1] } else { None };
                let second = if k > 1 { row[k - 2] } else { None };
                solve_at(k, neighbour, second, row, points);
            }
            for k in (0..n_az.saturating_sub(1)).rev() {
                let neighbour = row[k + 1];
                if neighbour.is_some() {
                    solve_at(k, neighbour, row.get(k + 2).copied().flatten(), row, points);
                }
            }
        };
        sweep(&mut row, &mut points);
        // Multi-start just beyond the edges of what continuation reached (in a row where it
        // reached nothing, at the azimuth nearest the beam): another branch may begin there, as
        // where the tug's equilibrium jumps from one side of the ship to the other.
        let mut tried = vec![false; n_az];
        let mut failures = 0;
        while failures < FRONTIER_FAILURES {
            let known = |j: usize| row[j].is_some() || tried[j];
            let adjacent = |k: usize| (k > 0 && known(k - 1)) || (k + 1 < n_az && known(k + 1));
            let any_known = (0..n_az).any(known);
            let beam = |k: usize| ((spec.azimuths_deg[k].abs() - 90.0).abs() * 1e3) as u64;
            let Some(k) = (0..n_az).filter(|&k| !known(k) && (adjacent(k) || !any_known)).min_by_key(|&k| beam(k)) else { break };
            tried[k] = true;
            match direct_point(rig, &cmd(k), &[]) {
                (p, Some(eta)) => {
                    row[k] = Some((cmd(k), eta));
                    points[k] = p;
                    sweep(&mut row, &mut points);
                }
                _ => failures += 1,
            }
        }
        out.extend(points);
        progress(out.len(), total);
        previous_row = row;
    }
    out
}

/// The envelope over the points of the escort capability.
pub fn summarize(rig: &EscortRig, points: &[EscortPoint]) -> PolarSummary {
    let cap: Vec<&EscortPoint> = points.iter().filter(|p| p.in_capability()).collect();
    let steer = cap.iter().max_by(|a, b| a.steering_t.abs().total_cmp(&b.steering_t.abs()));
    let brake = cap.iter().max_by(|a, b| a.braking_t.total_cmp(&b.braking_t));
    PolarSummary {
        bollard_pull_t: rig.bollard_pull_n / TONNE_FORCE,
        max_steering_force_t: steer.map_or(f64::NAN, |p| p.steering_t.abs()),
        azimuth_at_max_steering_deg: steer.map_or(f64::NAN, |p| p.azimuth_deg),
        rpm_at_max_steering: steer.map_or(f64::NAN, |p| p.propeller_rpm_cmd),
        max_braking_force_t: brake.map_or(f64::NAN, |p| p.braking_t),
        azimuth_at_max_braking_deg: brake.map_or(f64::NAN, |p| p.azimuth_deg),
        rpm_at_max_braking: brake.map_or(f64::NAN, |p| p.propeller_rpm_cmd),
        points: points.len(),
        converged: points.iter().filter(|p| p.converged).count(),
        capability: cap.len(),
        unstable: points.iter().filter(|p| p.converged && !p.dynamically_stable).count(),
        beyond_deck_edge: points.iter().filter(|p| p.converged && p.beyond_deck_edge).count(),
        beyond_downflooding: points.iter().filter(|p| p.converged && p.beyond_downflooding).count(),
    }
}
