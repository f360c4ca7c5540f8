//! Plots of the full-DOF escort manoeuvre like the seed paper's Fig. 7, drawn from the run's
//! `timeseries.csv`: (a) ship and tug tracks in earth axes, and the ship's track over L_pp;
//! (b) tug engine rpm, azimuths, line tension, steering and braking force; (c) ship speed and
//! yaw rate. Written next to the CSV as `fig7a_trajectory.png`, `fig7b_tug.png`, `fig7c_ship.png`.

use std::path::Path;

use anyhow::{Context, Result};

use crate::plot::{Figure, Panel, Series, Style, save_png};

/// At most this many points per series (the CSV is thinned on reading).
const MAX_POINTS: usize = 4000;

struct Columns {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Columns {
    fn read(path: &Path) -> Result<Self> {
        let mut r = csv::Reader::from_path(path).with_context(|| format!("cannot read {}", path.display()))?;
        let header: Vec<String> = r.headers()?.iter().map(str::to_string).collect();
        let all: Vec<csv::StringRecord> = r.records().collect::<Result<_, _>>()?;
        let stride = all.len().div_ceil(MAX_POINTS).max(1);
        let rows = all.iter().step_by(stride).map(|rec| rec.iter().map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
        Ok(Self { header, rows })
    }

    fn col(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.header.iter().position(|h| h == name)?;
        Some(self.rows.iter().map(|r| r.get(i).copied().unwrap_or(f64::NAN)).collect())
    }

    fn series(&self, label: &str, x: &str, y: &str, scale: f64, style: Style) -> Option<Series> {
        let (xs, ys) = (self.col(x)?, self.col(y)?);
        Some(Series::new(label, xs.iter().zip(&ys).map(|(a, b)| (*a, b * scale)).collect(), style))
    }
}

/// Writes the three figures for the ship `ship`, tug `tug` and line `line` of a run folder.
pub fn escort_failure_plots(out_dir: &Path, ship: &str, tug: &str, line: &str, lpp_m: f64) -> Result<Vec<std::path::PathBuf>> {
    let c = Columns::read(&out_dir.join("timeseries.csv"))?;
    let t = "t_s";
    let mut files = Vec::new();
    // (a) Tracks: east on x, north on y, as a chart.
    let mut tracks = Panel::new("Tracks in earth axes", "east [m]", "north [m]");
    tracks.equal_aspect = true;
    tracks.series = [
        c.series("ship (midship)", &format!("{ship}_y_m"), &format!("{ship}_x_m"), 1.0, Style::Line),
        c.series("tug", &format!("{tug}_y_m"), &format!("{tug}_x_m"), 1.0, Style::Line),
    ]
    .into_iter()
    .flatten()
    .collect();
    let mut norm = Panel::new("Ship track over L_pp", "y / L_pp", "x / L_pp");
    norm.equal_aspect = true;
    if let (Some(x), Some(y)) = (c.col(&format!("{ship}_x_m")), c.col(&format!("{ship}_y_m"))) {
        norm.series.push(Series::new("ship", y.iter().zip(&x).map(|(e, n)| (e / lpp_m, n / lpp_m)).collect(), Style::Line));
    }
    let p = out_dir.join("fig7a_trajectory.png");
    save_png(&Figure::new("Escort after total loss of propulsion: trajectories (cf. Fig. 7a)", vec![tracks, norm]), &p)?;
    files.push(p);
    // (b) The tug's commands and the forces.
    let mut rpm = Panel::new("Tug engines", "time [s]", "engine speed [rpm]");
    let mut az = Panel::new("Tug azimuths (thrust direction)", "time [s]", "azimuth, 0–360 [deg]");
    for unit in ["port", "stbd"] {
        if let Some(s) = c.series(&format!("{unit} engine"), t, &format!("{tug}_{unit}_engine_rpm"), 1.0, Style::Line) {
            rpm.series.push(s);
        }
        if let Some(mut s) = c.series(&format!("{unit} azimuth"), t, &format!("{tug}_{unit}_azimuth_deg"), 1.0, Style::Line) {
            // 0–360° so that the braking attitude around 180° does not wrap.
            for p in &mut s.points {
                p.1 = p.1.rem_euclid(360.0);
            }
            az.series.push(s);
        }
    }
    let g = 1.0 / tugsim_sim::units::TONNE_FORCE;
    let mut tension = Panel::new("Towline", "time [s]", "tension [t]");
    tension.series = c.series("max tension", t, &format!("{line}_tension_max_t"), 1.0, Style::Line).into_iter().collect();
    let mut forces = Panel::new("Forces of the line on the ship (ship axes)", "time [s]", "force [t]");
    forces.series = [
        c.series("steering (+ stbd)", t, &format!("{line}_steering_N"), g, Style::Line),
        c.series("braking (+ aft)", t, &format!("{line}_braking_N"), g, Style::Line),
    ]
    .into_iter()
    .flatten()
    .collect();
    let p = out_dir.join("fig7b_tug.png");
    let mut fig = Figure::new("Tug engine rpm, azimuths, towline tension and forces (cf. Fig. 7b)", vec![rpm, az, tension, forces]);
    fig.columns = 2;
    save_png(&fig, &p)?;
    files.push(p);
    // (c) Ship speed and yaw rate.
    let mut speed = Panel::new("Ship speed", "time [s]", "speed [kn]");
    speed.series = c.series("speed", t, &format!("{ship}_speed_kn"), 1.0, Style::Line).into_iter().collect();
    speed.hlines.push((1.0, "1 kn".into()));
    let mut yaw = Panel::new("Ship yaw rate", "time [s]", "yaw rate [deg/s]");
    yaw.series = c.series("yaw rate", t, &format!("{ship}_r_deg_s"), 1.0, Style::Line).into_iter().collect();
    let mut heel = Panel::new("Tug heel", "time [s]", "heel [deg]");
    heel.series = c.series("heel", t, &format!("{tug}_phi_deg"), 1.0, Style::Line).into_iter().collect();
    let p = out_dir.join("fig7c_ship.png");
    save_png(&Figure::new("Ship speed and yaw rate, tug heel (cf. Fig. 7c)", vec![speed, yaw, heel]), &p)?;
    files.push(p);
    Ok(files)
}
