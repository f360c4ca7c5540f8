//! What the instruments show: plain data in sailor's units, filled by the trainer from the latest
//! physics snapshot once per frame.
//!
//! Nothing here knows about the model: the trainer converts SI to the units named in the field
//! names (kn, t = tonnes-force, m, °, rpm, °/min) and fills these structs; the instruments only
//! read them. Angles follow the model's conventions: azimuth 0° = thrust ahead, +90° = thrust to
//! starboard; heel, drift, rudder and rate of turn positive to starboard; headings true, 0…360°.
//! Plan positions are `[north, east]` in metres in the earth frame.

use crate::input::PadMode;

/// One azimuth stern drive with its engine (index 0 = port, 1 = starboard).
#[derive(Clone, Debug, PartialEq)]
pub struct DriveView {
    /// Short name shown on the dial, e.g. "PORT" or "STBD".
    pub name: String,
    /// Actual azimuth [°], direction of the thrust on the hull, −180…180, 0 = ahead, +90 = to starboard.
    pub azimuth_deg: f64,
    /// Commanded azimuth [°], same convention.
    pub azimuth_cmd_deg: f64,
    /// Actual propeller speed [rpm] (≥ 0).
    pub prop_rpm: f64,
    /// Propeller speed the engine order leads to [rpm].
    pub prop_rpm_cmd: f64,
    /// Propeller speed at rated engine speed [rpm]: the full scale of the thrust bar.
    pub prop_rpm_max: f64,
    /// Actual engine speed [rpm].
    pub engine_rpm: f64,
    /// Engine speed set-point from the throttle lever [rpm].
    pub engine_rpm_cmd: f64,
    /// Rated engine speed [rpm]: the full scale of the engine gauge.
    pub engine_rpm_rated: f64,
    /// Engine load [% of rated power].
    pub engine_load_pct: f64,
    /// Throttle lever set-point in the model, 0…1 (idle … rated); used to start the levers from.
    pub throttle_cmd: f64,
    /// Clutch engaged.
    pub clutched: bool,
    /// Engine running (false after an engine loss).
    pub engine_running: bool,
}

/// The towing winch.
#[derive(Clone, Debug, PartialEq)]
pub struct WinchView {
    /// Deployed line length [m].
    pub line_out_m: f64,
    /// Mode in words, upper case: "BRAKE", "PAY OUT", "HEAVE IN", "RENDER", "RELEASED".
    pub mode: String,
    /// Brake applied.
    pub brake_on: bool,
    /// Brake failure active (the brake slips).
    pub brake_failed: bool,
    /// Line speed [m/s], positive paying out.
    pub line_speed_m_s: f64,
    /// Full scale of the line-speed indicator [m/s].
    pub line_speed_max_m_s: f64,
    /// The towline has parted: nothing is on the drum's end, the panel shows "LINE PARTED"
    /// instead of live readings.
    pub parted: bool,
}

/// The towline's load against its limits.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TowlineView {
    /// Tension at the tug's winch [t].
    pub tension_t: f64,
    /// Safe working load [t].
    pub swl_t: f64,
    /// Minimum breaking load [t].
    pub mbl_t: f64,
    /// Tension as a percentage of MBL [%].
    pub pct_mbl: f64,
    /// The line has parted.
    pub broken: bool,
}

/// The escorted ship.
#[derive(Clone, Debug, PartialEq)]
pub struct ShipView {
    /// Speed through the water [kn].
    pub speed_kn: f64,
    /// Heading [°], 0…360.
    pub heading_deg: f64,
    /// Rate of turn [°/min], positive to starboard.
    pub rate_of_turn_deg_min: f64,
    /// Actual rudder angle [°], positive to starboard.
    pub rudder_deg: f64,
    /// Ordered rudder angle [°].
    pub rudder_cmd_deg: f64,
    /// Rudder angle at hard over [°]: the full scale of the rudder indicator.
    pub rudder_max_deg: f64,
    /// Propulsion state in words: "RUNNING 85 rpm", "LOST", "WINDMILLING 12 rpm".
    pub propulsion: String,
    /// Propulsion available (false after a propulsion failure).
    pub propulsion_ok: bool,
    /// Steering available (false after a steering failure: the rudder is jammed).
    pub steering_ok: bool,
}

