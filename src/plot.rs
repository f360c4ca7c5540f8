//! PNG plotting for engineering figures.
//!
//! A small, self-contained layer over `plotters` for the plots the simulator
//! writes next to its results: drift-trial curves, escort polar envelopes,
//! time histories of a manoeuvre and x–y trajectories.
//!
//! A [`Figure`] holds one or more [`Panel`]s laid out on a grid; each panel
//! holds [`Series`] of `(x, y)` points plus optional annotated [`Marker`]s and
//! labelled horizontal reference lines (e.g. the safe working load of a
//! towline). [`save_png`] renders the figure to a PNG file.
//!
//! Behaviour worth knowing:
//! - Non-finite points (NaN, ±inf) are skipped; in line styles they break the
//!   line into separate pieces instead of joining across the gap.
//! - Ranges are chosen automatically with a little padding unless given
//!   explicitly; explicit ranges are used as they are and data outside them
//!   is clipped to the plot area. [`axis_ranges`] is the pure function that
//!   makes this choice.
//! - `equal_aspect` panels get the same data scale on both axes (one metre is
//!   the same number of pixels in x and y), which is what trajectory and
//!   relative-position plots need.
//! - Series colours come from the Okabe–Ito colour-blind-safe palette
//!   ([`PALETTE`]) by position in the panel, unless a series sets its own.
//! - Text uses an embedded DejaVu Sans font, so output does not depend on the
//!   fonts installed on the machine, and the same figure always gives the
//!   same bytes.

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{Result, anyhow, bail};
use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, register_font};

/// Embedded DejaVu Sans (see `assets/fonts/LICENSE-DejaVu.txt`).
static FONT_BYTES: &[u8] = include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/fonts/DejaVuSans.ttf"));

/// Font family name the embedded font is registered under. `sans-serif` is
/// also what `plotters` falls back to for any text whose font is not set.
const FONT_FAMILY: &str = "sans-serif";

/// Largest accepted figure side in pixels.
const MAX_SIDE_PX: u32 = 8192;

/// Smallest plotting area (inside the axes) a panel may end up with.
const MIN_PLOT_PX: i32 = 40;

/// Magnitude beyond which data values are clamped when choosing ranges, so
/// that spans and padding stay finite.
const MAX_MAGNITUDE: f64 = 1e300;

/// Okabe–Ito colour-blind-safe palette, in the order series use it.
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0, 114, 178),   // blue
    (213, 94, 0),    // vermillion
    (0, 158, 115),   // bluish green
    (204, 121, 167), // reddish purple
    (230, 159, 0),   // orange
    (86, 180, 233),  // sky blue
    (0, 0, 0),       // black
    (240, 228, 66),  // yellow
];

/// Colour of reference lines and markers.
const ANNOTATION_RGB: (u8, u8, u8) = (60, 60, 60);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// Solid line through the points in order.
    #[default]
    Line,
    /// Filled dots at the points, no line.
    Points,
    /// Solid line with a dot at each point.
    LineAndPoints,
    /// Dashed line through the points in order.
    Dashed,
}

/// One data series of a panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// Points in drawing order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: Style,
    /// Explicit RGB colour; `None` takes the palette colour for the series'
    /// position in the panel.
    pub color: Option<(u8, u8, u8)>,
}

impl Series {
    /// A series with a palette colour.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Self { label: label.into(), points, style, color: None }
    }

    /// The same series with an explicit RGB colour.
    pub fn with_color(mut self, rgb: (u8, u8, u8)) -> Self {
        self.color = Some(rgb);
        self
    }
}

/// An annotated point, e.g. the maximum steering force of an escort run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Marker {
    /// Position in data coordinates.
    pub at: (f64, f64),
    /// Text written next to the point.
    pub label: String,
}

impl Marker {
    /// A marker at `at` with text `label`.
    pub fn new(at: (f64, f64), label: impl Into<String>) -> Self {
        Self { at, label: label.into() }
    }
}

/// One set of axes with its series and annotations.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Title above the axes; empty for none.
    pub title: String,
    /// X axis label, including units, e.g. `"time [s]"`.
    pub x_label: String,
    /// Y axis label, including units, e.g. `"towline force [kN]"`.
    pub y_label: String,
    /// Data series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Same data scale on both axes (for x–y trajectories).
    pub equal_aspect: bool,
    /// Fixed x range (either order); `None` chooses one from the data. With
    /// `equal_aspect` a fixed range is the least that is shown.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range (either order); `None` chooses one from the data. With
    /// `equal_aspect` a fixed range is the least that is shown.
    pub y_range: Option<(f64, f64)>,
    /// Annotated points.
    pub markers: Vec<Marker>,
    /// Labelled horizontal reference lines `(y, label)`, e.g. a towline SWL.
    pub hlines: Vec<(f64, String)>,
}

impl Panel {
    /// An empty panel with a title and axis labels.
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Self { title: title.into(), x_label: x_label.into(), y_label: y_label.into(), ..Self::default() }
    }
}

/// A figure: panels laid out row by row on a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title above all panels; empty for none.
    pub title: String,
    /// Panels, filled into the grid row by row.
    pub panels: Vec<Panel>,
    /// Grid columns; 0 picks a near-square grid. Never more than the number
    /// of panels.
    pub columns: usize,
    /// Image width in pixels.
    pub width_px: u32,
    /// Image height in pixels.
    pub height_px: u32,
}

impl Default for Figure {
    fn default() -> Self {
        Self { title: String::new(), panels: Vec::new(), columns: 0, width_px: 1200, height_px: 800 }
    }
}

impl Figure {
    /// A 1200×800 figure with an automatic grid.
    pub fn new(title: impl Into<String>, panels: Vec<Panel>) -> Self {
        Self { title: title.into(), panels, ..Self::default() }
    }
}

/// Data ranges of a panel's axes, each as `(low, high)` with `low < high`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRanges {
    /// X range.
    pub x: (f64, f64),
    /// Y range.
    pub y: (f64, f64),
}

