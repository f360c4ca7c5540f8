//! A current that varies in space (and optionally in time): a field on a rectilinear grid read
//! from a CSV file, interpolated bilinearly in space and linearly in time (the project's
//! environment reference §2.3: "the general form is a gridded (x, y, t) field with bilinear
//! interpolation"). [`Current`] is what the world holds: a uniform current or a field.
//!
//! ## The file
//!
//! ```text
//! # comment lines start with '#'; blank lines are skipped
//! t_s,north_m,east_m,speed_kn,towards_deg
//! 0,0,-1000,0.8,0
//! 0,0,0,2.0,0
//! ...
//! ```
//!
//! * The header names the columns, in any order: `north_m`, `east_m` (the node's position in
//!   the scenario's earth frame, NED, metres), `speed_kn` (≥ 0, at most 10 kn, as a uniform
//!   current) and `towards_deg` (the set: the direction the water flows towards, degrees from
//!   north, in [−360, 360]), and optionally `t_s` (the node's time level, seconds of simulated
//!   time). Plain comma-separated numbers; no quoting.
//! * The nodes form a regular (rectilinear) grid: every combination of the distinct `north_m`,
//!   `east_m` (and `t_s`) values in the file is given exactly once, in any row order; the
//!   spacing may vary along an axis.
//! * An axis with a single value is allowed: the field is then constant along it (one row of
//!   nodes is a field that varies only east–west; one node is a uniform current; no `t_s`
//!   column, or a single time level, is a steady field).
//! * Every problem is reported as `file:line:column: column name: what was expected` (all of
//!   them, up to [`MAX_PROBLEMS`]): a wrong or missing header name, a row with the wrong number
//!   of fields, a value that is no finite number or out of range, a node given twice, a node of
//!   the grid missing. The file must be a regular file of at most
//!   [`crate::config::MAX_FILE_BYTES`] (a FIFO or a device is refused, as for every input file).
//!
//! ## Interpolation
//!
//! * [A] The north and east **velocity components** are interpolated, not speed and direction:
//!   a tide turning between two levels passes through slack water instead of swinging round at
//!   full speed, and a direction near 0°/360° needs no wrapping.
//! * Bilinear in (north, east) within a cell, linear in time between levels: the field is
//!   continuous, exact at the nodes, the mean of the four nodes at a cell's centre.
//! * [A] Outside the grid the value of the nearest edge is held (clamped, per axis): a vessel
//!   leaving the surveyed area keeps the last known stream rather than meeting an extrapolated
//!   one that grows without bound. Before the first time level the first holds, after the last
//!   the last (a run longer than the tidal data keeps its last state rather than stopping).
//!   Where a value is held the field's gradient along that axis is zero.
//!
//! ## The water's acceleration
//!
//! [`CurrentField::sample`] also gives the water's own acceleration there, the material
//! derivative Dv_c/Dt = ∂v_c/∂t + (v_c·∇)v_c of the interpolated field. The world adds it to each
//! vessel's acceleration over the ground (`world.rs`): [A] the pressure gradient that
//! accelerates the water acts on the displaced volume too (Froude–Krylov, ρ∇·Dv_c/Dt, which for a
//! floating body is its mass) and the added mass reacts only to the acceleration relative to the
//! water (the "independent flow fields" form of Morison's equation), so a vessel at rest in the
//! water is carried by the stream like the water around it, with no drag needed to drag it along.
//! The exact equations of a body in a non-uniform flow add vorticity and strain terms (Thomasson
//! & Woolsey 2013, IEEE JOE 38(2)) that are left out.

use std::path::Path;
use std::sync::Arc;

use glam::DVec3;

use crate::config::{Document, Problem, Problems};

/// The columns a field file has (`t_s` optional).
pub const COLUMNS: [&str; 5] = ["north_m", "east_m", "speed_kn", "towards_deg", "t_s"];

/// Largest current speed a node may have [kn] (as a uniform current in a scenario).
pub const MAX_SPEED_KN: f64 = 10.0;

/// Problems listed per file before the rest are only counted.
pub const MAX_PROBLEMS: usize = 20;

