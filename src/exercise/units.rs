//! Units of exercise quantities: the unit a recorded channel is in (from its name's suffix, the
//! project's output convention: `_N`, `_t`, `_kn`, `_m_s`, `_deg`, `_m`, `_s`, …) and the
//! conversions an instructor may ask for within one dimension (a force in N, kN or t; a speed in
//! m/s or kn). A threshold in a unit of another dimension is refused when the file is read.

/// A physical dimension with the units it may be written in and their size in the first one.
struct Dimension {
    name: &'static str,
    units: &'static [(&'static str, f64)],
}

/// 1 tonne-force [N] (standard gravity, as everywhere in the project).
const TONNE_FORCE_N: f64 = 9_806.65;

const DIMENSIONS: &[Dimension] = &[
    Dimension { name: "a force", units: &[("N", 1.0), ("kN", 1e3), ("t", TONNE_FORCE_N)] },
    Dimension { name: "a speed", units: &[("m/s", 1.0), ("kn", 1852.0 / 3600.0)] },
    Dimension { name: "an angle", units: &[("deg", 1.0)] },
    Dimension { name: "an angular rate", units: &[("deg/s", 1.0)] },
    Dimension { name: "a length", units: &[("m", 1.0)] },
    Dimension { name: "a time", units: &[("s", 1.0), ("min", 60.0)] },
    Dimension { name: "a fraction of the line's MBL", units: &[("%MBL", 1.0)] },
    Dimension { name: "a count", units: &[("count", 1.0)] },
    Dimension { name: "a moment", units: &[("N·m", 1.0)] },
    Dimension { name: "a shaft speed", units: &[("rpm", 1.0)] },
    Dimension { name: "a fraction", units: &[("1", 1.0), ("%", 0.01)] },
];

/// The unit of a recorded channel, from its name (`towline_tension_max_t` → `t`); channels
/// without a unit suffix (a throttle 0 … 1) are fractions, unit `1`.
pub fn channel_unit(channel: &str) -> &'static str {
    const SUFFIXES: &[(&str, &str)] = &[
        ("_pct_mbl", "%MBL"),
        ("_deg_s", "deg/s"),
        ("_m_s", "m/s"),
        ("_kn", "kn"),
        ("_deg", "deg"),
        ("_Nm", "N·m"),
        ("_N", "N"),
        ("_t", "t"),
        ("_rpm", "rpm"),
        ("_m", "m"),
        ("_s", "s"),
        ("_pct", "%"),
    ];
    SUFFIXES.iter().find(|(s, _)| channel.ends_with(s)).map_or("1", |(_, u)| u)
}

fn dimension_of(unit: &str) -> Option<&'static Dimension> {
    DIMENSIONS.iter().find(|d| d.units.iter().any(|(u, _)| *u == unit))
}

fn size_of(unit: &str) -> Option<f64> {
    DIMENSIONS.iter().flat_map(|d| d.units).find(|(u, _)| *u == unit).map(|(_, s)| *s)
}

/// The factor that turns a value in `from` into one in `to`, or why it cannot.
pub fn conversion(from: &str, to: &str) -> Result<f64, String> {
    let (Some(df), Some(sf)) = (dimension_of(from), size_of(from)) else {
        return Err(format!("\"{from}\" is not a unit this version knows"));
    };
    let Some(dt) = dimension_of(to) else {
        return Err(format!("unknown unit \"{to}\"; expected {} ({})", df.name, units_of(df)));
    };
    if !std::ptr::eq(df, dt) {
        return Err(format!("\"{to}\" is {}, but the quantity is {}: expected one of {}", dt.name, df.name, units_of(df)));
    }
    Ok(sf / size_of(to).unwrap_or(1.0))
}

fn units_of(d: &Dimension) -> String {
    d.units.iter().map(|(u, _)| format!("\"{u}\"")).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_carry_their_units_and_convert_within_a_dimension() {
        assert_eq!(channel_unit("towline_tension_max_t"), "t");
        assert_eq!(channel_unit("towline_steering_N"), "N");
        assert_eq!(channel_unit("tanker_speed_kn"), "kn");
        assert_eq!(channel_unit("tug_u_m_s"), "m/s");
        assert_eq!(channel_unit("tug_r_deg_s"), "deg/s");
        assert_eq!(channel_unit("tug_clearance_m"), "m");
        assert_eq!(channel_unit("tug_port_throttle"), "1");
        assert_eq!(channel_unit("towline_tension_pct_mbl"), "%MBL");
        assert!((conversion("N", "t").expect("force") - 1.0 / 9806.65).abs() < 1e-15);
        assert!((conversion("kn", "m/s").expect("speed") - 0.514_444).abs() < 1e-6);
        assert_eq!(conversion("s", "min").expect("time"), 1.0 / 60.0);
        let e = conversion("t", "m").expect_err("a force is not a length");
        assert!(e.contains("a length") && e.contains("a force") && e.contains("\"kN\""), "{e}");
        assert!(conversion("t", "furlong").expect_err("unknown").contains("unknown unit"));
    }
}
