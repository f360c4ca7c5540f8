//! The report's charts as inline SVG (no script, no external reference): time histories with
//! threshold lines and breach markers, the track of the vessels on equal axes (north up, east to
//! the right) with their outlines at regular times, and the event timeline. Every chart is
//! [`WIDTH`] wide with the same plotting column ([`LEFT`], [`PLOT_PX`]), so the time axes of the
//! histories and the timeline line up on the page. Ranges and tick texts come from the PNG
//! plotting layer ([`crate::plot`]); colours from its Okabe–Ito palette. Text read from files is
//! escaped here. This module holds what the charts share (sizes, colours, axes, legend, event
//! markers); each chart has its own.

mod scatter;
mod time;
mod timeline;
mod track;

use std::fmt::Write as _;

pub use scatter::{Dot, Group, ScatterChart, scatter_chart};
pub use time::{Level, Line, Mark, MarkStyle, TimeChart, time_chart};
pub use timeline::timeline;
pub use track::{TrackChart, VesselTrack, track_chart};

use super::assessment::EventKind;
use super::text::esc;
use crate::plot;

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
