//! tugsim trainer instruments, instructor station and input mapping.
//!
//! * [`view`]: the plain data the instruments show ([`ConsoleView`] and its parts), in sailor's
//!   units, filled by the trainer from the physics snapshot; [`ConsoleView::sample`] is a
//!   representative state for tests and screenshots.
//! * [`alerts`]: the standard alerts derived from a view.
//! * [`palette`]: day, dusk, night (default) and bright colours, applied to egui's visuals.
//! * [`instruments`]: one painter-drawn instrument per file (`fn xxx_ui(ui, data, pal)`).
//! * [`console_ui`]: the layout around the free 3D area (bottom strip, right column, top bar),
//!   with the [`instructor`] station (F2) and the [`help`] overlay (F1).
//! * [`debrief`]: the debrief bar (scrubber, play and speed, markers, take control here).
//! * [`input`]: gamepad (gilrs) and keyboard mapped to sim commands by pure functions, and the
//!   mapping file.
//! * [`gamepad_diagram`]: a labelled picture of a pad mapping.
//!
//! The crate sends nothing itself: it returns [`tugsim_sim::command::Command`]s and UI actions
//! for the trainer to stamp and forward.

#![warn(missing_docs)]

pub mod alerts;
pub mod console;
pub mod debrief;
pub mod exercise;
pub mod gamepad_diagram;
pub mod help;
pub mod input;
pub mod instructor;
pub mod instruments;
pub mod palette;
pub mod sample;
pub mod state;
pub mod view;

pub use alerts::derive_alerts;
pub use console::{ConsoleOutput, RENDER_SCALES, console_ui, render_scale_label, scene_placeholder_ui};
pub use debrief::{DebriefOutput, DebriefView, Marker, MarkerKind, debrief_ui, split_scene_rect};
pub use exercise::{CriterionState, CriterionView, ExerciseAction, ExerciseView, exercise_window};
pub use gamepad_diagram::gamepad_diagram_ui;
pub use help::help_ui;
pub use input::{ControlEvent, Controls, KeyState, LeverState, Mapping, MappingError, PadState, UiAction, map_keys, map_pad};
pub use instructor::{InstructorOutput, instructor_ui};
pub use palette::{Palette, PaletteKind};
pub use state::{InstructorState, LogFilter, UiState};
pub use view::{Alert, AlertLevel, ConsoleView, LeadView, LogKind, LogLine, PendingView};