/// Renders `fig` and writes it as a PNG file to `path`, which must end in
/// `.png`. The parent directory must exist.
pub fn save_png(fig: &Figure, path: &Path) -> Result<()> {
    let is_png = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        bail!("plot file {} must have a .png extension", path.display());
    }
    check_size(fig)?;
    // Drawn to a temporary file beside the target and renamed into place: an interrupted run
    // leaves the old plot or none, never half an image.
    let stem = path.file_stem().map_or_else(|| "plot".into(), |s| s.to_string_lossy().into_owned());
    let temp = path.with_file_name(format!(".{stem}.tmp-{}.png", std::process::id()));
    let root = BitMapBackend::new(&temp, (fig.width_px, fig.height_px)).into_drawing_area();
    draw_figure(&root, fig)?;
    root.present().map_err(|e| anyhow!("writing plot {}: {e}", path.display()))?;
    drop(root);
    std::fs::rename(&temp, path).map_err(|e| anyhow!("writing plot {}: {e}", path.display()))
}

/// Renders `fig` into an RGB buffer (3 bytes a pixel, rows top to bottom),
/// exactly as [`save_png`] would encode it.
pub fn render_rgb(fig: &Figure) -> Result<Vec<u8>> {
    check_size(fig)?;
    let (w, h) = (fig.width_px, fig.height_px);
    let mut buf = vec![0u8; 3 * w as usize * h as usize];
    {
        let backend: BitMapBackend<'_> =
            BitMapBackend::with_buffer_and_format(&mut buf, (w, h)).map_err(|e| anyhow!("plot buffer: {e}"))?;
        let root = backend.into_drawing_area();
        draw_figure(&root, fig)?;
        root.present().map_err(|e| anyhow!("plot buffer: {e}"))?;
    }
    Ok(buf)
}

/// Chooses the axis ranges of `panel` for a plotting area whose axes span
/// `plot_px = (width, height)` pixels.
///
/// Explicit ranges are taken as they are (sorted); missing ones cover all
/// finite points, markers and (for y) reference lines, padded by 5% of the
/// span on each side. When only one axis is fixed, the other is fitted to
/// the points that fall inside the fixed one. A single value gets a span of
/// ±10% of its magnitude (±1 around zero); no data at all gives `0..1`.
/// With `equal_aspect`, the axis with the smaller data-per-pixel scale is
/// widened about its centre so both scales are equal. The result always has
/// finite bounds with `low < high`.
pub fn axis_ranges(panel: &Panel, plot_px: (u32, u32)) -> AxisRanges {
    let fixed_x = panel.x_range.and_then(valid_range);
    let fixed_y = panel.y_range.and_then(valid_range);

    let points: Vec<(f64, f64)> = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(panel.markers.iter().map(|m| m.at))
        .filter(|&p| is_finite(p))
        .map(|(x, y)| (clamp_magnitude(x), clamp_magnitude(y)))
        .collect();
    let hline_ys = || panel.hlines.iter().map(|(y, _)| *y).filter(|y| y.is_finite()).map(clamp_magnitude);

    let inside = |v: f64, r: Option<(f64, f64)>| r.is_none_or(|(lo, hi)| v >= lo && v <= hi);
    let fit = |values: Vec<f64>, fallback: Vec<f64>| {
        if values.is_empty() { padded_extent(&fallback) } else { padded_extent(&values) }
    };

    let x = fixed_x.unwrap_or_else(|| {
        let all: Vec<f64> = points.iter().map(|p| p.0).collect();
        let within: Vec<f64> = points.iter().filter(|p| inside(p.1, fixed_y)).map(|p| p.0).collect();
        fit(within, all)
    });
    let y = fixed_y.unwrap_or_else(|| {
        let all: Vec<f64> = points.iter().map(|p| p.1).chain(hline_ys()).collect();
        let within: Vec<f64> = points.iter().filter(|p| inside(p.0, fixed_x)).map(|p| p.1).chain(hline_ys()).collect();
        fit(within, all)
    });

    let mut ranges = AxisRanges { x: sanitize(x), y: sanitize(y) };
    if panel.equal_aspect && plot_px.0 > 0 && plot_px.1 > 0 {
        let (pw, ph) = (f64::from(plot_px.0), f64::from(plot_px.1));
        let scale = ((ranges.x.1 - ranges.x.0) / pw).max((ranges.y.1 - ranges.y.0) / ph);
        let widen = |(lo, hi): (f64, f64), px: f64| {
            let half = 0.5 * scale * px;
            let mid = 0.5 * lo + 0.5 * hi;
            sanitize((mid - half, mid + half))
        };
        ranges.x = widen(ranges.x, pw);
        ranges.y = widen(ranges.y, ph);
    }
    ranges
}

fn is_finite(p: (f64, f64)) -> bool {
    p.0.is_finite() && p.1.is_finite()
}

fn clamp_magnitude(v: f64) -> f64 {
    v.clamp(-MAX_MAGNITUDE, MAX_MAGNITUDE)
}

/// A usable explicit range: finite, distinct ends, sorted.
fn valid_range((a, b): (f64, f64)) -> Option<(f64, f64)> {
    if a.is_finite() && b.is_finite() && a != b { Some(sanitize((a.min(b), a.max(b)))) } else { None }
}

/// Extent of `values` padded by 5% a side, with a span for a single value.
fn padded_extent(values: &[f64]) -> (f64, f64) {
    let mut iter = values.iter().copied();
    let Some(first) = iter.next() else {
        return (0.0, 1.0);
    };
    let (lo, hi) = iter.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let span = hi - lo;
    if span > 0.0 {
        (lo - 0.05 * span, hi + 0.05 * span)
    } else if lo == 0.0 {
        (-1.0, 1.0)
    } else {
        let half = 0.1 * lo.abs();
        (lo - half, lo + half)
    }
}