/// Missing nodes listed before the rest are only counted.
const MAX_MISSING_LISTED: usize = 5;

/// The current a vessel or a towline node sees at a point: the water's velocity and its
/// acceleration (the material derivative), both NED and horizontal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CurrentSample {
    /// The water's velocity v_c, NED [m/s].
    pub velocity_ned: DVec3,
    /// The water's acceleration Dv_c/Dt = ∂v_c/∂t + (v_c·∇)v_c, NED [m/s²].
    pub acceleration_ned: DVec3,
}

/// The current of the world: uniform and steady, or a field.
#[derive(Clone, Debug, PartialEq)]
pub enum Current {
    /// The same velocity everywhere and always, NED [m/s] (zero: still water).
    Uniform(DVec3),
    /// A field on a grid (shared: the world is cloned for snapshots).
    Field(Arc<CurrentField>),
}

impl Default for Current {
    fn default() -> Self {
        Current::Uniform(DVec3::ZERO)
    }
}

impl Current {
    /// True in still water (a uniform zero current): the dynamics skip the current altogether.
    pub fn is_still(&self) -> bool {
        matches!(self, Current::Uniform(v) if *v == DVec3::ZERO)
    }

    /// The water's velocity at (north, east) [m] and time `t_s` [s], NED [m/s].
    pub fn velocity_ned(&self, north_m: f64, east_m: f64, t_s: f64) -> DVec3 {
        match self {
            Current::Uniform(v) => *v,
            Current::Field(f) => f.velocity_ned(north_m, east_m, t_s),
        }
    }

    /// The water's velocity and acceleration at (north, east) [m] and time `t_s` [s].
    pub fn sample(&self, north_m: f64, east_m: f64, t_s: f64) -> CurrentSample {
        match self {
            Current::Uniform(v) => CurrentSample { velocity_ned: *v, acceleration_ned: DVec3::ZERO },
            Current::Field(f) => f.sample(north_m, east_m, t_s),
        }
    }

    /// The field, if the current is one.
    pub fn field(&self) -> Option<&CurrentField> {
        match self {
            Current::Uniform(_) => None,
            Current::Field(f) => Some(f),
        }
    }
}

/// A current field on a rectilinear (north, east) grid with optional time levels.
#[derive(Clone, Debug, PartialEq)]
pub struct CurrentField {
    label: String,
    north_m: Vec<f64>,
    east_m: Vec<f64>,
    t_s: Vec<f64>,
    /// (v_N, v_E) [m/s] of node (k, i, j) at index (k·n_north + i)·n_east + j.
    nodes: Vec<[f64; 2]>,
}

/// Where a coordinate falls on an axis: the two nodes around it, the fraction between them, and
/// the inverse spacing for the gradient (zero where the value is held: outside, or one node).
#[derive(Clone, Copy, Debug)]
struct Bracket {
    lo: usize,
    hi: usize,
    frac: f64,
    inv_width: f64,
}

fn bracket(axis: &[f64], x: f64) -> Bracket {
    let n = axis.len();
    if n < 2 {
        return Bracket { lo: 0, hi: 0, frac: 0.0, inv_width: 0.0 };
    }
    if x < axis[0] {
        return Bracket { lo: 0, hi: 1, frac: 0.0, inv_width: 0.0 };
    }
    if x >= axis[n - 1] {
        return Bracket { lo: n - 2, hi: n - 1, frac: 1.0, inv_width: 0.0 };
    }
    // axis[lo] <= x < axis[lo + 1] (a NaN x falls through to lo = 0 with a NaN fraction).
    let lo = axis.partition_point(|v| *v <= x).saturating_sub(1).min(n - 2);
    let w = axis[lo + 1] - axis[lo];
    Bracket { lo, hi: lo + 1, frac: (x - axis[lo]) / w, inv_width: 1.0 / w }
}

/// a + (b − a)·f, exactly a at f = 0 and b at f = 1, and exactly a everywhere when a = b (a
/// uniform field is the uniform current to the bit).
fn lerp(a: f64, b: f64, f: f64) -> f64 {
    if f <= 0.0 {
        a
    } else if f >= 1.0 {
        b
    } else {
        a + (b - a) * f
    }
}

