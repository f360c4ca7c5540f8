//! A representative console view (an indirect escort after the tanker's propulsion loss), for
//! tests, screenshots and the trainer before its first physics snapshot. The numbers are
//! plausible for a KVLCC2-size tanker escorted by a 32 m ASD tug on 80 m of 80 mm HMPE; they are
//! not a model result.

use crate::alerts::derive_alerts;
use crate::input::PadMode;
use crate::view::{
    ConsoleView, DriveView, LeadView, LogKind, LogLine, MapView, PadStatus, ShipForcesView, ShipView, TREND_WINDOW_S, TowlineView,
    TrendSample, Trends, TugAttitudeView, WinchView,
};

/// A drive from `[actual, commanded]` azimuth, propeller and engine speeds and the load.
fn drive(name: &str, [az, az_cmd]: [f64; 2], [rpm, rpm_cmd]: [f64; 2], [eng, eng_cmd]: [f64; 2], load: f64) -> DriveView {
    DriveView {
        name: name.to_string(),
        azimuth_deg: az,
        azimuth_cmd_deg: az_cmd,
        prop_rpm: rpm,
        prop_rpm_cmd: rpm_cmd,
        prop_rpm_max: 230.0,
        engine_rpm: eng,
        engine_rpm_cmd: eng_cmd,
        engine_rpm_rated: 1800.0,
        engine_load_pct: load,
        throttle_cmd: (eng_cmd - 700.0) / 1100.0,
        clutched: true,
        engine_running: true,
    }
}

impl ConsoleView {
    /// The sample view.
    pub fn sample() -> ConsoleView {
        let now = 742.5;
        let heading: f64 = 5.0;
        let h = heading.to_radians();
        let ship_len = 320.0;
        let stern = [-0.5 * ship_len * h.cos(), -0.5 * ship_len * h.sin()];
        let line_bearing = (heading + 180.0 + 31.5).to_radians();
        let line_len = 80.0;
        let tug_bow = [stern[0] + line_len * line_bearing.cos(), stern[1] + line_len * line_bearing.sin()];
        let tug_heading: f64 = 325.0;
        let th = tug_heading.to_radians();
        let tug_mid = [tug_bow[0] - 16.0 * th.cos(), tug_bow[1] - 16.0 * th.sin()];

        let speed_m_s = 6.1 * 0.514_444;
        let mut ship_track = Vec::new();
        let mut tug_track = Vec::new();
        let mut trends = Trends::default();
        let mut t = now - TREND_WINDOW_S;
        while t <= now + 1e-9 {
            let back = now - t;
            // A gentle swing to starboard: the course was a few degrees to port a few minutes ago.
            let c = (heading - back * 0.02).to_radians();
            let d = back * speed_m_s;
            let p = [-d * c.cos(), -d * c.sin()];
            ship_track.push(p);
            tug_track.push([p[0] + tug_mid[0] + (back * 0.05).sin() * 6.0, p[1] + tug_mid[1] - back * 0.08]);
            let ramp = (1.0 - back / TREND_WINDOW_S).clamp(0.0, 1.0);
            let wiggle = (t * 0.21).sin() * 6.0 + (t * 0.057).sin() * 4.0;
            let tension = 118.0 + 58.0 * ramp + wiggle * ramp.sqrt();
            trends.push(
                TrendSample {
                    t_s: t,
                    tension_t: tension,
                    // Positive to starboard: the sample tug pulls the stern to port.
                    steering_t: -(52.0 + 40.0 * ramp + wiggle * 0.5).abs(),
                    braking_t: 96.0 + 54.0 * ramp + wiggle * 0.8,
                    engine_rpm: [1480.0 + 170.0 * ramp + wiggle, 1520.0 + 160.0 * ramp - wiggle],
                    engine_load_pct: [72.0 + 16.0 * ramp, 76.0 + 16.0 * ramp],
                },
                TREND_WINDOW_S,
            );
            t += 1.0;
        }

        let mut view = ConsoleView {
            sim_time_s: now,
            time_scale: 1.0,
            paused: false,
            running_slow: None,
            tanker_name: "tanker".to_string(),
            tug_name: "tug".to_string(),
            line_name: "towline".to_string(),
            units: [
                drive("PORT", [35.0, 48.0], [196.0, 205.0], [1650.0, 1700.0], 88.0),
                drive("STBD", [-62.0, -62.0], [205.0, 205.0], [1690.0, 1700.0], 92.0),
            ],
            winch: WinchView {
                line_out_m: line_len,
                mode: "BRAKE".to_string(),
                brake_on: true,
                brake_failed: false,
                line_speed_m_s: 0.0,
                line_speed_max_m_s: 1.0,
                parted: false,
            },
            towline: TowlineView { tension_t: 176.0, swl_t: 165.0, mbl_t: 412.0, pct_mbl: 176.0 / 412.0 * 100.0, broken: false },
            ship: ShipView {
                speed_kn: 6.1,
                heading_deg: heading,
                rate_of_turn_deg_min: 1.2,
                rudder_deg: 10.0,
                rudder_cmd_deg: 10.0,
                rudder_max_deg: 35.0,
                propulsion: "LOST".to_string(),
                propulsion_ok: false,
                steering_ok: true,
            },
            tug: TugAttitudeView {
                drift_deg: 40.0,
                heel_deg: 9.5,
                deck_edge_deg: 12.2,
                heel_limit_deg: 15.0,
                speed_kn: 6.2,
                heading_deg: tug_heading,
            },
            forces: ShipForcesView { steering_t: -92.0, braking_t: 150.0, bollard_pull_t: 176.0 },
            map: MapView {
                ship_track,
                tug_track,
                ship_pose: ([0.0, 0.0], heading),
                tug_pose: (tug_mid, tug_heading),
                ship_length_m: ship_len,
                ship_beam_m: 58.0,
                tug_length_m: 32.0,
                tug_beam_m: 12.8,
                line: Some((stern, tug_bow)),
                north_up: true,
                other_tugs: Vec::new(),
                ghost: None,
            },
            alerts: Vec::new(),
            trends,
            pad: PadStatus { connected: true, seen: true, mode: PadMode::ThrustVector, name: "Xbox Wireless Controller".to_string() },
            lead: LeadView {
                line_off_stern_deg: Some(31.5),
                line_vertical_at_tug_deg: Some(12.0),
                clearance_m: None,
                closing_speed_m_s: None,
            },
            events: vec![
                LogLine::new(0.0, LogKind::Info, "Scenario: escort stand-by, KVLCC2 at 10 kn"),
                LogLine::new(412.0, LogKind::Command, "towline: winch hold on the brake"),
                LogLine::new(560.0, LogKind::Fault, "FAULT tanker propulsion lost (Locked)"),
                LogLine::new(601.5, LogKind::Command, "tug: port drive azimuth 48° (from 20°)"),
            ],
            pending: Vec::new(),
            exercise: None,
            tugs: vec!["tug".to_string()],
            orders: Vec::new(),
            capability: None,
            other_tugs: Vec::new(),
            environment: Default::default(),
        };
        view.alerts = derive_alerts(&view);
        view
    }
}
