//! From a physics [`Snapshot`] to the console's [`ConsoleView`], in sailor's units, plus the
//! history the UI keeps itself (tracks for the mini-map and the 3D view, trend graphs) in
//! bounded buffers.
//!
//! Conversions: speeds m/s → kn, forces N → t (tonnes-force), angles rad → ° (azimuth and rudder
//! −180…180, headings 0…360), rates rad/s → °/min, positions NED `[x, y]` → `[north, east]`.

use std::collections::VecDeque;

use tugsim_sim::tanker::ShaftState;
use tugsim_sim::towline::winch::WinchMode;
use tugsim_sim::units::{m_s_to_kn, n_to_tonnes};
use tugsim_ui::input::wrap_deg;
use tugsim_ui::view::{
    DriveView, EnvironmentView, MapTug, MapView, PadStatus, ShipForcesView, ShipView, TREND_WINDOW_S, TowlineView, TrendSample, Trends,
    TugAttitudeView, TugPanelView, WinchView,
};
use tugsim_ui::{Alert, AlertLevel, ConsoleView, LeadView, LogLine, PendingView, derive_alerts};

use super::snapshot::{LineSnap, Snapshot, TugSnap, UnitSnap, VesselSnap};

/// Track points kept per vessel.
pub const TRACK_POINTS: usize = 1800;
/// Sim time between track points [s].
pub const TRACK_INTERVAL_S: f64 = 2.0;
/// Sim time between trend samples [s].
pub const TREND_INTERVAL_S: f64 = 0.5;

/// A bounded track of plan positions `[north, east]` [m].
#[derive(Clone, Debug, Default)]
pub struct Track {
    points: VecDeque<[f64; 2]>,
    last_t: Option<f64>,
}

impl Track {
    /// Adds the position at sim time `t` if a track interval has passed; drops the oldest point
    /// beyond [`TRACK_POINTS`].
    pub fn sample(&mut self, t: f64, p: [f64; 2]) {
        if self.last_t.is_some_and(|l| t - l < TRACK_INTERVAL_S) {
            return;
        }
        if self.points.len() >= TRACK_POINTS {
            self.points.pop_front();
        }
        self.points.push_back(p);
        self.last_t = Some(t);
    }

