//! Integration tests of the physics crate (one test binary, several modules).

#![allow(clippy::expect_used, clippy::unwrap_used)] // a failed expectation is the test failing

mod autopilot;
mod body;
mod common;
mod contact;
mod current;
mod current_field;
mod escort;
mod escort_control;
mod gz;
mod tanker;
mod towline;
mod tug;
mod waves_dynamics;
mod wind_dynamics;
mod wind_gusts;