/// The tug's attitude.
#[derive(Clone, Debug, PartialEq)]
pub struct TugAttitudeView {
    /// Drift angle [°]: angle of the velocity through the water to the tug's centreline, positive
    /// when the water comes from starboard (the tug moves to port of its heading).
    pub drift_deg: f64,
    /// Heel [°], positive to starboard.
    pub heel_deg: f64,
    /// Heel at which the deck edge immerses [°].
    pub deck_edge_deg: f64,
    /// Operating heel limit for escort work, girting risk beyond [°].
    pub heel_limit_deg: f64,
    /// Speed through the water [kn].
    pub speed_kn: f64,
    /// Heading [°], 0…360.
    pub heading_deg: f64,
}

/// The forces of the line on the ship, in ship axes.
#[derive(Clone, Debug, PartialEq)]
pub struct ShipForcesView {
    /// Transverse force on the ship at the tow point [t], positive to starboard.
    pub steering_t: f64,
    /// Longitudinal force on the ship [t], positive astern (opposing headway).
    pub braking_t: f64,
    /// Magnitude of the line's pull on the ship [t].
    pub bollard_pull_t: f64,
}

/// A pose in the plan view: position `[north, east]` [m] and heading [°].
pub type Pose = ([f64; 2], f64);

/// Plan view for the mini-map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapView {
    /// Recent ship positions `[north, east]` [m], oldest first.
    pub ship_track: Vec<[f64; 2]>,
    /// Recent tug positions `[north, east]` [m], oldest first.
    pub tug_track: Vec<[f64; 2]>,
    /// Ship midship position and heading.
    pub ship_pose: Pose,
    /// Tug midship position and heading.
    pub tug_pose: Pose,
    /// Ship length [m].
    pub ship_length_m: f64,
    /// Ship beam [m].
    pub ship_beam_m: f64,
    /// Tug length [m].
    pub tug_length_m: f64,
    /// Tug beam [m].
    pub tug_beam_m: f64,
    /// Towline end points `[north, east]` [m] (ship end, tug end); `None` when no line is fast.
    pub line: Option<([f64; 2], [f64; 2])>,
    /// Default orientation: north up (true) or ship's head up (false). The console's own
    /// [`crate::UiState::map_north_up`] takes precedence there.
    pub north_up: bool,
    /// The other tugs (AI tugs), with their lines' end points while fast.
    pub other_tugs: Vec<MapTug>,
    /// Where the trainee's tug would lie at the equilibrium that delivers its order (the ghost).
    pub ghost: Option<Pose>,
}

/// Another tug on the plan.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapTug {
    /// Midship position and heading.
    pub pose: Pose,
    /// Length [m].
    pub length_m: f64,
    /// Beam [m].
    pub beam_m: f64,
    /// Its towline's end points (ship end, tug end) while fast.
    pub line: Option<([f64; 2], [f64; 2])>,
}

/// Another tug of the run (an AI tug, or one left with its levers as they were) as its console
/// panel shows it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TugPanelView {
    /// The tug's name.
    pub name: String,
    /// Its escort controller drives it.
    pub ai: bool,
    /// The pilot's order in force, if any.
    pub order: Option<String>,
    /// Its towline: tension, SWL, MBL, parted (a zero line when none is made fast).
    pub towline: TowlineView,
    /// Heel [°] (+ to starboard), the deck-edge immersion and the escort heel limit [°].
    pub heel_deg: f64,
    /// Heel at which the deck edge immerses [°].
    pub deck_edge_deg: f64,
    /// Escort heel limit [°].
    pub heel_limit_deg: f64,
    /// Speed over the ground [kn].
    pub speed_kn: f64,
    /// Each drive: (azimuth [°], propeller speed [rpm], engine running), port first.
    pub drives: Vec<(f64, f64, bool)>,
    /// Capsized.
    pub capsized: bool,
    /// Its hull touches the ship's.
    pub contact: bool,
}

/// Recent history as `[sim time s, value]` pairs, oldest first, for the trend graphs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trends {
    /// Towline tension [t].
    pub tension_t: Vec<[f64; 2]>,
    /// Steering force on the ship [t].
    pub steering_t: Vec<[f64; 2]>,
    /// Braking force on the ship [t].
    pub braking_t: Vec<[f64; 2]>,
    /// Engine speed per unit [rpm].
    pub engine_rpm: [Vec<[f64; 2]>; 2],
    /// Engine load per unit [%].
    pub engine_load_pct: [Vec<[f64; 2]>; 2],
}

/// One sample of every trended signal, for [`Trends::push`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrendSample {
    /// Sim time [s].
    pub t_s: f64,
    /// Towline tension [t].
    pub tension_t: f64,
    /// Steering force [t].
    pub steering_t: f64,
    /// Braking force [t].
    pub braking_t: f64,
    /// Engine speed per unit [rpm].
    pub engine_rpm: [f64; 2],
    /// Engine load per unit [%].
    pub engine_load_pct: [f64; 2],
}

