//! Scripted commands in scenario files: a flat table per `[[event]]` (`type = "set_rudder"`,
//! `vessel = "tanker"`, `deg = 10`), read with diagnostics, and checked against the scenario's
//! vessels and towlines.

use super::VesselSpec;
use crate::command::{Command, Fault, WinchAction};
use crate::config::{Check, Table};
use crate::tanker::ShaftFailureMode;

/// Reads a command written as a flat table: `type = "set_rudder"`, `vessel = "tanker"`, `deg = 10`.
/// Faults: `type = "fail"` (or `"restore"`), `fault = "tanker_propulsion"`, `vessel = ...`.
pub fn read_command(t: &Table<'_>) -> Option<Command> {
    const TYPES: &[&str] = &[
        "set_rudder",
        "set_propeller_rpm",
        "set_engine_order",
        "set_azimuth",
        "set_throttle",
        "set_clutch",
        "winch",
        "set_escort_controller",
        "set_trainee_tug",
        "set_waves",
        "tug_order",
        "set_current",
        "set_wind",
        "set_autopilot",
        "fail",
        "restore",
    ];
    let kind = t.choice("type", TYPES, None)?;
    let vessel = |t: &Table<'_>| t.string("vessel").map(str::to_string);
    let unit = |t: &Table<'_>| t.number("unit", Check::Range(0.0, 7.0)).map(|u| u as usize);
    Some(match kind {
        "set_rudder" => Command::SetRudder { vessel: vessel(t)?, deg: t.number("deg", Check::Range(-90.0, 90.0))? },
        "set_propeller_rpm" => Command::SetPropellerRpm { vessel: vessel(t)?, rpm: t.number("rpm", Check::Range(-3000.0, 3000.0))? },
        "set_engine_order" => Command::SetEngineOrder { vessel: vessel(t)?, order: t.number("order", Check::Range(-1.0, 1.0))? },
        "set_azimuth" => Command::SetAzimuth { vessel: vessel(t)?, unit: unit(t)?, deg: t.number("deg", Check::Range(-720.0, 720.0))? },
        "set_throttle" => Command::SetThrottle { vessel: vessel(t)?, unit: unit(t)?, frac: t.number("frac", Check::Range(0.0, 1.0))? },
        "set_clutch" => Command::SetClutch { vessel: vessel(t)?, unit: unit(t)?, engaged: t.bool_or("engaged", true) },
        "set_escort_controller" => Command::SetEscortController { vessel: vessel(t)?, enabled: t.bool_or("enabled", true) },
        "set_trainee_tug" => Command::SetTraineeTug { vessel: vessel(t)? },
        "set_wind" => Command::SetWind {
            speed_kn: t.number("speed_kn", Check::Range(0.0, 150.0))?,
            from_deg: t.number("from_deg", Check::Range(-360.0, 360.0))?,
        },
        "set_waves" => {
            let seed = t.number_or("seed", 1.0, Check::Range(0.0, 9_007_199_254_740_991.0));
            if seed.fract() != 0.0 {
                t.report("seed", "expected a whole number ≥ 0 (the sea's random phases)");
                return None;
            }
            Command::SetWaves {
                hs_m: t.number("hs_m", Check::Range(0.0, 20.0))?,
                tp_s: t.number("tp_s", Check::Range(1.0, 30.0))?,
                from_deg: t.number_or("from_deg", 0.0, Check::Range(-360.0, 360.0)),
                spectrum: t.choice("spectrum", &crate::waves::SpectrumKind::NAMES, Some("jonswap"))?.to_string(),
                gamma: t.opt_number("gamma", Check::Range(1.0, 10.0)),
                seed: seed as u64,
            }
        }
        "set_current" => Command::SetCurrent {
            speed_kn: t.number("speed_kn", Check::Range(0.0, 10.0))?,
            towards_deg: t.number("towards_deg", Check::Range(-360.0, 360.0))?,
        },
        "tug_order" => {
            let mode = t.choice("mode", &crate::escort::order::OrderMode::NAMES, None)?.to_string();
            let side = t.choice("side", &["port", "starboard"], Some("port"))?.to_string();
            // `force_t = "max"` (or absent): as much as the tug can give.
            let force_t = t.opt_number_or_max("force_t", Check::Range(0.0, 1000.0))?;
            let text = t.opt_string("text").map(str::to_string);
            Command::TugOrder { vessel: vessel(t)?, mode, side, force_t, text, take_over: t.bool_or("take_over", true) }
        }
        // `heading_deg` absent: the autopilot off.
        "set_autopilot" => {
            Command::SetAutopilot { vessel: vessel(t)?, heading_deg: t.opt_number("heading_deg", Check::Range(-360.0, 360.0)) }
        }
        "winch" => {
            let line = t.string("line").map(str::to_string);
            let mode = t.choice("mode", &["pay_out", "heave_in", "hold", "render", "emergency_release"], None)?;
            let action = match mode {
                "pay_out" => WinchAction::PayOut { speed_m_s: t.number("speed_m_s", Check::NonNegative)? },
                "heave_in" => WinchAction::HeaveIn { speed_m_s: t.number("speed_m_s", Check::NonNegative)? },
                "hold" => WinchAction::Hold,
                "render" => WinchAction::Render {
                    set_tension_t: t.number("set_tension_t", Check::Positive)?,
                    dead_band_t: t.number_or("dead_band_t", 0.0, Check::NonNegative),
                },
                _ => WinchAction::EmergencyRelease,
            };
            Command::Winch { line: line?, action }
        }
        "fail" | "restore" => {
            let f = t.choice("fault", &["tanker_propulsion", "tanker_steering", "tug_engine", "winch_brake", "towline_break"], None)?;
            let fault = match f {
                "tanker_propulsion" => Fault::TankerPropulsion {
                    vessel: vessel(t)?,
                    mode: match t.choice("mode", &["locked", "windmilling"], Some("locked"))? {
                        "windmilling" => ShaftFailureMode::Windmilling,
                        _ => ShaftFailureMode::Locked,
                    },
                },
                "tanker_steering" => Fault::TankerSteering { vessel: vessel(t)? },
                "tug_engine" => Fault::TugEngine { vessel: vessel(t)?, unit: unit(t)? },
                "winch_brake" => Fault::WinchBrake { line: t.string("line")?.to_string() },
                _ => Fault::TowlineBreak { line: t.string("line")?.to_string() },
            };
            if kind == "fail" { Command::Fail { fault } } else { Command::Restore { fault } }
        }
        _ => return None,
    })
}

