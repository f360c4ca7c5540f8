//! Commands: the only way anything outside the model changes it.
//!
//! Scenario scripts, the trainer's levers and gamepad, and the instructor station all send the
//! same `Command` values; the world applies each at the step it is stamped with and records it
//! in its journal, so a run is reproduced bit-identically by replaying the scenario with the
//! journal. Vessels and towlines are named as in the scenario file. Angles are in degrees and
//! speeds in rpm here because commands are written and read by people.

use serde::{Deserialize, Serialize};

use crate::fixed::Fixed;

use crate::tanker::ShaftFailureMode;

/// An action of the towing winch (models.md §6.9).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum WinchAction {
    /// Pay out at the given speed [m/s].
    PayOut {
        /// Line speed [m/s], ≥ 0.
        speed_m_s: f64,
    },
    /// Heave in at the given speed [m/s].
    HeaveIn {
        /// Line speed [m/s], ≥ 0.
        speed_m_s: f64,
    },
    /// Stop and hold on the brake.
    Hold,
    /// Automatic render/recover around a set tension.
    Render {
        /// Set tension [t] (tonnes-force).
        set_tension_t: f64,
        /// Dead band [t].
        dead_band_t: f64,
    },
    /// Emergency release: the line is let go.
    EmergencyRelease,
}

/// A fault the instructor (or a script) can trigger and restore.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "fault", rename_all = "snake_case")]
pub enum Fault {
    /// Total loss of the tanker's propulsion (the shaft locks or windmills).
    TankerPropulsion {
        /// Vessel name.
        vessel: String,
        /// What the shaft does after the loss.
        #[serde(default)]
        mode: ShaftFailureMode,
    },
    /// Tanker steering failure: the rudder jams where it is.
    TankerSteering {
        /// Vessel name.
        vessel: String,
    },
    /// Loss of one tug engine (the unit's shaft is declutched and spins down).
    TugEngine {
        /// Vessel name.
        vessel: String,
        /// Unit index (0 = port, 1 = starboard).
        unit: usize,
    },
    /// The winch brake loses its holding power.
    WinchBrake {
        /// Towline name.
        line: String,
    },
    /// The towline parts.
    TowlineBreak {
        /// Towline name.
        line: String,
    },
}

