//! The report's charts as inline SVG (no script, no external reference): time histories with
//! threshold lines and breach markers, the track of the vessels on equal axes (north up, east to
//! the right) with their outlines at regular times, and the event timeline. Every chart is
//! [`WIDTH`] wide with the same plotting column ([`LEFT`], [`PLOT_PX`]), so the time axes of the
//! histories and the timeline line up on the page. Ranges and tick texts come from the PNG
//! plotting layer ([`crate::plot`]); colours from its Okabe–Ito palette. Text read from files is
//! escaped here.

use std::fmt::Write as _;

use super::assessment::EventKind;
use super::decimate::thin_track;
use super::text::esc;
use crate::plot::{self, Panel, Series, Style};

/// An RGB colour.
pub type Rgb = (u8, u8, u8);

/// Chart width [px].
pub const WIDTH: f64 = 960.0;
/// Left edge of the plotting area [px].
pub const LEFT: f64 = 66.0;
/// Right margin [px].
const RIGHT: f64 = 18.0;
/// Width of the plotting area [px]: series are thinned to this many columns.
pub const PLOT_PX: usize = (WIDTH - LEFT - RIGHT) as usize;
/// Colour of thresholds and breaches (Okabe–Ito vermillion; no series uses it).
pub const BREACH_RGB: Rgb = plot::PALETTE[1];
/// Series colours: the palette without the breach colour and the yellow.
pub const SERIES_RGB: [Rgb; 6] =
    [plot::PALETTE[0], plot::PALETTE[2], plot::PALETTE[3], plot::PALETTE[4], plot::PALETTE[5], plot::PALETTE[6]];
/// Smallest drawn length of a vessel outline on the track [px].
pub const MIN_OUTLINE_PX: f64 = 10.0;

/// `#rrggbb`.
pub fn hex(c: Rgb) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// The colour of an event kind (timeline markers and the event table).
pub fn kind_rgb(kind: EventKind) -> Rgb {
    match kind {
        EventKind::Fault => (0, 0, 0),
        EventKind::Alarm => plot::PALETTE[4],
        EventKind::Contact => plot::PALETTE[3],
        EventKind::Breach => BREACH_RGB,
        EventKind::Trigger => plot::PALETTE[2],
        EventKind::Command => plot::PALETTE[0],
        EventKind::Other => (120, 120, 120),
    }
}

