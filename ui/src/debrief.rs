//! The debrief bar: one timeline of a recorded run under the console. A scrubber (drag or click
//! anywhere on it), play / pause, the replay speed (×1 to ×60), the markers (faults, alarms,
//! contacts, triggers, criterion breaches) as coloured ticks on the timeline and as buttons that
//! jump there, and "Take control here", which continues the run live from the cursor as a new
//! attempt.

use egui::{Color32, RichText, Sense, Stroke, Ui, pos2, vec2};

use crate::instruments::clock::format_sim_time;
use crate::palette::Palette;

/// Height of the debrief bar [points].
pub const DEBRIEF_HEIGHT: f32 = 92.0;
/// The replay speeds offered.
pub const DEBRIEF_SPEEDS: [f64; 5] = [1.0, 5.0, 10.0, 30.0, 60.0];

/// What a marker marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MarkerKind {
    /// A fault or a restore.
    Fault,
    /// An alarm (heel, deck edge, line load, …).
    Alarm,
    /// Hull contact.
    Contact,
    /// An exercise trigger.
    Trigger,
    /// A criterion's first breach.
    Breach,
}

impl MarkerKind {
    /// Short label.
    pub fn label(self) -> &'static str {
        match self {
            MarkerKind::Fault => "FAULT",
            MarkerKind::Alarm => "ALARM",
            MarkerKind::Contact => "CONTACT",
            MarkerKind::Trigger => "TRIGGER",
            MarkerKind::Breach => "BREACH",
        }
    }

    fn colour(self, pal: &Palette) -> Color32 {
        match self {
            MarkerKind::Fault | MarkerKind::Breach => pal.alarm,
            MarkerKind::Alarm => pal.warning,
            MarkerKind::Contact => pal.caution,
            MarkerKind::Trigger => pal.enhanced,
        }
    }
}

/// One marker.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Sim time [s].
    pub t_s: f64,
    /// Kind.
    pub kind: MarkerKind,
    /// Text.
    pub label: String,
}

/// What the bar shows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DebriefView {
    /// The run folder, as shown.
    pub run: String,
    /// Cursor [s].
    pub t_s: f64,
    /// End of the recording [s].
    pub end_s: f64,
    /// Playing.
    pub playing: bool,
    /// Replay speed.
    pub speed: f64,
    /// Markers in time order.
    pub markers: Vec<Marker>,
}

/// What the bar asks for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DebriefOutput {
    /// Move the cursor here [s].
    pub seek_s: Option<f64>,
    /// Play or pause.
    pub toggle_play: bool,
    /// New replay speed.
    pub speed: Option<f64>,
    /// Continue live from the cursor.
    pub take_control: bool,
}

/// The next replay speed up (`up`) or down from `s`.
pub fn step_speed(s: f64, up: bool) -> f64 {
    let next = if up {
        DEBRIEF_SPEEDS.iter().copied().find(|&v| v > s + 1e-9)
    } else {
        DEBRIEF_SPEEDS.iter().rev().copied().find(|&v| v < s - 1e-9)
    };
    next.unwrap_or(s)
}

/// Splits the free area above the console into the 3D view and the debrief bar below it.
pub fn split_scene_rect(scene: egui::Rect) -> (egui::Rect, egui::Rect) {
    let cut = (scene.max.y - DEBRIEF_HEIGHT).max(scene.min.y);
    (egui::Rect::from_min_max(scene.min, pos2(scene.max.x, cut)), egui::Rect::from_min_max(pos2(scene.min.x, cut), scene.max))
}

/// Draws the debrief bar in `rect` (the bottom of the area the console leaves free, so no
/// instrument is hidden).
pub fn debrief_ui(ui: &mut Ui, rect: egui::Rect, view: &DebriefView, pal: &Palette) -> DebriefOutput {
    let mut out = DebriefOutput::default();
    let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect).layout(egui::Layout::top_down(egui::Align::Min)));
    child.set_clip_rect(rect);
    egui::Frame::new().fill(pal.background).inner_margin(egui::Margin::symmetric(8, 4)).show(&mut child, |ui| {
        ui.set_min_size(rect.size() - vec2(16.0, 8.0));
        ui.horizontal(|ui| {
            ui.label(RichText::new("DEBRIEF").strong().color(pal.caution));
            let play = if view.playing { "Pause" } else { "Play" };
            if ui.button(play).clicked() {
                out.toggle_play = true;
            }
            ui.label("Speed");
            for s in DEBRIEF_SPEEDS {
                if ui.selectable_label((view.speed - s).abs() < 1e-9, format!("×{s:.0}")).clicked() {
                    out.speed = Some(s);
                }
            }
            ui.separator();
            ui.label(RichText::new(format!("{} / {}", format_sim_time(view.t_s), format_sim_time(view.end_s))).monospace());
            ui.separator();
            if ui
                .button(RichText::new("Take control here").strong())
                .on_hover_text("Continue live from this moment as a new attempt")
                .clicked()
            {
                out.take_control = true;
            }
        });
        if let Some(t) = scrubber(ui, view, pal) {
            out.seek_s = Some(t);
        }
        ui.horizontal(|ui| {
            // A solid scroll bar below the buttons (a floating one would cover them).
            ui.style_mut().spacing.scroll = egui::style::ScrollStyle::solid();
            // Scrolled by the wheel or the bar: a press on a marker is a click, never a drag.
            let source = egui::scroll_area::ScrollSource::MOUSE_WHEEL | egui::scroll_area::ScrollSource::SCROLL_BAR;
            egui::ScrollArea::horizontal().id_salt("tugsim_debrief_markers").scroll_source(source).show(ui, |ui| {
                ui.horizontal(|ui| {
                    for m in &view.markers {
                        let text =
                            RichText::new(format!("{} {}", m.kind.label(), format_sim_time(m.t_s))).color(m.kind.colour(pal)).small();
                        if ui.button(text).on_hover_text(&m.label).clicked() {
                            out.seek_s = Some(m.t_s);
                        }
                    }
                });
            });
        });
    });
    out
}

/// The timeline: the track, the markers' ticks and the cursor. Returns the time clicked or
/// dragged to.
fn scrubber(ui: &mut Ui, view: &DebriefView, pal: &Palette) -> Option<f64> {
    let width = ui.available_width();
    let (rect, response) = ui.allocate_exact_size(vec2(width, 18.0), Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::slider(true, view.t_s, "Debrief timeline"));
    let painter = ui.painter_at(rect);
    let end = view.end_s.max(1e-9);
    let x_of = |t: f64| rect.left() + (t / end).clamp(0.0, 1.0) as f32 * rect.width();
    let mid = rect.center().y;
    painter.line_segment([pos2(rect.left(), mid), pos2(rect.right(), mid)], Stroke::new(3.0, pal.frame));
    painter.line_segment([pos2(rect.left(), mid), pos2(x_of(view.t_s), mid)], Stroke::new(3.0, pal.regular));
    for m in &view.markers {
        let x = x_of(m.t_s);
        painter.line_segment([pos2(x, rect.top()), pos2(x, rect.bottom())], Stroke::new(2.0, m.kind.colour(pal)));
    }
    let cx = x_of(view.t_s);
    painter.circle_filled(pos2(cx, mid), 6.0, pal.caution);
    if (response.clicked() || response.dragged())
        && let Some(p) = response.interact_pointer_pos()
    {
        let frac = ((p.x - rect.left()) / rect.width().max(1.0)).clamp(0.0, 1.0) as f64;
        return Some(frac * end);
    }
    None
}