/// A command to the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Command {
    /// Rudder angle order [deg], positive = trailing edge to starboard (turns to starboard).
    SetRudder {
        /// Vessel name.
        vessel: String,
        /// Ordered rudder angle [deg].
        deg: f64,
    },
    /// Propeller speed order [rpm] (tanker).
    SetPropellerRpm {
        /// Vessel name.
        vessel: String,
        /// Ordered propeller speed [rpm].
        rpm: f64,
    },
    /// Engine telegraph order as a fraction of the rated rpm, −1 … 1 (tanker).
    SetEngineOrder {
        /// Vessel name.
        vessel: String,
        /// Fraction of rated rpm (1 = full ahead, −1 = full astern).
        order: f64,
    },
    /// ASD azimuth order [deg]: direction of the thrust on the hull, 0 = ahead, +90 = to starboard.
    SetAzimuth {
        /// Vessel name.
        vessel: String,
        /// Unit index (0 = port, 1 = starboard).
        unit: usize,
        /// Ordered azimuth [deg].
        deg: f64,
    },
    /// ASD throttle (engine speed lever) 0 … 1, idle to rated rpm.
    SetThrottle {
        /// Vessel name.
        vessel: String,
        /// Unit index (0 = port, 1 = starboard).
        unit: usize,
        /// Lever position 0 … 1.
        frac: f64,
    },
    /// Clutch of an ASD unit in or out.
    SetClutch {
        /// Vessel name.
        vessel: String,
        /// Unit index.
        unit: usize,
        /// True to engage.
        engaged: bool,
    },
    /// Winch action on a towline.
    Winch {
        /// Towline name.
        line: String,
        /// What to do.
        action: WinchAction,
    },
    /// The ship's heading autopilot (the pilot's or the bridge's): holds `heading_deg` with the
    /// rudder, or off (`None`: the rudder stays where it was last ordered).
    SetAutopilot {
        /// Vessel name (the tanker).
        vessel: String,
        /// Heading to hold [deg], or `None` to switch it off.
        heading_deg: Option<f64>,
    },
    /// Switches a tug's automatic escort controller on or off.
    SetEscortController {
        /// Vessel name (the tug).
        vessel: String,
        /// On or off.
        enabled: bool,
    },
    /// Gives the trainee the con of a tug (the instructor's choice in the trainer). The tug the
    /// trainee leaves becomes an AI tug: its escort controller, if the scenario gives it one,
    /// takes over and carries out its order in force. The new tug's controller is switched off
    /// (kept for the order hint) and its levers are the trainee's from here.
    SetTraineeTug {
        /// The tug the trainee takes.
        vessel: String,
    },
    /// Sets the steady wind (10 m height, mean).
    SetWind {
        /// Speed [kn].
        speed_kn: f64,
        /// Direction it comes from [deg, from north, clockwise].
        from_deg: f64,
    },
    /// Sets the sea (the instructor, or a script, changing the sea state): a long-crested sea of
    /// the spectrum with 100 components; `hs_m` 0 is calm water.
    SetWaves {
        /// Significant wave height [m] (0: calm).
        hs_m: f64,
        /// Peak period [s].
        tp_s: f64,
        /// Direction the waves come from [deg, from north, clockwise].
        from_deg: f64,
        /// `jonswap`, `pm` or `ittc`.
        #[serde(default = "default_spectrum")]
        spectrum: String,
        /// JONSWAP peak enhancement γ (`None`: the DNV value for Hs and Tp).
        #[serde(default)]
        gamma: Option<f64>,
        /// Seed of the random phases.
        #[serde(default = "default_seed")]
        seed: u64,
    },
    /// Sets a uniform current (the instructor, or a script, changing the tide); it replaces a
    /// current field for the rest of the run.
    SetCurrent {
        /// Speed [kn].
        speed_kn: f64,
        /// Direction it flows towards [deg, from north, clockwise].
        towards_deg: f64,
    },
    /// A pilot's order to a tug (carried out by its model-based escort controller; for a tug
    /// the trainee drives, shown on the console).
    TugOrder {
        /// The tug.
        vessel: String,
        /// `standby`, `steer`, `indirect`, `brake`, `direct`, `arrest` or `stop`.
        mode: String,
        /// `port` or `starboard`: the quarter the tug works on.
        #[serde(default = "default_side")]
        side: String,
        /// Ordered force [t]; `None`: the most the tug can give.
        #[serde(default)]
        force_t: Option<f64>,
        /// The order as the pilot says it (`None`: said from the other fields).
        #[serde(default)]
        text: Option<String>,
        /// The tug's escort controller takes over to carry it out (an AI tug); `false` for the
        /// tug a trainee drives: the order is shown with the controller's set-point as a hint.
        #[serde(default = "yes")]
        take_over: bool,
    },
    /// Triggers a fault.
    Fail {
        /// The fault.
        fault: Fault,
    },
    /// Restores a fault.
    Restore {
        /// The fault.
        fault: Fault,
    },
}

/// Range check of one command value: finite and within [lo, hi].
fn yes() -> bool {
    true
}

fn default_spectrum() -> String {
    "jonswap".into()
}

fn default_seed() -> u64 {
    1
}

fn default_side() -> String {
    "port".into()
}

fn in_range(what: &str, v: f64, lo: f64, hi: f64) -> Result<(), String> {
    if v.is_finite() && (lo..=hi).contains(&v) { Ok(()) } else { Err(format!("{what} must be a number in [{lo}, {hi}], got {v}")) }
}

/// A drive unit's name in event text: "port", "starboard", then "unit 3", "unit 4", … (index
/// 0 = port, 1 = starboard, as everywhere in the model and the trainer).
pub fn unit_name(unit: usize) -> String {
    match unit {
        0 => "port".to_string(),
        1 => "starboard".to_string(),
        n => format!("unit {}", n + 1),
    }
}

impl WinchAction {
    /// Short human description, e.g. "pay out 0.50 m/s".
    pub fn describe(&self) -> String {
        match self {
            WinchAction::PayOut { speed_m_s } => format!("pay out {speed_m_s:.2} m/s"),
            WinchAction::HeaveIn { speed_m_s } => format!("heave in {speed_m_s:.2} m/s"),
            WinchAction::Hold => "hold on the brake".to_string(),
            WinchAction::Render { set_tension_t, dead_band_t } => format!("render at {set_tension_t:.0} t (± {dead_band_t:.0} t)"),
            WinchAction::EmergencyRelease => "emergency release".to_string(),
        }
    }
}

