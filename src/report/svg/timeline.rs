//! The event timeline: one row per kind of event present, on the time axis of the charts.

use std::fmt::Write as _;

use super::{Area, LEFT, PLOT_PX, kind_marker, no_data, svg_open};
use crate::plot;
use crate::report::assessment::EventKind;
use crate::report::text::esc;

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