/// A marker of an event kind centred at `(x, y)`, with a hover text.
pub fn kind_marker(kind: EventKind, x: f64, y: f64, title: &str) -> String {
    let c = hex(kind_rgb(kind));
    let shape = match kind {
        EventKind::Fault => format!(r#"<path d="M{:.1},{:.1}l6,10h-12z" fill="{c}"/>"#, x, y - 6.0),
        EventKind::Alarm => format!(r#"<path d="M{:.1},{:.1}l6,6l-6,6l-6,-6z" fill="{c}"/>"#, x, y - 6.0),
        EventKind::Contact => format!(r#"<rect x="{:.1}" y="{:.1}" width="10" height="10" fill="{c}"/>"#, x - 5.0, y - 5.0),
        EventKind::Breach => {
            format!(r#"<path d="M{:.1},{:.1}l10,10m0,-10l-10,10" stroke="{c}" stroke-width="2.5"/>"#, x - 5.0, y - 5.0)
        }
        EventKind::Trigger => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="5" fill="{c}"/>"#),
        EventKind::Command => format!(r#"<rect x="{:.1}" y="{:.1}" width="3" height="12" fill="{c}"/>"#, x - 1.5, y - 6.0),
        EventKind::Other => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="4.5" fill="none" stroke="{c}" stroke-width="1.5"/>"#),
    };
    if title.is_empty() { shape } else { format!("<g><title>{}</title>{shape}</g>", esc(title)) }
}

/// A plotting area and its data ranges.
#[derive(Clone, Copy, Debug)]
struct Area {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: (f64, f64),
    y: (f64, f64),
}

impl Area {
    /// Pixel column of `x`, relative to the area.
    fn px(&self, x: f64) -> f64 {
        (x - self.x.0) / (self.x.1 - self.x.0) * self.width
    }

    /// Pixel row of `y`, relative to the area (up is up).
    fn py(&self, y: f64) -> f64 {
        (self.y.1 - y) / (self.y.1 - self.y.0) * self.height
    }

    /// Opens a nested `<svg>` on the area: what is drawn in it, in area coordinates, is clipped.
    fn open(&self, out: &mut String) {
        let _ = write!(
            out,
            r#"<svg x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" viewBox="0 0 {:.1} {:.1}">"#,
            self.left, self.top, self.width, self.height, self.width, self.height
        );
    }
}

fn svg_open(height: f64, label: &str) -> String {
    format!(r#"<svg class="chart" viewBox="0 0 {WIDTH:.0} {height:.0}" role="img" aria-label="{}">"#, esc(label))
}

/// Grid, frame, tick texts and axis labels of `a`.
fn axes(out: &mut String, a: &Area, x_label: &str, y_label: &str) {
    let x_ticks = plot::tick_labels(a.x, ((a.width / 90.0) as usize).clamp(2, 12));
    let y_ticks = plot::tick_labels(a.y, ((a.height / 45.0) as usize).clamp(2, 10));
    out.push_str(r##"<g class="grid" stroke="#ddd" stroke-width="1">"##);
    for (t, _) in &x_ticks {
        let x = a.left + a.px(*t);
        let _ = write!(out, r#"<path d="M{x:.1},{:.1}v{:.1}"/>"#, a.top, a.height);
    }
    for (t, _) in &y_ticks {
        let y = a.top + a.py(*t);
        let _ = write!(out, r#"<path d="M{:.1},{y:.1}h{:.1}"/>"#, a.left, a.width);
    }
    out.push_str("</g>");
    let _ = write!(
        out,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#444"/>"##,
        a.left, a.top, a.width, a.height
    );
    out.push_str(r#"<g class="tick">"#);
    for (t, s) in &x_ticks {
        let _ =
            write!(out, r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#, a.left + a.px(*t), a.top + a.height + 15.0, esc(s));
    }
    for (t, s) in &y_ticks {
        let _ = write!(out, r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#, a.left - 6.0, a.top + a.py(*t) + 4.0, esc(s));
    }
    out.push_str("</g>");
    let _ = write!(
        out,
        r#"<text class="axis" x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        a.left + 0.5 * a.width,
        a.top + a.height + 33.0,
        esc(x_label)
    );
    let (yx, yy) = (14.0, a.top + 0.5 * a.height);
    let _ = write!(
        out,
        r#"<text class="axis" x="{yx:.1}" y="{yy:.1}" text-anchor="middle" transform="rotate(-90 {yx:.1} {yy:.1})">{}</text>"#,
        esc(y_label)
    );
}

/// A legend row at height `y`: `(colour, dashed, text)` entries from the left of the plot.
fn legend(out: &mut String, y: f64, entries: &[(Rgb, bool, String)]) {
    let mut x = LEFT;
    for (c, dashed, label) in entries {
        let dash = if *dashed { r#" stroke-dasharray="6 4""# } else { "" };
        let _ = write!(out, r#"<path d="M{x:.1},{:.1}h22" stroke="{}" stroke-width="2.5"{dash}/>"#, y - 4.0, hex(*c));
        let _ = write!(out, r#"<text class="legend" x="{:.1}" y="{y:.1}">{}</text>"#, x + 27.0, esc(label));
        x += 40.0 + 6.6 * label.chars().count() as f64;
    }
}

/// Points as an SVG path (`M x,y x,y …`) in the area's pixels.
fn path_of(a: &Area, points: impl Iterator<Item = (f64, f64)>) -> String {
    let mut d = String::new();
    for (i, (x, y)) in points.enumerate() {
        let _ = write!(d, "{}{:.1},{:.1}", if i == 0 { "M" } else { " " }, a.px(x), a.py(y));
    }
    d
}

fn no_data(out: &mut String, a: &Area, text: &str) {
    let _ = write!(
        out,
        r##"<text class="axis" x="{:.1}" y="{:.1}" text-anchor="middle" fill="#888">{}</text>"##,
        a.left + 0.5 * a.width,
        a.top + 0.5 * a.height,
        esc(text)
    );
}

/// A series of a time chart, already thinned to [`PLOT_PX`] columns.
#[derive(Clone, Debug)]
pub struct Line {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: Rgb,
    /// `(t, value)` points.
    pub points: Vec<(f64, f64)>,
}

/// A labelled horizontal line (a criterion's threshold).
#[derive(Clone, Debug)]
pub struct Level {
    /// Value, in the chart's unit.
    pub y: f64,
    /// Text at its right end.
    pub label: String,
}

/// How a vertical mark is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkStyle {
    /// A criterion's first breach: solid, in the breach colour, with a triangle on top.
    Breach,
    /// An event (a fault): dotted grey.
    Event,
}

/// A vertical mark at a time.
#[derive(Clone, Debug)]
pub struct Mark {
    /// Time [s].
    pub t: f64,
    /// Short text beside it.
    pub label: String,
    /// Hover text.
    pub title: String,
    /// Drawing.
    pub style: MarkStyle,
}

/// A time-history chart.
#[derive(Clone, Debug)]
pub struct TimeChart {
    /// Accessible name.
    pub name: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// Time range [s].
    pub t_range: (f64, f64),
    /// Series.
    pub lines: Vec<Line>,
    /// Thresholds.
    pub levels: Vec<Level>,
    /// Breaches and events.
    pub marks: Vec<Mark>,
}

/// Draws a time chart.
pub fn time_chart(c: &TimeChart) -> String {
    const HEIGHT: f64 = 300.0;
    let (top, bottom) = (32.0, 44.0);
    let (w, h) = (PLOT_PX as f64, HEIGHT - top - bottom);
    let panel = Panel {
        x_range: (c.t_range.1 > c.t_range.0).then_some(c.t_range),
        series: c.lines.iter().map(|l| Series::new("", l.points.clone(), Style::Line)).collect(),
        hlines: c.levels.iter().map(|l| (l.y, String::new())).collect(),
        ..Panel::default()
    };
    let r = plot::axis_ranges(&panel, (PLOT_PX as u32, h as u32));
    let a = Area { left: LEFT, top, width: w, height: h, x: r.x, y: r.y };
    let mut out = svg_open(HEIGHT, &c.name);
    axes(&mut out, &a, "time [s]", &c.y_label);
    let mut entries: Vec<(Rgb, bool, String)> = c.lines.iter().map(|l| (l.color, false, l.label.clone())).collect();
    if !c.levels.is_empty() {
        entries.push((BREACH_RGB, true, "threshold".into()));
    }
    legend(&mut out, 18.0, &entries);
    a.open(&mut out);
    for l in &c.levels {
        let y = a.py(l.y);
        let _ = write!(out, r#"<path d="M0,{y:.1}h{w:.1}" stroke="{}" stroke-width="1.5" stroke-dasharray="8 5"/>"#, hex(BREACH_RGB));
        let ty = if y < 16.0 { y + 13.0 } else { y - 4.0 };
        let _ = write!(
            out,
            r#"<text class="halo mark" x="{:.1}" y="{ty:.1}" text-anchor="end" fill="{}">{}</text>"#,
            w - 4.0,
            hex(BREACH_RGB),
            esc(&l.label)
        );
    }
    // Marks behind the data, their labels over it.
    let marks: Vec<(usize, &Mark, f64)> =
        c.marks.iter().enumerate().filter(|(_, m)| m.t >= a.x.0 && m.t <= a.x.1).map(|(i, m)| (i, m, a.px(m.t))).collect();
    for &(_, m, x) in &marks {
        let style = match m.style {
            MarkStyle::Breach => format!(r#"stroke="{}" stroke-width="1.5""#, hex(BREACH_RGB)),
            MarkStyle::Event => r##"stroke="#777" stroke-width="1" stroke-dasharray="2 3""##.to_string(),
        };
        let _ = write!(out, r#"<path d="M{x:.1},0V{h:.1}" {style}/>"#);
    }
    for line in &c.lines {
        if line.points.is_empty() {
            continue;
        }
        let d = path_of(&a, line.points.iter().copied());
        let _ = write!(out, r#"<path d="{d}" fill="none" stroke="{}" stroke-width="1.6" stroke-linejoin="round"/>"#, hex(line.color));
    }
    for &(i, m, x) in &marks {
        let fill = if m.style == MarkStyle::Breach { hex(BREACH_RGB) } else { "#555".to_string() };
        let _ = write!(out, "<g><title>{}</title>", esc(&m.title));
        if m.style == MarkStyle::Breach {
            let _ = write!(out, r#"<path d="M{:.1},0h10l-5,8z" fill="{fill}"/>"#, x - 5.0);
        }
        let ty = 12.0 + 12.0 * (i % 3) as f64;
        let (anchor, tx) = if x > w - 140.0 { ("end", x - 4.0) } else { ("start", x + 4.0) };
        let _ = write!(
            out,
            r#"<text class="halo mark" x="{tx:.1}" y="{ty:.1}" text-anchor="{anchor}" fill="{fill}">{}</text></g>"#,
            esc(&m.label)
        );
    }
    out.push_str("</svg>");
    if c.lines.iter().all(|l| l.points.is_empty()) {
        no_data(&mut out, &a, "no data");
    }
    out.push_str("</svg>");
    out
}

/// One vessel on the track chart.
#[derive(Clone, Debug)]
pub struct VesselTrack<'a> {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: Rgb,
    /// North positions [m], one per row.
    pub north: &'a [f64],
    /// East positions [m].
    pub east: &'a [f64],
    /// Headings [deg].
    pub psi_deg: &'a [f64],
    /// Outline in the body frame (x forward, y starboard) [m]; `None` draws a heading arrow.
    pub outline: Option<&'a [(f64, f64)]>,
    /// Whether its outlines carry the time labels.
    pub labelled: bool,
}

/// The track chart: the vessels' positions and, every `every_s`, their outlines.
#[derive(Clone, Debug)]
pub struct TrackChart<'a> {
    /// Time of each row [s].
    pub t: &'a [f64],
    /// Vessels.
    pub vessels: Vec<VesselTrack<'a>>,
    /// Interval between outlines [s].
    pub every_s: f64,
}

/// The rows at multiples of `every_s` (the first row at or after each), and the last row.
pub fn marker_rows(t: &[f64], every_s: f64) -> Vec<usize> {
    let mut rows = Vec::new();
    let mut next = f64::NEG_INFINITY;
    for (i, &ti) in t.iter().enumerate() {
        if ti.is_finite() && ti >= next - 1e-6 {
            rows.push(i);
            next = ((ti + 1e-6) / every_s).floor() * every_s + every_s;
        }
    }
    if let Some(last) = t.len().checked_sub(1)
        && rows.last() != Some(&last)
    {
        // The end pose, unless it nearly coincides with the last regular one.
        if rows.last().is_none_or(|&r| t[last] - t[r] > 0.25 * every_s) {
            rows.push(last);
        }
    }
    rows
}

/// Draws the track chart.
pub fn track_chart(c: &TrackChart<'_>) -> String {
    let w = PLOT_PX as f64;
    let (top, bottom) = (32.0, 44.0);
    // The extent of the positions, grown by the largest outline.
    let mut ext = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY); // east lo/hi, north lo/hi
    let mut reach: f64 = 0.0;
    for v in &c.vessels {
        for (&e, &n) in v.east.iter().zip(v.north) {
            if e.is_finite() && n.is_finite() {
                ext = (ext.0.min(e), ext.1.max(e), ext.2.min(n), ext.3.max(n));
            }
        }
        if let Some(o) = v.outline {
            reach = o.iter().fold(reach, |r, p| r.max(p.0.hypot(p.1)));
        }
    }
    if !ext.0.is_finite() {
        let a = Area { left: LEFT, top, width: w, height: 200.0, x: (0.0, 1.0), y: (0.0, 1.0) };
        let mut out = svg_open(top + 200.0 + bottom, "track");
        axes(&mut out, &a, "east [m]", "north [m]");
        no_data(&mut out, &a, "no track data");
        out.push_str("</svg>");
        return out;
    }
    let corners = vec![(ext.0 - reach, ext.2 - reach), (ext.1 + reach, ext.3 + reach)];
    let (espan, nspan) = (ext.1 - ext.0 + 2.0 * reach, ext.3 - ext.2 + 2.0 * reach);
    let h = if espan > 0.0 { (w * nspan / espan).clamp(320.0, 820.0) } else { 600.0 };
    let panel = Panel { series: vec![Series::new("", corners, Style::Points)], equal_aspect: true, ..Panel::default() };
    let r = plot::axis_ranges(&panel, (PLOT_PX as u32, h as u32));
    let a = Area { left: LEFT, top, width: w, height: h, x: r.x, y: r.y };
    let px_per_m = w / (r.x.1 - r.x.0);
    let mut out = svg_open(top + h + bottom, "track of the vessels");
    axes(&mut out, &a, "east [m]", "north [m]");
    let mut entries: Vec<(Rgb, bool, String)> = c.vessels.iter().map(|v| (v.color, false, v.label.clone())).collect();
    entries.push(((90, 90, 90), false, format!("outlines every {} s", super::text::num(c.every_s))));
    legend(&mut out, 18.0, &entries);
    a.open(&mut out);
    let rows = marker_rows(c.t, c.every_s);
    let mut labels: Vec<(f64, f64)> = Vec::new();
    for v in &c.vessels {
        let pts: Vec<(f64, f64)> = v.east.iter().zip(v.north).map(|(&e, &n)| (a.px(e), a.py(n))).collect();
        let keep = thin_track(&pts, 0.75);
        let mut d = String::new();
        for (i, &k) in keep.iter().enumerate() {
            let _ = write!(d, "{}{:.1},{:.1}", if i == 0 { "M" } else { " " }, pts[k].0, pts[k].1);
        }
        let _ = write!(out, r#"<path d="{d}" fill="none" stroke="{}" stroke-width="1.4"/>"#, hex(v.color));
        for &row in &rows {
            let (Some(&e), Some(&n), Some(&psi)) = (v.east.get(row), v.north.get(row), v.psi_deg.get(row)) else { continue };
            if !(e.is_finite() && n.is_finite() && psi.is_finite()) {
                continue;
            }
            let (cx, cy) = (a.px(e), a.py(n));
            let (s, co) = psi.to_radians().sin_cos();
            // Body (forward, starboard) in pixels → chart (right = east, down = south).
            let to_px = |bx: f64, by: f64| (cx + bx * s + by * co, cy - (bx * co - by * s));
            let body: Vec<(f64, f64)> = match v.outline {
                Some(o) if !o.is_empty() => {
                    let (lo, hi) = o.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.0), hi.max(p.0)));
                    let k = px_per_m * ((MIN_OUTLINE_PX / ((hi - lo) * px_per_m)).max(1.0));
                    o.iter().map(|p| (p.0 * k, p.1 * k)).collect()
                }
                _ => vec![(8.0, 0.0), (-5.0, 4.5), (-5.0, -4.5)],
            };
            let mut d = String::new();
            let mut right = cx;
            for (i, p) in body.iter().enumerate() {
                let (x, y) = to_px(p.0, p.1);
                right = right.max(x);
                let _ = write!(d, "{}{x:.1},{y:.1}", if i == 0 { "M" } else { " " });
            }
            let _ = write!(out, "<g><title>{} at {:.0} s</title>", esc(&v.label), c.t[row]);
            let _ = write!(
                out,
                r#"<path d="{d}z" fill="{}" fill-opacity="0.25" stroke="{}" stroke-width="1"/></g>"#,
                hex(v.color),
                hex(v.color)
            );
            if v.labelled {
                // Right of the outline.
                let (lx, ly) = (right + 4.0, cy + 4.0);
                let free = labels.iter().all(|&(x, y)| (x - lx).abs() > 44.0 || (y - ly).abs() > 13.0);
                if free && lx < w - 30.0 && ly > 10.0 {
                    labels.push((lx, ly));
                    let _ = write!(out, r##"<text class="halo mark" x="{lx:.1}" y="{ly:.1}" fill="#222">{:.0} s</text>"##, c.t[row]);
                }
            }
        }
    }
    // North arrow, top right.
    let _ = write!(
        out,
        r##"<path d="M{:.1},34v-22m-5,8l5,-8l5,8" stroke="#333" stroke-width="1.5" fill="none"/><text class="axis" x="{:.1}" y="48" text-anchor="middle">N</text>"##,
        w - 20.0,
        w - 20.0
    );
    out.push_str("</svg></svg>");
    out
}

/// The event timeline: one row per kind present, a marker per event at its time; the hover
/// text and the number tie each marker to its row in the event table.
pub fn timeline(t_range: (f64, f64), events: &[(usize, f64, EventKind, String)]) -> String {
    let kinds: Vec<EventKind> = EventKind::ALL.into_iter().filter(|k| events.iter().any(|e| e.2 == *k)).collect();
    let (top, bottom, row_h) = (10.0, 44.0, 26.0);
    let h = row_h * kinds.len().max(1) as f64;
    let x = if t_range.1 > t_range.0 { t_range } else { (t_range.0 - 1.0, t_range.0 + 1.0) };
    let a = Area { left: LEFT, top, width: PLOT_PX as f64, height: h, x, y: (0.0, 1.0) };
    let mut out = svg_open(top + h + bottom, "event timeline");
    let ticks = plot::tick_labels(a.x, 10);
    out.push_str(r##"<g stroke="#ddd">"##);
    for (t, _) in &ticks {
        let _ = write!(out, r#"<path d="M{:.1},{top:.1}v{h:.1}"/>"#, a.left + a.px(*t));
    }
    out.push_str("</g>");
    for (t, s) in &ticks {
        let _ = write!(
            out,
            r#"<text class="tick" x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            a.left + a.px(*t),
            top + h + 15.0,
            esc(s)
        );
    }
    let _ = write!(
        out,
        r#"<text class="axis" x="{:.1}" y="{:.1}" text-anchor="middle">time [s]</text>"#,
        a.left + 0.5 * a.width,
        top + h + 33.0
    );
    let _ = write!(out, r##"<rect x="{LEFT:.1}" y="{top:.1}" width="{:.1}" height="{h:.1}" fill="none" stroke="#444"/>"##, a.width);
    for (i, kind) in kinds.iter().enumerate() {
        let y = top + row_h * (i as f64 + 0.5);
        let _ = write!(out, r#"<text class="tick" x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#, LEFT - 6.0, y + 4.0, kind.name());
        let mut last_label = f64::NEG_INFINITY;
        for (n, t, _, message) in events.iter().filter(|e| e.2 == *kind) {
            if !(*t >= a.x.0 && *t <= a.x.1) {
                continue;
            }
            let px = a.left + a.px(*t);
            out.push_str(&kind_marker(*kind, px, y, &format!("#{n} at {t:.1} s: {message}")));
            if px - last_label > 22.0 {
                let _ = write!(out, r#"<text class="mark" x="{:.1}" y="{:.1}">{n}</text>"#, px + 7.0, y - 3.0);
                last_label = px;
            }
        }
    }
    if kinds.is_empty() {
        no_data(&mut out, &a, "no events");
    }
    out.push_str("</svg>");
    out
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn marker_rows_fall_on_multiples_and_the_end() {
        let t: Vec<f64> = (0..=1500).map(f64::from).collect();
        let rows = marker_rows(&t, 120.0);
        assert_eq!(rows[..3], [0, 120, 240]);
        assert_eq!(rows.last(), Some(&1500));
        let t: Vec<f64> = (0..=242).map(f64::from).collect();
        assert_eq!(marker_rows(&t, 120.0), vec![0, 120, 240], "an end close to the last marker adds none");
    }

    #[test]
    fn charts_escape_text_and_have_no_script() {
        let c = TimeChart {
            name: "<x>".into(),
            y_label: "a & b".into(),
            t_range: (0.0, 10.0),
            lines: vec![Line { label: "<l>".into(), color: SERIES_RGB[0], points: vec![(0.0, 1.0), (10.0, 2.0)] }],
            levels: vec![Level { y: 1.5, label: "\"q\"".into() }],
            marks: vec![Mark { t: 5.0, label: "<m>".into(), title: "t".into(), style: MarkStyle::Breach }],
        };
        let s = time_chart(&c);
        assert!(!s.contains("<x>") && !s.contains("<l>") && !s.contains("<m>") && !s.contains("\"q\""));
        assert!(s.contains("&lt;l&gt;") && s.contains("a &amp; b"));
        assert!(!s.contains("<script"));
        let empty = TimeChart { lines: vec![], levels: vec![], marks: vec![], ..c };
        assert!(time_chart(&empty).contains("no data"));
    }
}
