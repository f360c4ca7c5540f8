//! The twin-ASD escort tug in 6 DOF (models.md §4–5, §8.2): parametric hull valid over 0–180°
//! drift plus two azimuthing stern drives with their propellers, shafts and diesel engines.
//!
//! State layout: η (6), ν (6), then 5 values per unit (see [`asd`]).
//!
//! Forces about CO (body frame): τ = τ_hull + Σ τ_unit + τ_roll damping + τ_ext, with the kept
//! added-mass Coriolis term C_A,kept·ν = [−m22·v·r − m26·r², m11·u·r, 0, 0, 0, −m11·u·v]
//! (models.md §2.2 table) and roll damping −(B1·p + B2·|p|·p) by the simplified Ikeda method.

pub mod asd;
mod file;
pub mod geometry;
pub mod gz;
pub mod hull;

pub use file::read_tug;

use asd::{AsdUnit, UNIT_STATES, UnitControl, UnitLoads};
use hull::{TugHull, TugHullForces};

use crate::body::Body6;
use crate::kinematics::eta_dot;
use crate::linalg::Vec6;
use crate::roll_damping::RollDampingTable;

/// Principal particulars and limits of a tug.
#[derive(Clone, Debug, PartialEq)]
pub struct TugParticulars {
    /// Length overall [m].
    pub loa_m: f64,
    /// Waterline length [m].
    pub lwl_m: f64,
    /// Moulded beam [m].
    pub beam_m: f64,
    /// Waterline beam [m].
    pub beam_wl_m: f64,
    /// Depth [m].
    pub depth_m: f64,
    /// Canoe-body draught T_h [m].
    pub draught_m: f64,
    /// Maximum draught (bottom of skeg) [m].
    pub max_draught_m: f64,
    /// Deck-edge immersion angle [rad].
    pub deck_edge_rad: f64,
    /// Heel limit for escort operation [rad].
    pub heel_limit_rad: f64,
}

/// A tug model with its commands.
#[derive(Clone, Debug)]
pub struct Tug {
    /// Display name of the design.
    pub type_name: String,
    /// Rigid body, added mass, restoring.
    pub body: Body6,
    /// Hull forces.
    pub hull: TugHull,
    /// Propulsion units (port first).
    pub units: Vec<AsdUnit>,
    /// Commands and discrete state per unit.
    pub controls: Vec<UnitControl>,
    /// Roll damping against speed.
    pub roll_damping: RollDampingTable,
    /// Particulars.
    pub particulars: TugParticulars,
    /// Named towing points [m].
    pub towing_points: Vec<(String, glam::DVec3)>,
    /// Righting-arm curve and stability angles (the roll restoring of `body` is this curve).
    pub gz: std::sync::Arc<gz::GzCurve>,
    /// Heel alarms and capsize state.
    pub stability_watch: gz::StabilityWatch,
}

/// Most propulsion units a tug model carries.
pub const MAX_UNITS: usize = 4;

/// The loads of a tug's units, held inline (no allocation in the time loop); dereferences to a
/// slice, port first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitLoadSet {
    len: usize,
    items: [UnitLoads; MAX_UNITS],
}

impl std::ops::Deref for UnitLoadSet {
    type Target = [UnitLoads];
    fn deref(&self) -> &[UnitLoads] {
        &self.items[..self.len]
    }
}

/// All loads of one evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct TugLoads {
    /// Hull.
    pub hull: TugHullForces,
    /// Units.
    pub units: UnitLoadSet,
    /// Roll damping moment [N·m].
    pub roll_damping_nm: f64,
    /// Total applied τ (hydrodynamic + propulsion + external).
    pub total: Vec6,
}

impl Tug {
    /// Number of integrated states.
    pub fn state_len(&self) -> usize {
        12 + UNIT_STATES * self.units.len()
    }

    /// State slice of unit `k` within the tug state.
    pub fn unit_range(k: usize) -> std::ops::Range<usize> {
        12 + UNIT_STATES * k..12 + UNIT_STATES * (k + 1)
    }

