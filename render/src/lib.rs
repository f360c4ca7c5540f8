//! tugsim 3D scene (wgpu). Filled in by the trainer work.
