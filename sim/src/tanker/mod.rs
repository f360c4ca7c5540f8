//! The tanker: KVLCC2 by the MMG standard method extended to 6 DOF (models.md §3).
//!
//! State layout (14 values): η = [x, y, z, φ, θ, ψ], ν = [u, v, w, p, q, r], rudder angle δ
//! [rad], propeller speed n [rev/s].
//!
//! Forces (about CO at midship, body frame):
//! ```text
//! X = X_H + X_R + X_P
//! Y = Y_H + Y_R
//! K = −z_H·Y_H + K_R − s_rot·Q − (B1·p + B2·|p|·p)      (models.md §3.8; Ikeda roll damping)
//! N = N_H + N_R
//! C_A,kept·ν = [−m_y·v·r, m_x·u·r, 0, 0, 0, 0]           (models.md §2.2 table)
//! ```
//! Heave and pitch are restored and damped linearly (see [`crate::body`]). Steering gear:
//! δ̇ = sat((δ_c − δ)/T_d, ±rate), |δ_c| ≤ δ_max.

pub mod autopilot;
mod file;
pub mod hull;
pub mod propulsion;
pub mod rudder;

pub use file::read_tanker;
pub use propulsion::{ShaftFailureMode, ShaftState, TankerPropellerLoads, TankerPropulsion};

use crate::body::Body6;
use crate::kinematics::eta_dot;
use crate::linalg::Vec6;
use crate::roll_damping::RollDampingTable;
use hull::{MmgHull, PlanarForces};
use rudder::{MmgRudder, RudderForces};

/// Number of state variables of a tanker.
pub const TANKER_STATES: usize = 14;
/// Index of the rudder angle in the tanker state.
pub const RUDDER: usize = 12;
/// Index of the propeller speed in the tanker state.
pub const PROPELLER: usize = 13;

/// Steering-gear parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SteeringGear {
    /// Maximum rudder angle [rad].
    pub limit_rad: f64,
    /// Maximum rudder rate [rad/s].
    pub rate_rad_s: f64,
    /// First-order time constant T_d [s].
    pub time_constant_s: f64,
}

/// A tanker model with its discrete (commanded and failure) state.
#[derive(Clone, Debug)]
pub struct Tanker {
    /// Display name of the vessel type (from the vessel file).
    pub type_name: String,
    /// Rigid body, added mass, restoring.
    pub body: Body6,
    /// Surge added mass m_x [kg].
    pub m_x: f64,
    /// Sway added mass m_y [kg].
    pub m_y: f64,
    /// Hull model.
    pub hull: MmgHull,
    /// Rudder model.
    pub rudder: MmgRudder,
    /// Propeller, wake and shaft.
    pub propulsion: TankerPropulsion,
    /// Steering gear.
    pub steering: SteeringGear,
    /// Roll damping (B1, B2) against speed.
    pub roll_damping: RollDampingTable,
    /// Vertical position of the hull lateral force z_H [m] (+ down).
    pub z_h_m: f64,
    /// Rated propeller speed [rev/s] (engine order 1.0).
    pub rated_rps: f64,
    /// Principal particulars.
    pub particulars: Particulars,
    /// Named towing points in the body frame [m].
    pub towing_points: Vec<(String, glam::DVec3)>,
    /// Ordered rudder angle [rad].
    pub rudder_cmd_rad: f64,
    /// Rudder jammed (steering failure).
    pub rudder_jammed: bool,
    /// Heading autopilot (off unless ordered).
    pub autopilot: autopilot::HeadingAutopilot,
    /// Ordered propeller speed [rev/s].
    pub rps_cmd: f64,
    /// Shaft state.
    pub shaft: ShaftState,
}

/// Principal particulars used by outputs and manoeuvre analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct Particulars {
    /// Length between perpendiculars [m].
    pub lpp_m: f64,
    /// Beam [m].
    pub beam_m: f64,
    /// Draught [m].
    pub draught_m: f64,
    /// Depth [m].
    pub depth_m: f64,
}

/// Every force component of one evaluation, for outputs and checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankerLoads {
    /// Hull (blended MMG / low-speed).
    pub hull: PlanarForces,
    /// Rudder.
    pub rudder: RudderForces,
    /// Propeller.
    pub propeller: TankerPropellerLoads,
    /// Roll damping moment [N·m].
    pub roll_damping_nm: f64,
    /// Total applied force τ (hydrodynamic + external) about CO.
    pub total: Vec6,
}

impl Tanker {
    /// Loads at state `x` with external forces `tau_ext` (towline) about CO in the body frame.
    pub fn loads(&self, x: &[f64], tau_ext: &Vec6) -> TankerLoads {
        let (u, v, p, r) = (x[6], x[7], x[9], x[11]);
        let delta = x[RUDDER];
        let n = x[PROPELLER];
        let speed = (u * u + v * v).sqrt();
        let drift = (-v).atan2(u);
        let hull = self.hull.forces_at(u, v, r, speed, drift);
        let propeller = self.propulsion.loads_at(u, speed, drift, r, n);
        let rudder = self.rudder.forces_at(speed, drift, r, delta, propeller.u_p_m_s, propeller.open_water.thrust_n);
        let roll_damping_nm = self.roll_damping.at_speed(speed).moment_n_m(p);
        let total = [
            hull.x_n + rudder.x_n + propeller.x_n + tau_ext[0],
            hull.y_n + rudder.y_n + tau_ext[1],
            tau_ext[2],
            -self.z_h_m * hull.y_n + rudder.k_nm + propeller.k_nm + roll_damping_nm + tau_ext[3],
            tau_ext[4],
            hull.n_nm + rudder.n_nm + tau_ext[5],
        ];
        TankerLoads { hull, rudder, propeller, roll_damping_nm, total }
    }