    /// Loads at state `x` with external forces `tau_ext`.
    pub fn loads(&self, x: &[f64], tau_ext: &Vec6) -> TugLoads {
        let nu = &x[6..12];
        let (u, v, p, r) = (nu[0], nu[1], nu[3], nu[5]);
        let hull = self.hull.forces(u, v, r, x[3]);
        let mut units = UnitLoadSet { len: self.units.len().min(MAX_UNITS), items: [UnitLoads::zero(); MAX_UNITS] };
        for (k, un) in self.units.iter().take(MAX_UNITS).enumerate() {
            units.items[k] = un.loads(nu, &x[Self::unit_range(k)], &self.controls[k]);
        }
        let roll_damping_nm = self.roll_damping.at_speed((u * u + v * v).sqrt()).moment_n_m(p);
        let mut total = hull.total;
        for l in units.iter() {
            total[0] += l.force_n.x;
            total[1] += l.force_n.y;
            total[2] += l.force_n.z;
            total[3] += l.moment_nm.x;
            total[4] += l.moment_nm.y;
            total[5] += l.moment_nm.z;
        }
        total[3] += roll_damping_nm;
        for i in 0..6 {
            total[i] += tau_ext[i];
        }
        TugLoads { hull, units, roll_damping_nm, total }
    }

    /// Kept added-mass Coriolis term C_A,kept(ν)·ν.
    pub fn coriolis_added(&self, nu: &[f64]) -> Vec6 {
        let ma = &self.body.m_a;
        let (m11, m22, m26) = (ma[0][0], ma[1][1], ma[1][5]);
        let (u, v, r) = (nu[0], nu[1], nu[5]);
        [-m22 * v * r - m26 * r * r, m11 * u * r, 0.0, 0.0, 0.0, -m11 * u * v]
    }

    /// ẋ for state `x` under external forces `tau_ext`.
    pub fn derivative(&self, x: &[f64], tau_ext: &Vec6, dx: &mut [f64]) {
        let eta: Vec6 = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let nu: Vec6 = [x[6], x[7], x[8], x[9], x[10], x[11]];
        let loads = self.loads(x, tau_ext);
        let nu_dot = self.body.acceleration(&eta, &nu, &loads.total, &self.coriolis_added(&nu));
        dx[..6].copy_from_slice(&eta_dot(&eta, &nu));
        dx[6..12].copy_from_slice(&nu_dot);
        for (k, un) in self.units.iter().enumerate() {
            let r = Self::unit_range(k);
            un.derivative(&x[r.clone()], &self.controls[k], &loads.units[k], &mut dx[r]);
        }
    }

    /// Discrete updates after a step; returns event messages.
    pub fn after_step(&mut self, x: &mut [f64]) -> Vec<String> {
        let mut events = Vec::new();
        for (k, un) in self.units.iter().enumerate() {
            if let Some(m) = un.after_step(&mut x[Self::unit_range(k)], &mut self.controls[k]) {
                events.push(m);
            }
        }
        events
    }

    /// Stops every engine and declutches it (as the engine-failure fault does).
    pub fn stop_engines(&mut self, x: &mut [f64]) {
        for (k, un) in self.units.iter().enumerate() {
            let ctl = &mut self.controls[k];
            ctl.engine_running = false;
            un.set_clutch(&mut x[Self::unit_range(k)], ctl, false);
        }
    }

    /// The stability watch after a step (heel alarms, capsize): `p_before` is the roll rate
    /// before the step of length `dt_s`, `t_s` the time after it. On capsize the engines stop;
    /// the world releases the towlines.
    pub fn watch_stability(&mut self, x: &mut [f64], p_before: f64, dt_s: f64, t_s: f64) -> gz::WatchReport {
        let p_dot = if dt_s > 0.0 { (x[9] - p_before) / dt_s } else { 0.0 };
        let inertia = self.body.total_mass_matrix()[3][3];
        let weight = self.body.restoring.displacement_weight_n;
        let report = self.stability_watch.check(&self.gz, t_s, x[3], x[9], p_dot, inertia, weight);
        if report.capsized_now {
            self.stop_engines(x);
        }
        report
    }

    /// Writes a steady straight-run initial state at surge speed u with both units at azimuth 0
    /// and the propeller speed that balances surge (the stand-by point), or at a given lever.
    /// Returns false if no propeller speed balances the resistance plus `extra_x_n`.
    pub fn initial_state(&mut self, x: &mut [f64], u: f64, extra_x_n: f64) -> bool {
        x[6] = u;
        let omega = match self.balancing_shaft_speed(u, extra_x_n) {
            Some(w) => w,
            None => return false,
        };
        for (k, un) in self.units.iter().enumerate() {
            let va = (1.0 - un.interaction.wake) * u;
            let (s, lever) = un.steady_state(omega, 0.0, va, un.interaction.eta_r);
            x[Self::unit_range(k)].copy_from_slice(&s);
            self.controls[k] = UnitControl { azimuth_cmd_rad: 0.0, throttle: lever, clutched: true, engine_running: true };
        }
        true
    }

