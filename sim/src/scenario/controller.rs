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
use crate::escort::capability::Side;
use crate::escort::controller::EscortControllerParams;
use crate::escort::model_based::{ModelBasedGains, ModelBasedParams};
use crate::escort::order::{OrderMode, TugOrder};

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
    /// Which controller, with its parameters.
    pub kind: ControllerKind,
}

/// The controller of an `[[escort_controller]]` table.
#[derive(Clone, Debug, PartialEq)]
pub enum ControllerKind {
    /// `controller = "baseline"` (the default): the seed paper's manoeuvre's controller.
    Baseline(EscortControllerParams),
    /// `controller = "model_based"`: tracks the escort capability, takes pilot orders.
    ModelBased(ModelBasedParams),
}

/// Reads one `[[escort_controller]]` table.
pub fn read_controller(t: &Table<'_>, vessels: &[VesselSpec], lines: &[TowlineSpec]) -> Option<ControllerSpec> {
    let tug = t.string("tug").map(str::to_string);
    let ship = t.string("ship").map(str::to_string);
    let line = t.string("line").map(str::to_string);
    let enabled = t.bool_or("enabled", false);
    let starboard = t.choice("side", &["port", "starboard"], Some("port"))? == "starboard";
    let kind = match t.choice("controller", &["baseline", "model_based"], Some("baseline"))? {
        "model_based" => ControllerKind::ModelBased(read_model_based(t, if starboard { Side::Starboard } else { Side::Port })?),
        _ => ControllerKind::Baseline(read_baseline(t, if starboard { 1.0 } else { -1.0 })?),
    };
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
    Some(ControllerSpec { tug, ship, line, enabled, kind })
}

/// The model-based controller's order on taking over and its gains (defaults:
/// [`ModelBasedParams::default`]).
fn read_model_based(t: &Table<'_>, side: Side) -> Option<ModelBasedParams> {
    let d = ModelBasedParams::default();
    let mode = OrderMode::parse(t.choice("order", &OrderMode::NAMES, Some("arrest"))?)?;
    let force_t = t.opt_number_or_max("order_force_t", Check::Range(0.0, 1000.0))?;
    let speeds_kn = t.opt_numbers("capability_speeds_kn", Check::Range(0.5, 30.0)).unwrap_or(d.speeds_kn.clone());
    if speeds_kn.is_empty() {
        t.report("capability_speeds_kn", "give at least one ship speed in knots");
    }
    let n = |key: &str, default: f64, check: Check| t.number_or(key, default, check);
    let d = d.gains;
    let gains = ModelBasedGains {
        heel_margin: n("heel_margin", d.heel_margin, Check::Range(0.1, 1.0)),
        tension_margin: n("tension_margin", d.tension_margin, Check::Range(0.1, 1.0)),
        choose_interval_s: n("choose_interval_s", d.choose_interval_s, Check::Range(0.02, 60.0)),
        force_rate_t_s: n("force_rate_t_s", d.force_rate_t_s, Check::Range(0.01, 100.0)),
        walk_azimuth_step_deg: n("walk_azimuth_step_deg", d.walk_azimuth_step_deg, Check::Range(1.0, 180.0)),
        azimuth_rate_deg_s: n("azimuth_rate_deg_s", d.azimuth_rate_deg_s, Check::Range(0.01, 60.0)),
        rpm_rate_1_s: n("rpm_rate_1_s", d.rpm_rate_1_s, Check::Range(0.01, 1000.0)),
        trim_bandwidth_rad_s: n("trim_bandwidth_rad_s", d.trim_bandwidth_rad_s, Check::Range(0.0, 1.0)),
        trim_limit_deg: n("trim_limit_deg", d.trim_limit_deg, Check::Range(0.0, 90.0)),
        k_rate_s: n("k_rate_s", d.k_rate_s, Check::Range(0.0, 100.0)),
        k_heading: n("k_heading", d.k_heading, Check::Range(0.0, 100.0)),
        k_heading_table: n("k_heading_table", d.k_heading_table, Check::Range(0.0, 100.0)),
        k_lever_yaw: n("k_lever_yaw", d.k_lever_yaw, Check::Range(0.0, 100.0)),
        k_force_rpm_t_s: n("k_force_rpm_t_s", d.k_force_rpm_t_s, Check::Range(0.0, 100.0)),
        max_rpm_trim: n("max_rpm_trim", d.max_rpm_trim, Check::Range(0.0, 1000.0)),
        force_filter_s: n("force_filter_s", d.force_filter_s, Check::Range(0.02, 600.0)),
        tension_guard_fraction: n("tension_guard_fraction", d.tension_guard_fraction, Check::Range(0.1, 1.0)),
        heel_guard_fraction: n("heel_guard_fraction", d.heel_guard_fraction, Check::Range(0.1, 1.0)),
        k_ship_heading_t_deg: n("k_ship_heading_t_deg", d.k_ship_heading_t_deg, Check::Range(0.0, 1000.0)),
        ship_heading_td_s: n("ship_heading_td_s", d.ship_heading_td_s, Check::Range(0.0, 1000.0)),
        k_track_deg: n("k_track_deg", d.k_track_deg, Check::Range(0.0, 1000.0)),
        max_hold_steering_t: n("max_hold_steering_t", d.max_hold_steering_t, Check::Range(0.0, 1000.0)),
        steering_band_t: n("steering_band_t", d.steering_band_t, Check::Range(0.0, 1000.0)),
        heading_rate_deg_s: n("heading_rate_deg_s", d.heading_rate_deg_s, Check::Range(0.01, 60.0)),
        direct_lever: n("direct_lever", d.direct_lever, Check::Range(0.0, 1.0)),
        turn_aft_rate_deg_s: n("turn_aft_rate_deg_s", d.turn_aft_rate_deg_s, Check::Range(0.01, 60.0)),
        approach_braking_t: n("approach_braking_t", d.approach_braking_t, Check::Range(0.0, 1000.0)),
        ease_off_speed_kn: n("ease_off_speed_kn", d.ease_off_speed_kn, Check::Range(0.0, 10.0)),
        standby_chord_fraction: n("standby_chord_fraction", d.standby_chord_fraction, Check::Range(0.5, 1.0)),
        standby_min_lever: n("standby_min_lever", d.standby_min_lever, Check::Range(0.0, 1.0)),
        standby_wake_gain: n("standby_wake_gain", d.standby_wake_gain, Check::Range(0.0, 2.0)),
        lever_rate_1_s: n("lever_rate_1_s", d.lever_rate_1_s, Check::Range(0.001, 10.0)),
    };
    Some(ModelBasedParams { order: TugOrder::new(mode, side, force_t), speeds_kn, gains })
}

/// The baseline controller's gains and thresholds.
fn read_baseline(t: &Table<'_>, side: f64) -> Option<EscortControllerParams> {
    let d = EscortControllerParams::default();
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
    Some(params)
}
