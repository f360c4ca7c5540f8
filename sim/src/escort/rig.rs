//! The escort-mimic rig (models.md §7.1, paper §3.1): the ship restrained on all DOF moving
//! straight ahead at constant speed, the tug free in 6 DOF on the towline from the ship's
//! towing point to the tug's, the tug's units commanded together (same azimuth, same rpm).
//!
//! Frame: the ship's CO at the NED origin at t = 0, heading north, upright; in steady state the
//! tug moves with the ship at (U, 0, 0) in NED with no rotation, so its steady state is fixed in
//! the frame moving with the ship. Relative position x_rel, y_rel are the tug's CO in ship axes.
//!
//! In an environment ([`RigAir`]): a uniform current moves ship and tug alike, so the mimic,
//! written through the water, does not change (Galilean invariance) — except through the wind,
//! whose load on the tug's windage (Blendermann, `wind.rs`) comes from the wind relative to the
//! water less the tug's velocity through it. The ship is restrained: its own wind load is not
//! part of what the tug can give.

use glam::DVec3;

use crate::kinematics::{point_in_world, world_from_body};
use crate::towline::catenary::{CatenaryInput, CatenarySolution, solve};
use crate::towline::coupling::body_wrench;
use crate::towline::properties::LineProperties;
use crate::tug::Tug;
use crate::tug::asd::{AZIMUTH, ENGINE, FUEL, GOVERNOR, SHAFT};
use crate::units::TAU;

/// Everything the mimic needs.
#[derive(Clone, Debug)]
pub struct EscortRig {
    /// The tug model.
    pub tug: Tug,
    /// The ship (restrained: only its geometry and towing point matter).
    pub ship: crate::tanker::Tanker,
    /// The ship's towing point in its body frame [m].
    pub ship_towing_point: DVec3,
    /// The ship's length between perpendiculars [m].
    pub ship_lpp_m: f64,
    /// The tug's towing point in its body frame [m].
    pub tug_towing_point: DVec3,
    /// Ship speed U [m/s].
    pub speed_m_s: f64,
    /// The line.
    pub line: LineProperties,
    /// Unstretched length [m].
    pub line_length_m: f64,
    /// Weight per unit length used by the catenary [N/m].
    pub line_weight_n_m: f64,
    /// Model bollard pull of the tug (from its bollard trial) [N].
    pub bollard_pull_n: f64,
    /// The wind on the tug, if the analysis is made in one (`None`: calm air).
    pub air: Option<RigAir>,
    /// The sea, as the mean drift force on the tug (`None`: calm water).
    pub sea: Option<RigSea>,
}

/// A sea an escort analysis is made in, as the steady mean drift force on the tug
/// (`waves/drift.rs`, for the tug's heading in the ship's frame; the ship heads north). The
/// first-order motions average out of a steady state; the drift does not.
#[derive(Clone, Debug, PartialEq)]
pub struct RigSea {
    /// The sea's components (directions NED, the ship heading north).
    pub components: Vec<crate::waves::WaveComponent>,
    /// The tug's waterline length [m] (the drift coefficients' scale).
    pub length_m: f64,
}

/// The wind an escort analysis is made in, as the tug meets it: its windage and the wind
/// **relative to the water** — the true wind less the current, `V_air − V_c` — which, less the
/// tug's velocity through the water, is the relative wind over its deck (`V_air − V_c − V_r`
/// equals `V_air − V_ground`). The ship heads north, so the directions are relative to her head.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigAir {
    /// The tug's windage.
    pub windage: crate::wind::Windage,
    /// Speed of the wind relative to the water [m/s].
    pub speed_m_s: f64,
    /// The direction it comes from, relative to the ship's head [rad] (+ from starboard).
    pub from_rad: f64,
}

impl RigAir {
    /// The air of a true wind (`speed_m_s` from `from_rad`) over a current (`current_ned`,
    /// the velocity it sets with), for a tug of `windage`, the ship heading north.
    pub fn new(windage: crate::wind::Windage, wind: Option<(f64, f64)>, current_ned: DVec3) -> Self {
        let (v, from) = wind.unwrap_or((0.0, 0.0));
        let air = DVec3::new(-v * from.cos(), -v * from.sin(), 0.0) - current_ned;
        Self { windage, speed_m_s: air.x.hypot(air.y), from_rad: (-air.y).atan2(-air.x) }
    }
}

/// The commands of one mimic point: both units at the same azimuth and propeller speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MimicCommand {
    /// Azimuth of both units [rad] (direction of thrust, 0 ahead, + to starboard).
    pub azimuth_rad: f64,
    /// Propeller speed set-point [rpm] (through the engine governor and gear).
    pub propeller_rpm: f64,
}

