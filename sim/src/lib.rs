//! # tugsim-sim — the physics of tugsim
//!
//! A 6-DOF time-domain model of a tanker and a twin-ASD escort tug coupled by an elastic-catenary
//! towline, after Piaggio, Martelli, Viviani & Figari (2017), "Manoeuvring model and simulation of
//! the non-linear dynamic interaction between tethered ship and tug during escort". The equations,
//! data and substitutions are documented module by module; the project's modelling reference
//! (models.md) is cited by section.
//!
//! The crate is pure: f64, SI units, deterministic, no graphics, no threads, no wall clock, no
//! global state. Time advances only through [`world::World::step`].

pub mod actuator;
pub mod blend;
pub mod body;
pub mod command;
pub mod config;
pub mod contact;
pub mod current_field;
pub mod escort;
pub mod fixed;
pub mod hydrostatics;
pub mod integrator;
pub mod kinematics;
pub mod linalg;
pub mod manoeuvre;
pub mod propeller;
pub mod rigid_body;
pub mod roll_damping;
pub mod run;
pub mod scenario;
pub mod tanker;
pub mod towline;
pub mod trials;
pub mod trig;
pub mod tug;
pub mod units;
pub mod vessel;
pub mod waves;
pub mod wind;
pub mod world;
