//! Which charts the report draws from a run and its assessment: the track of every vessel; the
//! line tension (`*_tension_max_t`), the tugs' heel (`*_phi_deg`), the steering and braking
//! forces (`*_steering_N`, `*_braking_N`, drawn in t); and a chart of each criterion channel not
//! on those. Each time chart carries the thresholds of the criteria on its channels (when the
//! criterion's unit converts to the chart's; heel limits on both sides), a marker at each such
//! criterion's first breach, and the faults of the event list.

use super::assessment::{Assessment, Comparison, Criterion, EventKind};
use super::channels::{Layout, N_PER_T, Unit};
use super::decimate::min_max_columns;
use super::run_files::Outline;
use super::svg::{self, Level, Line, Mark, MarkStyle, SERIES_RGB, TimeChart, TrackChart, VesselTrack};
use super::text::num;
use super::timeseries::Columns;

/// A drawn chart with its heading and caption.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Heading.
    pub title: String,
    /// The SVG.
    pub svg: String,
    /// Text under it.
    pub caption: String,
}

/// A time chart to draw: its series as `(column, legend text)` and its unit.
#[derive(Clone, Debug)]
struct Plan {
    title: String,
    unit: Option<Unit>,
    /// Factor from the columns' unit to the chart's.
    factor: f64,
    series: Vec<(String, String)>,
}

fn plans(header: &[String], layout: &Layout, criteria: &[Criterion]) -> Vec<Plan> {
    let present = |c: &String| header.contains(c);
    let mut plans = Vec::new();
    let tension: Vec<(String, String)> =
        layout.lines.iter().map(|l| (format!("{l}_tension_max_t"), format!("{l} tension"))).filter(|s| present(&s.0)).collect();
    if !tension.is_empty() {
        plans.push(Plan { title: "Line tension".into(), unit: Some(Unit::Tonne), factor: 1.0, series: tension });
    }
    let heel: Vec<(String, String)> =
        layout.heel_vessels().iter().map(|v| (format!("{v}_phi_deg"), format!("{v} heel"))).filter(|s| present(&s.0)).collect();
    if !heel.is_empty() {
        plans.push(Plan { title: "Tug heel".into(), unit: Some(Unit::Degree), factor: 1.0, series: heel });
    }
    let forces: Vec<(String, String)> = layout
        .lines
        .iter()
        .flat_map(|l| [(format!("{l}_steering_N"), format!("{l} steering")), (format!("{l}_braking_N"), format!("{l} braking"))])
        .filter(|s| present(&s.0))
        .collect();
    if !forces.is_empty() {
        plans.push(Plan { title: "Steering and braking force".into(), unit: Some(Unit::Tonne), factor: 1.0 / N_PER_T, series: forces });
    }
    for c in criteria {
        let Some(ch) = &c.channel else { continue };
        let plotted = plans.iter().any(|p| p.series.iter().any(|s| &s.0 == ch));
        if plotted || !present(ch) {
            continue;
        }
        let (quantity, unit) = Unit::split_channel(ch);
        let (unit, factor) = if unit == Some(Unit::Newton) { (Some(Unit::Tonne), 1.0 / N_PER_T) } else { (unit, 1.0) };
        plans.push(Plan { title: format!("{quantity} ({ch})"), unit, factor, series: vec![(ch.clone(), quantity)] });
    }
    plans
}

/// The columns the charts read.
pub fn wanted_columns(header: &[String], layout: &Layout, criteria: &[Criterion]) -> Vec<String> {
    let mut wanted = vec!["t_s".to_string()];
    for v in &layout.vessels {
        wanted.extend(["x_m", "y_m", "psi_deg"].map(|c| format!("{v}_{c}")));
    }
    for p in plans(header, layout, criteria) {
        wanted.extend(p.series.into_iter().map(|s| s.0));
    }
    let mut seen = std::collections::HashSet::new();
    wanted.retain(|w| seen.insert(w.clone()));
    wanted
}

/// An interval between outlines on the track that gives about ten of them.
pub fn outline_interval(duration_s: f64) -> f64 {
    const STEPS: [f64; 16] = [5.0, 10.0, 15.0, 20.0, 30.0, 60.0, 90.0, 120.0, 180.0, 300.0, 600.0, 900.0, 1200.0, 1800.0, 3600.0, 7200.0];
    STEPS.into_iter().find(|s| duration_s / s <= 12.0).unwrap_or(duration_s.max(1.0) / 10.0)
}

/// The time range of the rows (`0..1` when there are none).
pub fn time_range(cols: &Columns) -> (f64, f64) {
    let t = cols.get("t_s").unwrap_or(&[]);
    let finite = || t.iter().copied().filter(|v| v.is_finite());
    let range = (finite().fold(f64::INFINITY, f64::min), finite().fold(f64::NEG_INFINITY, f64::max));
    if range.0.is_finite() { range } else { (0.0, 1.0) }
}

