//! A run of a scenario: the world, the manoeuvre driver/analyser and the output cadence.
//! Shared by the headless runner, the replay and the trainer's physics thread.

use crate::manoeuvre::{Manoeuvre, Summary, SummaryValue};
use crate::scenario::{BuildError, Scenario};
use crate::world::{SimError, StampedCommand, World};

/// A scenario being run.
#[derive(Clone, Debug)]
pub struct Run {
    /// The simulated world.
    pub world: World,
    manoeuvre: Option<Manoeuvre>,
    total_steps: u64,
    output_every: u64,
    drive_manoeuvre: bool,
    scenario_name: String,
}

impl Run {
    /// Starts a scenario: builds the world, schedules its events and its manoeuvre's commands.
    pub fn new(scenario: &Scenario) -> Result<Self, BuildError> {
        let mut world = scenario.build_world()?;
        let manoeuvre = scenario.manoeuvre.clone().and_then(|m| Manoeuvre::new(m, &mut world));
        Ok(Self::assemble(scenario, world, manoeuvre, true))
    }

    /// Replays a recorded run: the scenario's initial state with exactly the journal's commands at
    /// their steps (the scenario's own events and the manoeuvre's commands are in the journal). The
    /// manoeuvre is still analysed, but does not drive.
    pub fn replay(scenario: &Scenario, journal: &[StampedCommand]) -> Result<Self, BuildError> {
        let mut stripped = scenario.clone();
        stripped.events.clear();
        let mut world = stripped.build_world()?;
        let manoeuvre = scenario.manoeuvre.clone().and_then(|m| {
            let mut scratch = world.clone();
            Manoeuvre::new(m, &mut scratch)
        });
        for c in journal {
            world.submit(c.step, c.command.clone());
        }
        Ok(Self::assemble(scenario, world, manoeuvre, false))
    }

    fn assemble(scenario: &Scenario, world: World, manoeuvre: Option<Manoeuvre>, drive: bool) -> Self {
        let output_every = ((scenario.output_interval_s / scenario.dt_s).round() as u64).max(1);
        Self {
            world,
            manoeuvre,
            total_steps: scenario.total_steps(),
            output_every,
            drive_manoeuvre: drive,
            scenario_name: scenario.name.clone(),
        }
    }

    /// Advances one step and lets the manoeuvre react.
    pub fn step(&mut self) -> Result<(), SimError> {
        self.world.step()?;
        if let Some(m) = &mut self.manoeuvre {
            let commands = m.observe(&self.world);
            if self.drive_manoeuvre {
                let at = self.world.step_index();
                for c in commands {
                    self.world.submit(at, c);
                }
            }
        }
        Ok(())
    }

    /// True when the scenario's duration has been simulated.
    pub fn done(&self) -> bool {
        self.world.step_index() >= self.total_steps
    }

    /// Number of steps of the whole scenario.
    pub fn total_steps(&self) -> u64 {
        self.total_steps
    }

    /// True when an output row is due at the current step.
    pub fn output_due(&self) -> bool {
        self.world.step_index().is_multiple_of(self.output_every)
    }

    /// The run summary: general keys, then the manoeuvre's quantities.
    pub fn summary(&self) -> Summary {
        let mut s: Summary = vec![
            ("scenario".into(), SummaryValue::Text(self.scenario_name.clone())),
            ("simulated_s".into(), self.world.time_s().into()),
            ("steps".into(), (self.world.step_index() as f64).into()),
            ("completed".into(), SummaryValue::Bool(self.done())),
        ];
        // Capsize of any tug (tug::gz): the earliest time, null when none capsized.
        let capsized = (0..self.world.vessels().len()).filter_map(|i| self.world.capsized(i)).reduce(f64::min);
        s.push(("capsized".into(), SummaryValue::Bool(capsized.is_some())));
        s.push(("capsized_at_s".into(), capsized.map_or(SummaryValue::Null, SummaryValue::Number)));
        if let Some(m) = &self.manoeuvre {
            s.extend(m.summary());
        }
        s
    }
}
