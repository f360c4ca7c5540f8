//! Turning a scenario into a world at t = 0: initial states, propeller speeds from the
//! self-propulsion search (including the stand-by towline force), events scheduled.

use super::{PropellerStart, Scenario};
use crate::tanker::{PROPELLER, RUDDER, TANKER_STATES};
use crate::vessel::VesselModel;
use crate::world::World;

/// Why a scenario could not be turned into a world.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BuildError {
    /// The self-propulsion search found no rpm.
    #[error("vessel {vessel}: no propeller speed balances surge at {speed_m_s:.3} m/s")]
    NoSelfPropulsionPoint {
        /// Vessel name.
        vessel: String,
        /// Speed.
        speed_m_s: f64,
    },
}

impl Scenario {
    /// Builds the world at t = 0 with the scripted events scheduled.
    pub fn build_world(&self) -> Result<World, BuildError> {
        let mut list = Vec::new();
        for spec in &self.vessels {
            let mut vessel = spec.vessel.clone();
            let i = &spec.initial;
            let mut x = vec![0.0; vessel.state_len()];
            x[0] = i.position_m[0];
            x[1] = i.position_m[1];
            x[2] = i.sinkage_m;
            x[3] = i.heel_rad;
            x[4] = i.trim_rad;
            x[5] = i.heading_rad;
            x[6] = i.speed_m_s;
            match &mut vessel.model {
                VesselModel::Tanker(t) => {
                    debug_assert_eq!(x.len(), TANKER_STATES);
                    x[RUDDER] = i.rudder_rad;
                    t.rudder_cmd_rad = i.rudder_rad;
                    let rps = match i.propeller {
                        PropellerStart::Rpm(rpm) => rpm / 60.0,
                        PropellerStart::SelfPropulsion => t
                            .self_propulsion_rps(i.speed_m_s, 0.0)
                            .ok_or_else(|| BuildError::NoSelfPropulsionPoint { vessel: vessel.name.clone(), speed_m_s: i.speed_m_s })?,
                    };
                    x[PROPELLER] = rps;
                    t.rps_cmd = rps;
                }
                VesselModel::Tug(t) => {
                    let ok = match i.propeller {
                        PropellerStart::SelfPropulsion => t.initial_state(&mut x, i.speed_m_s, 0.0),
                        PropellerStart::Rpm(rpm) => {
                            t.set_shaft_speed(&mut x, rpm / 60.0 * std::f64::consts::TAU, i.speed_m_s);
                            true
                        }
                    };
                    if !ok {
                        return Err(BuildError::NoSelfPropulsionPoint { vessel: vessel.name.clone(), speed_m_s: i.speed_m_s });
                    }
                }
            }
            list.push((vessel, x));
        }
        let mut world = World::new(self.dt_s, list);
        for e in &self.events {
            world.submit(self.step_of(e.t_s), e.command.clone());
        }
        Ok(world)
    }

    /// Step index of a time (rounded to the nearest step).
    pub fn step_of(&self, t_s: f64) -> u64 {
        (t_s / self.dt_s).round().max(0.0) as u64
    }

    /// Total number of steps.
    pub fn total_steps(&self) -> u64 {
        self.step_of(self.duration_s)
    }
}
