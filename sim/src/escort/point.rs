//! The quantities reported for one escort equilibrium (models.md §7.1 "Outputs per equilibrium"):
//! relative position and attitude of the tug, line tension and angles, the steering and braking
//! force on the ship (components of the line force in ship axes), normalised by the model
//! bollard pull, propulsion state, and stability.

use super::rig::{EscortRig, LineSolution, MimicCommand};
use super::stability::Stability;
use crate::tug::Tug;
use crate::tug::asd::{ENGINE, SHAFT};
use crate::units::{TAU, n_to_tonnes, wrap_to_pi};

/// How a point was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Newton on the steady equations.
    Direct,
    /// Time-domain marching to steady state.
    Marching,
}

/// One equilibrium of the escort mimic.
#[derive(Clone, Debug, PartialEq)]
pub struct EscortPoint {
    /// Commanded azimuth of both units [deg].
    pub azimuth_deg: f64,
    /// Commanded propeller speed [rpm].
    pub propeller_rpm_cmd: f64,
    /// Azimuth actually applied [deg] (the command plus the trim loop's correction, marching only).
    pub azimuth_applied_deg: f64,
    /// How it was found.
    pub method: Method,
    /// True if an equilibrium was found.
    pub converged: bool,
    /// Tug CO ahead of the ship's CO, in ship axes [m].
    pub x_rel_m: f64,
    /// Tug CO to starboard of the ship's CO, in ship axes [m].
    pub y_rel_m: f64,
    /// Tug heading relative to the ship [deg].
    pub heading_rel_deg: f64,
    /// Tug drift angle β = atan2(−v, u) [deg].
    pub drift_deg: f64,
    /// Tug heel [deg].
    pub heel_deg: f64,
    /// Tug trim [deg].
    pub trim_deg: f64,
    /// Largest tension along the line [t].
    pub tension_t: f64,
    /// Horizontal direction of the line from the ship's towing point, relative to the ship's
    /// heading [deg] (180 = right astern, −135 = on the port quarter).
    pub line_angle_deg: f64,
    /// Vertical angle of the line at the ship [deg] (+ leaving upwards).
    pub line_vertical_ship_deg: f64,
    /// Vertical angle of the line at the tug [deg] (+ rising into the tug).
    pub line_vertical_tug_deg: f64,
    /// Steering force on the ship F_steer = F_A,y (+ to starboard) [t].
    pub steering_t: f64,
    /// Braking force on the ship F_brake = −F_A,x (+ aft) [t].
    pub braking_t: f64,
    /// |F_steer| / bollard pull.
    pub steering_over_bollard: f64,
    /// F_brake / bollard pull.
    pub braking_over_bollard: f64,
    /// Propeller speed reached [rpm] (below the command when the engine is torque-limited).
    pub propeller_rpm: f64,
    /// Engine brake power, both units [kW].
    pub engine_power_kw: f64,
    /// Propeller quadrant of the units (1–4).
    pub quadrant: u8,
    /// Hydrodynamic pitch angle β_4q of the units [deg].
    pub beta_4q_deg: f64,
    /// Static stability of the pose.
    pub statically_stable: bool,
    /// Dynamic stability (no eigenvalue with a positive real part).
    pub dynamically_stable: bool,
    /// Largest real part of the eigenvalues [1/s].
    pub max_growth_rate_1_s: f64,
    /// Period of that mode [s].
    pub critical_mode_period_s: f64,
    /// Heel beyond deck-edge immersion.
    pub beyond_deck_edge: bool,
    /// Heel beyond the downflooding angle (the tug would capsize: never in the capability).
    pub beyond_downflooding: bool,
    /// The tug's towing point is abaft the ship's.
    pub abaft: bool,
    /// The line is in tension (more than 1 % of the bollard pull).
    pub line_taut: bool,
}

