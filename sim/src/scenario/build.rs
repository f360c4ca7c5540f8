//! Turning a scenario into a world at t = 0: initial states, vessels placed astern on their
//! towline, towlines built, propeller speeds from the self-propulsion search including the
//! stand-by towline force (models.md §7.2: "its propeller rps comes from the surge balance
//! including the stand-by towline force"), events scheduled.

use glam::DVec3;

use super::towline::{EndSpec, LineModelSpec, TowlineSpec};
use super::{PropellerStart, Scenario, VesselSpec};
use crate::kinematics::{point_in_world, world_from_body};
use crate::tanker::{PROPELLER, RUDDER};
use crate::towline::coupling::{LineEnd, LineModel, Towline, body_wrench};
use crate::towline::lumped::LumpedLine;
use crate::towline::winch::{Winch, WinchParams};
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
    /// A towline could not be set up.
    #[error("towline {line}: {reason}")]
    Towline {
        /// Line name.
        line: String,
        /// What went wrong.
        reason: String,
    },
    /// An escort controller could not be set up.
    #[error("escort controller of {tug}: {reason}")]
    Controller {
        /// The tug.
        tug: String,
        /// What went wrong.
        reason: String,
    },
    /// The environment could not be set up.
    #[error("environment: {0}")]
    Environment(String),
}

/// Shortest unstretched length the winch can leave out [m] ([A]).
const WINCH_MIN_LENGTH_M: f64 = 5.0;

fn line_error(line: &TowlineSpec, reason: impl Into<String>) -> BuildError {
    BuildError::Towline { line: line.name.clone(), reason: reason.into() }
}

impl Scenario {
    /// `message` prefixed with the location of the first vessel or towline table it names
    /// ("vessel tug", "tug:", "towline towline"), so that a problem found only by building or
    /// running the world still points into the file.
    pub fn locate(&self, message: &str) -> String {
        let names_vessel = |n: &str| message.contains(&format!("vessel {n}")) || message.starts_with(&format!("{n}:"));
        // A vessel named in the message's own words first (the tug that pitched, not the ship).
        let at = self
            .vessels
            .iter()
            .filter(|v| names_vessel(&v.vessel.name))
            .min_by_key(|v| message.find(&format!("vessel {}", v.vessel.name)).unwrap_or(usize::MAX))
            .map(|v| v.defined_at.as_str())
            .or_else(|| self.towlines.iter().find(|l| message.contains(&format!("towline {}", l.name))).map(|l| l.defined_at.as_str()));
        match at {
            Some(loc) => format!("{loc}: {message}"),
            None => message.to_string(),
        }
    }

    fn vessel_index(&self, name: &str) -> Option<usize> {
        self.vessels.iter().position(|v| v.vessel.name == name)
    }

    fn line_end(&self, e: &EndSpec) -> LineEnd {
        match e {
            EndSpec::Fixed { point_ned_m } => LineEnd::Fixed { point_ned: *point_ned_m },
            EndSpec::Vessel { vessel, point_in_body, .. } => {
                LineEnd::Vessel { index: self.vessel_index(vessel).unwrap_or(0), point_in_body: *point_in_body }
            }
        }
    }

    /// Rigid-body part of the initial state (η, ν) of every vessel, before placement.
    fn rigid_states(&self) -> Vec<Vec<f64>> {
        self.vessels
            .iter()
            .map(|spec| {
                let i = &spec.initial;
                let mut x = vec![0.0; spec.vessel.state_len()];
                x[0] = i.position_m[0];
                x[1] = i.position_m[1];
                x[2] = i.sinkage_m;
                x[3] = i.heel_rad;
                x[4] = i.trim_rad;
                x[5] = i.heading_rad;
                x[6] = i.speed_m_s;
                x
            })
            .collect()
    }

    /// Places vessel `k` at end B of its line, in line astern of end A on A's heading, so that
    /// the distance between the towing points is `chord_over_length`·L.
    fn place_astern(&self, k: usize, states: &mut [Vec<f64>]) -> Result<(), BuildError> {
        let spec: &VesselSpec = &self.vessels[k];
        let Some(p) = &spec.initial.astern_of else { return Ok(()) };
        let Some(line) = self.towlines.iter().find(|l| l.name == p.line) else { return Ok(()) };
        let a = match &line.from {
            EndSpec::Fixed { point_ned_m } => (*point_ned_m, 0.0),
            EndSpec::Vessel { vessel, point_in_body, .. } => {
                let ia = self.vessel_index(vessel).unwrap_or(0);
                let x = &states[ia];
                let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
                (point_in_world(&eta, *point_in_body), x[5])
            }
        };
        let EndSpec::Vessel { point_in_body: tp, .. } = &line.to else { return Ok(()) };
        let (pa, heading) = a;
        let x = &mut states[k];
        x[5] = heading;
        let r = world_from_body(x[3], x[4], heading);
        let tp_world = r * *tp;
        let z_b = x[2] + tp_world.z;
        let chord = p.chord_over_length * line.length_m;
        let dz = z_b - pa.z;
        if chord <= dz.abs() {
            return Err(line_error(
                line,
                format!("chord {chord:.1} m is shorter than the height difference {:.1} m of the towing points", dz.abs()),
            ));
        }
        let l = (chord * chord - dz * dz).sqrt();
        let dir = DVec3::new(heading.cos(), heading.sin(), 0.0);
        let pb = pa - dir * l;
        x[0] = pb.x - tp_world.x;
        x[1] = pb.y - tp_world.y;
        Ok(())
    }

