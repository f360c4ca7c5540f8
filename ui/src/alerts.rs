//! The standard alerts, derived from a [`ConsoleView`].
//!
//! | condition | level | text |
//! |---|---|---|
//! | towline parted | alarm | `TOWLINE PARTED` |
//! | tension ≥ 95 % MBL | alarm | `TOWLINE 96 % MBL` |
//! | tension ≥ 80 % MBL | warning | `TOWLINE 92 % MBL` |
//! | tension above SWL | caution | `TOWLINE 45 % MBL — ABOVE SWL` |
//! | heel beyond the escort heel limit | alarm | `HEEL 16° — GIRTING RISK` |
//! | heel beyond deck-edge immersion | warning | `HEEL 14° — GIRTING RISK` |
//! | tug engine stopped | alarm | `PORT ENGINE LOST`, `STBD ENGINE LOST` |
//! | winch brake failure | alarm | `WINCH BRAKE FAILURE` |
//! | tanker propulsion lost | warning | `TANKER PROPULSION LOST` |
//! | tanker steering failure | warning | `TANKER STEERING FAILURE` |
//! | pad lost after it was connected | warning | `PAD DISCONNECTED — LEVERS HELD` |
//! | physics slower than asked | caution | `RUNNING SLOW ×0.8` |
//!
//! Every other tug of the run (the AI tugs) gets the same line, heel and engine alerts, named
//! (`TUG2 TOWLINE 92 % MBL`, `TUG2 HEEL 14° — GIRTING RISK`, `TUG2 PORT ENGINE LOST`), and
//! alarms `TUG2 CAPSIZED` and `TUG2 HULL CONTACT WITH THE SHIP`.
//!
//! The tug's own failures (engine, brake, line, girting) are alarms because they endanger the tug
//! and need action at once; the tanker's failures are warnings to the tug master: they are the
//! situation the escort is there for.

use crate::view::{Alert, AlertLevel, ConsoleView, TowlineView, TugPanelView};

/// Towline tension at which the warning starts [% MBL].
pub const TOWLINE_WARNING_PCT_MBL: f64 = 80.0;
/// Towline tension at which the alarm starts [% MBL].
pub const TOWLINE_ALARM_PCT_MBL: f64 = 95.0;

/// Derives the standard alerts from a view, most urgent first (stable within a level).
pub fn derive_alerts(view: &ConsoleView) -> Vec<Alert> {
    let mut alerts = Vec::new();
    line_alerts(&mut alerts, "", &view.towline);
    heel_alerts(&mut alerts, "", view.tug.heel_deg, view.tug.deck_edge_deg, view.tug.heel_limit_deg);

    for unit in &view.units {
        if !unit.engine_running {
            alerts.push(Alert::new(AlertLevel::Alarm, format!("{} ENGINE LOST", unit.name)));
        }
    }
    if view.winch.brake_failed {
        alerts.push(Alert::new(AlertLevel::Alarm, "WINCH BRAKE FAILURE"));
    }
    if !view.ship.propulsion_ok {
        alerts.push(Alert::new(AlertLevel::Warning, "TANKER PROPULSION LOST"));
    }
    if !view.ship.steering_ok {
        alerts.push(Alert::new(AlertLevel::Warning, "TANKER STEERING FAILURE"));
    }
    if view.pad.seen && !view.pad.connected {
        alerts.push(Alert::new(AlertLevel::Warning, "PAD DISCONNECTED — LEVERS HELD"));
    }
    if let Some(ratio) = view.running_slow {
        alerts.push(Alert::new(AlertLevel::Caution, format!("RUNNING SLOW ×{ratio:.1}")));
    }
    for t in &view.other_tugs {
        other_tug_alerts(&mut alerts, t);
    }
    // Stable sort: most urgent first, the order above within a level.
    alerts.sort_by_key(|a| std::cmp::Reverse(a.level));
    alerts
}

/// A towline's alerts, each text after `prefix` (empty for the trainee's tug, "TUG2 " for another).
fn line_alerts(alerts: &mut Vec<Alert>, prefix: &str, line: &TowlineView) {
    if line.broken {
        alerts.push(Alert::new(AlertLevel::Alarm, format!("{prefix}TOWLINE PARTED")));
        return;
    }
    let text = format!("{prefix}TOWLINE {:.0} % MBL", line.pct_mbl);
    if line.pct_mbl >= TOWLINE_ALARM_PCT_MBL {
        alerts.push(Alert::new(AlertLevel::Alarm, text));
    } else if line.pct_mbl >= TOWLINE_WARNING_PCT_MBL {
        alerts.push(Alert::new(AlertLevel::Warning, text));
    } else if line.tension_t > line.swl_t {
        alerts.push(Alert::new(AlertLevel::Caution, format!("{text} — ABOVE SWL")));
    }
}

/// A tug's heel alerts [°], each text after `prefix`.
fn heel_alerts(alerts: &mut Vec<Alert>, prefix: &str, heel_deg: f64, deck_edge_deg: f64, heel_limit_deg: f64) {
    let heel = heel_deg.abs();
    let text = format!("{prefix}HEEL {heel:.0}° — GIRTING RISK");
    if heel > heel_limit_deg {
        alerts.push(Alert::new(AlertLevel::Alarm, text));
    } else if heel > deck_edge_deg {
        alerts.push(Alert::new(AlertLevel::Warning, text));
    }
}

/// Another tug's alerts, named: "TUG2 TOWLINE 92 % MBL", "TUG2 CAPSIZED", "TUG2 PORT ENGINE LOST".
/// An AI tug's dangers are the trainee's too: the ship both tugs hold answers to both lines.
fn other_tug_alerts(alerts: &mut Vec<Alert>, t: &TugPanelView) {
    let prefix = format!("{} ", t.name.to_uppercase());
    if t.capsized {
        alerts.push(Alert::new(AlertLevel::Alarm, format!("{prefix}CAPSIZED")));
        return;
    }
    if t.contact {
        alerts.push(Alert::new(AlertLevel::Alarm, format!("{prefix}HULL CONTACT WITH THE SHIP")));
    }
    if t.towline.mbl_t > 0.0 {
        line_alerts(alerts, &prefix, &t.towline);
    }
    heel_alerts(alerts, &prefix, t.heel_deg, t.deck_edge_deg, t.heel_limit_deg);
    for (k, (_, _, running)) in t.drives.iter().enumerate() {
        if !running {
            let unit = ["PORT", "STBD"].get(k).map_or_else(|| format!("UNIT {}", k + 1), |u| u.to_string());
            alerts.push(Alert::new(AlertLevel::Alarm, format!("{prefix}{unit} ENGINE LOST")));
        }
    }
}

/// The most urgent level among `alerts`, `None` when there are none.
pub fn highest_level(alerts: &[Alert]) -> Option<AlertLevel> {
    alerts.iter().map(|a| a.level).max()
}