/// The towline between the two towing points for given tug pose, with its end force on the tug.
#[derive(Clone, Copy, Debug)]
pub struct LineSolution {
    /// The catenary.
    pub catenary: CatenarySolution,
    /// Line azimuth in NED [rad].
    pub alpha_h_rad: f64,
    /// Force on the ship's towing point, NED [N].
    pub force_on_ship_ned: DVec3,
    /// Force on the tug's towing point, NED [N].
    pub force_on_tug_ned: DVec3,
}

impl EscortRig {
    /// The rig reflected in the ship's centreline: both towing points with y of the other
    /// sign (the hulls and the tug's pair of drives are symmetric). Its port-side equilibria are
    /// the mirror images of this rig's starboard-side ones.
    pub fn mirrored(&self) -> Self {
        // 0 − y, not −y: a point on the centreline stays at +0, so that the mirror of one
        // quarter's rig is the other quarter's rig bit for bit (and their capability is shared).
        let flip = |p: DVec3| DVec3::new(p.x, 0.0 - p.y, p.z);
        Self { ship_towing_point: flip(self.ship_towing_point), tug_towing_point: flip(self.tug_towing_point), ..self.clone() }
    }

    /// True when a towing point is off the centreline: the two sides of the ship then differ.
    pub fn is_asymmetric(&self) -> bool {
        self.ship_towing_point.y != 0.0 || self.tug_towing_point.y != 0.0
    }
}

impl EscortRig {
    /// The ship's towing point in NED at t = 0.
    pub fn ship_point_ned(&self) -> DVec3 {
        self.ship_towing_point
    }

    /// Lever position that gives `rpm` at the propeller through the governor set-point.
    pub fn lever_for_rpm(&self, rpm: f64) -> f64 {
        let un = &self.tug.units[0];
        let e = &un.engine;
        ((rpm / 60.0 * TAU * un.shaft.gear_ratio - e.idle_rad_s) / (e.rated_rad_s - e.idle_rad_s)).clamp(0.0, 1.0)
    }

    /// Highest propeller rpm (rated engine speed through the gear).
    pub fn max_propeller_rpm(&self) -> f64 {
        let un = &self.tug.units[0];
        un.engine.rated_rad_s / un.shaft.gear_ratio * 60.0 / TAU
    }

    /// Lowest propeller rpm the governor holds (idle).
    pub fn idle_propeller_rpm(&self) -> f64 {
        let un = &self.tug.units[0];
        un.engine.idle_rad_s / un.shaft.gear_ratio * 60.0 / TAU
    }

    /// The line at tug pose η = [x, y, z, φ, θ, ψ] (ship at t = 0), warm-started from `warm`.
    pub fn line(&self, eta: &[f64; 6], warm: Option<&CatenarySolution>) -> Option<LineSolution> {
        let pa = self.ship_point_ned();
        let pb = point_in_world(eta, self.tug_towing_point);
        let d = pb - pa;
        let span = d.x.hypot(d.y);
        let alpha = d.y.atan2(d.x);
        let input = CatenaryInput { span, height: -d.z, length: self.line_length_m, weight: self.line_weight_n_m, ea: self.line.ea_n };
        let seed = warm.and_then(|w| w.predict_warm_start(&input).or_else(|| w.warm_start()));
        let sol = solve(&input, seed).ok()?;
        let (c, s) = (alpha.cos(), alpha.sin());
        let h = sol.horizontal_tension;
        Some(LineSolution {
            catenary: sol,
            alpha_h_rad: alpha,
            force_on_ship_ned: DVec3::new(h * c, h * s, -sol.vertical_force_a),
            force_on_tug_ned: DVec3::new(-h * c, -h * s, sol.vertical_tension_b),
        })
    }

    /// Body velocity of a tug moving with the ship: ν = [R(Θ)ᵀ (U, 0, 0); 0].
    pub fn steady_velocity(&self, eta: &[f64; 6]) -> [f64; 6] {
        let v = world_from_body(eta[3], eta[4], eta[5]).transpose() * DVec3::new(self.speed_m_s, 0.0, 0.0);
        [v.x, v.y, v.z, 0.0, 0.0, 0.0]
    }

    /// The tug with both units commanded to `cmd` (azimuth, lever for the rpm), clutched in.
    pub fn tug_for(&self, cmd: &MimicCommand) -> Tug {
        let mut tug = self.tug.clone();
        let lever = self.lever_for_rpm(cmd.propeller_rpm);
        for c in &mut tug.controls {
            c.azimuth_cmd_rad = cmd.azimuth_rad;
            c.throttle = lever;
            c.clutched = true;
            c.engine_running = true;
        }
        tug
    }

