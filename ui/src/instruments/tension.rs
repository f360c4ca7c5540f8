//! Towline tension gauge: a large arc gauge in tonnes from 0 to the MBL with marks at the SWL and
//! the MBL and the alert bands (caution above SWL, warning from 80 % MBL, alarm from 95 % MBL), the
//! tension and % MBL as numbers coloured by the alert level, and a trend of the last minutes.

use egui::{Align2, Rect, Stroke, Ui, pos2, vec2};

use super::common::{self, BIG, LABEL, label_font, value_font};
use crate::alerts::{TOWLINE_ALARM_PCT_MBL, TOWLINE_WARNING_PCT_MBL};
use crate::palette::{Palette, mix};
use crate::view::{AlertLevel, TREND_WINDOW_S, TowlineView};

/// Half the sweep of the gauge [°] (0 at the top).
const HALF_SWEEP: f64 = 130.0;

/// Alert level of a towline state (same thresholds as [`crate::alerts::derive_alerts`]).
pub fn tension_level(d: &TowlineView) -> Option<AlertLevel> {
    if d.broken || d.pct_mbl >= TOWLINE_ALARM_PCT_MBL {
        Some(AlertLevel::Alarm)
    } else if d.pct_mbl >= TOWLINE_WARNING_PCT_MBL {
        Some(AlertLevel::Warning)
    } else if d.tension_t > d.swl_t {
        Some(AlertLevel::Caution)
    } else {
        None
    }
}