fn lerp2(a: [f64; 2], b: [f64; 2], f: f64) -> [f64; 2] {
    [lerp(a[0], b[0], f), lerp(a[1], b[1], f)]
}

fn slope2(a: [f64; 2], b: [f64; 2], inv_width: f64) -> [f64; 2] {
    if inv_width == 0.0 { [0.0, 0.0] } else { [(b[0] - a[0]) * inv_width, (b[1] - a[1]) * inv_width] }
}

/// The interpolated velocity and its two spatial derivatives at one time level.
#[derive(Clone, Copy)]
struct Level {
    v: [f64; 2],
    d_north: [f64; 2],
    d_east: [f64; 2],
}

impl CurrentField {
    /// Reads a field file (format in the module docs); `label` names it in messages.
    pub fn read(path: &Path) -> Result<Self, Problems> {
        let doc = Document::read(path)?;
        Self::from_csv(doc.label(), doc.text())
    }

    /// A field from CSV text; `label` names the file in messages.
    pub fn from_csv(label: &str, text: &str) -> Result<Self, Problems> {
        Reader::new(label).read(text)
    }

    /// A field from its axes and node velocities (v_N, v_E) [m/s], node (k, i, j) at index
    /// (k·n_north + i)·n_east + j; `None` unless every axis is strictly increasing and finite,
    /// non-empty, and the nodes fill the grid with finite values.
    pub fn from_nodes(label: &str, north_m: Vec<f64>, east_m: Vec<f64>, t_s: Vec<f64>, nodes: Vec<[f64; 2]>) -> Option<Self> {
        let increasing = |a: &[f64]| !a.is_empty() && a.iter().all(|x| x.is_finite()) && a.windows(2).all(|w| w[0] < w[1]);
        let count = north_m.len().checked_mul(east_m.len())?.checked_mul(t_s.len())?;
        let ok = increasing(&north_m)
            && increasing(&east_m)
            && increasing(&t_s)
            && nodes.len() == count
            && nodes.iter().all(|v| v[0].is_finite() && v[1].is_finite());
        ok.then(|| Self { label: label.to_string(), north_m, east_m, t_s, nodes })
    }

    /// The file it was read from, as named in messages.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// The grid's north coordinates [m], increasing.
    pub fn north_m(&self) -> &[f64] {
        &self.north_m
    }

    /// The grid's east coordinates [m], increasing.
    pub fn east_m(&self) -> &[f64] {
        &self.east_m
    }

    /// The time levels [s], increasing (one level: a steady field).
    pub fn t_s(&self) -> &[f64] {
        &self.t_s
    }

    /// True when the field has a single time level.
    pub fn is_steady(&self) -> bool {
        self.t_s.len() < 2
    }

    /// Node (k, i, j)'s velocity (v_N, v_E) [m/s].
    fn node(&self, k: usize, i: usize, j: usize) -> [f64; 2] {
        self.nodes[(k * self.north_m.len() + i) * self.east_m.len() + j]
    }

    fn level(&self, k: usize, n: Bracket, e: Bracket) -> Level {
        let (a, b) = (self.node(k, n.lo, e.lo), self.node(k, n.lo, e.hi));
        let (c, d) = (self.node(k, n.hi, e.lo), self.node(k, n.hi, e.hi));
        let south = lerp2(a, b, e.frac);
        let north = lerp2(c, d, e.frac);
        Level {
            v: lerp2(south, north, n.frac),
            d_north: slope2(south, north, n.inv_width),
            d_east: lerp2(slope2(a, b, e.inv_width), slope2(c, d, e.inv_width), n.frac),
        }
    }

    /// The water's velocity at (north, east) [m] and time `t_s` [s], NED [m/s] (z = 0).
    pub fn velocity_ned(&self, north_m: f64, east_m: f64, t_s: f64) -> DVec3 {
        self.sample(north_m, east_m, t_s).velocity_ned
    }