impl Command {
    /// Checks the command's values against the ranges a scenario file accepts for them (the
    /// same ranges as `[[event]]`), for journals read back from disk.
    pub fn validate(&self) -> Result<(), String> {
        let unit = |u: usize| if u <= 7 { Ok(()) } else { Err(format!("unit {u} is not a propulsion unit index (0 … 7)")) };
        match self {
            Command::SetRudder { deg, .. } => in_range("rudder angle [deg]", *deg, -90.0, 90.0),
            Command::SetPropellerRpm { rpm, .. } => in_range("propeller speed [rpm]", *rpm, -3000.0, 3000.0),
            Command::SetEngineOrder { order, .. } => in_range("engine order", *order, -1.0, 1.0),
            Command::SetAzimuth { unit: u, deg, .. } => unit(*u).and(in_range("azimuth [deg]", *deg, -720.0, 720.0)),
            Command::SetThrottle { unit: u, frac, .. } => unit(*u).and(in_range("throttle", *frac, 0.0, 1.0)),
            Command::SetClutch { unit: u, .. } => unit(*u),
            Command::Winch { action, .. } => match action {
                WinchAction::PayOut { speed_m_s } | WinchAction::HeaveIn { speed_m_s } => {
                    in_range("winch speed [m/s]", *speed_m_s, 0.0, 100.0)
                }
                WinchAction::Render { set_tension_t, dead_band_t } => in_range("render set tension [t]", *set_tension_t, 1e-9, 1e4)
                    .and(in_range("render dead band [t]", *dead_band_t, 0.0, 1e4)),
                WinchAction::Hold | WinchAction::EmergencyRelease => Ok(()),
            },
            Command::Fail { fault: Fault::TugEngine { unit: u, .. } } | Command::Restore { fault: Fault::TugEngine { unit: u, .. } } => {
                unit(*u)
            }
            Command::SetAutopilot { heading_deg: Some(h), .. } => in_range("autopilot heading [deg]", *h, -360.0, 360.0),
            Command::SetAutopilot { heading_deg: None, .. } => Ok(()),
            Command::SetWind { speed_kn, from_deg } => {
                in_range("wind speed [kn]", *speed_kn, 0.0, 150.0).and(in_range("wind direction [deg]", *from_deg, -360.0, 360.0))
            }
            Command::SetWaves { hs_m, tp_s, from_deg, spectrum, gamma, .. } => {
                if crate::waves::SpectrumKind::from_name(spectrum).is_none() {
                    return Err(format!("wave spectrum \"{spectrum}\" is not one of {}", crate::waves::SpectrumKind::NAMES.join(", ")));
                }
                in_range("significant wave height [m]", *hs_m, 0.0, 20.0)
                    .and(in_range("peak period [s]", *tp_s, 1.0, 30.0))
                    .and(in_range("wave direction [deg]", *from_deg, -360.0, 360.0))
                    .and(gamma.map_or(Ok(()), |g| in_range("JONSWAP γ", g, 1.0, 10.0)))
            }
            Command::SetCurrent { speed_kn, towards_deg } => {
                in_range("current speed [kn]", *speed_kn, 0.0, 10.0).and(in_range("current direction [deg]", *towards_deg, -360.0, 360.0))
            }
            Command::TugOrder { mode, side, force_t, .. } => {
                if crate::escort::order::OrderMode::parse(mode).is_none() {
                    return Err(format!("order mode \"{mode}\" is not one of {}", crate::escort::order::OrderMode::NAMES.join(", ")));
                }
                if side != "port" && side != "starboard" {
                    return Err(format!("order side \"{side}\" is not port or starboard"));
                }
                force_t.map_or(Ok(()), |f| in_range("ordered force [t]", f, 0.0, 1000.0))
            }
            Command::SetEscortController { .. } | Command::SetTraineeTug { .. } | Command::Fail { .. } | Command::Restore { .. } => Ok(()),
        }
    }

