//! The exercise window: before the start the candidate's brief with every criterion and its
//! threshold (STCW A-I/12: criteria shown beforehand) and a Start button; during the exercise the
//! criteria live — met in green, close to the limit in amber, broken in red with the time of the
//! breach, still to come in grey; at the end the verdict and where the outputs are.

use egui::{Color32, RichText, Ui};

use crate::instruments::clock::format_sim_time;
use crate::palette::Palette;

/// A criterion's state on screen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CriterionState {
    /// Not decided yet (its phase is to come, or an achievement not yet reached).
    #[default]
    Open,
    /// Met so far.
    Met,
    /// Met, but close to its limit.
    Close,
    /// Broken.
    Broken,
}

/// One criterion row.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CriterionView {
    /// Id.
    pub id: String,
    /// What the trainee reads.
    pub description: String,
    /// The threshold in words ("≤ 165 t").
    pub threshold: String,
    /// The value so far ("126.1 t"), empty when none.
    pub value: String,
    /// State.
    pub state: CriterionState,
    /// First breach [s].
    pub breach_s: Option<f64>,
}

/// The exercise as the console shows it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExerciseView {
    /// Exercise name.
    pub name: String,
    /// Brief: summary.
    pub summary: String,
    /// Objectives.
    pub objectives: Vec<String>,
    /// Conditions.
    pub conditions: Vec<String>,
    /// Limits.
    pub limits: Vec<String>,
    /// Criteria.
    pub criteria: Vec<CriterionView>,
    /// The exercise has been started (the brief acknowledged).
    pub started: bool,
    /// The verdict once the exercise is over ("PASSED — score 100/100 …").
    pub verdict: Option<String>,
}

fn colour(state: CriterionState, pal: &Palette) -> Color32 {
    match state {
        CriterionState::Open => pal.dim,
        CriterionState::Met => pal.enhanced,
        CriterionState::Close => pal.warning,
        CriterionState::Broken => pal.alarm,
    }
}

fn list(ui: &mut Ui, head: &str, items: &[String]) {
    if items.is_empty() {
        return;
    }
    ui.label(RichText::new(head).strong());
    for i in items {
        ui.label(format!("• {i}"));
    }
}

/// What the candidate asked for in the exercise window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ExerciseAction {
    /// Nothing.
    #[default]
    None,
    /// Start the exercise (the brief is read).
    Start,
    /// Open the debrief of the attempt just ended.
    Debrief,
}

/// Draws the exercise window; returns what the candidate pressed (Start on the brief, Debrief
/// once the verdict is in, when `debrief_offered`).
pub fn exercise_window(ctx: &egui::Context, view: &ExerciseView, pal: &Palette, debrief_offered: bool) -> ExerciseAction {
    let mut action = ExerciseAction::None;
    let title = if view.started { format!("Exercise: {}", view.name) } else { format!("Brief: {}", view.name) };
    // The brief is centred; the live panel (another window, so it is not held where the brief
    // was) sits at the top left of the 3D view, collapsible.
    let id = egui::Id::unique(if view.started { "tugsim_exercise_live" } else { "tugsim_exercise_brief" });
    let mut window = egui::Window::new(title).id(id).resizable(true).collapsible(true);
    window = if view.started {
        window.default_pos(egui::pos2(8.0, 72.0)).default_width(360.0)
    } else {
        window.anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0)).default_width(560.0)
    };
    window.show(ctx, |ui| {
        if !view.started {
            ui.label(&view.summary);
            ui.add_space(4.0);
            list(ui, "Objectives", &view.objectives);
            list(ui, "Conditions", &view.conditions);
            list(ui, "Limits", &view.limits);
            ui.add_space(4.0);
        }
        if let Some(v) = &view.verdict {
            ui.label(RichText::new(v).strong().size(16.0));
        }
        ui.label(RichText::new("Assessment criteria").strong());
        egui::Grid::new("tugsim_criteria").striped(true).num_columns(3).show(ui, |ui| {
            for c in &view.criteria {
                let col = colour(c.state, pal);
                let mark = match c.state {
                    CriterionState::Open => "OPEN",
                    CriterionState::Met => "MET",
                    CriterionState::Close => "NEAR",
                    CriterionState::Broken => "BROKEN",
                };
                ui.label(RichText::new(mark).color(col)).on_hover_text(&c.id);
                ui.label(RichText::new(&c.description).color(if view.started { col } else { pal.regular }));
                let mut right =
                    if view.started && !c.value.is_empty() { format!("{} ({})", c.value, c.threshold) } else { c.threshold.clone() };
                if let Some(t) = c.breach_s {
                    right.push_str(&format!(" — broken at {}", format_sim_time(t)));
                }
                ui.label(RichText::new(right).color(col));
                ui.end_row();
            }
        });
        ui.label(RichText::new("Automatic verdicts are advisory until an instructor validates the criteria.").small().color(pal.dim));
        if !view.started && ui.button("Start exercise").clicked() {
            action = ExerciseAction::Start;
        }
        if view.verdict.is_some()
            && debrief_offered
            && ui.button("Debrief").on_hover_text("The attempt on one timeline; take control from any moment").clicked()
        {
            action = ExerciseAction::Debrief;
        }
    });
    action
}