/// Default length of the trend history [s].
pub const TREND_WINDOW_S: f64 = 180.0;

impl Trends {
    /// Appends a sample and drops points older than `window_s` before it. A sample that goes back
    /// in time (a reset) clears the history first.
    pub fn push(&mut self, s: TrendSample, window_s: f64) {
        if self.tension_t.last().is_some_and(|p| p[0] > s.t_s) {
            *self = Self::default();
        }
        let cut = s.t_s - window_s;
        let mut series: Vec<(&mut Vec<[f64; 2]>, f64)> =
            vec![(&mut self.tension_t, s.tension_t), (&mut self.steering_t, s.steering_t), (&mut self.braking_t, s.braking_t)];
        let [rpm0, rpm1] = &mut self.engine_rpm;
        let [load0, load1] = &mut self.engine_load_pct;
        series.push((rpm0, s.engine_rpm[0]));
        series.push((rpm1, s.engine_rpm[1]));
        series.push((load0, s.engine_load_pct[0]));
        series.push((load1, s.engine_load_pct[1]));
        for (v, value) in series {
            v.push([s.t_s, value]);
            let old = v.iter().take_while(|p| p[0] < cut).count();
            // Drop in chunks so that a long history is not shifted on every frame.
            if old > 0 && (old >= 64 || old * 8 >= v.len()) {
                v.drain(..old);
            }
        }
    }
}

/// The gamepad as the console shows it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PadStatus {
    /// A pad is connected now.
    pub connected: bool,
    /// A pad has been connected at some time in this session (a disconnect then raises an alert).
    pub seen: bool,
    /// Current pad mode.
    pub mode: PadMode,
    /// Pad name, empty when unknown.
    pub name: String,
}

/// Alert level, in increasing order of urgency (OpenBridge: caution, warning, alarm).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AlertLevel {
    /// Needs awareness: a limit is being approached.
    Caution,
    /// Needs attention soon: a limit is exceeded or a system is degraded.
    Warning,
    /// Needs action now: danger to vessel, line or crew.
    Alarm,
}

/// One alert, in words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Alert {
    /// Urgency.
    pub level: AlertLevel,
    /// What is wrong, upper case, with its number and unit, e.g. "TOWLINE 92 % MBL".
    pub text: String,
}

impl Alert {
    /// A new alert.
    pub fn new(level: AlertLevel, text: impl Into<String>) -> Self {
        Self { level, text: text.into() }
    }
}

/// What an event-log line is about, for the instructor's filter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LogKind {
    /// A fault triggered or restored, or a model event (line parted, brake slipping, a command
    /// refused, the simulation stopped).
    Fault,
    /// A command: levers (one line per lever movement, once it settles), winch, clutch, ….
    Command,
    /// The trainer's own notes (reset, outputs, pad mode, input mapping).
    #[default]
    Info,
}

/// One event-log line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LogLine {
    /// Sim time [s] (for a lever movement, when it last moved).
    pub t_s: f64,
    /// What it is about.
    pub kind: LogKind,
    /// The text, in full.
    pub text: String,
}

impl LogLine {
    /// A new line.
    pub fn new(t_s: f64, kind: LogKind, text: impl Into<String>) -> Self {
        Self { t_s, kind, text: text.into() }
    }
}

/// A command scheduled for a later sim time and not yet applied (the instructor can cancel it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PendingView {
    /// Handle for cancelling it.
    pub id: u64,
    /// Sim time it applies at [s].
    pub t_s: f64,
    /// What it is, in words.
    pub text: String,
}

/// The towline's lead and the tug's distance from the ship's hull, as a tug master reads them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LeadView {
    /// Horizontal angle of the line off the ship's stern [°], positive when the line leads to
    /// starboard of the stern (the tug is on the ship's starboard quarter); `None` without a line.
    pub line_off_stern_deg: Option<f64>,
    /// Vertical angle of the line at the tug [°], positive when the line rises from the tug
    /// towards the ship's tow point.
    pub line_vertical_at_tug_deg: Option<f64>,
    /// Clearance between the tug's and the ship's hulls [m], when known.
    pub clearance_m: Option<f64>,
    /// Closing speed of the hulls [m/s], positive when closing, when known.
    pub closing_speed_m_s: Option<f64>,
}

