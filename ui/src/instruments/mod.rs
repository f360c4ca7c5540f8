//! The instruments, one per file, each `fn xxx_ui(ui, data, pal)` painting with the
//! [`egui::Painter`] (no images) into a rect it allocates from the space available, with every
//! number carrying its unit. Each sets an accessibility label summarising what it shows.
//!
//! Conventions (after the instruments guide): the *actual* value is filled and drawn in the
//! palette's enhanced colour, the *commanded* value is hollow in the regular colour; scales and
//! units are dim; alert colours appear only when a limit is reached.

pub mod alert_banner;
pub mod attitude;
pub mod azimuth;
pub mod capability;
pub mod clock;
pub mod common;
pub mod engine;
pub mod environment;
pub mod fleet;
pub mod lead;
pub mod minimap;
pub mod order;
pub mod plots;
pub mod ship;
pub mod ship_forces;
pub mod tension;
pub mod winch;

pub use alert_banner::alert_banner_ui;
pub use attitude::attitude_ui;
pub use azimuth::azimuth_ui;
pub use capability::{CAPABILITY_SIZE, capability_ui};
pub use clock::{ClockView, clock_ui};
pub use engine::engine_ui;
pub use environment::{ENVIRONMENT_SIZE, environment_ui, has_environment};
pub use fleet::{TUG_PANEL_SIZE, tug_panel_ui};
pub use lead::lead_ui;
pub use minimap::{minimap_oriented_ui, minimap_ui};
pub use order::{order_height, order_ui};
pub use plots::plots_ui;
pub use ship::ship_ui;
pub use ship_forces::ship_forces_ui;
pub use tension::tension_ui;
pub use winch::winch_ui;