/// Checks that a command's vessel or line exists in the scenario and that the command applies to
/// it; `report(field, message)` records each problem (a TOML table's field, or a line of an
/// events file).
pub(super) fn check_target(report: &dyn Fn(&str, String), c: &Command, vessels: &[VesselSpec], lines: &[super::towline::TowlineSpec]) {
    let name = match c {
        Command::SetRudder { vessel, .. }
        | Command::SetPropellerRpm { vessel, .. }
        | Command::SetEngineOrder { vessel, .. }
        | Command::SetAzimuth { vessel, .. }
        | Command::SetThrottle { vessel, .. }
        | Command::SetClutch { vessel, .. }
        | Command::SetEscortController { vessel, .. }
        | Command::SetTraineeTug { vessel }
        | Command::TugOrder { vessel, .. }
        | Command::SetAutopilot { vessel, .. } => vessel,
        Command::Fail { fault } | Command::Restore { fault } => match fault {
            Fault::TankerPropulsion { vessel, .. } | Fault::TankerSteering { vessel } | Fault::TugEngine { vessel, .. } => vessel,
            Fault::WinchBrake { line } | Fault::TowlineBreak { line } => return check_line(report, line, lines),
        },
        Command::Winch { line, .. } => return check_line(report, line, lines),
        Command::SetCurrent { .. } | Command::SetWind { .. } | Command::SetWaves { .. } => return,
    };
    let Some(target) = vessels.iter().find(|v| &v.vessel.name == name) else {
        report("vessel", format!("no vessel named \"{name}\" in this scenario"));
        return;
    };
    check_applicable(report, c, target);
}

/// A tanker order to a tug, a drive order to the tanker, or a unit the tug does not have.
fn check_applicable(report: &dyn Fn(&str, String), c: &Command, target: &VesselSpec) {
    use crate::vessel::VesselModel;
    let for_tanker = matches!(
        c,
        Command::SetRudder { .. }
            | Command::SetPropellerRpm { .. }
            | Command::SetEngineOrder { .. }
            | Command::SetAutopilot { .. }
            | Command::Fail { fault: Fault::TankerPropulsion { .. } | Fault::TankerSteering { .. } }
            | Command::Restore { fault: Fault::TankerPropulsion { .. } | Fault::TankerSteering { .. } }
    );
    let unit = match c {
        Command::SetAzimuth { unit, .. } | Command::SetThrottle { unit, .. } | Command::SetClutch { unit, .. } => Some(*unit),
        Command::Fail { fault: Fault::TugEngine { unit, .. } } | Command::Restore { fault: Fault::TugEngine { unit, .. } } => Some(*unit),
        _ => None,
    };
    let for_tug =
        unit.is_some() || matches!(c, Command::SetEscortController { .. } | Command::SetTraineeTug { .. } | Command::TugOrder { .. });
    let name = &target.vessel.name;
    match &target.vessel.model {
        VesselModel::Tanker(_) if for_tug => {
            report("type", format!("{name} is a tanker: it has no azimuth drives or escort controller ({})", c.describe()))
        }
        VesselModel::Tug(_) if for_tanker => {
            report("type", format!("{name} is a tug: it has no rudder or main engine order ({})", c.describe()))
        }
        VesselModel::Tug(tug) => {
            if let Some(u) = unit
                && u >= tug.units.len()
            {
                report("unit", format!("{name} has {} propulsion units (0 … {}), not unit {u}", tug.units.len(), tug.units.len() - 1));
            }
        }
        VesselModel::Tanker(_) => {}
    }
}

fn check_line(report: &dyn Fn(&str, String), name: &str, lines: &[super::towline::TowlineSpec]) {
    if !lines.iter().any(|l| l.name == name) {
        report("line", format!("no towline named \"{name}\" in this scenario"));
    }
}
