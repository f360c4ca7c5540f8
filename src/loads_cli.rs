//! `tugsim loads wind`: the wind loads on a vessel for a relative wind, from the `[windage]`
//! of its file and the coefficient model it names (`sim/src/wind.rs`, Blendermann 1994).

use std::path::Path;

use anyhow::{Result, anyhow, bail};
use serde_json::json;
use tugsim_sim::scenario::read_vessel_windage;
use tugsim_sim::units::kn_to_m_s;
use tugsim_sim::vessel::VesselModel;

/// Prints the loads of a relative wind of `speed_kn` from `angle_deg` off the bow.
pub fn wind(vessel: &Path, speed_kn: f64, angle_deg: f64, as_json: bool) -> Result<()> {
    if !(speed_kn.is_finite() && (0.0..=200.0).contains(&speed_kn)) {
        bail!("--speed-kn {speed_kn}: a relative wind speed in [0, 200] knots");
    }
    if !(angle_deg.is_finite() && angle_deg.abs() <= 360.0) {
        bail!("--angle-deg {angle_deg}: an angle off the bow in [-360, 360] degrees (0 head wind, 90 from starboard)");
    }
    let (model, windage) = read_vessel_windage(vessel).map_err(|e| anyhow!("{e}"))?;
    let Some(w) = windage else {
        bail!("{}: no [windage] table: the vessel's windage areas are needed for wind loads", vessel.display());
    };
    let name = match &model {
        VesselModel::Tanker(t) => t.type_name.clone(),
        VesselModel::Tug(t) => t.type_name.clone(),
    };
    let l = w.loads(kn_to_m_s(speed_kn), angle_deg.to_radians());
    let model_name = format!("Blendermann 1994 ({})", w.kind.name);
    if as_json {
        let j = json!({
            "vessel": name,
            "speed_kn": speed_kn,
            "angle_deg": angle_deg,
            "X_N": l.x_n,
            "Y_N": l.y_n,
            "N_Nm": l.n_nm,
            "K_Nm": l.k_nm,
            "CX": l.cx,
            "CY": l.cy,
            "CN": l.cn,
            "CK": l.ck,
            "A_F_m2": w.frontal_area_m2,
            "A_L_m2": w.lateral_area_m2,
            "L_oa_m": w.length_overall_m,
            "model": model_name,
        });
        println!("{}", serde_json::to_string_pretty(&j)?);
    } else {
        println!(
            "{name}: relative wind {speed_kn} kn from {angle_deg}° off the bow ({model_name}; A_F {} m², A_L {} m²)",
            w.frontal_area_m2, w.lateral_area_m2
        );
        println!("  X = {:.4e} N, Y = {:.4e} N, N = {:.4e} N m, K = {:.4e} N m", l.x_n, l.y_n, l.n_nm, l.k_nm);
        println!("  CX = {:.4}, CY = {:.4}, CN = {:.4}, CK = {:.4}", l.cx, l.cy, l.cn, l.ck);
    }
    Ok(())
}