    /// The water's velocity and acceleration Dv_c/Dt = ∂v_c/∂t + (v_c·∇)v_c at (north, east)
    /// [m] and time `t_s` [s] (see the module docs).
    pub fn sample(&self, north_m: f64, east_m: f64, t_s: f64) -> CurrentSample {
        let (n, e, t) = (bracket(&self.north_m, north_m), bracket(&self.east_m, east_m), bracket(&self.t_s, t_s));
        let (l0, l1) = (self.level(t.lo, n, e), self.level(t.hi, n, e));
        let v = lerp2(l0.v, l1.v, t.frac);
        let d_north = lerp2(l0.d_north, l1.d_north, t.frac);
        let d_east = lerp2(l0.d_east, l1.d_east, t.frac);
        let d_t = slope2(l0.v, l1.v, t.inv_width);
        let acc = [0, 1].map(|c| d_t[c] + d_north[c] * v[0] + d_east[c] * v[1]);
        CurrentSample { velocity_ned: DVec3::new(v[0], v[1], 0.0), acceleration_ned: DVec3::new(acc[0], acc[1], 0.0) }
    }
}

/// One data row of a field file.
struct Row {
    line: usize,
    /// Character column (1-based) where each header column's field starts on this line.
    columns: Vec<usize>,
    t_s: f64,
    north_m: f64,
    east_m: f64,
    velocity: [f64; 2],
}

/// Reads one file, collecting its problems.
struct Reader {
    label: String,
    problems: Vec<Problem>,
    more: usize,
}

/// The fields of a line with the 1-based character column where each starts.
fn split_fields(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for part in line.split(',') {
        let lead = part.len() - part.trim_start().len();
        out.push((line[..start + lead].chars().count() + 1, part.trim()));
        start += part.len() + 1;
    }
    out
}

impl Reader {
    fn new(label: &str) -> Self {
        Self { label: label.to_string(), problems: Vec::new(), more: 0 }
    }

    fn report(&mut self, line: usize, column: usize, field: &str, message: String) {
        if self.problems.len() < MAX_PROBLEMS {
            self.problems.push(Problem { file: self.label.clone(), line, column, field: field.to_string(), message });
        } else {
            self.more += 1;
        }
    }

    fn finish(mut self) -> Problems {
        if self.more > 0 {
            let more = self.more;
            self.problems.push(Problem {
                file: self.label.clone(),
                line: 0,
                column: 0,
                field: String::new(),
                message: format!("and {more} more problem(s) not listed"),
            });
        }
        Problems(self.problems)
    }

    /// The header's column indices of (north_m, east_m, speed_kn, towards_deg, t_s).
    fn header(&mut self, line: usize, text: &str) -> Option<[Option<usize>; 5]> {
        let mut at: [Option<usize>; 5] = [None; 5];
        let expected = "north_m, east_m, speed_kn, towards_deg and optionally t_s";
        let mut ok = true;
        for (k, (column, name)) in split_fields(text).into_iter().enumerate() {
            match COLUMNS.iter().position(|c| *c == name) {
                Some(c) if at[c].is_some() => {
                    self.report(line, column, name, format!("the column {name} is named twice in the header"));
                    ok = false;
                }
                Some(c) => at[c] = Some(k),
                None => {
                    let hint = match name {
                        "speed_m_s" | "speed" => "; the speed is in knots: speed_kn",
                        "towards" | "direction_deg" | "from_deg" | "direction" => {
                            "; the direction is the set, the way the water flows: towards_deg"
                        }
                        "x_m" | "north" | "n_m" => "; the position is north_m, east_m",
                        "y_m" | "east" | "e_m" => "; the position is north_m, east_m",
                        "t" | "time_s" | "time" => "; the time level is t_s",
                        _ => "",
                    };
                    let shown = if name.is_empty() { "an empty name".to_string() } else { format!("\"{}\"", name.escape_debug()) };
                    self.report(line, column, name, format!("unknown column {shown}: expected {expected}{hint}"));
                    ok = false;
                }
            }
        }
        for (c, name) in COLUMNS.iter().enumerate().take(4) {
            if at[c].is_none() {
                self.report(line, 1, name, format!("the header has no {name} column (expected {expected})"));
                ok = false;
            }
        }
        ok.then_some(at)
    }

