//! Integration tests of the `tugsim` binary: command-line contracts, bad input, determinism,
//! streaming outputs and memory.

#![allow(clippy::expect_used, clippy::unwrap_used)] // a failed expectation is the test failing

mod cli_core;
mod cli_current;
mod cli_escort;
mod cli_gz;
mod cli_tug_towline;
mod cli_waves;
mod cli_wind;
mod corpus;
mod debrief;
mod escort_report;
mod events_file;
mod exercise;
mod nmea;
mod records;
mod reliability;
mod report;
mod support;
mod sweep;
mod telemetry;
mod trainer;
