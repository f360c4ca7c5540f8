//! Integration tests of the physics crate (one test binary, several modules).

mod body;
mod common;
mod tanker;
mod towline;
mod tug;
