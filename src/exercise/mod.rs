//! Exercises: the training loop around a scenario — a brief the candidate reads beforehand,
//! instructor triggers (a fault at a fixed time, at a seeded random time in a window, or when a
//! condition has held), explicit assessment criteria with thresholds and weights, and the
//! assessment of a run from what it recorded (STCW A-I/12: performance criteria explicit and
//! shown to the candidate, automatic scores advisory until validated).
//!
//! * [`file`]: the exercise file and its checks;
//! * [`units`]: channel units and conversions for thresholds;
//! * [`series`]: the recorded rows and events an assessment reads;
//! * [`triggers`]: when triggers fire;
//! * [`criteria`]: each criterion's value, verdict and first breach;
//! * [`assessment`]: `assessment.json`, overrides;
//! * [`driver`]: an exercise riding on a run (headless or in the trainer);
//! * [`runner`]: the headless exercise run and the `exercise` / `assess` commands.

pub mod assessment;
pub mod criteria;
pub mod driver;
pub mod file;
pub mod runner;
pub mod series;
pub mod triggers;
pub mod units;