/// Makes a range finite and sorted, with a span large enough, relative to
/// its magnitude, for tick placement to work in floating point.
fn sanitize((lo, hi): (f64, f64)) -> (f64, f64) {
    let lo = if lo.is_finite() { clamp_magnitude(lo) } else { -1.0 };
    let hi = if hi.is_finite() { clamp_magnitude(hi) } else { 1.0 };
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let min_span = (lo.abs().max(hi.abs()) * 1e-9).max(1e-200);
    if hi - lo >= min_span {
        (lo, hi)
    } else {
        let mid = 0.5 * lo + 0.5 * hi;
        (mid - 0.5 * min_span, mid + 0.5 * min_span)
    }
}

fn check_size(fig: &Figure) -> Result<()> {
    let (w, h) = (fig.width_px, fig.height_px);
    if !(64..=MAX_SIDE_PX).contains(&w) || !(64..=MAX_SIDE_PX).contains(&h) {
        bail!("plot size {w}x{h} px is outside 64..={MAX_SIDE_PX} px a side");
    }
    Ok(())
}

/// Registers the embedded font with `plotters` once per process.
fn ensure_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES).is_ok());
    if ok { Ok(()) } else { bail!("the embedded plot font could not be loaded") }
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

fn draw_err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("drawing plot: {e}")
}

fn rgb((r, g, b): (u8, u8, u8)) -> RGBColor {
    RGBColor(r, g, b)
}

/// Pixel sizes of text and lines, scaled with the figure size.
#[derive(Debug, Clone, Copy)]
struct Metrics {
    scale: f64,
}

impl Metrics {
    fn for_figure(fig: &Figure) -> Self {
        let area = f64::from(fig.width_px) * f64::from(fig.height_px);
        Self { scale: (area / (1200.0 * 800.0)).sqrt().clamp(0.6, 3.0) }
    }

    fn px(&self, base: f64) -> f64 {
        base * self.scale
    }

    fn px_i32(&self, base: f64) -> i32 {
        // Bounded by the clamped scale, so the cast cannot overflow.
        self.px(base).round().max(1.0) as i32
    }

    fn px_u32(&self, base: f64) -> u32 {
        self.px_i32(base).unsigned_abs()
    }

    fn font(&self, base: f64) -> FontDesc<'static> {
        FontDesc::new(FontFamily::Name(FONT_FAMILY), self.px(base), FontStyle::Normal)
    }
}

fn draw_figure(root: &Area<'_>, fig: &Figure) -> Result<()> {
    ensure_font()?;
    let m = Metrics::for_figure(fig);
    root.fill(&WHITE).map_err(draw_err)?;
    let body = if fig.title.is_empty() {
        root.clone()
    } else {
        root.margin(m.px_i32(6.0), 0, 0, 0).titled(&fig.title, m.font(22.0)).map_err(draw_err)?
    };
    let n = fig.panels.len();
    if n == 0 {
        return Ok(());
    }
    let columns = match fig.columns {
        0 => (1..=n).find(|c| c * c >= n).unwrap_or(n),
        c => c.min(n),
    };
    let rows = n.div_ceil(columns);
    let cells = body.split_evenly((rows, columns));
    for (panel, cell) in fig.panels.iter().zip(cells.iter()) {
        draw_panel(cell, panel, m)?;
    }
    Ok(())
}

/// How tick values are written on an axis.
#[derive(Debug, Clone, Copy, PartialEq)]
struct TickFormat {
    scientific: bool,
    decimals: usize,
    /// Values closer to zero than this print as zero (avoids "-0.0").
    zero_below: f64,
}

impl TickFormat {
    /// The shortest format that writes the ticks distinctly and accurately.
    fn for_ticks(ticks: &[f64], span: f64) -> Self {
        let step = ticks.windows(2).map(|w| (w[1] - w[0]).abs()).filter(|d| *d > 0.0).fold(f64::INFINITY, f64::min);
        let step = if step.is_finite() { step } else { span.abs() };
        let largest = ticks.iter().fold(0.0f64, |a, t| a.max(t.abs()));
        let scientific = largest >= 1e6 || (largest > 0.0 && largest < 1e-3);
        let zero_below = step * 1e-6;
        let mut format = Self { scientific, decimals: 0, zero_below };
        let max_decimals = if scientific { 8 } else { 12 };
        for decimals in 0..=max_decimals {
            format.decimals = decimals;
            let texts: Vec<String> = ticks.iter().map(|&t| format.format(t)).collect();
            let distinct = texts.windows(2).all(|w| w[0] != w[1]);
            let accurate = texts.iter().zip(ticks).all(|(s, &t)| s.parse::<f64>().is_ok_and(|v| (v - t).abs() <= step * 1e-3 + zero_below));
            if distinct && accurate {
                break;
            }
        }
        format
    }

    fn format(&self, v: f64) -> String {
        let v = if v.abs() < self.zero_below { 0.0 } else { v };
        if self.scientific { format!("{:.*e}", self.decimals, v) } else { format!("{:.*}", self.decimals, v) }
    }
}

fn ticks(range: (f64, f64), count: usize) -> Vec<f64> {
    RangedCoordf64::from(range.0..range.1).key_points(count)
}

/// At most `count` tick values inside `range`, each with its text as the PNG axes write it
/// (for figures drawn by other means, e.g. the SVG charts of the exercise report).
pub fn tick_labels(range: (f64, f64), count: usize) -> Vec<(f64, String)> {
    let ticks = ticks(range, count);
    let format = TickFormat::for_ticks(&ticks, range.1 - range.0);
    ticks.into_iter().map(|t| (t, format.format(t))).collect()
}

/// Text formatter and widest label for one axis.
fn axis_labels(area: &Area<'_>, range: (f64, f64), count: usize, font: &FontDesc<'_>) -> (TickFormat, u32) {
    let ticks = ticks(range, count);
    let format = TickFormat::for_ticks(&ticks, range.1 - range.0);
    let widest = ticks
        .iter()
        .filter_map(|&t| area.estimate_text_size(&format.format(t), &TextStyle::from(font.clone())).ok())
        .map(|(w, _)| w)
        .max()
        .unwrap_or(0);
    (format, widest)
}