    /// Sets both units to a steady propeller speed ω [rad/s] at azimuth 0, with the governor
    /// state and lever that hold it at straight-run advance for surge speed u.
    pub fn set_shaft_speed(&mut self, x: &mut [f64], omega: f64, u: f64) {
        x[6] = u;
        for (k, un) in self.units.iter().enumerate() {
            let va = (1.0 - un.interaction.wake) * u;
            let (s, lever) = un.steady_state(omega, 0.0, va, un.interaction.eta_r);
            x[Self::unit_range(k)].copy_from_slice(&s);
            self.controls[k] = UnitControl { azimuth_cmd_rad: 0.0, throttle: lever, clutched: true, engine_running: true };
        }
    }

    fn surge_force_at(&self, u: f64, omega: f64) -> f64 {
        let mut x = vec![0.0; self.state_len()];
        x[6] = u;
        for k in 0..self.units.len() {
            x[Self::unit_range(k)][asd::SHAFT] = omega;
        }
        self.loads(&x, &[0.0; 6]).total[0]
    }

    /// Propeller shaft speed [rad/s] (same on both units, azimuth 0) balancing surge at speed u
    /// with an extra steady surge force; None if even the highest speed cannot.
    pub fn balancing_shaft_speed(&self, u: f64, extra_x_n: f64) -> Option<f64> {
        let max = self
            .units
            .iter()
            .map(|un| un.engine.high_idle_fraction * un.engine.rated_rad_s / un.shaft.gear_ratio)
            .fold(f64::INFINITY, f64::min);
        let f = |w: f64| self.surge_force_at(u, w) + extra_x_n;
        if f(max) < 0.0 {
            return None;
        }
        if f(0.0) >= 0.0 {
            return Some(0.0);
        }
        let (mut lo, mut hi) = (0.0, max);
        for _ in 0..80 {
            let m = 0.5 * (lo + hi);
            if f(m) < 0.0 {
                lo = m;
            } else {
                hi = m;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// Model bollard pull at a steady state `x` held at zero velocity: Σ (1 − t_0)·T_i·cos δ_i [N].
    pub fn propulsor_surge_force(&self, x: &[f64]) -> f64 {
        self.loads(x, &[0.0; 6]).units.iter().map(|l| l.force_n.x).sum()
    }

    /// Output channel names (after the common body channels).
    pub fn channel_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for un in &self.units {
            for c in [
                "azimuth_deg",
                "azimuth_cmd_deg",
                "throttle",
                "prop_rpm",
                "engine_rpm",
                "engine_cmd_rpm",
                "fuel_index",
                "engine_load_pct",
                "fuel_kg_h",
                "thrust_N",
                "torque_Nm",
                "Fx_N",
                "Fy_N",
                "va_m_s",
                "quadrant",
                "nozzle_N",
            ] {
                names.push(format!("{}_{c}", un.name));
            }
        }
        for c in ["X_hull_N", "Y_hull_N", "N_hull_Nm", "K_hull_Nm", "Y_lift_N", "Y_crossflow_N", "X_resistance_N", "beyond_deck_edge"] {
            names.push(c.to_string());
        }
        names
    }

    /// Output channel values.
    pub fn channel_values(&self, x: &[f64], loads: &TugLoads, out: &mut Vec<f64>) {
        let rpm = 60.0 / std::f64::consts::TAU;
        for (k, un) in self.units.iter().enumerate() {
            let ux = &x[Self::unit_range(k)];
            let l = &loads.units[k];
            let c = &self.controls[k];
            let e = &un.engine;
            let load = l.engine_torque_nm / e.rated_torque_nm() * 100.0;
            out.extend_from_slice(&[
                crate::units::wrap_to_pi(ux[asd::AZIMUTH]).to_degrees(),
                crate::units::wrap_to_pi(c.azimuth_cmd_rad).to_degrees(),
                c.throttle,
                ux[asd::SHAFT] * rpm,
                ux[asd::ENGINE] * rpm,
                if c.engine_running { e.set_point_rad_s(c.throttle) * rpm } else { 0.0 },
                ux[asd::FUEL],
                load,
                e.bsfc_kg_j * l.engine_torque_nm * ux[asd::ENGINE] * 3600.0,
                l.open_water.thrust_n,
                l.open_water.torque_nm,
                l.force_n.x,
                l.force_n.y,
                l.va_m_s,
                f64::from(l.open_water.quadrant),
                l.nozzle_force_n,
            ]);
        }
        let h = &loads.hull;
        out.extend_from_slice(&[
            h.total[0],
            h.total[1],
            h.total[5],
            h.total[3],
            h.lift[0],
            h.cross_flow[0],
            h.resistance_n,
            if x[3].abs() > self.particulars.deck_edge_rad { 1.0 } else { 0.0 },
        ]);
    }
}
