//! Escort analyses (models.md §7; the seed paper's §3): the "escort mimic" (the tug's
//! equilibria behind a restrained ship at constant speed, by a direct equilibrium solver with
//! linear stability and by time-domain marching), the escort polar over azimuth and rpm, and the
//! tug's escort controller for the full-DOF manoeuvre.

pub mod capability;
pub mod controller;
pub mod driver;
pub mod equilibrium;
pub mod marching;
pub mod model_based;
pub mod order;
pub mod pending;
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
    let stp = towing_point(&ship.towing_points, "stern", "the ship")?;
    let ttp = towing_point(&tug.towing_points, "bow", "the tug")?;
    let length = line_length_m.unwrap_or(props.default_length_m);
    let weight = props.weight_air_n_m;
    let mut rig = rig_from_parts(ship, tug, stp, ttp, props, length, weight)?;
    let speed = crate::units::kn_to_m_s(speed_kn);
    let free_speed = crate::trials::speed_trial(&rig.tug).map_err(|e| RigError::Setup(e.to_string()))?.speed_m_s;
    if !(speed_kn.is_finite() && speed_kn > 0.0) || speed > 0.95 * free_speed {
        return Err(RigError::Setup(format!(
            "escort speed {speed_kn} kn is outside the tug's means: it must be above 0 and below 95 % of the tug's free-running speed ({:.1} kn)",
            crate::units::m_s_to_kn(free_speed)
        )));
    }
    rig.speed_m_s = speed;
    Ok(rig)
}

fn towing_point(points: &[(String, glam::DVec3)], name: &str, whose: &str) -> Result<glam::DVec3, RigError> {
    points.iter().find(|(n, _)| n == name).map(|(_, p)| *p).ok_or_else(|| RigError::Setup(format!("{whose} has no `{name}` towing point")))
}

/// Builds the mimic rig from the models: the line of `length_m` and weight `weight_n_m` from
/// the ship's towing point `ship_point` to the tug's `tug_point` (body frames); the speed is
/// left at 0 for the caller to set.
pub fn rig_from_parts(
    ship: crate::tanker::Tanker,
    tug: crate::tug::Tug,
    ship_point: glam::DVec3,
    tug_point: glam::DVec3,
    props: crate::towline::properties::LineProperties,
    length_m: f64,
    weight_n_m: f64,
) -> Result<EscortRig, RigError> {
    let min_chord = (ship_point.z - tug_point.z).abs();
    if !(length_m.is_finite() && length_m > min_chord + 1.0) {
        return Err(RigError::Setup(format!(
            "a line of {length_m} m is shorter than the height between the towing points ({min_chord:.1} m) plus a metre"
        )));
    }
    let ship_lpp_m = ship.particulars.lpp_m;
    let bp = crate::trials::bollard_pull(&tug).map_err(|e| RigError::Setup(e.to_string()))?.pull_n;
    Ok(EscortRig {
        ship,
        ship_towing_point: ship_point,
        tug_towing_point: tug_point,
        speed_m_s: 0.0,
        line_weight_n_m: weight_n_m,
        line: props,
        line_length_m: length_m,
        bollard_pull_n: bp,
        ship_lpp_m,
        tug,
        air: None,
        sea: None,
    })
}
