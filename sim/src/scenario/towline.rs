//! `[[towline]]` tables of a scenario: which line (a towline file), between which towing
//! points, how long, which model (catenary or lumped mass), which weight, with or without the
//! tug's winch.
//!
//! ```toml
//! [[towline]]
//! name = "towline"
//! file = "../towlines/hmpe_80mm.toml"
//! from = { vessel = "tanker", point = "stern" }     # end A (or point_ned_m = [x, y, z], a bollard)
//! to = { vessel = "tug", point = "bow" }             # end B, where the winch is
//! length_m = 80.0                                    # default: the line file's default length
//! model = "catenary"                                 # or "lumped" (with segments = 20)
//! weight = "air"                                     # or "water" (models.md §6.2)
//! winch = true
//! drum_capacity_m = 300.0
//! ```

use glam::DVec3;

use super::VesselSpec;
use crate::config::{Check, Diagnostics, Document, Table};
use crate::towline::properties::{LineProperties, WeightChoice, read_line_properties};

/// One end of a towline in a scenario.
#[derive(Clone, Debug, PartialEq)]
pub enum EndSpec {
    /// A named towing point of a vessel.
    Vessel {
        /// Vessel name.
        vessel: String,
        /// Towing point name (in the vessel file's `[towing_points]`).
        point: String,
        /// The point in the body frame [m] (resolved while reading).
        point_in_body: DVec3,
    },
    /// A fixed point in the NED frame.
    Fixed {
        /// Position [m].
        point_ned_m: DVec3,
    },
}

/// Which model the line uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineModelSpec {
    /// Quasi-static elastic catenary (default, real time).
    Catenary,
    /// Lumped-mass dynamic line with `segments` segments.
    Lumped {
        /// Number of segments.
        segments: usize,
    },
}

/// A towline of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct TowlineSpec {
    /// Name used in commands and outputs.
    pub name: String,
    /// Where its table is (`file:line:column: towline[i]`).
    pub defined_at: String,
    /// Line properties from its file.
    pub props: LineProperties,
    /// End A.
    pub from: EndSpec,
    /// End B.
    pub to: EndSpec,
    /// Initial unstretched length [m].
    pub length_m: f64,
    /// Model.
    pub model: LineModelSpec,
    /// Weight used by the catenary.
    pub weight: WeightChoice,
    /// A winch at end B.
    pub winch: bool,
    /// Drum capacity (maximum deployed length) [m].
    pub drum_capacity_m: f64,
}

fn read_end(t: &Table<'_>, key: &str, vessels: &[VesselSpec]) -> Option<EndSpec> {
    let e = t.table(key)?;
    let out = if e.contains("point_ned_m") {
        e.point("point_ned_m").map(|p| EndSpec::Fixed { point_ned_m: p })
    } else {
        let vessel = e.string("vessel")?.to_string();
        let point = e.string("point")?.to_string();
        match vessels.iter().find(|v| v.vessel.name == vessel) {
            None => {
                e.report("vessel", format!("no vessel named \"{vessel}\" in this scenario"));
                None
            }
            Some(v) => match v.vessel.towing_point(&point) {
                Some(p) => Some(EndSpec::Vessel { vessel, point, point_in_body: p }),
                None => {
                    e.report(
                        "point",
                        format!("{vessel} has no towing point \"{point}\" (it has: {})", v.vessel.towing_point_names().join(", ")),
                    );
                    None
                }
            },
        }
    };
    e.finish();
    out
}

/// Reads a towline file on its own.
pub fn read_towline_file(path: &std::path::Path) -> Result<LineProperties, crate::config::Problems> {
    let doc = Document::read(path)?;
    let tree = doc.parse()?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &tree);
    let p = read_line_properties(&root);
    root.finish();
    let p = diag.finish(p)?;
    p.ok_or_else(|| crate::config::Problems::single(doc.label(), "", "the towline file could not be read"))
}

/// Reads one `[[towline]]` table.
pub fn read_towline(t: &Table<'_>, vessels: &[VesselSpec]) -> Option<TowlineSpec> {
    let name = t.name("name").map(str::to_string);
    let file = t.string("file");
    let props = file.and_then(|f| {
        let path = t.document().resolve(f);
        if !path.is_file() {
            t.report("file", format!("cannot read the towline file {f} (looked for {})", path.display()));
            return None;
        }
        match read_towline_file(&path) {
            Ok(p) => Some(p),
            Err(p) => {
                t.diagnostics().extend(p);
                None
            }
        }
    });
    let from = read_end(t, "from", vessels);
    let to = read_end(t, "to", vessels);
    let length = t.opt_number("length_m", Check::Range(1.0, 5000.0));
    let model = match t.choice("model", &["catenary", "lumped"], Some("catenary")) {
        Some("lumped") => Some(LineModelSpec::Lumped { segments: t.number_or("segments", 20.0, Check::Range(2.0, 400.0)) as usize }),
        Some(_) => Some(LineModelSpec::Catenary),
        None => None,
    };
    let weight = match t.choice("weight", &["air", "water"], Some("air")) {
        Some("water") => Some(WeightChoice::Water),
        Some(_) => Some(WeightChoice::Air),
        None => None,
    };
    let winch = t.bool_or("winch", true);
    let drum = t.number_or("drum_capacity_m", 300.0, Check::Range(1.0, 10000.0));
    let props = props?;
    let length_m = length.unwrap_or(props.default_length_m);
    if length_m > drum && winch {
        t.report("length_m", format!("{length_m} m exceeds the drum capacity {drum} m"));
    }
    if let (Some(EndSpec::Vessel { vessel: a, .. }), Some(EndSpec::Vessel { vessel: b, .. })) = (&from, &to)
        && a == b
    {
        t.report("to", "both ends are on the same vessel");
    }
    Some(TowlineSpec {
        name: name?,
        props,
        from: from?,
        to: to?,
        length_m,
        model: model?,
        weight: weight?,
        winch,
        drum_capacity_m: drum,
        defined_at: t.here(),
    })
}
