//! `[[escort_controller]]` tables: an escort controller driving a tug (models.md §7.2 (b)),
//! with every gain and threshold overridable (defaults: [`EscortControllerParams::default`]).
//!
//! ```toml
//! [[escort_controller]]
//! tug = "tug"
//! ship = "tanker"
//! line = "towline"
//! enabled = false          # switched on by a `set_escort_controller` event (or at start)
//! side = "port"            # the ship's quarter the tug works on
//! heading_deg = 30.0       # attitude target, tug heading relative to the ship
//! ```

use super::VesselSpec;
use super::towline::TowlineSpec;
use crate::config::{Check, Table};
use crate::escort::controller::EscortControllerParams;

/// An escort controller of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSpec {
    /// Tug name.
    pub tug: String,
    /// Ship name.
    pub ship: String,
    /// Towline name.
    pub line: String,
    /// Enabled from the start.
    pub enabled: bool,
    /// Parameters.
    pub params: EscortControllerParams,
}

/// Reads one `[[escort_controller]]` table.
pub fn read_controller(t: &Table<'_>, vessels: &[VesselSpec], lines: &[TowlineSpec]) -> Option<ControllerSpec> {
    let d = EscortControllerParams::default();
    let tug = t.string("tug").map(str::to_string);
    let ship = t.string("ship").map(str::to_string);
    let line = t.string("line").map(str::to_string);
    let enabled = t.bool_or("enabled", false);
    let side = match t.choice("side", &["port", "starboard"], Some("port"))? {
        "starboard" => 1.0,
        _ => -1.0,
    };
    let params = EscortControllerParams {
        side,
        heading_deg: t.number_or("heading_deg", d.heading_deg, Check::Range(0.0, 90.0)),
        bearing_deg: t.number_or("bearing_deg", d.bearing_deg, Check::Range(0.0, 90.0)),
        azimuth_ff_deg: t.number_or("azimuth_ff_deg", d.azimuth_ff_deg, Check::Range(0.0, 180.0)),
        k_heading: t.number_or("k_heading", d.k_heading, Check::NonNegative),
        k_rate_s: t.number_or("k_rate_s", d.k_rate_s, Check::NonNegative),
        k_bearing_1_s: t.number_or("k_bearing_1_s", d.k_bearing_1_s, Check::NonNegative),
        azimuth_range_deg: (
            t.number_or("azimuth_min_deg", d.azimuth_range_deg.0, Check::Range(0.0, 180.0)),
            t.number_or("azimuth_max_deg", d.azimuth_range_deg.1, Check::Range(0.0, 180.0)),
        ),
        full_power_speed_kn: t.number_or("full_power_speed_kn", d.full_power_speed_kn, Check::Positive),
        max_lever: t.number_or("max_lever", d.max_lever, Check::Range(0.0, 1.0)),
        lever_rate_1_s: t.number_or("lever_rate_1_s", d.lever_rate_1_s, Check::Positive),
        low_speed_lever: t.number_or("low_speed_lever", d.low_speed_lever, Check::Range(0.0, 1.0)),
        braking_speed_kn: t.number_or("braking_speed_kn", d.braking_speed_kn, Check::NonNegative),
        tension_limit_fraction: t.number_or("tension_limit_fraction", d.tension_limit_fraction, Check::Range(0.1, 1.5)),
        heel_limit_fraction: t.number_or("heel_limit_fraction", d.heel_limit_fraction, Check::Range(0.1, 1.5)),
        k_ship_heading: t.number_or("k_ship_heading", d.k_ship_heading, Check::Range(0.0, 100.0)),
        ship_heading_td_s: t.number_or("ship_heading_td_s", d.ship_heading_td_s, Check::Range(0.0, 1000.0)),
        ship_heading_min_lever_fraction: t.number_or(
            "ship_heading_min_lever_fraction",
            d.ship_heading_min_lever_fraction,
            Check::Range(0.0, 1.0),
        ),
        braking_transition_s: t.number_or("braking_transition_s", d.braking_transition_s, Check::Range(0.0, 600.0)),
        braking_transition_lever_fraction: t.number_or(
            "braking_transition_lever_fraction",
            d.braking_transition_lever_fraction,
            Check::Range(0.0, 1.0),
        ),
    };
    let (lo, hi) = params.azimuth_range_deg;
    if lo > hi {
        t.report("azimuth_max_deg", format!("the azimuth range is empty: azimuth_min_deg {lo}° is above azimuth_max_deg {hi}°"));
    }
    let (tug, ship, line) = (tug?, ship?, line?);
    for (key, name) in [("tug", &tug), ("ship", &ship)] {
        if !vessels.iter().any(|v| &v.vessel.name == name) {
            t.report(key, format!("no vessel named \"{name}\" in this scenario"));
        }
    }
    if let Some(v) = vessels.iter().find(|v| v.vessel.name == tug)
        && v.vessel.kind() != "tug"
    {
        t.report("tug", format!("{tug} is a {}, not a tug", v.vessel.kind()));
    }
    if !lines.iter().any(|l| l.name == line) {
        t.report("line", format!("no towline named \"{line}\" in this scenario"));
    }
    Some(ControllerSpec { tug, ship, line, enabled, params })
}
