//! # tugsim — the application
//!
//! The program around the physics crate: the command line, the headless runner and its
//! outputs, the engineering tools (tug trials, towline calculator, escort polars, benchmarks),
//! plots, the exercise report, telemetry, the trainee records, and the trainer (physics thread, 3D
//! view, instruments). It is a library so that tests construct its parts; `src/main.rs` only parses
//! the command line.

pub mod assets;
pub mod bench;
pub mod branch;
pub mod cli;
pub mod control_bench;
pub mod debrief;
pub mod escort_cli;
pub mod escort_plots;
pub mod escort_report;
pub mod exercise;
pub mod files;
pub mod headless;
pub mod in_memory;
pub mod json_outline;
pub mod loads_cli;
pub mod nmea;
pub mod output;
pub mod plot;
pub mod provenance;
pub mod records;
pub mod report;
pub mod rewind;
pub mod run_folder;
pub mod sweep;
pub mod telemetry;
pub mod telemetry_bridge;
pub mod telemetry_viewer;
pub mod towline_cli;
pub mod trainer;
pub mod trial;
pub mod waves_cli;
