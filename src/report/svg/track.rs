//! The track chart: every vessel's track on equal axes (north up, east to the right), its
//! outline to scale (at least [`MIN_OUTLINE_PX`] long) every `every_s`, time labels on one
//! vessel kept clear of each other, and a north arrow.

use std::fmt::Write as _;

use super::{Area, LEFT, MIN_OUTLINE_PX, PLOT_PX, Rgb, axes, hex, legend, no_data, svg_open};
use crate::plot::{self, Panel, Series, Style};
use crate::report::decimate::thin_track;
use crate::report::text::esc;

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
    entries.push(((90, 90, 90), false, format!("outlines every {} s", crate::report::text::num(c.every_s))));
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

#[cfg(test)]
mod tests {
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
}
