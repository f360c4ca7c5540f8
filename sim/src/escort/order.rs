//! A pilot's order to an escort tug (`tug_order`): what the tug is to do, on which side, with
//! how much force, and the order as the pilot says it ("steer 60 t to port").
//!
//! Side: the ship's quarter the tug works on, which is also the direction of the steering force
//! on the ship's stern — "steer 60 t to port" is the tug on the port quarter pulling the stern
//! 60 t to port (the ship's bow swings to starboard). Modes:
//! - `standby`: follow astern with the line just slack, ready;
//! - `steer`: indirect steering force of `force_t` (`max`: the usable edge);
//! - `indirect`: the largest usable indirect steering force (`steer max`);
//! - `brake`: braking force of `force_t` in the indirect (or, at low speed, direct) attitude;
//! - `direct`: direct braking, bow to the ship's towing point, pulling along the line;
//! - `arrest`: stop the ship — the most braking the tug can give, keeping the ship on her
//!   heading, indirect while the speed allows, then direct — until she is stopped;
//! - `stop`: units to idle and ahead (no pull).

use std::fmt;

use super::capability::{CapabilityTable, Demand, SetPoint, Side};

/// What the tug is ordered to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OrderMode {
    /// Follow astern, line just slack.
    Standby,
    /// Indirect steering force.
    Steer,
    /// The largest indirect steering force.
    Indirect,
    /// Braking force.
    Brake,
    /// Direct braking along the line.
    Direct,
    /// Arrest the ship.
    Arrest,
    /// No pull.
    Stop,
}

impl OrderMode {
    /// The names the command accepts.
    pub const NAMES: [&'static str; 7] = ["standby", "steer", "indirect", "brake", "direct", "arrest", "stop"];

    /// The mode for a name of [`Self::NAMES`].
    pub fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "standby" => Self::Standby,
            "steer" => Self::Steer,
            "indirect" => Self::Indirect,
            "brake" => Self::Brake,
            "direct" => Self::Direct,
            "arrest" => Self::Arrest,
            "stop" => Self::Stop,
            _ => return None,
        })
    }

    /// The mode's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standby => "standby",
            Self::Steer => "steer",
            Self::Indirect => "indirect",
            Self::Brake => "brake",
            Self::Direct => "direct",
            Self::Arrest => "arrest",
            Self::Stop => "stop",
        }
    }
}

/// A pilot's order.
#[derive(Clone, Debug, PartialEq)]
pub struct TugOrder {
    /// What to do.
    pub mode: OrderMode,
    /// The quarter the tug works on (and the direction of the steering force).
    pub side: Side,
    /// Ordered force [t]; `None`: as much as the tug can give within its limits.
    pub force_t: Option<f64>,
    /// The order as the pilot says it.
    pub text: String,
}

impl TugOrder {
    /// An order with the text a pilot would say for it.
    pub fn new(mode: OrderMode, side: Side, force_t: Option<f64>) -> Self {
        let mut o = Self { mode, side, force_t, text: String::new() };
        o.text = o.spoken();
        o
    }

    /// The order in words: "steer 60 t to port", "brake max", "arrest on the port quarter".
    pub fn spoken(&self) -> String {
        let side = match self.side {
            Side::Port => "port",
            Side::Starboard => "starboard",
        };
        let force = self.force_t.map_or_else(|| "max".to_string(), |f| format!("{f:.0} t"));
        match self.mode {
            OrderMode::Standby => "stand by astern".into(),
            OrderMode::Steer => format!("steer {force} to {side}"),
            OrderMode::Indirect => format!("indirect, steer max to {side}"),
            OrderMode::Brake => format!("brake {force} on the {side} quarter"),
            OrderMode::Direct => format!("direct, pull {force} astern"),
            OrderMode::Arrest => format!("arrest the ship from the {side} quarter"),
            OrderMode::Stop => "stop pulling, units to idle".into(),
        }
    }
}

impl TugOrder {
    /// The steady force the order asks of the capability (`None` for the orders no single
    /// equilibrium delivers: standby, direct, stop).
    pub fn demand(&self) -> Option<Demand> {
        match self.mode {
            OrderMode::Steer => Some(Demand::Steer(self.force_t)),
            OrderMode::Indirect => Some(Demand::Steer(None)),
            OrderMode::Brake => Some(Demand::Brake(self.force_t)),
            OrderMode::Arrest => Some(Demand::Brake(None)),
            OrderMode::Standby | OrderMode::Direct | OrderMode::Stop => None,
        }
    }

    /// The equilibrium of `table` that delivers the order at `speed_kn` (the ghost the trainer
    /// draws, the hint it gives): `None` when no single equilibrium does, or the speed is off
    /// the table.
    pub fn set_point(&self, table: &CapabilityTable, speed_kn: f64) -> Option<SetPoint> {
        table.choose(speed_kn, self.side, self.demand()?).map(|c| c.point)
    }
}

impl fmt::Display for TugOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_mode_name_parses_back_to_itself() {
        for n in OrderMode::NAMES {
            assert_eq!(OrderMode::parse(n).map(OrderMode::name), Some(n));
        }
        assert_eq!(OrderMode::parse("pull harder"), None);
    }

    #[test]
    fn the_spoken_order_says_mode_force_and_side() {
        assert_eq!(TugOrder::new(OrderMode::Steer, Side::Port, Some(60.0)).text, "steer 60 t to port");
        assert_eq!(TugOrder::new(OrderMode::Brake, Side::Starboard, None).to_string(), "brake max on the starboard quarter");
    }
}
