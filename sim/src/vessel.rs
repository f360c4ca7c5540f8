//! A vessel in the world: its scenario name, its model, and the operations the world needs
//! from every model (state size, derivative, commands, outputs).

use glam::DVec3;

use crate::command::{Command, Fault};
use crate::linalg::Vec6;
use crate::tanker::{ShaftFailureMode, ShaftState, TANKER_STATES, Tanker};
use crate::tug::Tug;

/// The model behind a vessel.
#[derive(Clone, Debug)]
pub enum VesselModel {
    /// An MMG tanker.
    Tanker(Box<Tanker>),
    /// A twin-ASD escort tug.
    Tug(Box<Tug>),
}

/// A vessel with its scenario name.
#[derive(Clone, Debug)]
pub struct Vessel {
    /// Name used in the scenario, commands and output columns.
    pub name: String,
    /// The model.
    pub model: VesselModel,
}

/// Why a command could not be applied.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CommandError {
    /// No vessel or line of that name.
    #[error("no {what} named \"{name}\" in this scenario")]
    UnknownTarget {
        /// "vessel" or "towline".
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// The command does not apply to this kind of vessel.
    #[error("{vessel} ({kind}) cannot {action}")]
    NotApplicable {
        /// Vessel name.
        vessel: String,
        /// Kind of vessel.
        kind: &'static str,
        /// What was asked.
        action: &'static str,
    },
    /// A value is out of range.
    #[error("{0}")]
    BadValue(String),
}

/// Common output channels of every vessel (the rigid-body state).
pub const BODY_CHANNELS: &[&str] = &[
    "x_m",
    "y_m",
    "z_m",
    "phi_deg",
    "theta_deg",
    "psi_deg",
    "u_m_s",
    "v_m_s",
    "w_m_s",
    "p_deg_s",
    "q_deg_s",
    "r_deg_s",
    "speed_kn",
    "drift_deg",
    "speed_through_water_kn",
    "drift_through_water_deg",
];

