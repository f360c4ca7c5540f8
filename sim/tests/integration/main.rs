//! Integration tests of the physics crate (one test binary, several modules).

mod body;
mod common;
mod escort;
mod tanker;
mod towline;
mod tug;
