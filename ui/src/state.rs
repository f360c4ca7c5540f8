//! Console state that lives between frames: palette, overlays, mini-map orientation and the
//! instructor station's inputs.

use tugsim_sim::tanker::ShaftFailureMode;

use crate::input::{Mapping, UiAction};
use crate::palette::{Palette, PaletteKind};
use crate::view::LogKind;

/// Which event-log lines the instructor station shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LogFilter {
    /// Faults, restores and model events (line parted, brake slipping, …).
    FaultsAndAlarms,
    /// Commands (levers, winch, …) only.
    Commands,
    /// Everything.
    #[default]
    All,
}

impl LogFilter {
    /// All filters, in selector order.
    pub const ALL: [LogFilter; 3] = [LogFilter::FaultsAndAlarms, LogFilter::Commands, LogFilter::All];

    /// Selector text (and accessibility label).
    pub fn label(self) -> &'static str {
        match self {
            LogFilter::FaultsAndAlarms => "Faults & alarms",
            LogFilter::Commands => "Commands",
            LogFilter::All => "All",
        }
    }

    /// Whether a line of this kind is shown.
    pub fn shows(self, kind: LogKind) -> bool {
        match self {
            LogFilter::FaultsAndAlarms => kind == LogKind::Fault,
            LogFilter::Commands => kind == LogKind::Command,
            LogFilter::All => true,
        }
    }
}

/// The instructor station's inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct InstructorState {
    /// Trigger at a set sim time instead of now.
    pub at_time: bool,
    /// The set sim time [s].
    pub at_time_s: f64,
    /// What the tanker's shaft does after a propulsion failure.
    pub propulsion_mode: ShaftFailureMode,
    /// Which event-log lines are shown.
    pub log_filter: LogFilter,
    /// The ship's bridge: the helm order to give [deg, + starboard].
    pub helm_deg: f64,
    /// The ship's bridge: the autopilot heading to set [deg].
    pub autopilot_heading_deg: f64,
    /// Pilot's orders: the tug addressed (index into the view's tugs).
    pub order_tug: usize,
    /// The tug to hand the trainee (index into the view's tugs).
    pub trainee_pick: usize,
    /// Pilot's orders: the mode (index into `OrderMode::NAMES`).
    pub order_mode: usize,
    /// Pilot's orders: the starboard quarter (else port).
    pub order_starboard: bool,
    /// Pilot's orders: the force [t].
    pub order_force_t: f64,
    /// Pilot's orders: as much as the tug can give.
    pub order_max: bool,
    /// Environment: the wind to set [kn].
    pub wind_kn: f64,
    /// Environment: where the wind comes from [deg].
    pub wind_from_deg: f64,
    /// Environment: the current to set [kn].
    pub current_kn: f64,
    /// Environment: the current's set, where it flows to [deg].
    pub current_towards_deg: f64,
    /// Environment: the sea to set: Hs [m], Tp [s], where it comes from [deg].
    pub waves: (f64, f64, f64),
}

impl Default for InstructorState {
    fn default() -> Self {
        Self {
            at_time: false,
            at_time_s: 60.0,
            propulsion_mode: ShaftFailureMode::Locked,
            log_filter: LogFilter::All,
            helm_deg: 0.0,
            autopilot_heading_deg: 0.0,
            order_tug: 0,
            trainee_pick: 0,
            order_mode: 1,
            order_starboard: false,
            order_force_t: 40.0,
            order_max: false,
            wind_kn: 20.0,
            wind_from_deg: 45.0,
            current_kn: 1.0,
            current_towards_deg: 90.0,
            waves: (2.0, 8.0, 0.0),
        }
    }
}

/// Console state.
#[derive(Clone, Debug, PartialEq)]
pub struct UiState {
    /// Palette in use.
    pub palette: PaletteKind,
    /// Help overlay shown.
    pub show_help: bool,
    /// Instructor station shown.
    pub show_instructor: bool,
    /// Mini-map north-up (true) or ship's-head-up.
    pub map_north_up: bool,
    /// Instructor inputs.
    pub instructor: InstructorState,
    /// The input mapping (the help overlay lists it).
    pub mapping: Mapping,
    /// The window is cleared to the palette's background before the console is drawn (the
    /// trainer's clear colour), so the panels do not paint it again: on a software rasteriser a
    /// filled panel costs as much per pixel as any other drawing, a clear next to nothing.
    pub background_cleared: bool,
    /// The 3D view's render scale chosen in the top bar's 3D menu: `None` automatic (full
    /// scale, lowered while frames are slow), else the fraction of the view's size.
    pub render_scale: Option<f64>,
    /// The trainer's note when it has lowered its quality automatically (shown in the top bar).
    pub quality_note: Option<String>,
}

impl Default for UiState {
    fn default() -> Self {
        Self {
            palette: PaletteKind::Night,
            show_help: false,
            show_instructor: false,
            map_north_up: true,
            instructor: InstructorState::default(),
            mapping: Mapping::default(),
            background_cleared: false,
            render_scale: None,
            quality_note: None,
        }
    }
}

impl UiState {
    /// The palette's colours.
    pub fn pal(&self) -> Palette {
        Palette::of(self.palette)
    }

    /// Applies a console action (help, instructor, palette, map orientation). Returns `false` for
    /// the actions the trainer handles (camera, pause, time scale, reset, pad mode).
    pub fn apply(&mut self, action: UiAction) -> bool {
        match action {
            UiAction::ToggleHelp => self.show_help = !self.show_help,
            UiAction::ToggleInstructor => self.show_instructor = !self.show_instructor,
            UiAction::CyclePalette => self.palette = self.palette.next(),
            UiAction::ToggleMapOrientation => self.map_north_up = !self.map_north_up,
            UiAction::CycleCamera
            | UiAction::TogglePause
            | UiAction::TimeScaleUp
            | UiAction::TimeScaleDown
            | UiAction::Reset
            | UiAction::Rewind
            | UiAction::SwitchPadMode(_) => return false,
        }
        true
    }
}
