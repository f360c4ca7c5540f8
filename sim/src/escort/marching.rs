//! The time-domain escort mimic (models.md §7.1 (a), the seed paper's method): the ship restrained
//! at constant speed, the tug free, commands ramped over 30 s, then integrated until steady
//! (over a 60 s window: relative position drift < 0.5 m, |r| < 0.01 °/s, tension change < 1 %;
//! at most 900 s). The sweep continues from one point to the next as in a towing tank, power
//! raised step by step and the azimuth swept at each power.
//!
//! With fixed commands the high-steering equilibria are dynamically unstable (a slow fish-tailing
//! mode); as a tug master does, the mimic then adds a slow trim loop: an integral loop on the
//! tug's heading acting on the azimuth, δ̇_trim = ω_b·(ψ* − ψ)/(∂ψ_eq/∂δ), bandwidth ω_b ≈ 0.05
//! rad/s, holding the heading ψ* that the direct solver found for the point (models.md §7.1).

use super::point::{EscortPoint, Method};
use super::rig::{EscortRig, MimicCommand};
use crate::tug::Tug;
use crate::vessel::{Vessel, VesselModel};
use crate::world::{Motion, SimError, World};

/// Settings of the time-domain mimic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MarchOptions {
    /// Integration step [s].
    pub dt_s: f64,
    /// Command ramp [s].
    pub ramp_s: f64,
    /// Steadiness window [s].
    pub window_s: f64,
    /// Longest run per point [s].
    pub max_s: f64,
    /// Trim-loop bandwidth [rad/s].
    pub trim_bandwidth_rad_s: f64,
}

impl Default for MarchOptions {
    fn default() -> Self {
        Self { dt_s: 0.02, ramp_s: 30.0, window_s: 60.0, max_s: 900.0, trim_bandwidth_rad_s: 0.05 }
    }
}

/// A heading to hold with the trim loop and the slope ∂ψ_eq/∂δ of the equilibrium heading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimTarget {
    /// Tug heading to hold [rad].
    pub heading_rad: f64,
    /// Slope of the equilibrium heading against azimuth [rad/rad].
    pub slope: f64,
}

/// The marching rig: a world with the restrained ship and the free tug on the line.
pub struct Marcher {
    rig: EscortRig,
    world: World,
    opts: MarchOptions,
    azimuth: f64,
    lever: f64,
    trim: f64,
}

/// One sample of the steadiness window: relative x, y [m], yaw rate [rad/s], tension [N].
type SteadySample = (f64, f64, f64, f64);

const SHIP: usize = 0;
const TUG: usize = 1;