    /// The full tug state for pose η and velocity ν, with the units at their commanded azimuth and
    /// their shafts at the steady speed the governor holds for the local inflow (or the
    /// torque-limited speed if the engine cannot hold the set-point). `tug` comes from
    /// [`Self::tug_for`].
    pub fn tug_state(&self, tug: &Tug, eta: &[f64; 6], nu: &[f64; 6]) -> Vec<f64> {
        let mut x = vec![0.0; tug.state_len()];
        x[..6].copy_from_slice(eta);
        x[6..12].copy_from_slice(nu);
        for (k, un) in tug.units.iter().enumerate() {
            let r = Tug::unit_range(k);
            let c = &tug.controls[k];
            x[r.start + AZIMUTH] = c.azimuth_cmd_rad;
            let e = &un.engine;
            let sh = &un.shaft;
            let omega_ref = e.set_point_rad_s(c.throttle) / sh.gear_ratio;
            // Torque balance on the shaft: i·η_G·η_s·Q_rated·φ_Q·y = Q_D(ω) + c_v·ω.
            let fuel_needed = |omega: f64, xs: &mut [f64]| {
                xs[r.start + SHAFT] = omega;
                xs[r.start + ENGINE] = sh.gear_ratio * omega;
                let l = un.loads(nu, &xs[r.clone()], c);
                let load = l.demanded_torque_nm + sh.viscous_nm_s * omega;
                load / (sh.gear_ratio * sh.eta_gear * sh.eta_shaft * e.rated_torque_nm() * e.torque_envelope(sh.gear_ratio * omega))
            };
            let mut omega = omega_ref;
            let mut y = fuel_needed(omega, &mut x);
            if y > 1.0 {
                // Torque-limited: the ω ≤ ω_ref at which full fuel balances the load (Illinois
                // false position on fuel_needed(ω) − 1, which grows with ω).
                let (mut a, mut fa) = (0.0, fuel_needed(0.0, &mut x) - 1.0);
                let (mut b, mut fb) = (omega_ref, y - 1.0);
                let mut side = 0;
                for _ in 0..60 {
                    let m = if fb != fa { (a * fb - b * fa) / (fb - fa) } else { 0.5 * (a + b) };
                    let fm = fuel_needed(m, &mut x) - 1.0;
                    if fm.abs() < 1e-12 || (b - a).abs() < 1e-12 * omega_ref {
                        a = m;
                        break;
                    }
                    if fm > 0.0 {
                        b = m;
                        fb = fm;
                        if side == 1 {
                            fa *= 0.5;
                        }
                        side = 1;
                    } else {
                        a = m;
                        fa = fm;
                        if side == -1 {
                            fb *= 0.5;
                        }
                        side = -1;
                    }
                }
                omega = a;
                y = 1.0;
                fuel_needed(omega, &mut x);
            }
            let err = (e.set_point_rad_s(c.throttle) - sh.gear_ratio * omega) / e.rated_rad_s;
            x[r.start + SHAFT] = omega;
            x[r.start + ENGINE] = sh.gear_ratio * omega;
            x[r.start + FUEL] = y.max(0.0);
            x[r.start + GOVERNOR] = y.max(0.0) - e.kp * err;
        }
        x
    }

    /// The wrench on the tug at state `x` (body axes) from the line and, in wind, the air, and
    /// in waves their mean drift.
    pub fn external_wrench(&self, x: &[f64], line: &LineSolution) -> [f64; 6] {
        let mut tau = body_wrench(x, self.tug_towing_point, line.force_on_tug_ned);
        if let Some(a) = &self.air {
            let (wind, _) = crate::wind::wind_wrench(&a.windage, a.speed_m_s, a.from_rad, x);
            for (t, w) in tau.iter_mut().zip(wind) {
                *t += w;
            }
        }
        if let Some(sea) = &self.sea {
            let (dx, dy) = crate::waves::drift::mean_drift_n(&sea.components, sea.length_m, x[5]);
            tau[0] += dx;
            tau[1] += dy;
        }
        tau
    }

    /// Generalised force imbalance M·ν̇ of the tug at pose η moving with the ship (N, N·m),
    /// together with the line solution used.
    pub fn residual(&self, tug: &Tug, eta: &[f64; 6], warm: Option<&CatenarySolution>) -> Option<([f64; 6], LineSolution)> {
        let nu = self.steady_velocity(eta);
        let x = self.tug_state(tug, eta, &nu);
        let line = self.line(eta, warm)?;
        let tau = self.external_wrench(&x, &line);
        let mut buffer = [0.0; 12 + crate::tug::asd::UNIT_STATES * crate::tug::MAX_UNITS];
        let dx = &mut buffer[..x.len()];
        tug.derivative(&x, &tau, dx);
        let m = tug.body.total_mass_matrix();
        let mut r = [0.0; 6];
        for (i, ri) in r.iter_mut().enumerate() {
            *ri = (0..6).map(|j| m[i][j] * dx[6 + j]).sum();
        }
        Some((r, line))
    }
}
