//! Escort analyses (models.md §7; the seed paper's §3): the "escort mimic" (the tug's
//! equilibria behind a restrained ship at constant speed, by a direct equilibrium solver with
//! linear stability and by time-domain marching), the escort polar over azimuth and rpm, and the
//! tug's escort controller for the full-DOF manoeuvre.

pub mod capability;
pub mod controller;
pub mod equilibrium;
pub mod marching;
pub mod point;
pub mod polar;
pub mod rig;
pub mod stability;

use std::path::Path;

use crate::config::Problems;
use crate::scenario::read_vessel_file;
use crate::scenario::towline::read_towline_file;
use crate::vessel::VesselModel;
pub use rig::EscortRig;

/// Why a rig could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum RigError {
    /// A file had problems.
    #[error("{0}")]
    File(#[from] Problems),
    /// A file is of the wrong kind, a point is missing, or a value is out of range.
    #[error("{0}")]
    Setup(String),
}

/// Builds the mimic rig from a ship file, a tug file and a line file: the line from the ship's
/// `stern` towing point to the tug's `bow` towing point, weight in air, at ship speed `speed_kn`.
pub fn rig_from_files(ship: &Path, tug: &Path, line: &Path, speed_kn: f64, line_length_m: Option<f64>) -> Result<EscortRig, RigError> {
    let ship = match read_vessel_file(ship)? {
        VesselModel::Tanker(t) => *t,
        VesselModel::Tug(_) => return Err(RigError::Setup(format!("{} is a tug, not a ship to escort", ship.display()))),
    };
    let tug = match read_vessel_file(tug)? {
        VesselModel::Tug(t) => *t,
        VesselModel::Tanker(_) => return Err(RigError::Setup(format!("{} is not a tug", tug.display()))),
    };
    let props = read_towline_file(line)?;
    let stp = ship
        .towing_points
        .iter()
        .find(|(n, _)| n == "stern")
        .map(|(_, p)| *p)
        .ok_or_else(|| RigError::Setup("the ship has no `stern` towing point".into()))?;
    let ttp = tug
        .towing_points
        .iter()
        .find(|(n, _)| n == "bow")
        .map(|(_, p)| *p)
        .ok_or_else(|| RigError::Setup("the tug has no `bow` towing point".into()))?;
    let speed = crate::units::kn_to_m_s(speed_kn);
    let free_speed = crate::trials::speed_trial(&tug).map_err(|e| RigError::Setup(e.to_string()))?.speed_m_s;
    if !(speed_kn.is_finite() && speed_kn > 0.0) || speed > 0.95 * free_speed {
        return Err(RigError::Setup(format!(
            "escort speed {speed_kn} kn is outside the tug's means: it must be above 0 and below 95 % of the tug's free-running speed ({:.1} kn)",
            crate::units::m_s_to_kn(free_speed)
        )));
    }
    let length = line_length_m.unwrap_or(props.default_length_m);
    let min_chord = (stp.z - ttp.z).abs();
    if !(length.is_finite() && length > min_chord + 1.0) {
        return Err(RigError::Setup(format!(
            "a line of {length} m is shorter than the height between the towing points ({min_chord:.1} m) plus a metre"
        )));
    }
    let ship_lpp_m = ship.particulars.lpp_m;
    let bp = crate::trials::bollard_pull(&tug).map_err(|e| RigError::Setup(e.to_string()))?.pull_n;
    Ok(EscortRig {
        ship,
        ship_towing_point: stp,
        tug_towing_point: ttp,
        speed_m_s: speed,
        line_weight_n_m: props.weight_air_n_m,
        line: props,
        line_length_m: length,
        bollard_pull_n: bp,
        ship_lpp_m,
        tug,
    })
}