impl EscortPoint {
    /// An empty point (no equilibrium) for a command.
    pub fn none(cmd: &MimicCommand, method: Method) -> Self {
        Self {
            azimuth_deg: cmd.azimuth_rad.to_degrees(),
            propeller_rpm_cmd: cmd.propeller_rpm,
            azimuth_applied_deg: cmd.azimuth_rad.to_degrees(),
            method,
            converged: false,
            x_rel_m: f64::NAN,
            y_rel_m: f64::NAN,
            heading_rel_deg: f64::NAN,
            drift_deg: f64::NAN,
            heel_deg: f64::NAN,
            trim_deg: f64::NAN,
            tension_t: f64::NAN,
            line_angle_deg: f64::NAN,
            line_vertical_ship_deg: f64::NAN,
            line_vertical_tug_deg: f64::NAN,
            steering_t: f64::NAN,
            braking_t: f64::NAN,
            steering_over_bollard: f64::NAN,
            braking_over_bollard: f64::NAN,
            propeller_rpm: f64::NAN,
            engine_power_kw: f64::NAN,
            quadrant: 0,
            beta_4q_deg: f64::NAN,
            statically_stable: false,
            dynamically_stable: false,
            max_growth_rate_1_s: f64::NAN,
            critical_mode_period_s: f64::NAN,
            beyond_deck_edge: false,
            beyond_downflooding: false,
            abaft: false,
            line_taut: false,
        }
    }

    /// True if the point belongs to the escort capability (models.md §7.1 item 1): a statically
    /// stable equilibrium with the line in tension and the tug abaft the ship's towing point,
    /// heeled less than the downflooding angle (beyond it the tug capsizes, `tug::gz`).
    pub fn in_capability(&self) -> bool {
        self.converged && self.statically_stable && self.line_taut && self.abaft && !self.beyond_downflooding
    }

    /// Describes the equilibrium at pose `eta` (tug moving with the ship at velocity `nu`).
    pub fn describe(
        rig: &EscortRig,
        cmd: &MimicCommand,
        eta: &[f64; 6],
        nu: &[f64; 6],
        line: &LineSolution,
        stab: Option<&Stability>,
        method: Method,
    ) -> Self {
        let tug = rig.tug_for(cmd);
        let x = rig.tug_state(&tug, eta, nu);
        let loads = tug.loads(&x, &[0.0; 6]);
        let bp = rig.bollard_pull_n.max(1.0);
        let fa = line.force_on_ship_ned;
        let pb = crate::kinematics::point_in_world(eta, rig.tug_towing_point);
        let power: f64 = (0..tug.units.len()).map(|k| loads.units[k].engine_torque_nm * x[Tug::unit_range(k)][ENGINE]).sum();
        let cat = &line.catenary;
        let u0 = &loads.units[0];
        let mut p = Self::none(cmd, method);
        p.converged = true;
        p.x_rel_m = eta[0];
        p.y_rel_m = eta[1];
        p.heading_rel_deg = wrap_to_pi(eta[5]).to_degrees();
        p.drift_deg = (-nu[1]).atan2(nu[0]).to_degrees();
        p.heel_deg = eta[3].to_degrees();
        p.trim_deg = eta[4].to_degrees();
        p.tension_t = n_to_tonnes(cat.tension_a.max(cat.tension_b));
        p.line_angle_deg = wrap_to_pi(line.alpha_h_rad).to_degrees();
        p.line_vertical_ship_deg = cat.vertical_force_a.atan2(cat.horizontal_tension).to_degrees();
        p.line_vertical_tug_deg = cat.vertical_tension_b.atan2(cat.horizontal_tension).to_degrees();
        p.steering_t = n_to_tonnes(fa.y);
        p.braking_t = n_to_tonnes(-fa.x);
        p.steering_over_bollard = fa.y.abs() / bp;
        p.braking_over_bollard = -fa.x / bp;
        p.propeller_rpm = x[Tug::unit_range(0)][SHAFT] * 60.0 / TAU;
        p.engine_power_kw = power / 1e3;
        p.quadrant = u0.open_water.quadrant;
        p.beta_4q_deg = u0.open_water.beta_4q_rad.to_degrees();
        if let Some(s) = stab {
            p.statically_stable = s.statically_stable;
            p.dynamically_stable = s.dynamically_stable();
            p.max_growth_rate_1_s = s.max_growth_rate;
            p.critical_mode_period_s = s.critical_mode_period_s;
        }
        p.beyond_deck_edge = eta[3].abs() > rig.tug.particulars.deck_edge_rad;
        p.beyond_downflooding = eta[3].abs() >= rig.tug.gz.downflooding_rad;
        p.abaft = pb.x < rig.ship_point_ned().x;
        p.line_taut = cat.tension_a.max(cat.tension_b) > 0.01 * bp;
        p
    }
}
