//! Reading the `[contact]` table of a vessel file: the outline at the height of contact, the
//! vertical band, and the fenders (tugs). Every part has a default derived from the vessel's
//! principal dimensions, so a file without `[contact]` still gets a hull that others cannot pass
//! through; the shipped files give their values with tags.
//!
//! ```toml
//! [contact]
//! outline_x_over_length = [-0.5, ..., 0.5]        # stations, fraction of the outline length, from CO
//! outline_half_breadth_over_half_beam = [...]    # half-breadth at each station, fraction of B/2
//! length_m = 32.0                                # outline length (default: LOA)
//! x_offset_m = 0.0                               # outline centre forward of CO
//! z_top_m = -2.1                                 # top of the side (deck/bulwark), body z, default −freeboard
//! belt_z_m = -1.6                                # height of the fender belt, body z (tugs)
//! point_spacing_m = 0.5                          # spacing of the contact points along the belt
//! [[contact.fender]]
//! name = "bow"  type = "..."  x_from_over_length = 0.3  x_to_over_length = 0.5
//! height_m = 1.0  compression = [...]  reaction_kn_m = [...]  limit = 0.55
//! damping_kn_s_m2 = 150.0  friction = 0.3
//! ```

use glam::{DVec2, DVec3};

use super::{ContactHull, ContactPoint, Fender, Outline, bare_hull};
use crate::config::{Check, Table};

/// What the reader needs to know of the vessel for the defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullDefaults {
    /// Length of the outline (overall length) [m].
    pub length_m: f64,
    /// Largest beam at the contact height [m].
    pub beam_m: f64,
    /// Freeboard: height of the side above CO (the waterline) [m].
    pub freeboard_m: f64,
    /// Deepest point below CO [m].
    pub draught_m: f64,
    /// True for a tug (fendered by default), false for a ship (bare hull).
    pub tug: bool,
}

/// Default ship outline (x/L from the outline's centre, b/(B/2)) [A]: a full-form tanker's loaded
/// waterline (parallel middle body from −0.30 L to +0.30 L, C_w ≈ 0.90 like KVLCC2's 0.8975) with
/// the stern counter and transom above the waterline aft and the raked stem forward.
const SHIP_X: [f64; 14] = [-0.5, -0.49, -0.47, -0.44, -0.40, -0.35, -0.30, 0.30, 0.36, 0.41, 0.45, 0.48, 0.495, 0.5];
const SHIP_B: [f64; 14] = [0.50, 0.62, 0.75, 0.86, 0.95, 0.99, 1.0, 1.0, 0.98, 0.92, 0.80, 0.60, 0.35, 0.12];

/// Default tug deck outline [A]: an ASD escort tug's sheer line, beamy aft with a wide transom for
/// the drives, full beam over the middle, a bluff round bow carrying the bow fender.
const TUG_X: [f64; 11] = [-0.5, -0.47, -0.40, -0.25, 0.10, 0.22, 0.32, 0.40, 0.45, 0.48, 0.5];
const TUG_B: [f64; 11] = [0.78, 0.88, 0.97, 1.0, 1.0, 0.96, 0.86, 0.70, 0.52, 0.36, 0.22];

fn default_fenders() -> Vec<(Fender, f64, f64)> {
    // [A] the two fender kinds of an escort tug (PIANC 2002 curve shapes, catalogue magnitudes
    // for the size class): a cylindrical bow fender 1.0 m high and W-section side belting.
    vec![
        (
            Fender {
                name: "bow (cylindrical 1000 × 500)".into(),
                height_m: 1.0,
                compression: vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55],
                reaction_n_m: vec![0.0, 1.2e5, 2.4e5, 3.5e5, 4.7e5, 6.5e5, 1.3e6],
                limit_fraction: 0.55,
                damping_n_s_m2: 1.5e5,
                friction: 0.3,
                hull_stiffness_n_m2: 2.0e8,
            },
            0.30,
            0.5,
        ),
        (
            Fender {
                name: "side belting (W-section 300)".into(),
                height_m: 0.3,
                compression: vec![0.0, 0.1, 0.2, 0.35, 0.45, 0.5],
                reaction_n_m: vec![0.0, 1.0e5, 2.0e5, 3.0e5, 3.3e5, 6.0e5],
                limit_fraction: 0.5,
                damping_n_s_m2: 1.0e5,
                friction: 0.3,
                hull_stiffness_n_m2: 2.0e8,
            },
            -0.5,
            0.30,
        ),
    ]
}

fn read_fender(t: Table<'_>) -> Option<(Fender, f64, f64)> {
    let name = t.string("name").map(str::to_string);
    t.allow(&["type", "source"]);
    let from = t.number("x_from_over_length", Check::Range(-0.5, 0.5));
    let to = t.number("x_to_over_length", Check::Range(-0.5, 0.5));
    let height = t.number("height_m", Check::Range(0.01, 5.0));
    let compression = t.numbers("compression", Check::Range(0.0, 1.0));
    let reaction = t.numbers("reaction_kn_m", Check::Range(0.0, 1.0e5));
    let limit = t.number("limit", Check::Range(0.05, 1.0));
    let damping = t.number_or("damping_kn_s_m2", 0.0, Check::Range(0.0, 1.0e5));
    let friction = t.number_or("friction", 0.3, Check::Range(0.0, 1.5));
    let hull = t.number_or("hull_stiffness_kn_m2", 2.0e5, Check::Range(1.0, 1.0e7));
    if let (Some(a), Some(b)) = (from, to)
        && b <= a
    {
        t.report("x_to_over_length", format!("the fender must end forward of where it starts ({a})"));
        return None;
    }
    let f = Fender {
        name: name?,
        height_m: height?,
        compression: compression?,
        reaction_n_m: reaction?.iter().map(|r| r * 1e3).collect(),
        limit_fraction: limit?,
        damping_n_s_m2: damping * 1e3,
        friction,
        hull_stiffness_n_m2: hull * 1e3,
    };
    if let Err(e) = f.validate() {
        t.report("compression", e);
        return None;
    }
    t.finish();
    Some((f, from?, to?))
}

