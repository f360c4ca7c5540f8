//! The debrief: a recorded run (headless or trainer) on one timeline, in the trainer's window.
//!
//! `tugsim debrief RUN_DIR` (and the end-of-exercise screen, and F6 "rewind" during an
//! exercise) shows the run at a cursor: the 3D scene with every camera, the instruments, the
//! trends and the event log as they were at that moment; a scrubber with play, pause and speed
//! ×1 to ×60; markers for faults, alarms, contacts, triggers and criterion breaches that jump
//! there when clicked; and the exercise's criteria with each breach. "Take control here"
//! branches the run at the cursor ([`crate::branch`], trainee commands dropped, triggers
//! re-armed) and continues live from there as a new attempt in its own run folder.
//!
//! * [`timeline`]: the run at any step (keyframes of the world, journal replayed from the nearest).
//! * [`markers`]: the markers.
//! * [`bench`]: scrubbing and assessment times for `tugsim bench`.

pub mod bench;
pub mod markers;
pub mod timeline;

use std::path::{Path, PathBuf};

pub use timeline::Timeline;

/// The folder of a branch taken from `parent` at `t_s`: `<parent>-from-<t>s`, then `-2`, `-3`, …
/// if it exists.
pub fn branch_dir(parent: &Path, t_s: f64) -> PathBuf {
    let name = parent.file_name().map_or_else(|| "run".to_string(), |s| s.to_string_lossy().to_string());
    let base = parent.with_file_name(format!("{name}-from-{:.0}s", t_s.max(0.0)));
    let mut dir = base.clone();
    let mut n = 1;
    while dir.exists() {
        n += 1;
        dir = base.with_file_name(format!("{}-{n}", base.file_name().map_or_else(String::new, |s| s.to_string_lossy().to_string())));
    }
    dir
}
