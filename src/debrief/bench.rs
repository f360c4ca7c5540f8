//! `tugsim bench`'s debrief and assessment measurements on a 30-minute exercise attempt (the
//! steering-failure exercise run headless with no trainee input): the assessment recomputed
//! from the run folder (`tugsim assess`'s work: CSV and event log read, every criterion
//! evaluated), the debrief's opening (one replay laying the keyframes), and scrubbing: 200
//! moves of the cursor to seeded random moments, each with the snapshot the window shows.

use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::Timeline;
use crate::trainer::snapshot::Snapshot;

/// The measurements [s].
#[derive(Clone, Copy, Debug)]
pub struct DebriefTimes {
    /// Simulated length of the attempt [s].
    pub run_s: f64,
    /// Assessment from the folder, fastest of five [s].
    pub assess_s: f64,
    /// Opening the timeline [s].
    pub open_s: f64,
    /// Slowest and median scrub [s].
    pub seek_max_s: f64,
    /// Median scrub [s].
    pub seek_p50_s: f64,
}

/// Runs the exercise into a scratch folder and measures.
pub fn debrief_times(assets: &Path) -> Result<DebriefTimes> {
    let file = assets.join("exercises/steering_failure_heading_hold.toml");
    let dir = std::env::temp_dir().join(format!("tugsim-bench-debrief-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = crate::exercise::runner::ExerciseRunOptions { out: Some(dir.clone()), ..Default::default() };
    let result = (|| {
        let (_, out, _) = crate::exercise::runner::run_headless(&file, &opts)?;
        let ex = crate::exercise::runner::load(&file)?;
        let mut assess_s = f64::INFINITY;
        for _ in 0..5 {
            let t0 = Instant::now();
            std::hint::black_box(crate::exercise::runner::assess_folder(&ex, &out)?);
            assess_s = assess_s.min(t0.elapsed().as_secs_f64());
        }
        let t0 = Instant::now();
        let mut timeline = Timeline::open(&out)?;
        let open_s = t0.elapsed().as_secs_f64();
        let mut rng = ChaCha8Rng::seed_from_u64(20_171_217);
        let mut snap = Snapshot::default();
        let mut times = Vec::with_capacity(200);
        for _ in 0..200 {
            let step = rng.next_u64() % (timeline.last_step + 1);
            let t0 = Instant::now();
            timeline.seek(step)?;
            timeline.snapshot(&mut snap);
            times.push(t0.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        Ok(DebriefTimes {
            run_s: timeline.end_s(),
            assess_s,
            open_s,
            seek_max_s: times.last().copied().unwrap_or(0.0),
            seek_p50_s: crate::trainer::bench::percentile(&times, 0.5),
        })
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}