/// The track chart.
pub fn track(cols: &Columns, layout: &Layout, outlines: &[Outline], outlines_missing: Option<&str>) -> Figure {
    let t = cols.get("t_s").unwrap_or(&[]);
    let (t0, t1) = time_range(cols);
    let every_s = outline_interval(if t1 > t0 { t1 - t0 } else { 1.0 });
    let labelled = layout.vessels.iter().find(|v| !layout.is_tug(v)).or(layout.vessels.first());
    let vessels: Vec<VesselTrack<'_>> = layout
        .vessels
        .iter()
        .enumerate()
        .filter_map(|(i, v)| {
            Some(VesselTrack {
                label: if layout.is_tug(v) && !v.to_lowercase().contains("tug") { format!("{v} (tug)") } else { v.clone() },
                color: SERIES_RGB[i % SERIES_RGB.len()],
                north: cols.get(&format!("{v}_x_m"))?,
                east: cols.get(&format!("{v}_y_m"))?,
                psi_deg: cols.get(&format!("{v}_psi_deg"))?,
                outline: outlines.iter().find(|o| &o.vessel == v).map(|o| o.points.as_slice()),
                labelled: Some(v) == labelled,
            })
        })
        .collect();
    let svg = svg::track_chart(&TrackChart { t, vessels, every_s });
    let mut caption = format!(
        "North up, east to the right, equal scales. Outlines every {} s to scale (drawn at least {} px long), \
         labelled with the time on the {}.",
        num(every_s),
        num(svg::MIN_OUTLINE_PX),
        labelled.map_or("first vessel", String::as_str)
    );
    if let Some(why) = outlines_missing {
        caption.push_str(&format!(" Arrows instead of outlines: {why}."));
    }
    Figure { title: String::new(), svg, caption: super::text::esc(&caption) }
}

fn threshold_label(c: &Criterion, threshold: f64) -> String {
    let unit = if c.unit.is_empty() { String::new() } else { format!(" {}", c.unit) };
    format!("{} {} {}{unit}", c.id, c.comparison.symbol(), num(threshold))
}

/// The time charts.
pub fn time_charts(header: &[String], cols: &Columns, layout: &Layout, a: &Assessment) -> Vec<Figure> {
    let t = cols.get("t_s").unwrap_or(&[]);
    let t_range = time_range(cols);
    let faults: Vec<Mark> = a
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Fault)
        .map(|e| Mark { t: e.t_s, label: "fault".into(), title: format!("{:.1} s: {}", e.t_s, e.message), style: MarkStyle::Event })
        .collect();
    let mut figures = Vec::new();
    for plan in plans(header, layout, &a.criteria) {
        let lines: Vec<Line> = plan
            .series
            .iter()
            .enumerate()
            .filter_map(|(i, (column, label))| {
                let v: Vec<f64> = cols.get(column)?.iter().map(|x| x * plan.factor).collect();
                Some(Line {
                    label: label.clone(),
                    color: SERIES_RGB[i % SERIES_RGB.len()],
                    points: min_max_columns(t, &v, t_range, svg::PLOT_PX),
                })
            })
            .collect();
        let on_chart: Vec<&Criterion> =
            a.criteria.iter().filter(|c| c.channel.as_ref().is_some_and(|ch| plan.series.iter().any(|s| &s.0 == ch))).collect();
        let mut levels = Vec::new();
        let mut notes = Vec::new();
        for c in &on_chart {
            let Some(threshold) = c.threshold else { continue };
            let factor = match (Unit::of_text(&c.unit), plan.unit) {
                (Some(from), Some(to)) => from.factor_to(to),
                _ => None,
            };
            let Some(factor) = factor else {
                notes.push(format!("{} has no line here: its unit ({}) is not the chart's", threshold_label(c, threshold), c.unit));
                continue;
            };
            levels.push(Level { y: threshold * factor, label: threshold_label(c, threshold) });
            let heel = c.channel.as_ref().is_some_and(|ch| ch.ends_with("_phi_deg"));
            if heel && c.comparison == Comparison::AtMost && threshold > 0.0 {
                levels.push(Level { y: -threshold * factor, label: format!("{} (port)", threshold_label(c, threshold)) });
            }
        }
        let mut marks: Vec<Mark> = on_chart
            .iter()
            .filter_map(|c| {
                let t = c.first_breach_s?;
                Some(Mark {
                    t,
                    label: format!("{} breach", c.id),
                    title: format!("{}: first breach at {t:.1} s", c.id),
                    style: MarkStyle::Breach,
                })
            })
            .collect();
        marks.extend(faults.iter().cloned());
        let unit = plan.unit.map_or_else(String::new, |u| format!(" [{}]", u.label()));
        let y_label =
            if plan.series.len() == 1 { format!("{}{unit}", plan.series[0].1) } else { format!("{}{unit}", plan.title.to_lowercase()) };
        let chart = TimeChart { name: plan.title.clone(), y_label, t_range, lines, levels, marks };
        let mut caption = String::from("Thinned to the smallest and largest value of each pixel column.");
        if !on_chart.is_empty() {
            let ids: Vec<String> = on_chart.iter().map(|c| c.id.clone()).collect();
            caption.push_str(&format!(" Criteria on this chart: {}.", ids.join(", ")));
        }
        for n in notes {
            caption.push_str(&format!(" {n}."));
        }
        figures.push(Figure { title: plan.title, svg: svg::time_chart(&chart), caption: super::text::esc(&caption) });
    }
    figures
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn about_ten_outlines_whatever_the_duration() {
        assert_eq!(outline_interval(1500.0), 180.0);
        assert_eq!(outline_interval(7200.0), 600.0);
        assert_eq!(outline_interval(60.0), 5.0);
    }
}