fn text_height(area: &Area<'_>, font: &FontDesc<'_>) -> u32 {
    area.estimate_text_size("0", &TextStyle::from(font.clone())).map(|(_, h)| h).unwrap_or(12)
}

fn px_to_i32(v: u32) -> i32 {
    i32::try_from(v).unwrap_or(i32::MAX)
}

fn draw_panel(cell: &Area<'_>, panel: &Panel, m: Metrics) -> Result<()> {
    let (cw, ch) = cell.dim_in_pixel();
    if px_to_i32(cw) < 2 * MIN_PLOT_PX || px_to_i32(ch) < 2 * MIN_PLOT_PX {
        bail!("plot panel of {cw}x{ch} px is too small; use a larger figure or fewer panels");
    }
    let area = if panel.title.is_empty() {
        cell.clone()
    } else {
        cell.margin(m.px_i32(6.0), 0, 0, 0).titled(&panel.title, m.font(17.0)).map_err(draw_err)?
    };
    let (aw, ah) = area.dim_in_pixel();

    let tick_font = m.font(13.0);
    let desc_font = m.font(15.0);
    let tick_h = text_height(&area, &tick_font);
    let desc_h = text_height(&area, &desc_font);
    let desc_space = |label: &str| if label.is_empty() { 0 } else { desc_h + m.px_u32(6.0) };

    let margin = (m.px_u32(10.0), m.px_u32(24.0), m.px_u32(6.0), m.px_u32(6.0)); // top, right, bottom, left
    let x_area = tick_h + m.px_u32(12.0) + desc_space(&panel.x_label);

    // Tick counts and a first label width from a guessed plotting area.
    let (gw, gh) =
        (px_to_i32(aw) - px_to_i32(margin.1 + margin.3 + m.px_u32(60.0)), px_to_i32(ah) - px_to_i32(margin.0 + margin.2 + x_area));
    if gw < MIN_PLOT_PX || gh < MIN_PLOT_PX {
        bail!("plot panel of {cw}x{ch} px is too small; use a larger figure or fewer panels");
    }
    let x_count = (f64::from(gw) / m.px(90.0)).clamp(2.0, 10.0) as usize;
    let y_count = (f64::from(gh) / m.px(45.0)).clamp(2.0, 10.0) as usize;
    let guess = axis_ranges(panel, (gw.unsigned_abs() - 1, gh.unsigned_abs() - 1));
    let mut y_widest = axis_labels(&area, guess.y, y_count, &tick_font).1;

    // Measure the real plotting area, fix the ranges for it, and widen the
    // label area once more if the final tick labels need it.
    let mut builder = ChartBuilder::on(&area);
    let mut attempts = 0;
    let (ranges, pw, ph) = loop {
        attempts += 1;
        let y_area = y_widest + m.px_u32(18.0) + desc_space(&panel.y_label);
        builder
            .margin_top(margin.0)
            .margin_right(margin.1)
            .margin_bottom(margin.2)
            .margin_left(margin.3)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area);
        let probe = builder.build_cartesian_2d(0.0..1.0, 0.0..1.0).map_err(draw_err)?;
        let (px_x, px_y) = probe.plotting_area().get_pixel_range();
        drop(probe);
        let (pw, ph) = (px_x.end - px_x.start, px_y.end - px_y.start);
        if pw < MIN_PLOT_PX || ph < MIN_PLOT_PX {
            bail!("plot panel of {cw}x{ch} px is too small; use a larger figure or fewer panels");
        }
        // The axes map onto one pixel less than the area's extent.
        let ranges = axis_ranges(panel, (pw.unsigned_abs() - 1, ph.unsigned_abs() - 1));
        let needed = axis_labels(&area, ranges.y, y_count, &tick_font).1;
        if needed <= y_widest || attempts >= 3 {
            break (ranges, pw, ph);
        }
        y_widest = needed;
    };
    let (x_format, _) = axis_labels(&area, ranges.x, x_count, &tick_font);
    let (y_format, _) = axis_labels(&area, ranges.y, y_count, &tick_font);
    let x_fmt = move |v: &f64| x_format.format(*v);
    let y_fmt = move |v: &f64| y_format.format(*v);

    let mut chart = builder.build_cartesian_2d(ranges.x.0..ranges.x.1, ranges.y.0..ranges.y.1).map_err(draw_err)?;

    {
        let mut mesh = chart.configure_mesh();
        mesh.x_labels(x_count)
            .y_labels(y_count)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style(tick_font.clone())
            .axis_desc_style(desc_font.clone())
            .bold_line_style(RGBColor(205, 205, 205).stroke_width(1))
            .light_line_style(RGBColor(238, 238, 238).stroke_width(1))
            .max_light_lines(4)
            .axis_style(BLACK.stroke_width(1));
        if !panel.x_label.is_empty() {
            mesh.x_desc(panel.x_label.as_str());
        }
        if !panel.y_label.is_empty() {
            mesh.y_desc(panel.y_label.as_str());
        }
        mesh.draw().map_err(draw_err)?;
    }

    draw_hlines(&mut chart, panel, &ranges, m)?;
    let mut any_label = false;
    for (index, series) in panel.series.iter().enumerate() {
        draw_series(&mut chart, series, index, &ranges, m)?;
        any_label |= !series.label.is_empty();
    }
    draw_markers(&mut chart, panel, &ranges, m)?;

    let has_data = panel.series.iter().any(|s| s.points.iter().any(|&p| is_finite(p)));
    if !has_data && panel.x_range.is_none() && panel.y_range.is_none() {
        let style = TextStyle::from(m.font(15.0)).color(&RGBColor(130, 130, 130)).pos(Pos::new(HPos::Center, VPos::Center));
        let centre = (0.5 * (ranges.x.0 + ranges.x.1), 0.5 * (ranges.y.0 + ranges.y.1));
        chart.draw_series(std::iter::once(Text::new("no data", centre, style))).map_err(draw_err)?;
    }

    if any_label {
        // Legend size as plotters lays it out: swatch, text, margins.
        let legend_font = m.font(13.0);
        let labels: Vec<&str> = panel.series.iter().filter(|s| !s.label.is_empty()).map(|s| s.label.as_str()).collect();
        let widest = labels
            .iter()
            .filter_map(|l| area.estimate_text_size(l, &TextStyle::from(legend_font.clone())).ok())
            .map(|(w, _)| w)
            .max()
            .unwrap_or(0);
        let line_h = text_height(&area, &legend_font) + m.px_u32(5.0);
        let legend_w = f64::from(widest) + m.px(30.0 + 24.0);
        let legend_h = f64::from(line_h) * labels.len() as f64 + m.px(20.0);
        let legend_extent = (legend_w / f64::from(pw), legend_h / f64::from(ph));
        chart
            .configure_series_labels()
            .position(legend_position(panel, &ranges, legend_extent))
            .margin(m.px_i32(8.0))
            .legend_area_size(m.px_i32(30.0))
            .label_font(legend_font)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(150, 150, 150))
            .draw()
            .map_err(draw_err)?;
    }
    Ok(())
}

