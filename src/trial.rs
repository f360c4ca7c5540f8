//! `tugsim trial ...`: tug trials for naval architects (bollard pull, free-running speed, drift
//! forces, crash stop), as human text or one JSON object.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde_json::json;
use tugsim_sim::scenario::read_vessel_file;
use tugsim_sim::trials;
use tugsim_sim::tug::Tug;
use tugsim_sim::units::{TONNE_FORCE, m_s_to_kn};
use tugsim_sim::vessel::VesselModel;

use crate::plot::{Figure, Panel, Series, Style, save_png};

/// Reads a tug file or reports every problem.
pub fn load_tug(path: &Path) -> Result<Tug> {
    match read_vessel_file(path).map_err(|p| anyhow::anyhow!("{p}"))? {
        VesselModel::Tug(t) => Ok(*t),
        VesselModel::Tanker(_) => bail!("{} describes a tanker, not a tug", path.display()),
    }
}

fn emit(json_out: bool, value: serde_json::Value, text: String) {
    if json_out {
        println!("{value}");
    } else {
        print!("{text}");
    }
}

/// `trial bollard`.
pub fn bollard(path: &Path, json_out: bool) -> Result<()> {
    let tug = load_tug(path)?;
    let b = trials::bollard_pull(&tug).context("bollard-pull trial")?;
    let t = b.pull_n / TONNE_FORCE;
    let value = json!({
        "tug": tug.type_name,
        "bollard_pull_t": t,
        "bollard_pull_kn": b.pull_n / 1e3,
        "engine_rpm": b.engine_rpm,
        "propeller_rpm": b.propeller_rpm,
        "shaft_power_kw": b.shaft_power_w / 1e3,
        "brake_power_kw": b.brake_power_w / 1e3,
        "gear_ratio": b.gear_ratio,
        "fuel_index": b.fuel_index,
        "direction": "ahead, towing over the stern, both units at azimuth 0°",
        "settle_time_s": b.settle_time_s,
    });
    let mut s = String::new();
    let _ = writeln!(s, "Bollard pull of {} (ahead, over the stern, both units at 0°, full power)", tug.type_name);
    let _ = writeln!(s, "  bollard pull     {t:8.1} t   ({:.0} kN, bollard thrust deduction included)", b.pull_n / 1e3);
    let _ = writeln!(s, "  engine speed     {:8.0} rpm", b.engine_rpm);
    let _ =
        writeln!(s, "  propeller speed  {:8.1} rpm   (gear ratio {:.3}, matched to rated power at bollard)", b.propeller_rpm, b.gear_ratio);
    let _ = writeln!(
        s,
        "  shaft power      {:8.0} kW    (delivered, both units; brake {:.0} kW)",
        b.shaft_power_w / 1e3,
        b.brake_power_w / 1e3
    );
    emit(json_out, value, s);
    Ok(())
}

/// `trial speed`.
pub fn speed(path: &Path, json_out: bool) -> Result<()> {
    let tug = load_tug(path)?;
    let r = trials::speed_trial(&tug).context("speed trial")?;
    let kn = m_s_to_kn(r.speed_m_s);
    let value = json!({
        "tug": tug.type_name,
        "speed_kn": kn,
        "speed_m_s": r.speed_m_s,
        "engine_rpm": r.engine_rpm,
        "propeller_rpm": r.propeller_rpm,
        "settle_time_s": r.settle_time_s,
    });
    let s = format!(
        "Free-running speed of {} at full power ahead\n  speed            {kn:8.2} kn\n  engine speed     {:8.0} rpm\n  propeller speed  {:8.1} rpm\n",
        tug.type_name, r.engine_rpm, r.propeller_rpm
    );
    emit(json_out, value, s);
    Ok(())
}

