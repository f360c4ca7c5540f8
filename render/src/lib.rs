//! tugsim 3D scene (wgpu 30): sea to the horizon under a sky gradient, procedural tanker and tug
//! hulls, the towline coloured by tension, force arrows, tracks on the water, four cameras, day
//! and night palettes. It renders into its own colour + depth target, on the application's
//! device or headless to RGBA bytes and PNG files.
//!
//! The crate knows nothing of the physics: each frame it is handed a [`SceneFrame`], plain data
//! in the simulator's conventions.
//!
//! # Frames
//!
//! * Input is in the NED earth frame (x north, y east, z down, metres, f64) with vessel attitude
//!   as zyx Euler angles `[φ, θ, ψ]`, `R = Rz(ψ)·Ry(θ)·Rx(φ)` mapping body (x forward,
//!   y starboard, z down, origin at midship on the design waterline) to NED. The sea surface is
//!   the plane z = 0.
//! * Internally everything is converted to render axes, x east, y up, z south (right-handed,
//!   `render = (ned.y, -ned.z, -ned.x)`), relative to the camera eye, in f32: positions are
//!   differenced in f64 first, so ships far from the origin do not jitter. See [`frames`].
//! * Depth is reversed (near = 1, far = 0) with an infinite far plane for the perspective
//!   cameras.
//!
//! # Modules
//!
//! * [`scene`]: the public frame description (vessels, towline, arrows, tracks, camera).
//! * [`frames`]: frame and colour-space conversions.
//! * [`camera`]: eye placement, matrices, and [`project_to_pixel`].
//! * `hull`: procedural body-frame meshes of the tanker and the tug.
//! * `mesh`: vertex format and primitive shapes; `geometry`: per-frame geometry.
//! * `palette`: day, dusk, night and bright colours and lighting ([`Lighting`]), [`tension_colour`].
//! * [`SceneRenderer`]: pipelines and targets on any device; [`HeadlessRenderer`],
//!   [`render_to_rgba`], [`render_to_png`]: offscreen.
//!
//! # Use from a UI
//!
//! Create a [`SceneRenderer`] on the UI's `wgpu::Device` and call [`SceneRenderer::render`] each
//! frame with an encoder that is submitted before the UI draws. Show the target with a
//! [`SceneBlit`] in the UI's render pass (a paint callback): a plain copy, much cheaper on a
//! software rasteriser than a UI's textured rectangle. [`SceneRenderer::color_view`] (plain
//! `Rgba8Unorm`, sRGB-encoded content) can also be registered as a UI texture.

#![warn(missing_docs)]

mod blit;
pub mod camera;
mod error;
pub mod frames;
mod geometry;
mod headless;
mod hull;
mod mesh;
mod palette;
mod renderer;
pub mod scene;

pub use blit::{RegionClear, SceneBlit};
pub use camera::{NEAR_PLANE_M, PERSPECTIVE_FOV_Y_DEG, project_to_pixel};
pub use error::RenderError;
pub use headless::{HeadlessRenderer, render_to_png, render_to_rgba, write_png};
pub use palette::{Lighting, tension_colour};
pub use renderer::{COLOR_FORMAT, DEPTH_FORMAT, SceneRenderer};
pub use scene::{Arrow, Camera, HullKind, HullShape, MAX_SEA_WAVES, SceneFrame, SeaWave, Towline, Track, VesselInstance};

/// The wgpu crate this renderer is built against (30.0.2), for callers that create devices.
pub use wgpu;
