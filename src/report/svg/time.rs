//! The time-history chart: series thinned to the plot's pixel columns, thresholds as dashed
//! lines, breaches and events as vertical marks (behind the data, their labels over it).

use std::fmt::Write as _;

use super::{Area, BREACH_RGB, LEFT, PLOT_PX, Rgb, axes, hex, legend, no_data, path_of, svg_open};
use crate::plot::{self, Panel, Series, Style};
use crate::report::text::esc;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::svg::SERIES_RGB;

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