/// `trial drift`: CSV and PNG into `out`.
pub fn drift(path: &Path, speed_kn: f64, out: &Path, json_out: bool) -> Result<()> {
    if !(speed_kn.is_finite() && speed_kn > 0.0 && speed_kn <= 25.0) {
        bail!("--speed-kn must be in (0, 25] knots, got {speed_kn}");
    }
    let tug = load_tug(path)?;
    let v = tugsim_sim::units::kn_to_m_s(speed_kn);
    let drifts: Vec<f64> = (0..=180).map(f64::from).collect();
    let pts = trials::drift_trial(&tug, v, &drifts);
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut csv = String::from("drift_deg,X_N,Y_N,N_Nm,K_Nm,Y_lift_N,Y_crossflow_N,X_resistance_N,x_cp_m\n");
    for p in &pts {
        // The centre of pressure is undefined without a side force: an empty field, not NaN.
        let xcp = if p.y_n.abs() > 1e-9 { (p.n_nm / p.y_n).to_string() } else { String::new() };
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{}",
            p.drift_deg, p.x_n, p.y_n, p.n_nm, p.k_nm, p.y_lift_n, p.y_cross_flow_n, p.resistance_n, xcp
        );
    }
    let csv_path = out.join("drift.csv");
    crate::files::write_atomic(&csv_path, csv.as_bytes())?;
    let t = |n: f64| n / TONNE_FORCE;
    let series = |label: &str, f: &dyn Fn(&trials::DriftPoint) -> f64, style: Style| {
        Series::new(label, pts.iter().map(|p| (p.drift_deg, f(p))).collect(), style)
    };
    let mut forces =
        Panel::new(format!("Hull forces at {speed_kn} kn (β > 0: drifting to port)"), "drift angle β [deg]", "force, body axes [t]");
    forces.series = vec![
        series("side force Y", &|p| t(p.y_n), Style::Line),
        series("lift part", &|p| t(p.y_lift_n), Style::Dashed),
        series("cross-flow part", &|p| t(p.y_cross_flow_n), Style::Dashed),
        series("longitudinal X", &|p| t(p.x_n), Style::Line),
    ];
    let mut moments = Panel::new("Moments about midship", "drift angle β [deg]", "moment [t·m]");
    moments.series = vec![series("yaw N", &|p| t(p.n_nm), Style::Line), series("roll K", &|p| t(p.k_nm), Style::Line)];
    let fig = Figure::new(format!("{}: steady hull forces against drift", tug.type_name), vec![forces, moments]);
    let png = out.join("drift.png");
    save_png(&fig, &png)?;
    let peak = pts.iter().max_by(|a, b| a.y_n.abs().total_cmp(&b.y_n.abs())).map_or((0.0, 0.0), |p| (p.drift_deg, p.y_n.abs()));
    let value = json!({
        "tug": tug.type_name,
        "speed_kn": speed_kn,
        "max_side_force_t": t(peak.1),
        "drift_at_max_side_force_deg": peak.0,
        "side_force_at_90deg_t": t(pts[90].y_n.abs()),
        "resistance_at_0deg_t": t(-pts[0].x_n),
        "csv": csv_path.display().to_string(),
        "png": png.display().to_string(),
    });
    let s = format!(
        "Drift trial of {} at {speed_kn} kn (0–180°, hull only)\n  maximum side force {:.1} t at β = {:.0}°\n  side force at 90°  {:.1} t\n  resistance at 0°   {:.2} t\n  wrote {} and {}\n",
        tug.type_name,
        t(peak.1),
        peak.0,
        t(pts[90].y_n.abs()),
        t(-pts[0].x_n),
        csv_path.display(),
        png.display()
    );
    emit(json_out, value, s);
    Ok(())
}

