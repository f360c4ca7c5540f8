//! A run of a scenario: the world, the manoeuvre driver/analyser and the output cadence.
//! Shared by the headless runner, the replay and the trainer's physics thread.

use crate::manoeuvre::{Manoeuvre, Summary, SummaryValue};
use crate::scenario::{BuildError, Scenario};
use crate::world::{SimError, StampedCommand, World};

/// Simulated time `tugsim check` runs a scenario for [s].
pub const PREFLIGHT_S: f64 = 10.0;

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

    /// What `tugsim check` does beyond reading the files: builds the world (self-propulsion
    /// search, line placement, lumped-line start) and runs the first [`PREFLIGHT_S`] seconds (or
    /// the whole run if shorter) on a copy, so that a file whose values read well but make no
    /// working vessel (a NaN at step 0, a blow-up within seconds) is refused before a run.
    /// The message starts with the location of the vessel's or towline's table it names.
    pub fn preflight(scenario: &Scenario) -> Result<(), String> {
        let mut run = Self::new(scenario).map_err(|e| scenario.locate(&e.to_string()))?;
        let steps = run.total_steps().min((PREFLIGHT_S / scenario.dt_s).ceil() as u64);
        for _ in 0..steps {
            run.step().map_err(|e| scenario.locate(&format!("the run fails within its first {PREFLIGHT_S} s: {e}")))?;
        }
        Ok(())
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

    /// The run summary: general keys (every run has them), then the manoeuvre's quantities. A
    /// manoeuvre key that is also a general key replaces the general value in place.
    pub fn summary(&self) -> Summary {
        let w = &self.world;
        let stats = w.run_stats();
        let contact = w.contact_stats();
        let t = crate::units::n_to_tonnes;
        // Simulated time as the decimal the step count means (735 × 0.02 s is 14.7 s, not
        // 14.700000000000001): rounded to the nanosecond.
        let simulated_s = (w.time_s() * 1e9).round() / 1e9;
        let mut s: Summary = vec![
            ("scenario".into(), SummaryValue::Text(self.scenario_name.clone())),
            ("simulated_s".into(), simulated_s.into()),
            ("steps".into(), SummaryValue::Integer(w.step_index())),
            ("completed".into(), SummaryValue::Bool(self.done())),
            ("max_tension_t".into(), t(stats.max_tension_n).into()),
            ("max_tension_pct_mbl".into(), (100.0 * stats.max_tension_frac_mbl).into()),
            // In a seaway the tension swings at the encounter frequency: its mean and the mean of
            // its highest third of peaks (the significant tension) beside the largest.
            ("tension_mean_t".into(), w.tension_record().mean_n().map_or(SummaryValue::Null, |v| t(v).into())),
            ("tension_significant_t".into(), w.tension_record().significant_n().map_or(SummaryValue::Null, |v| t(v).into())),
            ("max_tug_heel_deg".into(), stats.max_tug_heel_rad.to_degrees().into()),
            ("line_broken".into(), SummaryValue::Bool(stats.line_broken)),
            ("contacts".into(), SummaryValue::Integer(contact.contacts)),
            ("collisions".into(), SummaryValue::Integer(contact.collisions)),
            ("max_contact_force_t".into(), t(contact.max_force_n).into()),
            ("max_closing_speed_m_s".into(), contact.max_closing_speed_m_s.into()),
        ];
        // Capsize of any tug (tug::gz): the earliest time, null when none capsized.
        let capsized = (0..self.world.vessels().len()).filter_map(|i| self.world.capsized(i)).reduce(f64::min);
        s.push(("capsized".into(), SummaryValue::Bool(capsized.is_some())));
        s.push(("capsized_at_s".into(), capsized.map_or(SummaryValue::Null, SummaryValue::Number)));
        if let Some(m) = &self.manoeuvre {
            for (k, v) in m.summary() {
                match s.iter_mut().find(|(key, _)| *key == k) {
                    Some(slot) => slot.1 = v,
                    None => s.push((k, v)),
                }
            }
        }
        s
    }
}