/// Paints the tension gauge; `trend` is `[sim time s, tension t]`, oldest first.
pub fn tension_ui(ui: &mut Ui, data: &TowlineView, trend: &[[f64; 2]], pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(240.0, 215.0), vec2(160.0, 160.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "TOWLINE TENSION", pal);
    let level = tension_level(data);
    let color = pal.level_or_enhanced(level);

    let trend_h = 34.0;
    let gauge = Rect::from_min_max(body.min, pos2(body.right(), body.bottom() - trend_h - 4.0));
    let radius = (gauge.height() * 0.54).min(gauge.width() * 0.5 - 16.0).max(30.0);
    let center = pos2(gauge.center().x, gauge.top() + radius + 8.0);
    let mbl = data.mbl_t.max(1.0);
    let deg_of = |t: f64| -HALF_SWEEP + 2.0 * HALF_SWEEP * (t / mbl).clamp(0.0, 1.0);

    // Scale and alert bands.
    common::arc_band(&painter, center, radius, -HALF_SWEEP, HALF_SWEEP, 2.0, pal.frame);
    let band_r = radius - 5.0;
    let swl = data.swl_t.min(mbl);
    let warn = mbl * TOWLINE_WARNING_PCT_MBL / 100.0;
    let alarm = mbl * TOWLINE_ALARM_PCT_MBL / 100.0;
    let faded = |c| mix(pal.surface, c, 0.75);
    common::arc_band(&painter, center, band_r, deg_of(swl), deg_of(warn.max(swl)), 6.0, faded(pal.caution));
    common::arc_band(&painter, center, band_r, deg_of(warn.max(swl)), deg_of(alarm), 6.0, faded(pal.warning));
    common::arc_band(&painter, center, band_r, deg_of(alarm), deg_of(mbl), 6.0, faded(pal.alarm));
    let step = common::nice_step(mbl, 4.0);
    let minor = step / 5.0;
    let mut t = 0.0;
    while t <= mbl + 1e-6 {
        let major = ((t / step).round() * step - t).abs() < 1e-6;
        let (len, w, c) = if major { (10.0, 2.0, pal.regular) } else { (5.0, 1.0, pal.dim) };
        let d = deg_of(t);
        painter.line_segment([common::dial_point(center, radius, d), common::dial_point(center, radius - len, d)], Stroke::new(w, c));
        if major {
            painter.text(
                common::dial_point(center, radius - 20.0, d),
                Align2::CENTER_CENTER,
                format!("{t:.0}"),
                label_font(LABEL - 1.0),
                pal.dim,
            );
        }
        t += minor;
    }
    // SWL and MBL marks outside the scale.
    for (value, text, c) in [(swl, "SWL", pal.caution), (mbl, "MBL", pal.alarm)] {
        let d = deg_of(value);
        painter
            .line_segment([common::dial_point(center, radius + 2.0, d), common::dial_point(center, radius + 10.0, d)], Stroke::new(2.5, c));
        painter.text(common::dial_point(center, radius + 17.0, d), Align2::CENTER_CENTER, text, label_font(LABEL - 1.0), c);
    }

    // Needle and numbers.
    if data.broken {
        common::chip(
            &painter,
            pos2(center.x, center.y + 4.0),
            Align2::CENTER_CENTER,
            "PARTED",
            BIG - 6.0,
            pal.alarm,
            pal.on_level(AlertLevel::Alarm),
        );
    } else {
        let d = deg_of(data.tension_t);
        let dir = common::dial_dir(d);
        let n = vec2(-dir.y, dir.x);
        let tip = center + dir * (radius - 3.0);
        let base = center + dir * (radius * 0.45);
        painter.add(egui::Shape::convex_polygon(vec![tip, base + n * 4.0, base - n * 4.0], color, Stroke::NONE));
        common::arc_band(&painter, center, radius - 5.0, -HALF_SWEEP, d, 3.0, color);
        // The number sits on a box of the alert colour when there is one: readable on every palette.
        let (text_color, fill) = match level {
            Some(l) => (pal.on_level(l), Some(pal.level(l))),
            None => (pal.enhanced, None),
        };
        let tension = format!("{:.0}", data.tension_t);
        let at = pos2(center.x, center.y + 6.0);
        common::value_unit_boxed(&painter, at, Align2::CENTER_CENTER, &tension, "t", BIG + 6.0, text_color, fill, pal);
        let pct_color = if level.is_some() { pal.regular } else { pal.enhanced };
        let pct = format!("{:.0} % MBL", data.pct_mbl);
        painter.text(pos2(center.x, center.y + 34.0), Align2::CENTER_CENTER, pct, value_font(LABEL + 3.0), pct_color);
    }
    painter.text(
        pos2(rect.right() - 2.0, rect.top() + 1.0),
        Align2::RIGHT_TOP,
        format!("SWL {:.0} t · MBL {:.0} t", data.swl_t, data.mbl_t),
        label_font(LABEL - 1.0),
        pal.dim,
    );

    // Trend of the last minutes with the SWL and warning lines.
    let trend_rect = Rect::from_min_max(pos2(body.left() + 4.0, body.bottom() - trend_h), pos2(body.right() - 4.0, body.bottom() - 2.0));
    let now = trend.last().map_or(0.0, |p| p[0]);
    let y_max = (trend.iter().map(|p| p[1]).fold(data.swl_t, f64::max) * 1.35).min(mbl);
    common::sparkline(&painter, trend_rect, trend, now, TREND_WINDOW_S, y_max, color, &[(swl, pal.caution), (warn, pal.warning)], pal);
    painter.text(trend_rect.left_bottom() + vec2(3.0, -1.0), Align2::LEFT_BOTTOM, "t, 3 min", label_font(LABEL - 2.0), pal.dim);
    // The peak of the trend's window: in a seaway the line's tension swings with the tug's wave
    // motion, and the peaks are what load the line.
    let peak = trend.iter().filter(|p| p[0] >= now - TREND_WINDOW_S).map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    if peak.is_finite() {
        let text = format!("peak {peak:.0} t");
        painter.text(trend_rect.right_bottom() + vec2(-3.0, -1.0), Align2::RIGHT_BOTTOM, text, label_font(LABEL - 2.0), pal.regular);
    }

    let state = match level {
        None => "normal",
        Some(AlertLevel::Caution) => "above SWL",
        Some(AlertLevel::Warning) => "warning",
        Some(AlertLevel::Alarm) => "alarm",
    };
    common::describe(
        &response,
        if data.broken {
            "towline parted".to_string()
        } else {
            let peak = if peak.is_finite() { format!(", peak {peak:.0} t in 3 min") } else { String::new() };
            format!("towline tension {:.0} t, {:.0} % MBL, {state}{peak}", data.tension_t, data.pct_mbl)
        },
    );
    response
}