    /// The points, oldest first.
    pub fn points(&self) -> impl Iterator<Item = &[f64; 2]> {
        self.points.iter()
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True without points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// What the UI remembers between snapshots.
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Ship track.
    pub ship: Track,
    /// Tug track.
    pub tug: Track,
    /// Trend graphs.
    pub trends: Trends,
    last_trend_t: Option<f64>,
    attempt: Option<u32>,
    last_t: f64,
    /// The vessel the tug track follows (the trainee's tug: a new one starts a new track).
    tug_vessel: Option<usize>,
}

impl History {
    /// Takes in a snapshot: clears everything after a reset (new attempt, or time went back),
    /// then samples tracks and trends. Returns true when the history was cleared (the levers
    /// should be synchronised again).
    pub fn observe(&mut self, s: &Snapshot) -> bool {
        let restarted = self.attempt != Some(s.attempt) || s.time_s < self.last_t;
        if restarted {
            *self = Self { attempt: Some(s.attempt), ..Self::default() };
        }
        self.last_t = s.time_s;
        if let Some(v) = s.tanker_vessel() {
            self.ship.sample(s.time_s, [v.eta[0], v.eta[1]]);
        }
        let tug_vessel = s.tug.as_ref().map(|t| t.vessel);
        if tug_vessel != self.tug_vessel {
            self.tug = Track::default();
            self.tug_vessel = tug_vessel;
        }
        if let Some(v) = s.tug_vessel() {
            self.tug.sample(s.time_s, [v.eta[0], v.eta[1]]);
        }
        if !self.last_trend_t.is_some_and(|l| s.time_s - l < TREND_INTERVAL_S) {
            self.trends.push(trend_sample(s), TREND_WINDOW_S);
            self.last_trend_t = Some(s.time_s);
        }
        restarted
    }
}

fn trend_sample(s: &Snapshot) -> TrendSample {
    let mut t = TrendSample { t_s: s.time_s, ..TrendSample::default() };
    if let Some(l) = &s.line {
        t.tension_t = if l.broken { 0.0 } else { n_to_tonnes(l.tension_max_n) };
        t.steering_t = n_to_tonnes(l.steering_n);
        t.braking_t = n_to_tonnes(l.braking_n);
    }
    if let Some(tug) = &s.tug {
        for (k, u) in tug.units.iter().take(2).enumerate() {
            t.engine_rpm[k] = u.engine_rpm;
            t.engine_load_pct[k] = u.engine_load_pct;
        }
    }
    t
}

/// Heading in 0…360 [°].
pub fn heading_deg(psi_rad: f64) -> f64 {
    psi_rad.to_degrees().rem_euclid(360.0)
}

fn speed_kn(v: &VesselSnap) -> f64 {
    m_s_to_kn(v.nu[0].hypot(v.nu[1]))
}

fn drive_view(name: &str, u: Option<&UnitSnap>) -> DriveView {
    let Some(u) = u else {
        return DriveView {
            name: name.to_string(),
            azimuth_deg: 0.0,
            azimuth_cmd_deg: 0.0,
            prop_rpm: 0.0,
            prop_rpm_cmd: 0.0,
            prop_rpm_max: 1.0,
            engine_rpm: 0.0,
            engine_rpm_cmd: 0.0,
            engine_rpm_rated: 1.0,
            engine_load_pct: 0.0,
            throttle_cmd: 0.0,
            clutched: false,
            engine_running: false,
        };
    };
    DriveView {
        name: name.to_string(),
        azimuth_deg: wrap_deg(u.azimuth_rad.to_degrees()),
        azimuth_cmd_deg: wrap_deg(u.azimuth_cmd_rad.to_degrees()),
        prop_rpm: u.prop_rpm.max(0.0),
        prop_rpm_cmd: u.prop_rpm_cmd,
        prop_rpm_max: u.prop_rpm_max.max(1.0),
        engine_rpm: u.engine_rpm.max(0.0),
        engine_rpm_cmd: u.engine_rpm_cmd,
        engine_rpm_rated: u.engine_rpm_rated.max(1.0),
        engine_load_pct: u.engine_load_pct.max(0.0),
        throttle_cmd: u.throttle,
        clutched: u.clutched,
        engine_running: u.engine_running,
    }
}

fn winch_mode_text(mode: WinchMode) -> &'static str {
    match mode {
        WinchMode::Brake => "BRAKE",
        WinchMode::PayOut => "PAY OUT",
        WinchMode::HeaveIn => "HEAVE IN",
        WinchMode::Render => "RENDER",
        WinchMode::Released => "RELEASED",
    }
}

/// The ship's propulsion in words and whether it is available.
pub fn propulsion_text(shaft: ShaftState, rpm: f64) -> (String, bool) {
    match shaft {
        ShaftState::Driven => (format!("RUNNING {rpm:.0} rpm"), true),
        ShaftState::SpinningDown { .. } if rpm.abs() >= 0.5 => (format!("LOST {rpm:.0} rpm"), false),
        ShaftState::SpinningDown { .. } => ("LOST".to_string(), false),
        ShaftState::Windmilling => (format!("WINDMILLING {rpm:.0} rpm"), false),
    }
}

