//! What a time-series header holds, found from the channel names alone: the vessels (prefixes
//! of `_x_m` columns with `_y_m` and `_psi_deg` beside them), which of them are tugs (a
//! `_beyond_deck_edge` hull channel), the towlines (prefixes of `_tension_max_t`), and the unit
//! of a channel from its name, with the conversion of a criterion's unit into a chart's.

/// Newtons per tonne-force.
pub const N_PER_T: f64 = 9806.65;

/// The vessels and lines of a header.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layout {
    /// Vessel names, in header order.
    pub vessels: Vec<String>,
    /// The vessels that are tugs.
    pub tugs: Vec<String>,
    /// Towline names, in header order.
    pub lines: Vec<String>,
}

impl Layout {
    /// Reads the layout from the header's names.
    pub fn of(header: &[String]) -> Self {
        let has = |name: String| header.contains(&name);
        let vessels: Vec<String> = header
            .iter()
            .filter_map(|h| h.strip_suffix("_x_m"))
            .filter(|v| !v.is_empty() && has(format!("{v}_y_m")) && has(format!("{v}_psi_deg")))
            .map(str::to_string)
            .collect();
        let tugs = vessels.iter().filter(|v| has(format!("{v}_beyond_deck_edge"))).cloned().collect();
        let lines = header.iter().filter_map(|h| h.strip_suffix("_tension_max_t")).filter(|l| !l.is_empty()).map(str::to_string).collect();
        Self { vessels, tugs, lines }
    }

    /// True when `name` is a tug.
    pub fn is_tug(&self, name: &str) -> bool {
        self.tugs.iter().any(|t| t == name)
    }

    /// The vessels whose heel is plotted: the tugs, or every vessel when none is a tug.
    pub fn heel_vessels(&self) -> &[String] {
        if self.tugs.is_empty() { &self.vessels } else { &self.tugs }
    }
}

/// Units a channel or a criterion can have, as far as the report converts them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Tonne-force.
    Tonne,
    /// Newton.
    Newton,
    /// Kilonewton.
    Kilonewton,
    /// Degree.
    Degree,
    /// Knot.
    Knot,
    /// Metre.
    Metre,
    /// Metre per second.
    MetrePerSecond,
    /// Second.
    Second,
    /// Per cent (of the line's MBL, of an engine's rating).
    Percent,
}

impl Unit {
    /// How the unit is written on an axis.
    pub fn label(self) -> &'static str {
        match self {
            Self::Tonne => "t",
            Self::Newton => "N",
            Self::Kilonewton => "kN",
            Self::Degree => "deg",
            Self::Knot => "kn",
            Self::Metre => "m",
            Self::MetrePerSecond => "m/s",
            Self::Second => "s",
            Self::Percent => "%",
        }
    }

    /// A channel's name without its unit, in words (`tanker_speed_kn` → `tanker speed`), and
    /// its unit from the end of the name (`_t`, `_N`, `_kN`, `_deg`, `_kn`, `_m`, `_m_s`, `_s`,
    /// `_pct`, `_pct_mbl`; none for others: rates, moments, flags).
    pub fn split_channel(name: &str) -> (String, Option<Self>) {
        // Longest first: `_m_s` before `_s`, `_pct_mbl` before `_t`… (rates and moments have none).
        const SUFFIXES: [(&str, Unit); 10] = [
            ("_m_s", Unit::MetrePerSecond),
            ("_pct_mbl", Unit::Percent),
            ("_pct", Unit::Percent),
            ("_kN", Unit::Kilonewton),
            ("_deg", Unit::Degree),
            ("_kn", Unit::Knot),
            ("_N", Unit::Newton),
            ("_t", Unit::Tonne),
            ("_m", Unit::Metre),
            ("_s", Unit::Second),
        ];
        let words = |stem: &str| stem.replace('_', " ");
        if name.ends_with("_deg_s") || name.ends_with("_Nm") {
            return (words(name), None);
        }
        match SUFFIXES.iter().find(|(s, _)| name.len() > s.len() && name.ends_with(s)) {
            Some(&(s, u)) => (words(&name[..name.len() - s.len()]), Some(u)),
            None => (words(name), None),
        }
    }

    /// A criterion's unit as written in the assessment.
    pub fn of_text(text: &str) -> Option<Self> {
        let t = text.trim();
        Some(match t {
            "t" | "tf" | "tonne" | "tonnes" => Self::Tonne,
            "N" => Self::Newton,
            "kN" => Self::Kilonewton,
            "deg" | "°" | "degree" | "degrees" => Self::Degree,
            "kn" | "kt" | "kts" | "knot" | "knots" => Self::Knot,
            "m" => Self::Metre,
            "m/s" => Self::MetrePerSecond,
            "s" => Self::Second,
            _ if t.starts_with('%') || t == "pct" || t.starts_with("pct_") => Self::Percent,
            _ => return None,
        })
    }

    fn force_in_newtons(self) -> Option<f64> {
        match self {
            Self::Newton => Some(1.0),
            Self::Kilonewton => Some(1e3),
            Self::Tonne => Some(N_PER_T),
            _ => None,
        }
    }

    /// The factor that turns a value in `self` into `to`, when the two measure the same thing.
    pub fn factor_to(self, to: Self) -> Option<f64> {
        if self == to {
            return Some(1.0);
        }
        match (self.force_in_newtons(), to.force_in_newtons()) {
            (Some(a), Some(b)) => Some(a / b),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn finds_vessels_tugs_and_lines_from_the_header() {
        let header: Vec<String> = ["t_s", "tanker_x_m", "tanker_y_m", "tanker_psi_deg", "tug_x_m", "tug_y_m", "tug_psi_deg"]
            .iter()
            .chain(&["tug_beyond_deck_edge", "towline_tension_max_t", "towline_span_m", "buoy_x_m"])
            .map(|s| s.to_string())
            .collect();
        let l = Layout::of(&header);
        assert_eq!(l.vessels, vec!["tanker", "tug"]);
        assert_eq!(l.tugs, vec!["tug"]);
        assert_eq!(l.lines, vec!["towline"]);
        assert_eq!(l.heel_vessels(), &["tug".to_string()]);
    }

    fn unit_of(name: &str) -> Option<Unit> {
        Unit::split_channel(name).1
    }

    #[test]
    fn units_from_names_and_texts_convert_forces_only() {
        assert_eq!(unit_of("towline_tension_max_t"), Some(Unit::Tonne));
        assert_eq!(unit_of("tanker_speed_kn"), Some(Unit::Knot));
        assert_eq!(unit_of("tug_closing_speed_m_s"), Some(Unit::MetrePerSecond));
        assert_eq!(unit_of("towline_tension_pct_mbl"), Some(Unit::Percent));
        assert_eq!(unit_of("tug_r_deg_s"), None);
        assert_eq!(Unit::split_channel("towline_tension_pct_mbl"), ("towline tension".into(), Some(Unit::Percent)));
        assert_eq!(Unit::split_channel("tug_closing_speed_m_s"), ("tug closing speed".into(), Some(Unit::MetrePerSecond)));
        assert_eq!(unit_of("tanker_N_hull_Nm"), None);
        assert_eq!(Unit::of_text("kN").and_then(|u| u.factor_to(Unit::Tonne)), Some(1e3 / N_PER_T));
        assert_eq!(Unit::of_text("kn"), Some(Unit::Knot));
        assert_eq!(Unit::of_text("°").and_then(|u| u.factor_to(Unit::Degree)), Some(1.0));
        assert_eq!(Unit::Second.factor_to(Unit::Knot), None);
        assert_eq!(Unit::of_text("furlongs"), None);
    }
}
