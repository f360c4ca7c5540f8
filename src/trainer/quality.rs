//! The trainer's drawing quality: the 3D view's render scale (fixed, or lowered automatically
//! while frames are slow) and the instruments' redraw rate.
//!
//! # Render scale
//!
//! The 3D view is drawn into its own target of `scale ×` the view's size in pixels and enlarged
//! (bilinear) into the window, so its cost falls with the square of the scale. Lines, lights and
//! markers keep a minimum width in the target's pixels, so they look a little bolder when the
//! scale is below 1.
//!
//! `auto` starts at full scale on a GPU and at the lowest level on a software rasteriser (an
//! adapter of type CPU: there the steady state is the lowest level at 1280×720, and starting
//! from full scale would spend the first seconds in slow frames). Each [`AutoScale::WINDOW`] frames it compares the median frame
//! time with the budget of [`TARGET_FPS`], and the 90th percentile with [`SLOW_FRAME_MS`] (the
//! frames that also redraw the instruments are the slow ones, a third to a half of them), and
//! steps through [`AutoScale::LEVELS`]: one step down when either exceeds its limit (two when
//! it exceeds it by half again), one step up
//! when both have stayed below [`AutoScale::RAISE_FRACTION`] of theirs for
//! [`AutoScale::RAISE_WINDOWS`] windows in a row (the hysteresis keeps a frame rate near the
//! budget from flickering between two scales). The window after a change is not judged: it
//! still holds frames of the old size.
//!
//! # Instruments
//!
//! The instruments change visibly a few times a second (a needle, a digit, a trend's new point),
//! while the 3D view moves every frame. [`InstrumentClock`] says on which frames the instrument
//! layer is redrawn: at most `instruments_hz` times a second, every frame when the rate is 0 or
//! above the frame rate. Any input (a click, a key) redraws them at once.

/// Frame rate the automatic render scale keeps to.
pub const TARGET_FPS: f64 = 30.0;
/// Longest frame the automatic scale accepts at its 90th percentile [ms].
pub const SLOW_FRAME_MS: f64 = 45.0;
/// Lowest render scale accepted (on the command line, and by the automatic scale).
pub const MIN_RENDER_SCALE: f64 = 0.25;
/// Default instrument redraw rate [Hz].
pub const DEFAULT_INSTRUMENTS_HZ: f64 = 15.0;

/// How the 3D view's render scale is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum RenderScale {
    /// Full scale while frames keep to the budget, lowered in steps while they do not.
    #[default]
    Auto,
    /// This fraction of the view's size (MIN_RENDER_SCALE … 1).
    Fixed(f64),
}

impl std::str::FromStr for RenderScale {
    type Err = String;

    /// `auto`, or a number in [0.25, 1] (a percentage with `%`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        if t.eq_ignore_ascii_case("auto") {
            return Ok(Self::Auto);
        }
        let (number, factor) = match t.strip_suffix('%') {
            Some(p) => (p.trim(), 0.01),
            None => (t, 1.0),
        };
        let v: f64 =
            number.parse().map_err(|_| format!("expected `auto` or a scale in [{MIN_RENDER_SCALE}, 1] (e.g. 0.5 or 50%), got `{s}`"))?;
        let v = v * factor;
        if !(MIN_RENDER_SCALE..=1.0).contains(&v) {
            return Err(format!("render scale must be in [{MIN_RENDER_SCALE}, 1] (or `auto`), got `{s}`"));
        }
        Ok(Self::Fixed(v))
    }
}

/// Parses `--instruments-hz`: a rate in [0, 240] Hz, 0 = every frame.
pub fn parse_instruments_hz(s: &str) -> Result<f64, String> {
    let v: f64 = s.trim().parse().map_err(|_| format!("expected a rate in Hz (0 = every frame), got `{s}`"))?;
    if !(0.0..=240.0).contains(&v) {
        return Err(format!("instrument rate must be in [0, 240] Hz (0 = every frame), got `{s}`"));
    }
    Ok(v)
}

/// The trainer's drawing quality.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quality {
    /// The 3D view's render scale.
    pub render_scale: RenderScale,
    /// Instrument redraws per second (0: every frame).
    pub instruments_hz: f64,
}

impl Default for Quality {
    fn default() -> Self {
        Self { render_scale: RenderScale::Auto, instruments_hz: DEFAULT_INSTRUMENTS_HZ }
    }
}

impl Quality {
    /// Everything every frame at full scale (the tests' default: each frame shows the latest
    /// state).
    pub const FULL: Quality = Quality { render_scale: RenderScale::Fixed(1.0), instruments_hz: 0.0 };
}

/// The automatic render scale (module docs).
#[derive(Clone, Debug)]
pub struct AutoScale {
    level: usize,
    window: Vec<f64>,
    /// The next window holds frames drawn at the previous scale: not judged.
    settling: bool,
    fast_windows: u32,
}