type Chart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn draw_series<'a>(chart: &mut Chart<'a, 'a>, series: &Series, index: usize, ranges: &AxisRanges, m: Metrics) -> Result<()> {
    let color = rgb(series.color.unwrap_or(PALETTE[index % PALETTE.len()]));
    let width = m.px_u32(2.0);
    let line = color.stroke_width(width);
    let dot = color.filled();
    let dot_r = m.px_i32(3.5);
    let (dash, gap) = (m.px_u32(9.0), m.px_u32(6.0));

    let lined = matches!(series.style, Style::Line | Style::LineAndPoints | Style::Dashed);
    if lined {
        for run in clipped_runs(&series.points, ranges) {
            if series.style == Style::Dashed {
                chart.draw_series(DashedLineSeries::new(run, dash, gap, line)).map_err(draw_err)?;
            } else {
                // Segment by segment: plotters' thick polylines mitre sharp corners into long
                // spikes (a sudden jump in a time history draws a stray line across the figure).
                chart.draw_series(run.windows(2).map(|w| PathElement::new(vec![w[0], w[1]], line))).map_err(draw_err)?;
            }
        }
    }
    let dots: Vec<(f64, f64)> = match series.style {
        Style::Points | Style::LineAndPoints => series.points.iter().copied().filter(|&p| is_finite(p) && contains(ranges, p)).collect(),
        // A point with no finite neighbour would be invisible as a line.
        Style::Line | Style::Dashed => isolated_points(&series.points).filter(|&p| contains(ranges, p)).collect(),
    };
    let r = if lined && series.style != Style::LineAndPoints { m.px_i32(2.5) } else { dot_r };
    chart.draw_series(dots.into_iter().map(|p| Circle::new(p, r, dot))).map_err(draw_err)?;

    if series.label.is_empty() {
        return Ok(());
    }
    // Legend entry: an empty series that only carries the label and swatch.
    let anno = chart.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>()).map_err(draw_err)?;
    anno.label(series.label.as_str());
    let len = m.px_i32(22.0);
    match series.style {
        Style::Line => {
            anno.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + len, y)], line));
        }
        Style::Dashed => {
            let third = len / 3;
            anno.legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (third, 0)], line)
                    + PathElement::new(vec![(2 * third, 0), (len, 0)], line)
            });
        }
        Style::Points => {
            anno.legend(move |(x, y)| Circle::new((x + len / 2, y), dot_r, dot));
        }
        Style::LineAndPoints => {
            anno.legend(move |(x, y)| {
                EmptyElement::at((x, y)) + PathElement::new(vec![(0, 0), (len, 0)], line) + Circle::new((len / 2, 0), dot_r, dot)
            });
        }
    }
    Ok(())
}

fn draw_hlines(chart: &mut Chart<'_, '_>, panel: &Panel, ranges: &AxisRanges, m: Metrics) -> Result<()> {
    let color = rgb(ANNOTATION_RGB);
    let line = color.stroke_width(m.px_u32(1.5));
    for (y, label) in &panel.hlines {
        let y = *y;
        if !(y.is_finite() && y >= ranges.y.0 && y <= ranges.y.1) {
            continue;
        }
        chart
            .draw_series(DashedLineSeries::new(vec![(ranges.x.0, y), (ranges.x.1, y)], m.px_u32(12.0), m.px_u32(6.0), line))
            .map_err(draw_err)?;
        if label.is_empty() {
            continue;
        }
        // Label above the line at the right end, or below it near the top.
        let near_top = (y - ranges.y.0) / (ranges.y.1 - ranges.y.0) > 0.9;
        let (v_pos, dy) = if near_top { (VPos::Top, m.px_i32(4.0)) } else { (VPos::Bottom, -m.px_i32(4.0)) };
        let style = TextStyle::from(m.font(12.0)).color(&color).pos(Pos::new(HPos::Right, v_pos));
        chart
            .draw_series(std::iter::once(EmptyElement::at((ranges.x.1, y)) + Text::new(label.clone(), (-m.px_i32(6.0), dy), style)))
            .map_err(draw_err)?;
    }
    Ok(())
}

fn draw_markers(chart: &mut Chart<'_, '_>, panel: &Panel, ranges: &AxisRanges, m: Metrics) -> Result<()> {
    let color = rgb(ANNOTATION_RGB);
    for marker in &panel.markers {
        let p = marker.at;
        if !(is_finite(p) && contains(ranges, p)) {
            continue;
        }
        let fx = (p.0 - ranges.x.0) / (ranges.x.1 - ranges.x.0);
        let fy = (p.1 - ranges.y.0) / (ranges.y.1 - ranges.y.0);
        let gap = m.px_i32(7.0);
        let (h_pos, dx) = if fx > 0.7 { (HPos::Right, -gap) } else { (HPos::Left, gap) };
        let (v_pos, dy) = if fy > 0.85 { (VPos::Top, gap) } else { (VPos::Bottom, -gap) };
        let style = TextStyle::from(m.font(12.0)).color(&color).pos(Pos::new(h_pos, v_pos));
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(p)
                    + Circle::new((0, 0), m.px_i32(3.0), color.filled())
                    + Circle::new((0, 0), m.px_i32(6.0), color.stroke_width(m.px_u32(1.5)))
                    + Text::new(marker.label.clone(), (dx, dy), style),
            ))
            .map_err(draw_err)?;
    }
    Ok(())
}

