//! Integration tests of the `tugsim` binary: command-line contracts, bad input, determinism,
//! streaming outputs and memory.

mod cli_core;
mod cli_escort;
mod cli_tug_towline;
mod support;
mod telemetry;