    /// One value of a data row, checked.
    fn value(&mut self, line: usize, column: usize, name: &str, text: &str) -> Option<f64> {
        let unit = match name {
            "north_m" | "east_m" => " in metres",
            "speed_kn" => " in knots",
            "towards_deg" => " in degrees",
            _ => " in seconds",
        };
        let x = match text.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            Ok(x) => {
                self.report(line, column, name, format!("expected a finite number{unit}, got {x}"));
                return None;
            }
            Err(_) => {
                let got = if text.is_empty() { "nothing".to_string() } else { format!("\"{}\"", text.escape_debug()) };
                self.report(line, column, name, format!("expected a number{unit}, got {got}"));
                return None;
            }
        };
        let bad = match name {
            "speed_kn" if x < 0.0 => Some(format!("must be ≥ 0 (the speed; its direction is towards_deg), got {x}")),
            "speed_kn" if x > MAX_SPEED_KN => Some(format!("must be in [0, {MAX_SPEED_KN}] kn, got {x}")),
            "towards_deg" if !(-360.0..=360.0).contains(&x) => Some(format!("must be in [-360, 360], got {x}")),
            _ => None,
        };
        match bad {
            Some(m) => {
                self.report(line, column, name, m);
                None
            }
            None => Some(x),
        }
    }

    fn row(&mut self, line: usize, text: &str, at: &[Option<usize>; 5], width: usize) -> Option<Row> {
        let fields = split_fields(text);
        if fields.len() != width {
            let name = if fields.len() < width { COLUMNS[at.iter().position(|a| *a == Some(fields.len())).unwrap_or(0)] } else { "" };
            self.report(
                line,
                fields.last().map_or(1, |f| f.0),
                name,
                format!("expected {width} comma-separated values (as the header), got {}", fields.len()),
            );
            return None;
        }
        let mut values = [0.0; 5];
        let mut ok = true;
        for (c, name) in COLUMNS.iter().enumerate() {
            let Some(k) = at[c] else { continue };
            match self.value(line, fields[k].0, name, fields[k].1) {
                Some(x) => values[c] = x,
                None => ok = false,
            }
        }
        let [north_m, east_m, speed_kn, towards_deg, t_s] = values;
        let v = crate::units::kn_to_m_s(speed_kn);
        let a = towards_deg.to_radians();
        let columns = COLUMNS.iter().enumerate().map(|(c, _)| at[c].map_or(1, |k| fields[k].0)).collect();
        ok.then(|| Row { line, columns, t_s, north_m, east_m, velocity: [v * a.cos(), v * a.sin()] })
    }

    fn read(mut self, text: &str) -> Result<CurrentField, Problems> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut at = None;
        let mut header_line = 0;
        let mut width = 0;
        let mut rows = Vec::new();
        let mut header_ok = true;
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let body = raw.trim();
            if body.is_empty() || body.starts_with('#') {
                continue;
            }
            if header_line == 0 {
                header_line = line;
                width = split_fields(raw).len();
                at = self.header(line, raw);
                header_ok = at.is_some();
                continue;
            }
            if let Some(columns) = &at
                && let Some(r) = self.row(line, raw, columns, width)
            {
                rows.push(r);
            }
        }
        if header_line == 0 {
            self.report(
                1,
                1,
                "",
                "no header: expected a first line north_m,east_m,speed_kn,towards_deg (and optionally t_s), then one row per node".into(),
            );
            return Err(self.finish());
        }
        if header_ok && rows.is_empty() && self.problems.is_empty() {
            self.report(header_line, 1, "", "no data rows after the header: expected one row per node of the grid".into());
        }
        if !self.problems.is_empty() {
            return Err(self.finish());
        }
        let has_time = at.is_some_and(|a| a[4].is_some());
        let axis = |f: &dyn Fn(&Row) -> f64| {
            let mut a: Vec<f64> = rows.iter().map(f).collect();
            a.sort_by(f64::total_cmp);
            a.dedup_by(|x, y| x == y);
            a
        };
        let north = axis(&|r: &Row| r.north_m);
        let east = axis(&|r: &Row| r.east_m);
        let times = axis(&|r: &Row| r.t_s);
        let index = |a: &[f64], x: f64| a.partition_point(|v| *v < x);
        let key = |r: &Row| (index(&times, r.t_s), index(&north, r.north_m), index(&east, r.east_m));
        let describe = |k: usize, i: usize, j: usize| {
            let t = if has_time { format!(", t_s = {}", times[k]) } else { String::new() };
            format!("north_m = {}, east_m = {}{t}", north[i], east[j])
        };
        let mut seen: std::collections::HashMap<(usize, usize, usize), usize> = std::collections::HashMap::with_capacity(rows.len());
        for r in &rows {
            let (k, i, j) = key(r);
            if let Some(first) = seen.get(&(k, i, j)) {
                let message = format!("the node {} is given again (first on line {first}): give every node once", describe(k, i, j));
                self.report(r.line, r.columns[0], "north_m", message);
            } else {
                seen.insert((k, i, j), r.line);
            }
        }
        let grid = [times.len(), north.len(), east.len()];
        let count = grid.iter().try_fold(1usize, |acc, &n| acc.checked_mul(n)).unwrap_or(usize::MAX);
        if count > seen.len() {
            let mut listed = 0;
            'search: for k in 0..grid[0] {
                for i in 0..grid[1] {
                    for j in 0..grid[2] {
                        if seen.contains_key(&(k, i, j)) {
                            continue;
                        }
                        // Point at a row of the same north_m (same time level first): its east_m
                        // (or t_s) column is where the node's row is missing.
                        let same_level = rows.iter().find(|r| key(r).0 == k && key(r).1 == i);
                        let (r, column, field) = match same_level {
                            Some(r) => (r, r.columns[1], "east_m"),
                            None => match rows.iter().find(|r| key(r).1 == i) {
                                Some(r) => (r, r.columns[4], "t_s"),
                                None => continue,
                            },
                        };
                        let message = format!(
                            "no row for the node {}: the rows give {} north_m × {} east_m{} values, a grid of {count} nodes, of which {} are given; every node of the grid must be given once",
                            describe(k, i, j),
                            grid[1],
                            grid[2],
                            if has_time { format!(" × {} t_s", grid[0]) } else { String::new() },
                            seen.len()
                        );
                        self.report(r.line, column, field, message);
                        listed += 1;
                        if listed == MAX_MISSING_LISTED {
                            break 'search;
                        }
                    }
                }
            }
            let unlisted = count - seen.len() - listed;
            if unlisted > 0 {
                self.report(0, 0, "", format!("and {unlisted} more node(s) of the grid have no row"));
            }
        }
        if !self.problems.is_empty() {
            return Err(self.finish());
        }
        let mut nodes = vec![[0.0; 2]; count];
        for r in &rows {
            let (k, i, j) = key(r);
            nodes[(k * grid[1] + i) * grid[2] + j] = r.velocity;
        }
        Ok(CurrentField { label: self.label, north_m: north, east_m: east, t_s: times, nodes })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::kn_to_m_s;

    /// A 3 × 2 grid with two time levels, the values chosen so that no two nodes agree.
    fn field() -> CurrentField {
        let mut text = String::from("# test\nt_s,north_m,east_m,speed_kn,towards_deg\n");
        for (k, t) in [0.0, 600.0].iter().enumerate() {
            for (i, n) in [0.0, 100.0, 300.0].iter().enumerate() {
                for (j, e) in [-50.0, 50.0].iter().enumerate() {
                    let speed = 0.5 + 0.3 * i as f64 + 0.2 * j as f64 + 1.0 * k as f64;
                    let towards = 10.0 * i as f64 + 40.0 * j as f64 + 90.0 * k as f64;
                    text.push_str(&format!("{t},{n},{e},{speed},{towards}\n"));
                }
            }
        }
        CurrentField::from_csv("f.csv", &text).expect("field")
    }

    fn node_velocity(speed_kn: f64, towards_deg: f64) -> DVec3 {
        let (v, a) = (kn_to_m_s(speed_kn), towards_deg.to_radians());
        DVec3::new(v * a.cos(), v * a.sin(), 0.0)
    }

    #[test]
    fn nodes_are_exact_and_cell_centres_are_the_mean_of_their_four_nodes() {
        let f = field();
        for (k, t) in [0.0, 600.0].iter().enumerate() {
            for (i, n) in [0.0, 100.0, 300.0].iter().enumerate() {
                for (j, e) in [-50.0, 50.0].iter().enumerate() {
                    let want = node_velocity(
                        0.5 + 0.3 * i as f64 + 0.2 * j as f64 + k as f64,
                        10.0 * i as f64 + 40.0 * j as f64 + 90.0 * k as f64,
                    );
                    assert_eq!(f.velocity_ned(*n, *e, *t), want, "node ({t}, {n}, {e})");
                }
            }
            // Cell centres: the mean of the four corners (to round-off).
            for (n0, n1) in [(0.0, 100.0), (100.0, 300.0)] {
                let corners = [(n0, -50.0), (n0, 50.0), (n1, -50.0), (n1, 50.0)];
                let mean = corners.iter().map(|(n, e)| f.velocity_ned(*n, *e, *t)).sum::<DVec3>() / 4.0;
                let centre = f.velocity_ned(0.5 * (n0 + n1), 0.0, *t);
                assert!((centre - mean).length() < 1e-15, "centre of ({n0}, {n1}) at {t}: {centre} vs {mean}");
            }
        }
    }

    #[test]
    fn time_is_linear_between_levels_and_held_outside_them() {
        let f = field();
        let (n, e) = (180.0, 12.0);
        let (a, b) = (f.velocity_ned(n, e, 0.0), f.velocity_ned(n, e, 600.0));
        assert!((a - b).length() > 0.1, "the levels differ");
        for t in [150.0, 300.0, 450.0] {
            let want = a + (b - a) * (t / 600.0);
            assert!((f.velocity_ned(n, e, t) - want).length() < 1e-15, "t = {t}");
        }
        assert_eq!(f.velocity_ned(n, e, -100.0), a);
        assert_eq!(f.velocity_ned(n, e, 1e6), b);
        // ∂v/∂t between the levels.
        let s = f.sample(n, e, 300.0);
        let grad_n = (f.velocity_ned(n + 0.01, e, 300.0) - f.velocity_ned(n - 0.01, e, 300.0)) / 0.02;
        let grad_e = (f.velocity_ned(n, e + 0.01, 300.0) - f.velocity_ned(n, e - 0.01, 300.0)) / 0.02;
        let v = s.velocity_ned;
        let want = (b - a) / 600.0 + grad_n * v.x + grad_e * v.y;
        assert!((s.acceleration_ned - want).length() < 1e-9, "{} vs {want}", s.acceleration_ned);
    }

    #[test]
    fn outside_the_grid_the_edge_holds_and_its_gradient_is_zero() {
        let f = field();
        assert_eq!(f.velocity_ned(-500.0, -400.0, 0.0), f.velocity_ned(0.0, -50.0, 0.0));
        assert_eq!(f.velocity_ned(900.0, 30.0, 0.0), f.velocity_ned(300.0, 30.0, 0.0));
        assert_eq!(f.velocity_ned(120.0, 400.0, 0.0), f.velocity_ned(120.0, 50.0, 0.0));
        assert_eq!(f.sample(-500.0, -400.0, -5.0).acceleration_ned, DVec3::ZERO);
        assert!(f.velocity_ned(f64::NAN, 0.0, 0.0).x.is_nan(), "a NaN position gives NaN, never a panic");
    }

    #[test]
    fn a_single_row_or_node_is_constant_along_its_axis() {
        let f = CurrentField::from_csv("r.csv", "north_m,east_m,speed_kn,towards_deg\n0,0,1,90\n0,100,2,90\n").expect("one row");
        assert!(f.is_steady() && f.north_m().len() == 1);
        let v = f.velocity_ned(-1234.0, 50.0, 0.0);
        assert!((v.y - kn_to_m_s(1.5)).abs() < 1e-12 && v.x.abs() < 1e-12, "{v}");
        let one = CurrentField::from_csv("u.csv", "north_m,east_m,speed_kn,towards_deg\n5,5,1.5,120\n").expect("one node");
        assert_eq!(one.velocity_ned(1e4, -1e4, 99.0), node_velocity(1.5, 120.0));
        assert_eq!(one.sample(0.0, 0.0, 0.0).acceleration_ned, DVec3::ZERO);
    }

    fn problems(text: &str) -> Vec<Problem> {
        CurrentField::from_csv("c.csv", text).expect_err("a bad file").0
    }

    #[test]
    fn bad_files_name_line_column_and_what_was_expected() {
        let head = "north_m,east_m,speed_kn,towards_deg\n";
        let p = problems(&format!("{head}0,0,1,90\n0,100,abc,90\n"));
        assert_eq!((p[0].line, p[0].column, p[0].field.as_str()), (3, 7, "speed_kn"), "{p:?}");
        assert!(p[0].to_string().starts_with("c.csv:3:7: speed_kn: expected a number in knots, got \"abc\""), "{}", p[0]);
        let p = problems(&format!("{head}0,0,-1,90\n0,100,1,nan\n"));
        assert!(p[0].field == "speed_kn" && p[0].message.contains("≥ 0"), "{p:?}");
        assert!(p[1].field == "towards_deg" && p[1].message.contains("finite"), "{p:?}");
        let p = problems("north_m,east_m,speed,towards_deg\n0,0,1,90\n");
        assert!(p.iter().any(|q| q.line == 1 && q.column == 16 && q.field == "speed" && q.message.contains("speed_kn")), "{p:?}");
        assert!(p.iter().any(|q| q.field == "speed_kn" && q.message.contains("no speed_kn column")), "{p:?}");
        let p = problems(&format!("{head}0,0,1,90\n0,100,1,90\n100,0,1,90\n"));
        assert_eq!(p.len(), 1, "{p:?}");
        assert!(p[0].line == 4 && p[0].field == "east_m" && p[0].message.contains("north_m = 100, east_m = 100"), "{p:?}");
        let p = problems(&format!("{head}0,0,1,90\n0,100,1,90\n0,0,2,90\n"));
        assert!(p[0].line == 4 && p[0].field == "north_m" && p[0].message.contains("first on line 2"), "{p:?}");
        let p = problems(&format!("{head}0,0,1\n"));
        assert!(p[0].line == 2 && p[0].message.contains("expected 4"), "{p:?}");
        assert!(problems("# nothing\n\n")[0].message.contains("no header"));
        assert!(problems(head)[0].message.contains("no data rows"));
        let many: String = (0..50).map(|k| format!("{k},0,x,0\n")).collect();
        let p = problems(&format!("{head}{many}"));
        assert_eq!(p.len(), MAX_PROBLEMS + 1);
        assert!(p[MAX_PROBLEMS].message.contains("30 more"), "{:?}", p[MAX_PROBLEMS]);
    }

    #[test]
    fn a_missing_time_level_node_points_at_the_t_s_column() {
        let text = "t_s,north_m,east_m,speed_kn,towards_deg\n0,0,0,1,0\n0,10,0,1,0\n60,0,0,1,0\n";
        let p = problems(text);
        assert_eq!(p.len(), 1, "{p:?}");
        assert!(p[0].line == 3 && p[0].field == "t_s" && p[0].column == 1 && p[0].message.contains("t_s = 60"), "{p:?}");
    }

    #[test]
    fn uniform_nodes_give_the_uniform_current_to_the_bit() {
        let v = node_velocity(1.5, 120.0);
        let f = CurrentField::from_nodes("n", vec![0.0, 7.0, 100.0], vec![-3.0, 3.0], vec![0.0, 50.0], vec![[v.x, v.y]; 12]).expect("grid");
        for p in [(1.234, 0.5, 3.3), (99.0, -2.9, 49.9), (-5.0, 8.0, 80.0)] {
            let s = f.sample(p.0, p.1, p.2);
            assert_eq!(s.velocity_ned, v);
            assert_eq!(s.acceleration_ned, DVec3::ZERO);
        }
        assert!(CurrentField::from_nodes("n", vec![1.0, 0.0], vec![0.0], vec![0.0], vec![[0.0; 2]; 2]).is_none());
    }
}