fn contains(r: &AxisRanges, (x, y): (f64, f64)) -> bool {
    x >= r.x.0 && x <= r.x.1 && y >= r.y.0 && y <= r.y.1
}

/// Finite points whose neighbours are both missing or non-finite.
fn isolated_points(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    let finite_at = |i: Option<usize>| i.and_then(|i| points.get(i)).is_some_and(|&p| is_finite(p));
    points
        .iter()
        .enumerate()
        .filter_map(move |(i, &p)| (is_finite(p) && !finite_at(i.checked_sub(1)) && !finite_at(i.checked_add(1))).then_some(p))
}

/// Clips segment `a`–`b` to the ranges (Liang–Barsky); returns the entry and
/// exit parameters along the segment, `0 <= t0 <= t1 <= 1`.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: &AxisRanges) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    if !(dx.is_finite() && dy.is_finite()) {
        return None;
    }
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [(-dx, a.0 - r.x.0), (dx, r.x.1 - a.0), (-dy, a.1 - r.y.0), (dy, r.y.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// Splits a polyline into connected pieces inside the ranges: non-finite
/// points break it, and so does leaving the plot area.
fn clipped_runs(points: &[(f64, f64)], r: &AxisRanges) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let lerp = |a: (f64, f64), b: (f64, f64), t: f64| (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let clipped = if is_finite(a) && is_finite(b) { clip_segment(a, b, r) } else { None };
        let Some((t0, t1)) = clipped else {
            if current.len() > 1 {
                runs.push(std::mem::take(&mut current));
            }
            current.clear();
            continue;
        };
        if t0 > 0.0 || current.is_empty() {
            if current.len() > 1 {
                runs.push(std::mem::take(&mut current));
            }
            current.clear();
            current.push(if t0 > 0.0 { lerp(a, b, t0) } else { a });
        }
        if t1 < 1.0 {
            current.push(lerp(a, b, t1));
            runs.push(std::mem::take(&mut current));
        } else {
            current.push(b);
        }
    }
    if current.len() > 1 {
        runs.push(current);
    }
    runs
}

/// Picks the plot corner with the least drawn content under a legend that
/// covers the fraction `extent = (width, height)` of the plot.
///
/// The plot is divided into a grid of cells; a cell counts once however many
/// points fall in it, so dense and sparse series weigh alike.
fn legend_position(panel: &Panel, r: &AxisRanges, extent: (f64, f64)) -> SeriesLabelPosition {
    const CELLS: usize = 24;
    const CORNERS: [(SeriesLabelPosition, bool, bool); 4] = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let cells = CELLS as f64;
    let mut occupied = [[false; CELLS]; CELLS];
    let to_cell = |p: (f64, f64)| (cells * (p.0 - r.x.0) / (r.x.1 - r.x.0), cells * (p.1 - r.y.0) / (r.y.1 - r.y.0));
    let mut mark = |(cx, cy): (f64, f64)| {
        if (0.0..cells).contains(&cx) && (0.0..cells).contains(&cy) {
            // In range, so the casts cannot truncate to a wrong cell.
            occupied[cx as usize][cy as usize] = true;
        }
    };
    let mut mark_segment = |a: (f64, f64), b: (f64, f64)| {
        let (a, b) = (to_cell(a), to_cell(b));
        let cells_spanned = (b.0 - a.0).abs().max((b.1 - a.1).abs());
        // Two samples per cell crossed, bounded for segments far off scale.
        let steps = (2.0 * cells_spanned).clamp(1.0, 4.0 * cells).ceil() as u32;
        for k in 0..=steps {
            let t = f64::from(k) / f64::from(steps);
            mark((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    };
    for series in &panel.series {
        for pair in series.points.windows(2) {
            if is_finite(pair[0]) && is_finite(pair[1]) {
                mark_segment(pair[0], pair[1]);
            }
        }
        for &p in &series.points {
            if is_finite(p) {
                mark_segment(p, p);
            }
        }
    }
    for marker in panel.markers.iter().filter(|m| is_finite(m.at)) {
        mark_segment(marker.at, marker.at);
    }
    for &(y, _) in panel.hlines.iter().filter(|h| h.0.is_finite()) {
        mark_segment((r.x.0, y), (r.x.1, y));
    }

    let span = |f: f64| ((f.clamp(0.0, 1.0) * cells).ceil() as usize).clamp(1, CELLS);
    let (w, h) = (span(extent.0), span(extent.1));
    let count = |right: bool, upper: bool| {
        let xs = if right { CELLS - w..CELLS } else { 0..w };
        xs.map(|x| {
            let column = &occupied[x];
            let ys = if upper { CELLS - h..CELLS } else { 0..h };
            ys.filter(|&y| column[y]).count()
        })
        .sum::<usize>()
    };
    CORNERS.iter().min_by_key(|(_, right, upper)| count(*right, *upper)).map_or(SeriesLabelPosition::UpperRight, |c| c.0.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("tugsim-plot-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn sine(n: usize, amp: f64) -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 0.1;
                (t, amp * (t * 0.7).sin())
            })
            .collect()
    }

    fn two_panel_figure() -> Figure {
        let mut history = Panel::new("Towline force", "time [s]", "force [kN]");
        history.series.push(Series::new("line", sine(300, 800.0), Style::Line));
        history.series.push(Series::new("dashed", sine(300, 500.0), Style::Dashed));
        history.hlines.push((1000.0, "SWL 1000 kN".into()));
        history.markers.push(Marker::new((2.2, 800.0), "max"));

        let mut track = Panel::new("Track", "x [m]", "y [m]");
        track.equal_aspect = true;
        let circle: Vec<(f64, f64)> = (0..=100)
            .map(|i| {
                let a = i as f64 / 100.0 * std::f64::consts::TAU;
                (50.0 * a.cos(), 20.0 * a.sin())
            })
            .collect();
        track.series.push(Series::new("tug", circle, Style::LineAndPoints));
        track.series.push(Series::new("buoys", vec![(0.0, 0.0), (10.0, 5.0)], Style::Points).with_color((0, 0, 0)));
        Figure { title: "Two panels".into(), panels: vec![history, track], columns: 2, width_px: 1200, height_px: 800 }
    }

    fn decode(path: &Path) -> (u32, u32, Vec<u8>, png::ColorType) {
        let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
        let mut reader = png::Decoder::new(file).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf, info.color_type)
    }

    #[test]
    fn two_panel_figure_writes_a_decodable_non_blank_png() {
        let dir = temp_dir("two-panel");
        let path = dir.join("figure.png");
        let fig = two_panel_figure();
        save_png(&fig, &path).unwrap();

        let (w, h, pixels, color_type) = decode(&path);
        assert_eq!((w, h), (1200, 800));
        assert_eq!(color_type, png::ColorType::Rgb);
        assert_eq!(pixels.len(), 1200 * 800 * 3);

        let colours: std::collections::HashSet<&[u8]> = pixels.chunks(3).collect();
        assert!(colours.len() > 50, "only {} colours", colours.len());
        // Series colours appear as drawn.
        for rgb in [PALETTE[0], PALETTE[1]] {
            let px = [rgb.0, rgb.1, rgb.2];
            assert!(colours.contains(&px[..]), "missing series colour {rgb:?}");
        }
        // Each panel's plot region (middle of each half) has drawn pixels.
        for x_range in [200..500, 800..1100] {
            let mut drawn = 0;
            for y in 250..600 {
                for x in x_range.clone() {
                    let i = 3 * (y * 1200 + x);
                    if pixels[i..i + 3] != [255, 255, 255] {
                        drawn += 1;
                    }
                }
            }
            assert!(drawn > 1000, "panel near x={x_range:?} looks blank ({drawn})");
        }

        // The written file matches the in-memory rendering.
        assert_eq!(render_rgb(&fig).unwrap(), pixels);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn output_is_deterministic() {
        let dir = temp_dir("deterministic");
        let fig = two_panel_figure();
        let (a, b) = (dir.join("a.png"), dir.join("b.png"));
        save_png(&fig, &a).unwrap();
        save_png(&fig, &b).unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn awkward_data_does_not_panic() {
        let nan = f64::NAN;
        let inf = f64::INFINITY;
        let mut gaps = Panel::new("gaps", "x [-]", "y [-]");
        gaps.series = vec![
            Series::new("nan gaps", vec![(0.0, 1.0), (1.0, nan), (2.0, 3.0), (inf, 1.0), (4.0, 2.0), (5.0, 1.0)], Style::Line),
            Series::new("empty", vec![], Style::Dashed),
            Series::new("all nan", vec![(nan, nan), (nan, 1.0)], Style::Points),
        ];
        gaps.markers.push(Marker::new((nan, 1.0), "nowhere"));
        gaps.hlines.push((nan, "nan line".into()));
        let mut single = Panel::new("single point", "x", "y");
        single.series.push(Series::new("one", vec![(3.0, 3.0)], Style::Line));
        single.equal_aspect = true;
        let empty = Panel::new("", "", "");
        let mut bad_ranges = Panel::new("bad ranges", "x", "y");
        bad_ranges.x_range = Some((5.0, 5.0));
        bad_ranges.y_range = Some((nan, 1.0));
        bad_ranges.series.push(Series::new("s", sine(50, 1.0), Style::LineAndPoints));
        let mut clipped = Panel::new("clipped", "x", "y");
        clipped.x_range = Some((2.0, 1.0));
        clipped.y_range = Some((-0.5, 0.5));
        clipped.hlines.push((10.0, "off scale".into()));
        clipped.series.push(Series::new("s", sine(100, 3.0), Style::Dashed));
        let mut extreme = Panel::new("extreme", "x", "y");
        extreme.series.push(Series::new("huge", vec![(-1e308, 1e308), (1e308, -1e308), (0.0, f64::MIN_POSITIVE)], Style::Line));
        let mut tiny_span = Panel::new("tiny span", "x", "y");
        tiny_span.series.push(Series::new(
            "flat",
            vec![(1e10, 1e-300), (1e10 + 1e-3, 2e-300), (1e10 + 2e-3, 1e-300)],
            Style::LineAndPoints,
        ));
        tiny_span.equal_aspect = true;
        let mut subnormal = Panel::new("subnormal", "x", "y");
        subnormal.series.push(Series::new("tiny", vec![(0.0, 1e-300), (1.0, 2e-300), (1e-310, 0.0)], Style::Points));

        let fig = Figure {
            title: String::new(),
            panels: vec![gaps, single, empty, bad_ranges, clipped, extreme, tiny_span, subnormal],
            columns: 0,
            width_px: 1400,
            height_px: 1000,
        };
        let pixels = render_rgb(&fig).unwrap();
        assert_eq!(pixels.len(), 1400 * 1000 * 3);

        let nothing = Figure { panels: vec![], ..Figure::default() };
        render_rgb(&nothing).unwrap();
    }

    #[test]
    fn unusable_sizes_and_paths_are_errors() {
        let mut fig = two_panel_figure();
        fig.width_px = 0;
        assert!(render_rgb(&fig).is_err());
        fig.width_px = 100_000;
        assert!(render_rgb(&fig).is_err());
        fig.width_px = 200;
        fig.height_px = 100;
        assert!(render_rgb(&fig).is_err(), "panels too small to draw");
        let dir = temp_dir("bad-path");
        assert!(save_png(&two_panel_figure(), &dir.join("figure.jpg")).is_err());
        assert!(save_png(&two_panel_figure(), &dir.join("missing/figure.png")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    fn scale(r: &AxisRanges, px: (u32, u32)) -> (f64, f64) {
        ((r.x.1 - r.x.0) / f64::from(px.0), (r.y.1 - r.y.0) / f64::from(px.1))
    }

    #[test]
    fn equal_aspect_gives_equal_data_scale() {
        let shapes = [
            vec![(0.0, 0.0), (1000.0, 10.0)],
            vec![(0.0, 0.0), (1.0, 500.0)],
            vec![(-3.0, 2.0), (4.0, 9.0), (1.0, -6.0)],
            vec![(5.0, 5.0)],
        ];
        for points in shapes {
            for px in [(500, 300), (300, 500), (1000, 1000), (1, 800)] {
                let mut panel = Panel::new("", "", "");
                panel.equal_aspect = true;
                panel.series.push(Series::new("", points.clone(), Style::Line));
                let r = axis_ranges(&panel, px);
                let (sx, sy) = scale(&r, px);
                assert!((sx - sy).abs() <= 1e-9 * sx.max(sy), "{sx} vs {sy} for {points:?} {px:?}");
                for &(x, y) in &points {
                    assert!(x > r.x.0 && x < r.x.1 && y > r.y.0 && y < r.y.1);
                }
            }
        }
    }

    #[test]
    fn equal_aspect_keeps_fixed_ranges_visible() {
        let mut panel = Panel::new("", "", "");
        panel.equal_aspect = true;
        panel.x_range = Some((0.0, 100.0));
        panel.y_range = Some((0.0, 10.0));
        let r = axis_ranges(&panel, (400, 400));
        assert_eq!(r.x, (0.0, 100.0));
        assert!(r.y.0 <= 0.0 && r.y.1 >= 10.0);
        let (sx, sy) = scale(&r, (400, 400));
        assert!((sx - sy).abs() < 1e-12);
    }

    #[test]
    fn automatic_ranges_pad_and_handle_degenerate_data() {
        let mut panel = Panel::new("", "", "");
        panel.series.push(Series::new("", vec![(0.0, 10.0), (f64::NAN, 1e9), (10.0, 20.0)], Style::Line));
        let r = axis_ranges(&panel, (500, 300));
        assert_eq!(r.x, (-0.5, 10.5));
        assert_eq!(r.y, (9.5, 20.5));

        // Reference lines extend the y range; markers extend both.
        panel.hlines.push((40.0, "SWL".into()));
        panel.markers.push(Marker::new((-10.0, 10.0), "m"));
        let r = axis_ranges(&panel, (500, 300));
        assert!(r.y.1 > 40.0 && r.x.0 < -10.0);

        let empty = Panel::default();
        assert_eq!(axis_ranges(&empty, (500, 300)), AxisRanges { x: (0.0, 1.0), y: (0.0, 1.0) });

        let mut single = Panel::default();
        single.series.push(Series::new("", vec![(0.0, 50.0)], Style::Points));
        let r = axis_ranges(&single, (500, 300));
        assert_eq!(r.x, (-1.0, 1.0));
        assert_eq!(r.y, (45.0, 55.0));
    }

    #[test]
    fn fixed_range_fits_the_other_axis_to_visible_points() {
        let mut panel = Panel::default();
        panel.series.push(Series::new("", vec![(0.0, 100.0), (1.0, 1.0), (2.0, 2.0), (3.0, -100.0)], Style::Line));
        panel.x_range = Some((2.5, 0.5));
        let r = axis_ranges(&panel, (500, 300));
        assert_eq!(r.x, (0.5, 2.5));
        assert_eq!(r.y, (0.95, 2.05));
    }

    #[test]
    fn lines_are_split_at_gaps_and_clipped_to_the_ranges() {
        let r = AxisRanges { x: (0.0, 10.0), y: (0.0, 10.0) };
        let nan = f64::NAN;
        let runs = clipped_runs(&[(1.0, 1.0), (2.0, 2.0), (nan, 0.0), (3.0, 3.0), (4.0, 4.0)], &r);
        assert_eq!(runs, vec![vec![(1.0, 1.0), (2.0, 2.0)], vec![(3.0, 3.0), (4.0, 4.0)]]);

        // Leaves through the top and comes back: two pieces on the border.
        let runs = clipped_runs(&[(1.0, 5.0), (3.0, 15.0), (5.0, 5.0)], &r);
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(1.0, 5.0), (2.0, 10.0)]);
        assert_eq!(runs[1], vec![(4.0, 10.0), (5.0, 5.0)]);

        // Entirely outside, and crossing straight through.
        assert!(clipped_runs(&[(-5.0, -5.0), (-1.0, 20.0)], &r).is_empty());
        assert_eq!(clipped_runs(&[(-10.0, 5.0), (20.0, 5.0)], &r), vec![vec![(0.0, 5.0), (10.0, 5.0)]]);

        let isolated: Vec<_> = isolated_points(&[(1.0, 1.0), (nan, 1.0), (2.0, 2.0), (3.0, 3.0)]).collect();
        assert_eq!(isolated, vec![(1.0, 1.0)]);
    }

    #[test]
    fn tick_labels_are_short_and_distinct() {
        let fmt = |ticks: &[f64]| {
            let f = TickFormat::for_ticks(ticks, ticks[ticks.len() - 1] - ticks[0]);
            ticks.iter().map(|&t| f.format(t)).collect::<Vec<_>>()
        };
        assert_eq!(fmt(&[0.0, 200.0, 400.0]), ["0", "200", "400"]);
        assert_eq!(fmt(&[-0.2, -0.1, -1e-17, 0.1]), ["-0.2", "-0.1", "0.0", "0.1"]);
        assert_eq!(fmt(&[0.25, 0.5, 0.75]), ["0.25", "0.50", "0.75"]);
        assert_eq!(fmt(&[1e6, 2e6]), ["1e6", "2e6"]);
        assert_eq!(fmt(&[1.5e6, 2e6]), ["1.5e6", "2.0e6"]);
    }
}