    /// Short human description, for event logs. Drive units are named "port" / "starboard".
    pub fn describe(&self) -> String {
        match self {
            // The lever orders, which come by the thousand, through the fast fixed-point writer.
            Command::SetRudder { vessel, deg } => format!("{vessel}: rudder {}°", Fixed(*deg, 1)),
            Command::SetPropellerRpm { vessel, rpm } => format!("{vessel}: propeller {} rpm", Fixed(*rpm, 1)),
            Command::SetEngineOrder { vessel, order } => {
                format!("{vessel}: engine order {order:+.2}")
            }
            Command::SetAzimuth { vessel, unit, deg } => {
                format!("{vessel}: {} drive azimuth {}°", unit_name(*unit), Fixed(*deg, 0))
            }
            Command::SetThrottle { vessel, unit, frac } => {
                format!("{vessel}: {} drive throttle {} %", unit_name(*unit), Fixed(frac * 100.0, 0))
            }
            Command::SetClutch { vessel, unit, engaged } => {
                format!("{vessel}: {} drive clutch {}", unit_name(*unit), if *engaged { "in" } else { "out" })
            }
            Command::Winch { line, action } => format!("{line}: winch {}", action.describe()),
            Command::SetEscortController { vessel, enabled } => {
                format!("{vessel}: escort controller {}", if *enabled { "on" } else { "off" })
            }
            Command::SetTraineeTug { vessel } => format!("{vessel}: the trainee takes the con"),
            Command::SetWind { speed_kn, from_deg } => format!("wind {speed_kn:.0} kn from {:03.0}°", from_deg.rem_euclid(360.0)),
            Command::SetWaves { hs_m, tp_s, from_deg, spectrum, .. } if *hs_m > 0.0 => {
                format!("waves Hs {hs_m:.1} m, Tp {tp_s:.1} s from {:03.0}° ({spectrum})", from_deg.rem_euclid(360.0))
            }
            Command::SetWaves { .. } => "waves: calm water".to_string(),
            Command::SetCurrent { speed_kn, towards_deg } => {
                format!("current {speed_kn:.1} kn towards {:03.0}°", towards_deg.rem_euclid(360.0))
            }
            Command::TugOrder { vessel, .. } => match self.tug_order() {
                Some(o) => format!("{vessel}: order \"{}\"", o.text),
                None => format!("{vessel}: an order that is not valid"),
            },
            Command::SetAutopilot { vessel, heading_deg: Some(h) } => {
                format!("{vessel}: autopilot on, heading {:03.0}°", h.rem_euclid(360.0))
            }
            Command::SetAutopilot { vessel, heading_deg: None } => format!("{vessel}: autopilot off"),
            Command::Fail { fault } => format!("FAULT {}", fault.describe()),
            Command::Restore { fault } => format!("RESTORED {}", fault.describe()),
        }
    }
}

impl Command {
    /// The pilot's order a `TugOrder` command carries (`None` for any other command, or when
    /// its mode or side is not valid).
    pub fn tug_order(&self) -> Option<crate::escort::order::TugOrder> {
        use crate::escort::capability::Side;
        use crate::escort::order::{OrderMode, TugOrder};
        let Command::TugOrder { mode, side, force_t, text, .. } = self else { return None };
        let side = match side.as_str() {
            "port" => Side::Port,
            "starboard" => Side::Starboard,
            _ => return None,
        };
        let mut o = TugOrder::new(OrderMode::parse(mode)?, side, *force_t);
        if let Some(t) = text.as_ref().filter(|t| !t.trim().is_empty()) {
            o.text = t.clone();
        }
        Some(o)
    }
}

impl Fault {
    /// Short human description.
    pub fn describe(&self) -> String {
        match self {
            Fault::TankerPropulsion { vessel, mode } => {
                format!("{vessel} propulsion lost ({mode:?})")
            }
            Fault::TankerSteering { vessel } => {
                format!("{vessel} steering failure (rudder jammed)")
            }
            Fault::TugEngine { vessel, unit } => format!("{vessel} {} engine lost", unit_name(*unit)),
            Fault::WinchBrake { line } => format!("{line}: winch brake failure"),
            Fault::TowlineBreak { line } => format!("{line} parted"),
        }
    }
}