impl Vessel {
    /// Kind name for messages.
    pub fn kind(&self) -> &'static str {
        match self.model {
            VesselModel::Tanker(_) => "tanker",
            VesselModel::Tug(_) => "tug",
        }
    }

    /// Number of integrated states.
    pub fn state_len(&self) -> usize {
        match &self.model {
            VesselModel::Tanker(_) => TANKER_STATES,
            VesselModel::Tug(t) => t.state_len(),
        }
    }

    /// ẋ of this vessel's slice of the world state.
    pub fn derivative(&self, x: &[f64], tau_ext: &Vec6, dx: &mut [f64]) {
        match &self.model {
            VesselModel::Tanker(t) => t.derivative(x, tau_ext, dx),
            VesselModel::Tug(t) => t.derivative(x, tau_ext, dx),
        }
    }

    /// Discrete updates after a completed step; returns event messages.
    pub fn after_step(&mut self, x: &mut [f64]) -> Vec<String> {
        match &mut self.model {
            VesselModel::Tanker(t) => {
                t.after_step(x);
                Vec::new()
            }
            VesselModel::Tug(t) => t.after_step(x),
        }
    }

    /// The named towing points in the body frame [m].
    pub fn towing_points(&self) -> &[(String, DVec3)] {
        match &self.model {
            VesselModel::Tanker(t) => &t.towing_points,
            VesselModel::Tug(t) => &t.towing_points,
        }
    }

    /// A named towing point in the body frame.
    pub fn towing_point(&self, name: &str) -> Option<DVec3> {
        self.towing_points().iter().find(|(n, _)| n == name).map(|(_, p)| *p)
    }

    /// Names of the towing points.
    pub fn towing_point_names(&self) -> Vec<String> {
        self.towing_points().iter().map(|(n, _)| n.clone()).collect()
    }

    /// Principal dimensions for displays: (length overall, beam, depth, draught) [m].
    pub fn dimensions(&self) -> (f64, f64, f64, f64) {
        match &self.model {
            VesselModel::Tanker(t) => (t.particulars.lpp_m * 1.02, t.particulars.beam_m, t.particulars.depth_m, t.particulars.draught_m),
            VesselModel::Tug(t) => (t.particulars.loa_m, t.particulars.beam_m, t.particulars.depth_m, t.particulars.draught_m),
        }
    }

    /// The hull as the wave-frequency model sees it: waterline length, beam, draught and the
    /// natural roll period of its body.
    pub fn wave_hull(&self) -> crate::waves::motion::WaveHull {
        let (body, b, t) = match &self.model {
            VesselModel::Tanker(k) => (&k.body, k.particulars.beam_m, k.particulars.draught_m),
            VesselModel::Tug(k) => (&k.body, k.particulars.beam_m, k.particulars.draught_m),
        };
        crate::waves::motion::WaveHull::of(body, self.length_m(), b, t)
    }

    /// How its wave-frequency motion enters the world: superposed for the ship, as a force on
    /// its own equations for a tug (see [`crate::waves::motion::WaveCoupling`]).
    pub fn wave_coupling(&self) -> crate::waves::motion::WaveCoupling {
        use crate::waves::motion::{ForcingModel, WaveCoupling};
        match &self.model {
            VesselModel::Tanker(_) => WaveCoupling::Kinematic,
            VesselModel::Tug(k) => WaveCoupling::Forced(Box::new(ForcingModel::of(&k.body))),
        }
    }

    /// Length between perpendiculars (or waterline length) [m].
    pub fn length_m(&self) -> f64 {
        match &self.model {
            VesselModel::Tanker(t) => t.particulars.lpp_m,
            VesselModel::Tug(t) => t.particulars.lwl_m,
        }
    }

    /// Names of the model-specific output channels (after [`BODY_CHANNELS`]).
    pub fn channel_names(&self) -> Vec<String> {
        match &self.model {
            VesselModel::Tanker(_) => Tanker::channel_names().iter().map(|s| s.to_string()).collect(),
            VesselModel::Tug(t) => t.channel_names(),
        }
    }

    /// All output channel values (body channels first).
    /// `current_body` is the current in the body axes (Rᵀv_c): the speed and drift over the ground
    /// come from the state, those through the water and every hydrodynamic load from ν − Rᵀv_c.
    pub fn channel_values(&self, x: &[f64], tau_ext: &Vec6, current_body: DVec3, out: &mut Vec<f64>) {
        let (u, v) = (x[6], x[7]);
        let (ur, vr) = (u - current_body.x, v - current_body.y);
        out.extend_from_slice(&[
            x[0],
            x[1],
            x[2],
            x[3].to_degrees(),
            x[4].to_degrees(),
            crate::units::wrap_to_pi(x[5]).to_degrees(),
            u,
            v,
            x[8],
            x[9].to_degrees(),
            x[10].to_degrees(),
            x[11].to_degrees(),
            crate::units::m_s_to_kn(u.hypot(v)),
            (-v).atan2(u).to_degrees(),
            crate::units::m_s_to_kn(ur.hypot(vr)),
            (-vr).atan2(ur).to_degrees(),
        ]);
        let mut relative = x.to_vec();
        for k in 0..3 {
            relative[6 + k] -= current_body[k];
        }
        match &self.model {
            VesselModel::Tanker(t) => {
                let loads = t.loads(&relative, tau_ext);
                t.channel_values(&relative, &loads, out);
            }
            VesselModel::Tug(t) => {
                let loads = t.loads(&relative, tau_ext);
                t.channel_values(&relative, &loads, out);
            }
        }
    }

    fn not_applicable(&self, action: &'static str) -> CommandError {
        CommandError::NotApplicable { vessel: self.name.clone(), kind: self.kind(), action }
    }

    /// Applies a command addressed to this vessel. `x` is the vessel's state slice.
    pub fn apply(&mut self, cmd: &Command, x: &mut [f64]) -> Result<(), CommandError> {
        let finite = |v: f64, what: &str| {
            if v.is_finite() { Ok(v) } else { Err(CommandError::BadValue(format!("{what} must be a finite number, got {v}"))) }
        };
        match (&mut self.model, cmd) {
            (VesselModel::Tanker(t), Command::SetRudder { deg, .. }) => {
                t.order_rudder(finite(*deg, "rudder angle")?);
                // A helm order is hand steering: the autopilot lets go of the rudder.
                t.autopilot.heading_rad = None;
                Ok(())
            }
            (VesselModel::Tanker(t), Command::SetPropellerRpm { rpm, .. }) => {
                t.order_rps(finite(*rpm, "propeller rpm")? / 60.0);
                Ok(())
            }
            (VesselModel::Tanker(t), Command::SetEngineOrder { order, .. }) => {
                let o = finite(*order, "engine order")?;
                if !(-1.0..=1.0).contains(&o) {
                    return Err(CommandError::BadValue(format!("engine order must be in [-1, 1], got {o}")));
                }
                let rated = t.rated_rps;
                t.order_rps(o * rated);
                Ok(())
            }
            (VesselModel::Tanker(t), Command::Fail { fault: Fault::TankerPropulsion { mode, .. } }) => {
                t.shaft = match mode {
                    ShaftFailureMode::Locked => ShaftState::SpinningDown { from_rps: x[crate::tanker::PROPELLER] },
                    ShaftFailureMode::Windmilling => ShaftState::Windmilling,
                };
                Ok(())
            }
            (VesselModel::Tanker(t), Command::Restore { fault: Fault::TankerPropulsion { .. } }) => {
                t.shaft = ShaftState::Driven;
                Ok(())
            }
            (VesselModel::Tanker(t), Command::SetAutopilot { heading_deg, .. }) => {
                t.autopilot.heading_rad = match heading_deg {
                    Some(h) => Some(finite(*h, "autopilot heading")?.to_radians()),
                    None => None,
                };
                Ok(())
            }
            (VesselModel::Tanker(t), Command::Fail { fault: Fault::TankerSteering { .. } }) => {
                t.rudder_jammed = true;
                Ok(())
            }
            (VesselModel::Tanker(t), Command::Restore { fault: Fault::TankerSteering { .. } }) => {
                t.rudder_jammed = false;
                Ok(())
            }
            (VesselModel::Tug(t), Command::SetAzimuth { unit, deg, .. }) => {
                let d = finite(*deg, "azimuth")?;
                let c = t.controls.get_mut(*unit).ok_or_else(|| CommandError::BadValue(format!("{} has no unit {unit}", self.name)))?;
                c.azimuth_cmd_rad = d.to_radians();
                Ok(())
            }
            (VesselModel::Tug(t), Command::SetThrottle { unit, frac, .. }) => {
                let f = finite(*frac, "throttle")?;
                let c = t.controls.get_mut(*unit).ok_or_else(|| CommandError::BadValue(format!("{} has no unit {unit}", self.name)))?;
                c.throttle = f.clamp(0.0, 1.0);
                Ok(())
            }
            (VesselModel::Tug(t), Command::SetClutch { unit, engaged, .. }) => {
                let k = *unit;
                if k >= t.units.len() {
                    return Err(CommandError::BadValue(format!("{} has no unit {k}", self.name)));
                }
                let range = Tug::unit_range(k);
                let (un, ctl) = (&t.units[k], &mut t.controls[k]);
                un.set_clutch(&mut x[range], ctl, *engaged);
                Ok(())
            }
            (VesselModel::Tug(t), Command::Fail { fault: Fault::TugEngine { unit, .. } }) => {
                let k = *unit;
                if k >= t.units.len() {
                    return Err(CommandError::BadValue(format!("{} has no unit {k}", self.name)));
                }
                let range = Tug::unit_range(k);
                let (un, ctl) = (&t.units[k], &mut t.controls[k]);
                ctl.engine_running = false;
                un.set_clutch(&mut x[range], ctl, false);
                Ok(())
            }
            (VesselModel::Tug(t), Command::Restore { fault: Fault::TugEngine { unit, .. } }) => {
                let k = *unit;
                let range = Tug::unit_range(k);
                let (un, ctl) = match (t.units.get(k), t.controls.get_mut(k)) {
                    (Some(u), Some(c)) => (u, c),
                    _ => return Err(CommandError::BadValue(format!("{} has no unit {k}", self.name))),
                };
                // Restart: the engine is brought to idle declutched, then clutched in.
                ctl.engine_running = true;
                x[range.start + crate::tug::asd::ENGINE] = un.engine.idle_rad_s;
                x[range.start + crate::tug::asd::GOVERNOR] = 0.2;
                un.set_clutch(&mut x[range], ctl, true);
                Ok(())
            }
            (_, Command::SetRudder { .. }) => Err(self.not_applicable("take a rudder order")),
            (_, Command::SetPropellerRpm { .. } | Command::SetEngineOrder { .. }) => Err(self.not_applicable("take an engine order")),
            (_, Command::SetAzimuth { .. } | Command::SetThrottle { .. } | Command::SetClutch { .. }) => {
                Err(self.not_applicable("take an azimuth-drive order"))
            }
            (_, Command::SetEscortController { .. } | Command::SetTraineeTug { .. }) => {
                Err(self.not_applicable("run an escort controller"))
            }
            (_, Command::TugOrder { .. }) => Err(self.not_applicable("take a tug order")),
            (_, Command::SetAutopilot { .. }) => Err(self.not_applicable("take a heading autopilot order")),
            (_, _) => Err(self.not_applicable("take this fault")),
        }
    }
}