    /// ẋ for state `x` under external forces `tau_ext`.
    pub fn derivative(&self, x: &[f64], tau_ext: &Vec6, dx: &mut [f64]) {
        let eta: Vec6 = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let nu: Vec6 = [x[6], x[7], x[8], x[9], x[10], x[11]];
        let loads = self.loads(x, tau_ext);
        let (u, v, r) = (nu[0], nu[1], nu[5]);
        let coriolis_added = [-self.m_y * v * r, self.m_x * u * r, 0.0, 0.0, 0.0, 0.0];
        let nu_dot = self.body.acceleration(&eta, &nu, &loads.total, &coriolis_added);
        let ed = eta_dot(&eta, &nu);
        dx[..6].copy_from_slice(&ed);
        dx[6..12].copy_from_slice(&nu_dot);
        dx[RUDDER] = if self.rudder_jammed {
            0.0
        } else {
            crate::actuator::rate_limited_lag(self.rudder_cmd_rad - x[RUDDER], self.steering.time_constant_s, self.steering.rate_rad_s)
        };
        dx[PROPELLER] = self.propulsion.rps_rate(self.shaft, x[PROPELLER], self.rps_cmd, loads.propeller.open_water.torque_nm);
    }

    /// Discrete updates after a completed step: a locked shaft stops at zero instead of reversing.
    pub fn after_step(&mut self, x: &mut [f64]) {
        if let ShaftState::SpinningDown { from_rps } = self.shaft
            && x[PROPELLER] * from_rps <= 0.0
        {
            x[PROPELLER] = 0.0;
        }
    }

    /// Orders a rudder angle (clamped to the steering gear's limit).
    pub fn order_rudder(&mut self, deg: f64) {
        self.rudder_cmd_rad = crate::units::clamp(deg.to_radians(), -self.steering.limit_rad, self.steering.limit_rad);
    }

    /// Orders a propeller speed; ignored by the plant while propulsion is lost.
    pub fn order_rps(&mut self, rps: f64) {
        self.rps_cmd = crate::units::clamp(rps, -1.05 * self.rated_rps, 1.05 * self.rated_rps);
    }

    /// Total surge force at steady straight motion (v = r = 0, δ = 0) with propeller speed n;
    /// used by the self-propulsion search.
    pub fn straight_run_surge_force(&self, u: f64, n_rps: f64) -> f64 {
        let mut x = [0.0; TANKER_STATES];
        x[6] = u;
        x[PROPELLER] = n_rps;
        self.loads(&x, &[0.0; 6]).total[0]
    }

    /// Propeller speed [rev/s] that balances surge at speed `u` in a straight run, with an extra
    /// steady surge force `extra_x_n` (e.g. a towline). Bisection on the monotone thrust curve.
    pub fn self_propulsion_rps(&self, u: f64, extra_x_n: f64) -> Option<f64> {
        let f = |n: f64| self.straight_run_surge_force(u, n) + extra_x_n;
        let mut lo = 0.0;
        let mut hi = 1.0;
        let mut k = 0;
        while f(hi) < 0.0 {
            hi *= 2.0;
            k += 1;
            if k > 20 {
                return None;
            }
        }
        if f(lo) > 0.0 {
            return None;
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if f(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// Names of the output channels (without the vessel prefix), in `channel_values` order.
    pub fn channel_names() -> &'static [&'static str] {
        &[
            "rudder_deg",
            "rudder_cmd_deg",
            "prop_rpm",
            "prop_cmd_rpm",
            "prop_thrust_N",
            "prop_torque_Nm",
            "X_hull_N",
            "Y_hull_N",
            "N_hull_Nm",
            "X_rudder_N",
            "Y_rudder_N",
            "N_rudder_Nm",
            "X_prop_N",
            "K_roll_damping_Nm",
        ]
    }

    /// Output channel values at state `x`.
    pub fn channel_values(&self, x: &[f64], loads: &TankerLoads, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            x[RUDDER].to_degrees(),
            self.rudder_cmd_rad.to_degrees(),
            x[PROPELLER] * 60.0,
            if matches!(self.shaft, ShaftState::Driven) { self.rps_cmd * 60.0 } else { 0.0 },
            loads.propeller.open_water.thrust_n,
            loads.propeller.open_water.torque_nm,
            loads.hull.x_n,
            loads.hull.y_n,
            loads.hull.n_nm,
            loads.rudder.x_n,
            loads.rudder.y_n,
            loads.rudder.n_nm,
            loads.propeller.x_n,
            loads.roll_damping_nm,
        ]);
    }
}