    fn build_towline(&self, spec: &TowlineSpec, states: &[Vec<f64>]) -> Result<Towline, BuildError> {
        let a = self.line_end(&spec.from);
        let b = self.line_end(&spec.to);
        let ends_at = |e: &LineEnd| match e {
            LineEnd::Fixed { point_ned } => *point_ned,
            LineEnd::Vessel { index, point_in_body } => {
                let x = &states[*index];
                point_in_world(&[x[0], x[1], x[2], x[3], x[4], x[5]], *point_in_body)
            }
        };
        let (pa, pb) = (ends_at(&a), ends_at(&b));
        let model = match spec.model {
            LineModelSpec::Catenary => LineModel::Catenary,
            LineModelSpec::Lumped { segments } => LineModel::Lumped(Box::new(
                LumpedLine::new(spec.props.lumped_params(segments), spec.length_m, pa, pb).map_err(|e| line_error(spec, e.to_string()))?,
            )),
        };
        let winch = if spec.winch {
            let params = WinchParams::from_mbl(spec.props.mbl_n, WINCH_MIN_LENGTH_M.min(spec.length_m), spec.drum_capacity_m);
            Some(Winch::new(params, spec.length_m).map_err(|e| line_error(spec, e.to_string()))?)
        } else {
            None
        };
        Ok(Towline::new(spec.name.clone(), spec.props.clone(), a, b, spec.props.weight(spec.weight), spec.length_m, model, winch))
    }

    /// Builds the world at t = 0 with the scripted events scheduled.
    pub fn build_world(&self) -> Result<World, BuildError> {
        let mut states = self.rigid_states();
        for k in 0..self.vessels.len() {
            self.place_astern(k, &mut states)?;
        }
        let mut lines = Vec::new();
        for spec in &self.towlines {
            lines.push(self.build_towline(spec, &states)?);
        }
        // Steady line forces at the initial geometry, as body-frame surge forces on each vessel.
        let mut offsets = vec![0];
        let mut flat = Vec::new();
        for x in &states {
            flat.extend_from_slice(x);
            offsets.push(flat.len());
        }
        let mut surge_from_lines = vec![0.0; self.vessels.len()];
        for line in &mut lines {
            let ends = line.ends(&flat, &offsets);
            let st = line.evaluate(&ends, true);
            for (end, f) in [(&line.a, st.force_a_ned), (&line.b, st.force_b_ned)] {
                if let LineEnd::Vessel { index, point_in_body } = end {
                    surge_from_lines[*index] += body_wrench(&states[*index], *point_in_body, f)[0];
                }
            }
        }
        let mut list = Vec::new();
        for (k, spec) in self.vessels.iter().enumerate() {
            let mut vessel = spec.vessel.clone();
            let i = &spec.initial;
            let mut x = states[k].clone();
            let extra = surge_from_lines[k];
            let no_balance = || BuildError::NoSelfPropulsionPoint { vessel: spec.vessel.name.clone(), speed_m_s: i.speed_m_s };
            match &mut vessel.model {
                VesselModel::Tanker(t) => {
                    x[RUDDER] = i.rudder_rad;
                    t.rudder_cmd_rad = i.rudder_rad;
                    let rps = match i.propeller {
                        PropellerStart::Rpm(rpm) => rpm / 60.0,
                        PropellerStart::SelfPropulsion => t.self_propulsion_rps(i.speed_m_s, extra).ok_or_else(no_balance)?,
                    };
                    x[PROPELLER] = rps;
                    t.rps_cmd = rps;
                }
                VesselModel::Tug(t) => {
                    let ok = match i.propeller {
                        PropellerStart::SelfPropulsion => t.initial_state(&mut x, i.speed_m_s, extra),
                        PropellerStart::Rpm(rpm) => {
                            t.set_shaft_speed(&mut x, rpm / 60.0 * std::f64::consts::TAU, i.speed_m_s);
                            true
                        }
                    };
                    if !ok {
                        return Err(no_balance());
                    }
                }
            }
            list.push((vessel, x));
        }
        // The initial speeds are through the water: over the ground the current at each vessel's
        // position is added.
        let current = self.environment.current_model();
        for (_, x) in &mut list {
            let over = world_from_body(x[3], x[4], x[5]).transpose() * current.velocity_ned(x[0], x[1], 0.0);
            x[6] += over.x;
            x[7] += over.y;
            x[8] += over.z;
        }
        let mut world = World::with_towlines(self.dt_s, list, lines);
        world.set_current(current);
        if let Some(w) = &self.environment.waves {
            // Checked when the scenario was read.
            world.set_sea(crate::waves::WaveField::new(w).map_err(|e| BuildError::Environment(e.to_string()))?);
        }
        world.set_gusts(self.environment.gusts);
        world.set_wind(self.environment.wind);
        for (i, v) in self.vessels.iter().enumerate() {
            world.set_contact_hull(i, v.contact.clone());
            world.set_windage(i, v.windage);
        }
        for c in &self.controllers {
            let (Some(tug), Some(ship), Some(line)) =
                (self.vessel_index(&c.tug), self.vessel_index(&c.ship), self.towlines.iter().position(|l| l.name == c.line))
            else {
                continue;
            };
            let controller = super::escort_driver::build_driver(c, &self.vessels[ship], &self.vessels[tug], &self.towlines[line])?;
            world.add_controller(crate::world::ControllerSlot { tug, ship, line, controller });
        }
        world.reserve_commands(self.events.len());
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