/// The console view of a snapshot. `extra_events` are the UI's own log lines (merged by time);
/// `north_up` is the mini-map's default orientation.
pub fn console_view(s: &Snapshot, history: &History, pad: PadStatus, extra_events: &[LogLine]) -> ConsoleView {
    let tug_v = s.tug_vessel();
    let ship_v = s.tanker_vessel();
    let units = s.tug.as_ref().map(|t| t.units.as_slice()).unwrap_or_default();
    let towline = s.line.as_ref().map(towline_view).unwrap_or_default();
    let broken = towline.broken;
    let winch = s.line.as_ref().and_then(|l| l.winch.as_ref());
    let ship = match (&s.tanker, ship_v) {
        (Some(t), Some(v)) => {
            let (propulsion, propulsion_ok) = propulsion_text(t.shaft, t.prop_rpm);
            ShipView {
                speed_kn: speed_kn(v),
                heading_deg: heading_deg(v.eta[5]),
                rate_of_turn_deg_min: v.nu[5].to_degrees() * 60.0,
                rudder_deg: t.rudder_rad.to_degrees(),
                rudder_cmd_deg: t.rudder_cmd_rad.to_degrees(),
                rudder_max_deg: t.rudder_max_rad.to_degrees().max(1.0),
                propulsion,
                propulsion_ok,
                steering_ok: !t.rudder_jammed,
            }
        }
        _ => ShipView {
            speed_kn: 0.0,
            heading_deg: 0.0,
            rate_of_turn_deg_min: 0.0,
            rudder_deg: 0.0,
            rudder_cmd_deg: 0.0,
            rudder_max_deg: 35.0,
            propulsion: "NO SHIP".to_string(),
            propulsion_ok: true,
            steering_ok: true,
        },
    };
    let tug = match (tug_v, &s.tug) {
        (Some(v), Some(t)) => TugAttitudeView {
            drift_deg: if v.nu[0].hypot(v.nu[1]) > 0.05 { (-v.nu[1]).atan2(v.nu[0]).to_degrees() } else { 0.0 },
            heel_deg: v.eta[3].to_degrees(),
            deck_edge_deg: t.deck_edge_rad.to_degrees(),
            heel_limit_deg: t.heel_limit_rad.to_degrees(),
            speed_kn: speed_kn(v),
            heading_deg: heading_deg(v.eta[5]),
        },
        _ => TugAttitudeView { drift_deg: 0.0, heel_deg: 0.0, deck_edge_deg: 12.0, heel_limit_deg: 15.0, speed_kn: 0.0, heading_deg: 0.0 },
    };
    let forces = s.line.as_ref().map_or(ShipForcesView { steering_t: 0.0, braking_t: 0.0, bollard_pull_t: 0.0 }, |l| {
        let f = l.force_a_ned_n;
        ShipForcesView {
            steering_t: n_to_tonnes(l.steering_n),
            braking_t: n_to_tonnes(l.braking_n),
            bollard_pull_t: n_to_tonnes((f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt()),
        }
    });
    let pose = |v: Option<&VesselSnap>| v.map_or(([0.0, 0.0], 0.0), |v| ([v.eta[0], v.eta[1]], heading_deg(v.eta[5])));
    let dims = |v: Option<&VesselSnap>| v.map_or((0.0, 0.0), |v| (v.dims_m[0], v.dims_m[1]));
    let (ship_length_m, ship_beam_m) = dims(ship_v);
    let (tug_length_m, tug_beam_m) = dims(tug_v);
    let line = s
        .line
        .as_ref()
        .filter(|l| !l.broken && !l.shape_ned_m.is_empty())
        .map(|l| ([l.a_ned_m[0], l.a_ned_m[1]], [l.b_ned_m[0], l.b_ned_m[1]]));
    let map = MapView {
        ship_track: history.ship.points().copied().collect(),
        tug_track: history.tug.points().copied().collect(),
        ship_pose: pose(ship_v),
        tug_pose: pose(tug_v),
        ship_length_m,
        ship_beam_m,
        tug_length_m,
        tug_beam_m,
        line,
        north_up: true,
        other_tugs: others(s).map(|(t, v)| map_tug(s, t, v)).collect(),
        ghost: s.ghost.map(|g| ([g[0], g[1]], heading_deg(g[2]))),
    };
    let mut events: Vec<LogLine> = s.events.iter().chain(extra_events).cloned().collect();
    events.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let pending = s.pending.iter().map(|p| PendingView { id: p.id, t_s: p.time_s, text: p.text.clone() }).collect();
    let mut view = ConsoleView {
        sim_time_s: s.time_s,
        time_scale: s.pacing.time_scale,
        paused: s.paused,
        running_slow: if s.paused || s.finished { None } else { s.pacing.running_slow() },
        tanker_name: ship_v.map(|v| v.name.clone()).unwrap_or_default(),
        tug_name: tug_v.map(|v| v.name.clone()).unwrap_or_default(),
        line_name: s.line.as_ref().map(|l| l.name.clone()).unwrap_or_default(),
        units: [drive_view("PORT", units.first()), drive_view("STBD", units.get(1))],
        winch: WinchView {
            line_out_m: winch.map_or(0.0, |w| w.line_out_m),
            mode: winch.map_or("NO WINCH", |w| winch_mode_text(w.mode)).to_string(),
            brake_on: winch.is_some_and(|w| w.brake_on),
            brake_failed: winch.is_some_and(|w| w.brake_failed),
            line_speed_m_s: winch.map_or(0.0, |w| w.speed_m_s),
            line_speed_max_m_s: winch.map_or(1.0, |w| w.max_speed_m_s.max(0.1)),
            parted: broken,
        },
        towline,
        ship,
        tug,
        forces,
        map,
        alerts: Vec::new(),
        trends: history.trends.clone(),
        pad,
        lead: lead_view(s),
        events,
        pending,
        exercise: s.exercise.clone(),
        tugs: s.tugs.clone(),
        orders: s.orders.clone(),
        capability: s.capability.clone(),
        other_tugs: others(s).map(|(t, v)| tug_panel(s, t, v)).collect(),
        environment: environment_view(&s.environment),
    };
    view.alerts = alerts(&view, s);
    view
}

/// Wind and current in knots and degrees (a current below 0.05 kn is none).
fn environment_view(e: &super::snapshot::EnvironmentSnap) -> EnvironmentView {
    let c = e.current_ned;
    let drift = m_s_to_kn(c[0].hypot(c[1]));
    EnvironmentView {
        true_wind: e.wind.map(|(v, from)| (m_s_to_kn(v), heading_deg(from))),
        wind_now_kn: m_s_to_kn(e.wind_now_m_s),
        apparent_wind: e.apparent_wind.map(|(v, a)| (m_s_to_kn(v), a.to_degrees())),
        current: (drift >= 0.05).then(|| (drift, heading_deg(c[1].atan2(c[0])))),
        tug_speed_through_water_kn: m_s_to_kn(e.tug_through_water_m_s),
        waves: e.waves.map(|(hs, tp, from)| (hs, tp, from.rem_euclid(360.0))),
    }
}

/// The tugs other than the trainee's, with their vessel entries.
fn others(s: &Snapshot) -> impl Iterator<Item = (&TugSnap, &VesselSnap)> {
    let trainee = s.tug.as_ref().map(|t| t.vessel);
    s.fleet.iter().filter(move |t| Some(t.vessel) != trainee).filter_map(|t| Some((t, s.vessels.get(t.vessel)?)))
}

/// The towline view of a line snapshot (tension at its larger end).
fn towline_view(l: &LineSnap) -> TowlineView {
    let (tension_t, mbl_t) = (n_to_tonnes(l.tension_max_n), n_to_tonnes(l.mbl_n));
    TowlineView {
        tension_t: if l.broken { 0.0 } else { tension_t },
        swl_t: n_to_tonnes(l.swl_n),
        mbl_t,
        pct_mbl: if mbl_t > 0.0 && !l.broken { 100.0 * tension_t / mbl_t } else { 0.0 },
        broken: l.broken,
    }
}

/// Another tug on the plan, with its line while fast.
fn map_tug(s: &Snapshot, t: &TugSnap, v: &VesselSnap) -> MapTug {
    let line = t
        .line
        .and_then(|k| s.lines.get(k))
        .filter(|l| !l.broken && !l.shape_ned_m.is_empty())
        .map(|l| ([l.a_ned_m[0], l.a_ned_m[1]], [l.b_ned_m[0], l.b_ned_m[1]]));
    MapTug { pose: ([v.eta[0], v.eta[1]], heading_deg(v.eta[5])), length_m: v.dims_m[0], beam_m: v.dims_m[1], line }
}

/// Another tug's console panel.
fn tug_panel(s: &Snapshot, t: &TugSnap, v: &VesselSnap) -> TugPanelView {
    TugPanelView {
        name: v.name.clone(),
        ai: t.ai,
        order: t.order_text.clone(),
        towline: t.line.and_then(|k| s.lines.get(k)).map(towline_view).unwrap_or_default(),
        heel_deg: v.eta[3].to_degrees(),
        deck_edge_deg: t.deck_edge_rad.to_degrees(),
        heel_limit_deg: t.heel_limit_rad.to_degrees(),
        speed_kn: speed_kn(v),
        drives: t.units.iter().map(|u| (u.azimuth_rad.to_degrees(), u.prop_rpm, u.engine_running)).collect(),
        capsized: t.capsized_at_s.is_some(),
        contact: t.clearance_m.is_some_and(|c| c < 0.0),
    }
}

/// Angle of a line off the stern [°] from its bearing relative to the ship's heading [rad]:
/// 0 = straight astern, positive when it leads to starboard of the stern.
pub fn off_stern_deg(bearing_rad: f64) -> f64 {
    let b = bearing_rad.to_degrees();
    let off = 180.0 - b.abs();
    if b >= 0.0 { off } else { -off }
}

/// The line's lead (while it is fast) and the hull proximity (when the world reports it).
fn lead_view(s: &Snapshot) -> LeadView {
    let line = s.line.as_ref().filter(|l| !l.broken);
    LeadView {
        line_off_stern_deg: line.map(|l| off_stern_deg(l.bearing_from_a_rad)),
        line_vertical_at_tug_deg: line.map(|l| -l.alpha_v_b_rad.to_degrees()),
        clearance_m: s.tug.as_ref().and_then(|t| t.clearance_m),
        closing_speed_m_s: s.tug.as_ref().and_then(|t| t.closing_speed_m_s),
    }
}

/// The standard alerts plus the trainer's own (simulation stopped, exercise complete).
pub fn alerts(view: &ConsoleView, s: &Snapshot) -> Vec<Alert> {
    let mut a = derive_alerts(view);
    let tug = s.tug.as_ref();
    if let Some(t) = tug.and_then(|t| t.capsized_at_s) {
        a.push(Alert::new(AlertLevel::Alarm, format!("TUG CAPSIZED AT {t:.0} s — EXERCISE OVER, F5 RESETS")));
    } else if tug.and_then(|t| t.clearance_m).is_some_and(|c| c < 0.0) {
        a.push(Alert::new(AlertLevel::Alarm, "HULL CONTACT WITH THE SHIP"));
    }
    if s.failure.is_some() {
        a.push(Alert::new(AlertLevel::Alarm, "SIMULATION STOPPED — F5 RESETS"));
    } else if s.finished {
        a.push(Alert::new(AlertLevel::Caution, "EXERCISE COMPLETE — F5 RESETS"));
    }
    a.sort_by_key(|x| std::cmp::Reverse(x.level));
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tracks_are_bounded_and_sampled() {
        let mut t = Track::default();
        for i in 0..(TRACK_POINTS * 3) {
            t.sample(i as f64, [i as f64, 0.0]);
        }
        assert!(t.len() <= TRACK_POINTS);
        // One point every TRACK_INTERVAL_S.
        let pts: Vec<_> = t.points().copied().collect();
        assert!((pts[1][0] - pts[0][0] - TRACK_INTERVAL_S).abs() < 1e-9);
    }

    #[test]
    fn line_angle_off_the_stern() {
        assert!((off_stern_deg(std::f64::consts::PI) - 0.0).abs() < 1e-9, "straight astern");
        assert!((off_stern_deg(155f64.to_radians()) - 25.0).abs() < 1e-9, "to starboard of the stern");
        assert!((off_stern_deg(-155f64.to_radians()) + 25.0).abs() < 1e-9, "to port of the stern");
        assert!((off_stern_deg(90f64.to_radians()) - 90.0).abs() < 1e-9, "abeam to starboard");
    }

    #[test]
    fn propulsion_words() {
        assert_eq!(propulsion_text(ShaftState::Driven, 62.4).0, "RUNNING 62 rpm");
        assert!(!propulsion_text(ShaftState::SpinningDown { from_rps: 1.0 }, 0.0).1);
        assert_eq!(propulsion_text(ShaftState::SpinningDown { from_rps: 1.0 }, 0.0).0, "LOST");
    }

    #[test]
    fn history_clears_on_a_new_attempt() {
        let mut h = History::default();
        let mut s = Snapshot { time_s: 10.0, ..Snapshot::default() };
        assert!(h.observe(&s));
        s.time_s = 20.0;
        assert!(!h.observe(&s));
        s.attempt = 1;
        s.time_s = 0.0;
        assert!(h.observe(&s));
    }
}