impl Default for AutoScale {
    fn default() -> Self {
        Self { level: 0, window: Vec::with_capacity(Self::WINDOW), settling: false, fast_windows: 0 }
    }
}

impl AutoScale {
    /// Starting at the lowest level (a software rasteriser), else at full scale.
    pub fn starting_low(low: bool) -> Self {
        Self { level: if low { Self::LEVELS.len() - 1 } else { 0 }, ..Self::default() }
    }

    /// The scales it steps through.
    pub const LEVELS: [f64; 5] = [1.0, 0.85, 0.7, 0.6, 0.5];
    /// Frames per judgement.
    pub const WINDOW: usize = 20;
    /// A window is fast when its median is below this fraction of the budget.
    pub const RAISE_FRACTION: f64 = 0.6;
    /// Fast windows in a row before the scale goes up a step.
    pub const RAISE_WINDOWS: u32 = 3;

    /// The current scale.
    pub fn scale(&self) -> f64 {
        Self::LEVELS[self.level]
    }

    /// True when the scale is below full (the trainer says so in its top bar).
    pub fn lowered(&self) -> bool {
        self.level > 0
    }

    /// Counts a frame that took `frame_ms`; returns the new scale when it changes.
    pub fn frame(&mut self, frame_ms: f64) -> Option<f64> {
        if !frame_ms.is_finite() || frame_ms < 0.0 {
            return None;
        }
        self.window.push(frame_ms);
        if self.window.len() < Self::WINDOW {
            return None;
        }
        self.window.sort_by(f64::total_cmp);
        let median = self.window[Self::WINDOW / 2];
        let p90 = self.window[Self::WINDOW * 9 / 10 - 1];
        self.window.clear();
        if std::mem::take(&mut self.settling) {
            return None;
        }
        let budget = 1000.0 / TARGET_FPS;
        let before = self.level;
        if median > budget || p90 > SLOW_FRAME_MS {
            self.fast_windows = 0;
            // far too slow (half as slow again as allowed): two steps at once
            let steps = if median > 1.5 * budget || p90 > 1.5 * SLOW_FRAME_MS { 2 } else { 1 };
            self.level = (self.level + steps).min(Self::LEVELS.len() - 1);
        } else if median < Self::RAISE_FRACTION * budget && p90 < Self::RAISE_FRACTION * SLOW_FRAME_MS && self.level > 0 {
            self.fast_windows += 1;
            if self.fast_windows >= Self::RAISE_WINDOWS {
                self.fast_windows = 0;
                self.level -= 1;
            }
        } else {
            self.fast_windows = 0;
        }
        (self.level != before).then(|| {
            self.settling = true;
            self.scale()
        })
    }
}

/// The top bar's note while the automatic scale has lowered the 3D view (`choice` is the top
/// bar's render-scale choice, `None` automatic); none otherwise.
pub fn quality_note(choice: Option<f64>, auto: &AutoScale) -> Option<String> {
    (choice.is_none() && auto.lowered()).then(|| format!("3D AT {:.0} % — LOWERED FOR FRAME RATE", auto.scale() * 100.0))
}

/// Which frames redraw the instruments (module docs).
#[derive(Clone, Debug, Default)]
pub struct InstrumentClock {
    last_s: Option<f64>,
    redraws: u64,
}

impl InstrumentClock {
    /// True when the frame at `now_s` (seconds, any monotonic origin) redraws the instruments at
    /// `hz` (0: every frame); `input` forces a redraw.
    pub fn due(&mut self, now_s: f64, hz: f64, input: bool) -> bool {
        let due = match self.last_s {
            None => true,
            Some(_) if input || hz <= 0.0 => true,
            Some(last) => now_s - last >= 1.0 / hz - 1e-4,
        };
        if due {
            self.last_s = Some(now_s);
            self.redraws += 1;
        }
        due
    }