/// Everything the console shows in one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ConsoleView {
    /// Sim time [s].
    pub sim_time_s: f64,
    /// Requested time scale (1 = real time).
    pub time_scale: f64,
    /// The simulation is paused.
    pub paused: bool,
    /// Achieved speed ratio when the physics cannot keep up with the requested time scale.
    pub running_slow: Option<f32>,
    /// Name of the escorted ship in the scenario (for instructor commands).
    pub tanker_name: String,
    /// Name of the tug in the scenario (for lever and instructor commands).
    pub tug_name: String,
    /// Name of the towline in the scenario (for winch and instructor commands).
    pub line_name: String,
    /// Drives: port, starboard.
    pub units: [DriveView; 2],
    /// The winch.
    pub winch: WinchView,
    /// The towline.
    pub towline: TowlineView,
    /// The escorted ship.
    pub ship: ShipView,
    /// The tug's attitude.
    pub tug: TugAttitudeView,
    /// Line forces on the ship.
    pub forces: ShipForcesView,
    /// Mini-map data.
    pub map: MapView,
    /// Active alerts (usually [`crate::alerts::derive_alerts`] plus the trainer's own).
    pub alerts: Vec<Alert>,
    /// Trend histories.
    pub trends: Trends,
    /// Gamepad status.
    pub pad: PadStatus,
    /// The line's lead and the hull clearance.
    pub lead: LeadView,
    /// Event log, oldest first.
    pub events: Vec<LogLine>,
    /// Commands scheduled for a later sim time, soonest first.
    pub pending: Vec<PendingView>,
    /// The exercise being run, if any (brief, live criteria, verdict).
    pub exercise: Option<crate::exercise::ExerciseView>,
    /// Every tug of the run (the instructor addresses orders to them).
    pub tugs: Vec<String>,
    /// The pilot's orders in force, one per tug that has been given one.
    pub orders: Vec<OrderView>,
    /// The trainee's tug's escort envelope at the present speed (none until it is computed).
    pub capability: Option<CapabilityView>,
    /// The other tugs' panels (AI tugs), in scenario order.
    pub other_tugs: Vec<TugPanelView>,
    /// Wind and current (calm: both `None`).
    pub environment: EnvironmentView,
}

/// The wind and the current as a tug master reads them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnvironmentView {
    /// True wind at 10 m: (mean speed [kn], the direction it comes from [°, 0…360]).
    pub true_wind: Option<(f64, f64)>,
    /// The wind speed now, gusts included [kn].
    pub wind_now_kn: f64,
    /// Apparent wind over the trainee's tug: (speed [kn], angle it comes from off the bow [°],
    /// + from starboard).
    pub apparent_wind: Option<(f64, f64)>,
    /// Current: (drift, its speed [kn]; set, the direction it flows towards [°, 0…360]).
    pub current: Option<(f64, f64)>,
    /// The trainee's tug's speed through the water [kn] (its log) beside its speed over the
    /// ground (the attitude card's).
    pub tug_speed_through_water_kn: f64,
    /// The sea: (Hs [m], Tp [s], the direction it comes from [°, 0…360]).
    pub waves: Option<(f64, f64, f64)>,
}

/// The escort envelope at the ship's present speed: every equilibrium of the tug's capability
/// (steering against braking force on the ship), the usable ones and the unstable ones marked,
/// with the tug's present operating point and its margins.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CapabilityView {
    /// The grid speed whose capability is drawn [kn].
    pub grid_speed_kn: f64,
    /// The equilibria.
    pub dots: Vec<EnvelopeDot>,
    /// The line's present force on the ship: (steering + to starboard, braking) [t].
    pub operating: (f64, f64),
    /// Heel limit minus the present heel [deg].
    pub heel_margin_deg: f64,
    /// SWL minus the present tension [t].
    pub line_margin_t: f64,
}

/// One equilibrium of the envelope.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvelopeDot {
    /// Steering force [t] (+ to starboard).
    pub steering_t: f64,
    /// Braking force [t].
    pub braking_t: f64,
    /// Stable and inside the heel and line margins.
    pub usable: bool,
    /// Dynamically unstable.
    pub unstable: bool,
}

/// A pilot's order to a tug as the console shows it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OrderView {
    /// The tug.
    pub tug: String,
    /// The order as the pilot said it.
    pub text: String,
    /// The set-point the escort controller would choose for it, in words (a hint for the trainee).
    pub hint: Option<String>,
    /// An AI tug carries it out (its escort controller drives it).
    pub ai: bool,
}
