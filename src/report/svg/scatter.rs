//! An x–y scatter chart: groups of points, each with its colour and marker, over the same axes,
//! grid and legend as the time charts (the escort report's force diagram: braking against
//! steering force, one group per kind of equilibrium).

use std::fmt::Write as _;

use super::{Area, LEFT, PLOT_PX, Rgb, axes, hex, no_data, svg_open};
use crate::plot::{self, Panel, Series, Style};
use crate::report::text::esc;

/// How the points of a group are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dot {
    /// A filled disc.
    Filled,
    /// A ring (drawn over the filled ones).
    Ring,
    /// A cross.
    Cross,
}

/// A group of points with one legend entry.
#[derive(Clone, Debug)]
pub struct Group {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: Rgb,
    /// Marker.
    pub dot: Dot,
    /// `(x, y, hover text)`.
    pub points: Vec<(f64, f64, String)>,
}

/// A scatter chart.
#[derive(Clone, Debug)]
pub struct ScatterChart {
    /// Accessible name.
    pub name: String,
    /// X axis label with unit.
    pub x_label: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// The groups, drawn in order.
    pub groups: Vec<Group>,
}

/// Draws a scatter chart.
pub fn scatter_chart(c: &ScatterChart) -> String {
    const HEIGHT: f64 = 420.0;
    let (top, bottom) = (32.0, 44.0);
    let (w, h) = (PLOT_PX as f64, HEIGHT - top - bottom);
    let panel = Panel {
        series: c.groups.iter().map(|g| Series::new("", g.points.iter().map(|p| (p.0, p.1)).collect(), Style::Points)).collect(),
        ..Panel::default()
    };
    let r = plot::axis_ranges(&panel, (PLOT_PX as u32, h as u32));
    let a = Area { left: LEFT, top, width: w, height: h, x: r.x, y: r.y };
    let mut out = svg_open(HEIGHT, &c.name);
    axes(&mut out, &a, &c.x_label, &c.y_label);
    legend_dots(&mut out, 18.0, &c.groups);
    if c.groups.iter().all(|g| g.points.is_empty()) {
        no_data(&mut out, &a, "no equilibrium to draw");
        out.push_str("</svg>");
        return out;
    }
    a.open(&mut out);
    for g in &c.groups {
        let color = hex(g.color);
        for (x, y, title) in &g.points {
            let (px, py) = (a.px(*x), a.py(*y));
            let shape = dot(g.dot, px, py, &color);
            if title.is_empty() {
                out.push_str(&shape);
            } else {
                let _ = write!(out, "<g><title>{}</title>{shape}</g>", esc(title));
            }
        }
    }
    out.push_str("</svg></svg>");
    out
}

fn dot(kind: Dot, x: f64, y: f64, color: &str) -> String {
    match kind {
        Dot::Filled => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.5" fill="{color}"/>"#),
        Dot::Ring => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="6" fill="none" stroke="{color}" stroke-width="1.8"/>"#),
        Dot::Cross => {
            format!(r#"<path d="M{:.1},{:.1}l8,8m0,-8l-8,8" stroke="{color}" stroke-width="2"/>"#, x - 4.0, y - 4.0)
        }
    }
}

/// A legend row of the groups' markers at height `y`.
fn legend_dots(out: &mut String, y: f64, groups: &[Group]) {
    let mut x = LEFT;
    for g in groups {
        out.push_str(&dot(g.dot, x + 6.0, y - 4.0, &hex(g.color)));
        let _ = write!(out, r#"<text class="legend" x="{:.1}" y="{y:.1}">{}</text>"#, x + 16.0, esc(&g.label));
        x += 30.0 + 6.6 * g.label.chars().count() as f64;
    }
}
