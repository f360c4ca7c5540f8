//! tugsim-ui tests: input mapping, mapping file, alerts, and rendering (egui_kittest on the
//! software Vulkan/GL rasterizer; snapshots under `ui/tests/snapshots/`).

// Test helpers outside `#[test]` functions may unwrap too.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod alerts;
mod input;
mod mapping;
mod render;
