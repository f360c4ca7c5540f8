//! Measurements for `--bench-frames N`: frame rate, the physics thread's wake-up jitter and the
//! process's resident memory.

use std::time::Instant;

use super::snapshot::PacingStats;

/// Frames at the start that are not timed (pipeline creation, first uploads).
pub const WARM_UP_FRAMES: u32 = 10;

/// Nearest-rank percentile `q` (0 … 1) of sorted values; 0 for none.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = (q.clamp(0.0, 1.0) * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

/// Resident set size of this process [kB] (`VmRSS` in /proc/self/status; Linux only).
pub fn rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Counts frames and times them.
#[derive(Clone, Debug)]
pub struct FrameBench {
    target: u32,
    frames: u32,
    started: Option<Instant>,
    last: Option<Instant>,
    frame_ms: Vec<f64>,
}

/// What a bench run measured.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchReport {
    /// Frames timed (after the warm-up).
    pub frames: u32,
    /// Frames per second over the timed frames.
    pub fps: f64,
    /// Median frame time [ms].
    pub frame_p50_ms: f64,
    /// 99th-percentile frame time [ms].
    pub frame_p99_ms: f64,
    /// Physics pacing (jitter p50/p99 from the thread's wake-up lateness).
    pub physics: PacingStats,
    /// Resident memory [kB].
    pub rss_kb: Option<u64>,
    /// Size of the 3D view's render target [px] (the view's size × the render scale).
    pub scene_px: (u32, u32),
    /// The drawing quality the frames were drawn at.
    pub quality: BenchQuality,
}

/// The drawing quality of a bench run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchQuality {
    /// The 3D view's render scale at the end of the run.
    pub render_scale: f64,
    /// The scale was chosen automatically.
    pub auto: bool,
    /// Instrument redraws per second (0: every frame).
    pub instruments_hz: f64,
}

impl std::fmt::Display for BenchReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "frames {} (after {} warm-up)", self.frames, WARM_UP_FRAMES)?;
        writeln!(f, "fps {:.1}", self.fps)?;
        writeln!(f, "frame_ms p50 {:.2} p99 {:.2}", self.frame_p50_ms, self.frame_p99_ms)?;
        writeln!(f, "scene_px {}x{}", self.scene_px.0, self.scene_px.1)?;
        let q = &self.quality;
        let rate = if q.instruments_hz > 0.0 { format!("{} Hz", q.instruments_hz) } else { "every frame".to_string() };
        writeln!(f, "render_scale {:.2}{} instruments {rate}", q.render_scale, if q.auto { " (auto)" } else { "" })?;
        writeln!(
            f,
            "physics_jitter_ms p50 {:.3} p99 {:.3} ({} wake-ups, speed ratio {:.2}, {} steps dropped)",
            self.physics.jitter_p50_ms,
            self.physics.jitter_p99_ms,
            self.physics.jitter_samples,
            self.physics.speed_ratio,
            self.physics.dropped_steps
        )?;
        match self.rss_kb {
            Some(k) => write!(f, "rss_mb {:.1}", k as f64 / 1024.0),
            None => write!(f, "rss_mb unknown"),
        }
    }
}

impl FrameBench {
    /// A bench of `target` timed frames.
    pub fn new(target: u32) -> Self {
        Self { target: target.max(1), frames: 0, started: None, last: None, frame_ms: Vec::with_capacity(target as usize) }
    }

    /// Counts a frame; true once the target is reached.
    pub fn frame(&mut self) -> bool {
        let now = Instant::now();
        self.frames += 1;
        if self.frames == WARM_UP_FRAMES {
            self.started = Some(now);
        } else if self.frames > WARM_UP_FRAMES
            && let Some(last) = self.last
        {
            self.frame_ms.push(now.duration_since(last).as_secs_f64() * 1e3);
        }
        self.last = Some(now);
        self.timed() >= self.target
    }

    /// True on the frame the timing starts (the last warm-up frame).
    pub fn timing_started(&self) -> bool {
        self.frames == WARM_UP_FRAMES
    }

    fn timed(&self) -> u32 {
        self.frames.saturating_sub(WARM_UP_FRAMES)
    }

    /// The report so far.
    pub fn report(&self, physics: PacingStats, scene_px: (u32, u32), quality: BenchQuality) -> BenchReport {
        let secs = match (self.started, self.last) {
            (Some(a), Some(b)) => b.duration_since(a).as_secs_f64(),
            _ => 0.0,
        };
        let mut v = self.frame_ms.clone();
        v.sort_by(f64::total_cmp);
        BenchReport {
            frames: self.timed(),
            fps: if secs > 0.0 { f64::from(self.timed()) / secs } else { 0.0 },
            frame_p50_ms: percentile(&v, 0.5),
            frame_p99_ms: percentile(&v, 0.99),
            physics,
            rss_kb: rss_kb(),
            scene_px,
            quality,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_nearest_rank() {
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&v, 0.5), 50.0);
        assert_eq!(percentile(&v, 0.99), 99.0);
        assert_eq!(percentile(&v, 1.0), 100.0);
        assert_eq!(percentile(&[], 0.5), 0.0);
        assert_eq!(percentile(&[3.0], 0.0), 3.0);
    }

    #[test]
    fn bench_counts_after_warm_up() {
        let mut b = FrameBench::new(3);
        let mut done = false;
        let mut started = 0;
        for _ in 0..(WARM_UP_FRAMES + 3) {
            done = b.frame();
            started += usize::from(b.timing_started());
        }
        assert_eq!(started, 1);
        assert!(done);
        let quality = BenchQuality { render_scale: 1.0, auto: false, instruments_hz: 0.0 };
        assert_eq!(b.report(PacingStats::default(), (1, 1), quality).frames, 3);
    }
}