/// `trial crash-stop`.
pub fn crash_stop(path: &Path, json_out: bool) -> Result<()> {
    let tug = load_tug(path)?;
    let c = trials::crash_stop(&tug).context("crash-stop trial")?;
    if ![c.approach_speed_m_s, c.time_to_stop_s, c.head_reach_m, c.lateral_m, c.heading_change_deg].iter().all(|v| v.is_finite()) {
        anyhow::bail!("{}: the crash stop did not come to a stop (the tug never reached zero speed within the trial)", path.display());
    }
    let value = json!({
        "tug": tug.type_name,
        "approach_speed_kn": m_s_to_kn(c.approach_speed_m_s),
        "time_to_stop_s": c.time_to_stop_s,
        "head_reach_m": c.head_reach_m,
        "lateral_deviation_m": c.lateral_m,
        "heading_change_deg": c.heading_change_deg,
        "method": "from steady full ahead, both units slewed outward to 180° at full power",
    });
    let s = format!(
        "Crash stop of {} (full ahead → both units outward to 180°, full power)\n  approach speed   {:6.2} kn\n  time to stop     {:6.1} s\n  head reach       {:6.1} m\n  lateral          {:6.1} m\n  heading change   {:6.1}°\n",
        tug.type_name,
        m_s_to_kn(c.approach_speed_m_s),
        c.time_to_stop_s,
        c.head_reach_m,
        c.lateral_m,
        c.heading_change_deg
    );
    emit(json_out, value, s);
    Ok(())
}

/// `trial gz`: the righting-arm curve over 0–180° and the stability angles.
pub fn gz(path: &Path, json_out: bool) -> Result<()> {
    let tug = load_tug(path)?;
    let c = &tug.gz;
    let restoring = &tug.body.restoring;
    // Every whole degree, from the curve the dynamics use.
    let heel_deg: Vec<f64> = (0..=180).map(f64::from).collect();
    let gz_m: Vec<f64> = heel_deg.iter().map(|d| restoring.righting_lever_m(d.to_radians())).collect();
    let deg = f64::to_degrees;
    let value = json!({
        "tug": tug.type_name,
        "heel_deg": heel_deg,
        "gz_m": gz_m,
        "gm_m": c.gm_t_m,
        "deck_edge_deg": deg(c.deck_edge_rad),
        "downflooding_deg": deg(c.downflooding_rad),
        "downflooding_point": c.downflooding_name,
        "vanishing_deg": deg(c.vanishing_rad),
        "max_gz_m": c.max_gz_m,
        "angle_of_max_gz_deg": deg(c.angle_of_max_gz_rad),
        "displacement_t": tug.body.mass.mass_kg / 1e3,
        "kg_m": tug.particulars.draught_m - tug.body.mass.cg_m.z,
        "method": "hull sections per strip (V bottom, wall side, flare to the deck; bulwark as in the file), constant displacement by sinkage, free trim neglected",
    });
    let mut s = String::new();
    let _ = writeln!(s, "Righting arm of {} (sections at constant displacement, free trim neglected)", tug.type_name);
    let _ = writeln!(s, "  GM_T                       {:7.3} m", c.gm_t_m);
    let _ = writeln!(s, "  deck-edge immersion        {:7.1}°", deg(c.deck_edge_rad));
    let _ = writeln!(s, "  downflooding               {:7.1}°   ({})", deg(c.downflooding_rad), c.downflooding_name);
    let _ = writeln!(s, "  maximum GZ                 {:7.3} m at {:.1}°", c.max_gz_m, deg(c.angle_of_max_gz_rad));
    let _ = writeln!(s, "  vanishing stability        {:7.1}°", deg(c.vanishing_rad));
    let _ = writeln!(s, "  heel [deg]   GZ [m]");
    for (h, g) in heel_deg.iter().zip(&gz_m).step_by(5) {
        if *h > deg(c.vanishing_rad) + 10.0 {
            break;
        }
        let _ = writeln!(s, "  {h:8.0}   {g:7.3}");
    }
    emit(json_out, value, s);
    Ok(())
}

/// Default output folder of the drift trial.
pub fn default_drift_out(tug: &Path) -> PathBuf {
    PathBuf::from("runs").join(format!("drift_{}", tug.file_stem().map_or_else(|| "tug".into(), |s| s.to_string_lossy().to_string())))
}