/// Reads `[contact]` (or builds the defaults) for a vessel.
pub fn read_contact(root: &Table<'_>, d: HullDefaults) -> Option<ContactHull> {
    let t = root.opt_table("contact");
    let (xs, bs) = match &t {
        Some(t) if t.contains("outline_x_over_length") || t.contains("outline_half_breadth_over_half_beam") => (
            t.numbers("outline_x_over_length", Check::Range(-0.6, 0.6))?,
            t.numbers("outline_half_breadth_over_half_beam", Check::Range(0.0, 1.2))?,
        ),
        _ if d.tug => (TUG_X.to_vec(), TUG_B.to_vec()),
        _ => (SHIP_X.to_vec(), SHIP_B.to_vec()),
    };
    let num = |key: &str, default: f64, check: Check| t.as_ref().map_or(default, |t| t.number_or(key, default, check));
    let length = num("length_m", d.length_m, Check::Range(0.1, 2000.0));
    let x_offset = num("x_offset_m", 0.0, Check::Range(-1000.0, 1000.0));
    let z_top = num("z_top_m", -d.freeboard_m, Check::Range(-100.0, 0.0));
    let belt_z = num("belt_z_m", -d.freeboard_m, Check::Range(-100.0, 100.0));
    let spacing = num("point_spacing_m", if d.tug { 0.5 } else { 2.0 }, Check::Range(0.05, 10.0));
    let half_beam = 0.5 * d.beam_m;
    let hull_line = match Outline::new(xs.iter().map(|x| x * length + x_offset).collect(), bs.iter().map(|b| b * half_beam).collect()) {
        Ok(o) => o,
        Err(e) => {
            match &t {
                Some(t) => t.report("outline_x_over_length", e.to_string()),
                None => root.report("contact", e.to_string()),
            }
            return None;
        }
    };
    let fender_specs = match &t {
        Some(t) if t.contains("fender") => t.tables("fender").into_iter().map(read_fender).collect::<Option<Vec<_>>>()?,
        _ if d.tug => default_fenders(),
        _ => Vec::new(),
    };
    if let Some(t) = t {
        t.allow(&["source", "description"]);
        t.finish();
    }
    let fendered = !fender_specs.is_empty();
    let (fenders, ranges): (Vec<Fender>, Vec<(f64, f64)>) = if fendered {
        fender_specs.into_iter().map(|(f, a, b)| (f, (a * length + x_offset, b * length + x_offset))).unzip()
    } else {
        (vec![bare_hull()], vec![(f64::NEG_INFINITY, f64::INFINITY)])
    };
    // Points on the outer face: the hull line offset by the fender height along its normal.
    let poly = hull_line.polygon();
    let perimeter: f64 = (0..poly.len()).map(|i| (poly[(i + 1) % poly.len()] - poly[i]).length()).sum();
    if perimeter.is_nan() || perimeter / spacing > 100_000.0 {
        let msg = format!("{perimeter:.3e} m of outline at {spacing} m spacing would need more than 100 000 contact points");
        root.report("contact", msg);
        return None;
    }
    let mut points = Vec::new();
    let m = poly.len();
    for i in 0..m {
        let (a, b) = (poly[i], poly[(i + 1) % m]);
        let e = b - a;
        let len = e.length();
        if len <= 0.0 {
            continue;
        }
        let outward = DVec2::new(e.y, -e.x) / len * winding_sign(&poly);
        let n = (len / spacing).ceil().max(1.0) as usize;
        for j in 0..n {
            let c = a + e * ((j as f64 + 0.5) / n as f64);
            let k = ranges.iter().position(|(lo, hi)| c.x >= *lo && c.x <= *hi).unwrap_or(ranges.len() - 1);
            let h = if fendered { fenders[k].height_m } else { 0.0 };
            let p = c + outward * h;
            points.push(ContactPoint { position_m: DVec3::new(p.x, p.y, belt_z), length_m: len / n as f64, fender: k });
        }
    }
    let outer = if fendered {
        let height_at = |x: f64| ranges.iter().position(|(lo, hi)| x >= *lo && x <= *hi).map_or(0.0, |k| fenders[k].height_m);
        hull_line.grown(height_at)
    } else {
        hull_line
    };
    Some(ContactHull::new(outer, z_top.min(belt_z), d.draught_m, fenders, points, fendered))
}

/// +1 when the polygon's outward normal of edge e is (e.y, −e.x)/|e|, −1 otherwise.
fn winding_sign(poly: &[DVec2]) -> f64 {
    let m = poly.len();
    let area2: f64 = (0..m).map(|i| poly[i].x * poly[(i + 1) % m].y - poly[(i + 1) % m].x * poly[i].y).sum();
    // Counter-clockwise in the (x, y) plane (positive area): outward is (e.y, −e.x).
    if area2 > 0.0 { 1.0 } else { -1.0 }
}