    /// Redraws so far.
    pub fn redraws(&self) -> u64 {
        self.redraws
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn render_scale_parses_auto_numbers_and_percentages() {
        assert_eq!("auto".parse::<RenderScale>(), Ok(RenderScale::Auto));
        assert_eq!("0.5".parse::<RenderScale>(), Ok(RenderScale::Fixed(0.5)));
        assert_eq!("75%".parse::<RenderScale>(), Ok(RenderScale::Fixed(0.75)));
        assert_eq!("1".parse::<RenderScale>(), Ok(RenderScale::Fixed(1.0)));
        for bad in ["0.1", "1.5", "fast", "", "NaN"] {
            let e = bad.parse::<RenderScale>().unwrap_err();
            assert!(e.contains(bad) && e.contains("0.25"), "{e}");
        }
        assert_eq!(parse_instruments_hz("15"), Ok(15.0));
        assert_eq!(parse_instruments_hz("0"), Ok(0.0));
        assert!(parse_instruments_hz("-1").unwrap_err().contains("[0, 240]"));
        assert!(parse_instruments_hz("x").is_err());
    }

    fn run(auto: &mut AutoScale, frame_ms: f64, frames: usize) -> Vec<f64> {
        (0..frames).filter_map(|_| auto.frame(frame_ms)).collect()
    }

    #[test]
    fn slow_frames_lower_the_scale_step_by_step_to_its_floor() {
        let mut auto = AutoScale::default();
        assert_eq!(auto.scale(), 1.0);
        // 40 ms frames: one step every other window (the window after a change settles)
        let changes = run(&mut auto, 40.0, AutoScale::WINDOW * 20);
        assert_eq!(changes, AutoScale::LEVELS[1..].to_vec());
        assert_eq!(auto.scale(), 0.5);
        // far too slow: two steps at a time
        let mut fast = AutoScale::default();
        assert_eq!(run(&mut fast, 60.0, AutoScale::WINDOW * 20), vec![0.7, 0.5]);
        assert_eq!(auto.scale(), 0.5);
        assert!(auto.lowered());
    }

    #[test]
    fn fast_frames_raise_it_back_only_after_several_windows() {
        let mut auto = AutoScale::default();
        run(&mut auto, 60.0, AutoScale::WINDOW * 20);
        // one fast window is not enough
        assert!(run(&mut auto, 5.0, AutoScale::WINDOW).is_empty());
        let changes = run(&mut auto, 5.0, AutoScale::WINDOW * 40);
        let mut up = AutoScale::LEVELS[..4].to_vec();
        up.reverse();
        assert_eq!(changes, up);
        assert!(!auto.lowered());
    }

    #[test]
    fn a_low_start_is_raised_by_fast_frames_and_held_by_slow_ones() {
        let mut low = AutoScale::starting_low(true);
        assert_eq!(low.scale(), 0.5);
        assert!(low.lowered());
        assert!(run(&mut low, 40.0, AutoScale::WINDOW * 10).is_empty(), "the floor holds");
        let changes = run(&mut low, 5.0, AutoScale::WINDOW * 40);
        assert_eq!(changes.last(), Some(&1.0));
        assert_eq!(AutoScale::starting_low(false).scale(), 1.0);
    }

    #[test]
    fn a_frame_rate_between_the_thresholds_holds_the_scale() {
        let mut auto = AutoScale::default();
        run(&mut auto, 40.0, AutoScale::WINDOW * 2);
        let held = auto.scale();
        assert!(held < 1.0);
        // 25 ms: inside the budget (33 ms), above the raise threshold (20 ms)
        assert!(run(&mut auto, 25.0, AutoScale::WINDOW * 50).is_empty());
        assert_eq!(auto.scale(), held);
    }

    #[test]
    fn slow_instrument_frames_lower_the_scale_too() {
        // median 20 ms (inside the budget) but every third frame 50 ms: the 90th percentile
        let mut auto = AutoScale::default();
        let changes: Vec<f64> = (0..AutoScale::WINDOW * 2).filter_map(|i| auto.frame(if i % 3 == 0 { 50.0 } else { 20.0 })).collect();
        assert_eq!(changes, vec![0.85]);
    }

    #[test]
    fn a_median_ignores_single_slow_frames() {
        let mut auto = AutoScale::default();
        let mut changes = Vec::new();
        for i in 0..AutoScale::WINDOW * 10 {
            let ms = if i % 10 == 0 { 200.0 } else { 25.0 };
            changes.extend(auto.frame(ms));
        }
        assert!(changes.is_empty(), "{changes:?}");
        assert_eq!(auto.frame(f64::NAN), None);
    }

    #[test]
    fn the_note_shows_only_an_automatic_lowering() {
        let mut auto = AutoScale::default();
        assert_eq!(quality_note(None, &auto), None);
        run(&mut auto, 40.0, AutoScale::WINDOW);
        assert_eq!(quality_note(None, &auto).as_deref(), Some("3D AT 85 % — LOWERED FOR FRAME RATE"));
        // a scale chosen by hand is not a lowering
        assert_eq!(quality_note(Some(0.5), &auto), None);
    }

    #[test]
    fn instruments_redraw_at_their_rate_and_on_input() {
        let mut clock = InstrumentClock::default();
        // 60 fps for 2 s at 15 Hz: the first frame, then every 4th frame
        let frames: Vec<bool> = (0..120).map(|i| clock.due(f64::from(i) / 60.0, 15.0, false)).collect();
        assert_eq!(clock.redraws(), 30);
        assert!(frames[0] && !frames[1] && !frames[2] && !frames[3] && frames[4]);
        // input redraws at once
        assert!(clock.due(2.001, 15.0, true));
        // 0 Hz: every frame
        let mut every = InstrumentClock::default();
        assert!((0..10).all(|i| every.due(f64::from(i) / 60.0, 0.0, false)));
    }
}
