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
//! The tug's own failures (engine, brake, line, girting) are alarms because they endanger the tug
//! and need action at once; the tanker's failures are warnings to the tug master: they are the
//! situation the escort is there for.

use crate::view::{Alert, AlertLevel, ConsoleView};

/// Towline tension at which the warning starts [% MBL].
pub const TOWLINE_WARNING_PCT_MBL: f64 = 80.0;
/// Towline tension at which the alarm starts [% MBL].
pub const TOWLINE_ALARM_PCT_MBL: f64 = 95.0;

/// Derives the standard alerts from a view, most urgent first (stable within a level).
pub fn derive_alerts(view: &ConsoleView) -> Vec<Alert> {
    let mut alerts = Vec::new();
    let line = &view.towline;
    if line.broken {
        alerts.push(Alert::new(AlertLevel::Alarm, "TOWLINE PARTED"));
    } else {
        let text = format!("TOWLINE {:.0} % MBL", line.pct_mbl);
        if line.pct_mbl >= TOWLINE_ALARM_PCT_MBL {
            alerts.push(Alert::new(AlertLevel::Alarm, text));
        } else if line.pct_mbl >= TOWLINE_WARNING_PCT_MBL {
            alerts.push(Alert::new(AlertLevel::Warning, text));
        } else if line.tension_t > line.swl_t {
            alerts.push(Alert::new(AlertLevel::Caution, format!("{text} — ABOVE SWL")));
        }
    }

    let heel = view.tug.heel_deg.abs();
    let heel_text = format!("HEEL {heel:.0}° — GIRTING RISK");
    if heel > view.tug.heel_limit_deg {
        alerts.push(Alert::new(AlertLevel::Alarm, heel_text));
    } else if heel > view.tug.deck_edge_deg {
        alerts.push(Alert::new(AlertLevel::Warning, heel_text));
    }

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
    // Stable sort: most urgent first, the order above within a level.
    alerts.sort_by_key(|a| std::cmp::Reverse(a.level));
    alerts
}

/// The most urgent level among `alerts`, `None` when there are none.
pub fn highest_level(alerts: &[Alert]) -> Option<AlertLevel> {
    alerts.iter().map(|a| a.level).max()
}