impl Marcher {
    /// Starts with the tug in stand-by astern (line at 0.99 L) at idle, azimuth 0.
    pub fn new(rig: &EscortRig, opts: MarchOptions) -> Self {
        let tug = rig.tug.clone();
        let mut xs = vec![0.0; crate::tanker::TANKER_STATES];
        xs[6] = rig.speed_m_s;
        let mut xt = vec![0.0; tug.state_len()];
        let a = rig.ship_point_ned();
        let tp = rig.tug_towing_point;
        let chord = 0.99 * rig.line_length_m;
        let dz = tp.z - a.z;
        let l = (chord * chord - dz * dz).max(1.0).sqrt();
        xt[0] = a.x - l - tp.x;
        let mut tug_v = tug;
        tug_v.set_shaft_speed(&mut xt, rig.tug.units[0].engine.idle_rad_s / rig.tug.units[0].shaft.gear_ratio, rig.speed_m_s);
        let line = crate::towline::coupling::Towline::new(
            "line".into(),
            rig.line.clone(),
            crate::towline::coupling::LineEnd::Vessel { index: SHIP, point_in_body: rig.ship_towing_point },
            crate::towline::coupling::LineEnd::Vessel { index: TUG, point_in_body: rig.tug_towing_point },
            rig.line_weight_n_m,
            rig.line_length_m,
            crate::towline::coupling::LineModel::Catenary,
            None,
        );
        let mut world = World::with_towlines(
            opts.dt_s,
            vec![
                (Vessel { name: "ship".into(), model: VesselModel::Tanker(Box::new(rig.ship.clone())) }, xs),
                (Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(tug_v)) }, xt),
            ],
            vec![line],
        );
        world.set_motion(SHIP, Motion::Prescribed);
        Self { rig: rig.clone(), world, opts, azimuth: 0.0, lever: 0.0, trim: 0.0 }
    }

    fn set_controls(&mut self, azimuth: f64, lever: f64) {
        let (v, _) = self.world.vessel_mut(TUG);
        if let VesselModel::Tug(t) = &mut v.model {
            for c in &mut t.controls {
                c.azimuth_cmd_rad = azimuth;
                c.throttle = lever;
            }
        }
    }

    /// The tug's pose relative to the ship and its velocity.
    fn relative(&self) -> ([f64; 6], [f64; 6]) {
        let s = self.world.vessel_state(SHIP);
        let t = self.world.vessel_state(TUG);
        ([t[0] - s[0], t[1] - s[1], t[2], t[3], t[4], t[5]], [t[6], t[7], t[8], t[9], t[10], t[11]])
    }

    /// Simulated time so far [s].
    pub fn time_s(&self) -> f64 {
        self.world.time_s()
    }

    /// Runs one point: ramps to `cmd`, integrates to a steady state (holding `trim` if given).
    pub fn point(&mut self, cmd: &MimicCommand, trim: Option<TrimTarget>) -> Result<EscortPoint, SimError> {
        let o = self.opts;
        let (az0, lever0) = (self.azimuth + self.trim, self.lever);
        let lever1 = self.rig.lever_for_rpm(cmd.propeller_rpm);
        if trim.is_none() {
            self.trim = 0.0;
        }
        let steps_ramp = (o.ramp_s / o.dt_s).round() as usize;
        let per_sample = (1.0 / o.dt_s).round().max(1.0) as usize;
        let window = (o.window_s).round() as usize;
        let mut samples: std::collections::VecDeque<SteadySample> = std::collections::VecDeque::with_capacity(window + 2);
        let max_steps = (o.max_s / o.dt_s).round() as usize;
        let mut converged = false;
        for k in 0..max_steps {
            if self.world.towlines()[0].broken {
                break;
            }
            let f = if k < steps_ramp { (k as f64 + 1.0) / steps_ramp as f64 } else { 1.0 };
            if let Some(tt) = trim
                && k >= steps_ramp
                && tt.slope.abs() > 1e-3
            {
                let (eta, _) = self.relative();
                self.trim += o.trim_bandwidth_rad_s * (tt.heading_rad - eta[5]) / tt.slope * o.dt_s;
                self.trim = self.trim.clamp(-0.5, 0.5);
            }
            let az = az0 + (cmd.azimuth_rad + self.trim - az0) * f;
            let lever = lever0 + (lever1 - lever0) * f;
            self.set_controls(az, lever);
            self.world.step()?;
            if k >= steps_ramp && k % per_sample == 0 {
                let (eta, nu) = self.relative();
                let tension = self.world.line_states()[0].max_tension_n();
                samples.push_back((eta[0], eta[1], nu[5], tension));
                if samples.len() > window {
                    samples.pop_front();
                }
                if samples.len() == window {
                    let range = |g: &dyn Fn(&SteadySample) -> f64| {
                        let (lo, hi) = samples.iter().map(g).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
                        hi - lo
                    };
                    let t_mean = samples.iter().map(|s| s.3).sum::<f64>() / samples.len() as f64;
                    let r_max = samples.iter().map(|s| s.2.abs()).fold(0.0, f64::max);
                    if range(&|s| s.0) < 0.5
                        && range(&|s| s.1) < 0.5
                        && r_max < 0.01f64.to_radians()
                        && range(&|s| s.3) < 0.01 * t_mean.max(1.0)
                    {
                        converged = true;
                        break;
                    }
                }
            }
        }
        self.azimuth = cmd.azimuth_rad;
        self.lever = lever1;
        let (eta, nu) = self.relative();
        let applied = MimicCommand { azimuth_rad: cmd.azimuth_rad + self.trim, propeller_rpm: cmd.propeller_rpm };
        let broken = self.world.towlines()[0].broken;
        let Some(line) = self.rig.line(&eta, None).filter(|_| !broken) else { return Ok(EscortPoint::none(cmd, Method::Marching)) };
        let mut p = EscortPoint::describe(&self.rig, &applied, &eta, &nu, &line, None, Method::Marching);
        p.azimuth_deg = cmd.azimuth_rad.to_degrees();
        p.azimuth_applied_deg = applied.azimuth_rad.to_degrees();
        p.converged = converged;
        p.statically_stable = converged;
        p.dynamically_stable = converged && trim.is_none();
        Ok(p)
    }

    /// The tug model in the world (for outputs).
    pub fn tug(&self) -> Option<&Tug> {
        match &self.world.vessels()[TUG].model {
            VesselModel::Tug(t) => Some(t),
            VesselModel::Tanker(_) => None,
        }
    }
}

/// The polar by marching: every point starts from stand-by astern at idle (models.md §7.1:
/// "initial condition: stand-by in line astern"), ramps its commands and runs to steady. With
/// `direct` (the direct polar of the same spec) the trim loop holds each point's equilibrium
/// heading.
pub fn marching_polar(
    rig: &EscortRig,
    spec: &super::polar::PolarSpec,
    direct: Option<&[EscortPoint]>,
    opts: MarchOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<EscortPoint>, SimError> {
    let n_az = spec.azimuths_deg.len();
    let total = n_az * spec.propeller_rpms.len();
    let mut out = Vec::with_capacity(total);
    for (row, &rpm) in spec.propeller_rpms.iter().enumerate() {
        for (k, &az) in spec.azimuths_deg.iter().enumerate() {
            let cmd = MimicCommand { azimuth_rad: az.to_radians(), propeller_rpm: rpm };
            let trim = direct.and_then(|d| {
                let p = d.get(row * n_az + k)?;
                if !p.converged {
                    return None;
                }
                // Slope of the equilibrium heading from the neighbouring direct points.
                let nb = |j: usize| d.get(row * n_az + j).filter(|q| q.converged);
                let (a, b) = (k.checked_sub(1).and_then(nb).unwrap_or(p), nb(k + 1).unwrap_or(p));
                let dd = (b.azimuth_deg - a.azimuth_deg).to_radians();
                let slope = if dd.abs() > 1e-9 { (b.heading_rel_deg - a.heading_rel_deg).to_radians() / dd } else { 0.0 };
                Some(TrimTarget { heading_rad: p.heading_rel_deg.to_radians(), slope })
            });
            let mut m = Marcher::new(rig, opts);
            out.push(m.point(&cmd, trim)?);
            progress(out.len(), total);
        }
    }
    Ok(out)
}
