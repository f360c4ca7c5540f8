//! Propeller open-water models: the four-quadrant representation (van Lammeren 1969 / Roddy,
//! Hess & Faller 2006), the Wageningen B-series and Ka 4-70/19A first-quadrant polynomials, the
//! project's stop-gap four-quadrant curves for the ducted Ka 4-70/19A (models.md §5.5, with
//! correction 0.1.1), and the KVLCC2 tanker curves (models.md §3.6).

pub mod bseries;
pub mod composite;
pub mod error;
pub mod fourier;
pub mod ka470;
pub mod numerics;
pub mod open_water;
pub mod stopgap;
pub mod tanker4q;
pub mod toml_fields;

pub use error::PropellerError;
pub use open_water::{FourQuadrantCurves, OpenWaterLoads, open_water};
