//! `tugsim escort polar`: the escort mimic swept over azimuth and propeller speed (models.md
//! §7.1): `polar.csv` (one row per equilibrium), `polar.png` (the envelope of steering against
//! braking force, and the tug's relative positions in ship axes, like the seed paper's Fig. 6),
//! `summary.json`; with `--speeds` the envelope against speed (`speeds.csv`); with
//! `--environment FILE` in the wind and current of that file's `[environment]`.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde_json::json;
use tugsim_sim::escort::point::EscortPoint;
use tugsim_sim::escort::polar::{PolarSpec, PolarSummary, direct_polar, summarize};
use tugsim_sim::escort::{EscortRig, rig_from_files};

use crate::plot::{Figure, Marker, Panel, Series, Style, save_png};

/// Options of `escort polar`.
pub struct PolarArgs {
    /// Tug file.
    pub tug: PathBuf,
    /// Ship file.
    pub ship: PathBuf,
    /// Line file.
    pub line: PathBuf,
    /// Line length [m] (default: the line file's).
    pub line_length_m: Option<f64>,
    /// Escort speed [kn].
    pub speed_kn: f64,
    /// Extra speeds for the envelope table [kn].
    pub speeds_kn: Vec<f64>,
    /// Azimuths [deg] (default 0..180 by 5).
    pub azimuths_deg: Option<Vec<f64>>,
    /// Propeller rpms (default 8 levels from the idle to the rated speed).
    pub rpms: Option<Vec<f64>>,
    /// Output folder.
    pub out: PathBuf,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// A file whose `[environment]` (wind, current) the polar is computed in.
    pub environment: Option<PathBuf>,
}

/// The environment of a polar: the wind the tug meets and the sea's mean drift on it.
pub struct PolarEnvironment {
    /// The wind (`None`: calm air).
    pub air: Option<tugsim_sim::escort::rig::RigAir>,
    /// The sea (`None`: calm water).
    pub sea: Option<tugsim_sim::escort::rig::RigSea>,
    /// What `summary.json` says of it.
    pub described: serde_json::Value,
}

/// The environment of the `[environment]` of `file` for the tug of file `tug`, the ship heading
/// north (its directions are relative to her head). A current alone changes nothing (the mimic is
/// written through the water); gusts are left out (the polar is steady, in the mean wind); the
/// waves enter as their mean drift on the tug (the first-order motions average out of a steady
/// state).
pub fn polar_environment(file: &Path, tug: &Path) -> Result<PolarEnvironment> {
    let env = tugsim_sim::scenario::read_environment_file(file).map_err(|p| anyhow::anyhow!("{p}"))?;
    if let Some(f) = &env.current_field {
        bail!(
            "{}: the current is a field ({}); the polar is computed in a uniform current: give [environment] current = {{ speed_kn, towards_deg }}",
            file.display(),
            f.label()
        );
    }
    let kn = tugsim_sim::units::m_s_to_kn;
    let described = json!({
        "file": file.display().to_string(),
        "wind_kn": env.wind.map(|(v, _)| kn(v)),
        "wind_from_deg": env.wind.map(|(_, f)| f.to_degrees()),
        "current_kn": env.current.map(|(v, _)| kn(v)),
        "current_towards_deg": env.current.map(|(_, t)| t.to_degrees()),
        "gusts_left_out": env.gusts.is_some(),
        "waves_hs_m": env.waves.map(|w| w.hs_m),
        "waves_tp_s": env.waves.map(|w| w.tp_s),
        "waves_from_deg": env.waves.map(|w| w.from_deg),
        "waves_as": env.waves.map(|_| "mean drift on the tug"),
        "ship_heading_deg": 0.0,
    });
    let (model, windage) = tugsim_sim::scenario::read_vessel_windage(tug).map_err(|p| anyhow::anyhow!("{p}"))?;
    let sea = match (&env.waves, &model) {
        (Some(w), tugsim_sim::vessel::VesselModel::Tug(t)) => {
            let field = tugsim_sim::waves::WaveField::new(w).map_err(|e| anyhow::anyhow!("{}: waves: {e}", file.display()))?;
            Some(tugsim_sim::escort::rig::RigSea { components: field.components().to_vec(), length_m: t.particulars.lwl_m })
        }
        _ => None,
    };
    let air = match env.wind {
        None => None,
        Some(wind) => {
            let Some(windage) = windage else {
                bail!("{}: the tug file has no [windage]: the polar in a wind needs the tug's windage areas", tug.display());
            };
            Some(tugsim_sim::escort::rig::RigAir::new(windage, Some(wind), env.current_ned()))
        }
    };
    Ok(PolarEnvironment { air, sea, described })
}

/// The default sweep of a rig: azimuths 0–180° by 5° (37 values) and 8 rpm levels.
pub fn default_spec(rig: &EscortRig, azimuths: Option<Vec<f64>>, rpms: Option<Vec<f64>>) -> Result<PolarSpec> {
    let azimuths_deg = azimuths.unwrap_or_else(|| (0..=36).map(|i| f64::from(i) * 5.0).collect());
    if azimuths_deg.is_empty() {
        bail!("--azimuths is empty: give at least one azimuth in degrees");
    }
    if let Some(a) = azimuths_deg.iter().find(|a| !a.is_finite() || a.abs() > 360.0) {
        bail!("azimuth {a} is not an angle in [-360, 360] degrees");
    }
    let (lo, hi) = (rig.idle_propeller_rpm(), rig.max_propeller_rpm());
    let propeller_rpms = rpms.unwrap_or_else(|| (0..8).map(|i| lo + (hi - lo) * f64::from(i) / 7.0).collect());
    if propeller_rpms.is_empty() {
        bail!("--rpm is empty: give at least one propeller speed in rpm");
    }
    if let Some(r) = propeller_rpms.iter().find(|r| !r.is_finite() || **r < 0.0 || **r > 1.05 * hi) {
        bail!("propeller speed {r} rpm is outside the tug's range (idle {lo:.0} to rated {hi:.0} rpm)");
    }
    Ok(PolarSpec { azimuths_deg, propeller_rpms })
}

fn progress_bar(label: String) -> impl FnMut(usize, usize) {
    let label = label.to_string();
    let start = std::time::Instant::now();
    move |done, total| {
        let width = 30;
        let filled = (done * width).checked_div(total).unwrap_or(width);
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r{label} [{}{}] {done}/{total} {:.1} s",
            "#".repeat(filled),
            ".".repeat(width - filled),
            start.elapsed().as_secs_f64()
        );
        if done == total {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}

/// CSV of a polar.
pub fn polar_csv(points: &[EscortPoint]) -> String {
    let mut s = String::from(
        "azimuth_deg,propeller_rpm_cmd,converged,in_capability,x_rel_m,y_rel_m,heading_rel_deg,drift_deg,heel_deg,trim_deg,tension_t,line_angle_deg,line_vertical_ship_deg,line_vertical_tug_deg,steering_t,braking_t,steering_over_bollard,braking_over_bollard,propeller_rpm,engine_power_kw,quadrant,beta_4q_deg,statically_stable,dynamically_stable,max_growth_rate_1_s,critical_mode_period_s,beyond_deck_edge\n",
    );
    for p in points {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            p.azimuth_deg,
            p.propeller_rpm_cmd,
            p.converged,
            p.in_capability(),
            p.x_rel_m,
            p.y_rel_m,
            p.heading_rel_deg,
            p.drift_deg,
            p.heel_deg,
            p.trim_deg,
            p.tension_t,
            p.line_angle_deg,
            p.line_vertical_ship_deg,
            p.line_vertical_tug_deg,
            p.steering_t,
            p.braking_t,
            p.steering_over_bollard,
            p.braking_over_bollard,
            p.propeller_rpm,
            p.engine_power_kw,
            p.quadrant,
            p.beta_4q_deg,
            p.statically_stable,
            p.dynamically_stable,
            p.max_growth_rate_1_s,
            p.critical_mode_period_s,
            p.beyond_deck_edge
        );
    }
    // A point without an equilibrium has no values: empty fields, not NaN.
    s.lines()
        .map(|l| l.split(',').map(|f| if matches!(f, "NaN" | "inf" | "-inf") { "" } else { f }).collect::<Vec<_>>().join(",") + "\n")
        .collect()
}

fn polar_figure(title: &str, rig: &EscortRig, points: &[EscortPoint], summary: &PolarSummary, speed_kn: f64) -> Figure {
    let mut env = Panel::new(
        format!("Escort envelope at {speed_kn} kn (bollard pull {:.0} t)", summary.bollard_pull_t),
        "braking force on the ship [t]",
        "steering force on the ship [t]",
    );
    let mut pos = Panel::new("Tug position in ship axes (ship's stern at the top)", "y, starboard [m]", "x, ahead [m]");
    pos.equal_aspect = true;
    let mut rpms: Vec<f64> = points.iter().map(|p| p.propeller_rpm_cmd).collect();
    rpms.dedup();
    for rpm in &rpms {
        let pts: Vec<&EscortPoint> = points.iter().filter(|p| p.propeller_rpm_cmd == *rpm && p.in_capability()).collect();
        env.series.push(Series::new(
            format!("{rpm:.0} rpm"),
            pts.iter().map(|p| (p.braking_t, p.steering_t)).collect(),
            Style::LineAndPoints,
        ));
        pos.series.push(Series::new(format!("{rpm:.0} rpm"), pts.iter().map(|p| (p.y_rel_m, p.x_rel_m)).collect(), Style::LineAndPoints));
    }
    let unstable: Vec<(f64, f64)> =
        points.iter().filter(|p| p.in_capability() && !p.dynamically_stable).map(|p| (p.braking_t, p.steering_t)).collect();
    if !unstable.is_empty() {
        env.series.push(Series::new("dynamically unstable", unstable, Style::Points).with_color((0, 0, 0)));
    }
    if summary.max_steering_force_t.is_finite()
        && let Some(p) = points.iter().find(|p| {
            p.in_capability() && p.azimuth_deg == summary.azimuth_at_max_steering_deg && p.propeller_rpm_cmd == summary.rpm_at_max_steering
        })
    {
        env.markers.push(Marker::new(
            (p.braking_t, p.steering_t),
            format!("max steering {:.0} t at {:.0}°", summary.max_steering_force_t, p.azimuth_deg),
        ));
    }
    if summary.max_braking_force_t.is_finite()
        && let Some(p) = points.iter().find(|p| {
            p.in_capability() && p.azimuth_deg == summary.azimuth_at_max_braking_deg && p.propeller_rpm_cmd == summary.rpm_at_max_braking
        })
    {
        env.markers.push(Marker::new(
            (p.braking_t, p.steering_t),
            format!("max braking {:.0} t at {:.0}°", summary.max_braking_force_t, p.azimuth_deg),
        ));
    }
    let a = rig.ship_point_ned();
    pos.series.push(Series::new("ship's towing point", vec![(a.y, a.x)], Style::Points).with_color((0, 0, 0)));
    Figure::new(title, vec![env, pos])
}

fn summary_json(s: &PolarSummary, speed_kn: f64) -> serde_json::Value {
    let n = |x: f64| if x.is_finite() { json!(x) } else { serde_json::Value::Null };
    json!({
        "speed_kn": speed_kn,
        "bollard_pull_t": n(s.bollard_pull_t),
        "max_steering_force_t": n(s.max_steering_force_t),
        "azimuth_at_max_steering_deg": n(s.azimuth_at_max_steering_deg),
        "rpm_at_max_steering": n(s.rpm_at_max_steering),
        "max_steering_over_bollard": n(s.max_steering_force_t / s.bollard_pull_t),
        "max_braking_force_t": n(s.max_braking_force_t),
        "azimuth_at_max_braking_deg": n(s.azimuth_at_max_braking_deg),
        "rpm_at_max_braking": n(s.rpm_at_max_braking),
        "max_braking_over_bollard": n(s.max_braking_force_t / s.bollard_pull_t),
        "points": s.points,
        "equilibria": s.converged,
        "capability_points": s.capability,
        "unstable_equilibria": s.unstable,
        "beyond_deck_edge": s.beyond_deck_edge,
        "beyond_downflooding": s.beyond_downflooding,
    })
}

/// A polar computed in memory: what `escort polar` writes, without the files.
pub struct PolarOutcome {
    /// The rig at the first speed.
    pub rig: EscortRig,
    /// The first speed [kn].
    pub speed_kn: f64,
    /// Its equilibria (the rows of `polar.csv`).
    pub points: Vec<EscortPoint>,
    /// Their summary.
    pub summary: PolarSummary,
    /// The object of `summary.json` (with the environment, without the `speeds_table` path).
    pub summary_json: serde_json::Value,
    /// The text of `speeds.csv` (every speed's envelope), with more than one speed.
    pub speeds_csv: Option<String>,
}

impl PolarOutcome {
    /// The text of `polar.csv`.
    pub fn polar_csv(&self) -> String {
        polar_csv(&self.points)
    }

    /// The error `escort polar` ends with when no point has an equilibrium.
    pub fn no_equilibrium(&self) -> Option<String> {
        (self.summary.converged == 0)
            .then(|| format!("no equilibrium found at {} kn: the tug cannot hold a steady escort position at this speed", self.speed_kn))
    }
}

/// What [`compute_polar`] calls once the first speed is computed: the rig, its points and
/// summary, the speed.
pub type FirstSpeedHook<'a> = dyn FnMut(&EscortRig, &[EscortPoint], &PolarSummary, f64) -> Result<()> + 'a;

/// What [`compute_polar`] does around each speed.
pub struct PolarHooks<'a> {
    /// Before speed `k` (`v` kn): false stops the polar (an interrupt).
    pub before_speed: &'a mut dyn FnMut(usize, f64) -> Result<bool>,
    /// Once the first speed is computed: the rig, its points and summary, the speed.
    pub after_first: &'a mut FirstSpeedHook<'a>,
}

/// Computes the polar of `args` (every field but `out`): the options checked, then each speed in
/// turn. `None` when `hooks.before_speed` stopped it.
pub fn compute_polar(args: &PolarArgs, hooks: PolarHooks<'_>) -> Result<Option<PolarOutcome>> {
    let mut speeds = vec![args.speed_kn];
    for s in &args.speeds_kn {
        if !speeds.contains(s) {
            speeds.push(*s);
        }
    }
    if let Some(bad) = speeds.iter().find(|v| !(v.is_finite() && **v > 0.0 && **v <= 30.0)) {
        bail!("escort speed {bad} kn: the escort mimic needs a forward speed in (0, 30] kn");
    }
    if let Some(l) = args.line_length_m
        && !(l.is_finite() && l > 0.0)
    {
        bail!("--line-length-m {l}: a line length must be > 0 m");
    }
    if let Some(r) = args.rpms.as_ref().and_then(|r| r.iter().find(|r| !(r.is_finite() && **r >= 0.0)).copied()) {
        bail!("--rpm {r}: propeller speeds must be ≥ 0 rpm (the azimuth turns the thrust astern)");
    }
    let (air, sea, environment) = match &args.environment {
        Some(file) => {
            let e = polar_environment(file, &args.tug)?;
            (e.air, e.sea, Some(e.described))
        }
        None => (None, None, None),
    };
    let mut table = String::from(
        "speed_kn,bollard_pull_t,max_steering_force_t,azimuth_at_max_steering_deg,max_braking_force_t,azimuth_at_max_braking_deg,capability_points,unstable_equilibria\n",
    );
    let mut main = None;
    for (k, &v) in speeds.iter().enumerate() {
        if !(hooks.before_speed)(k, v)? {
            return Ok(None);
        }
        let mut rig = rig_from_files(&args.ship, &args.tug, &args.line, v, args.line_length_m).map_err(|e| anyhow::anyhow!("{e}"))?;
        rig.air = air;
        rig.sea.clone_from(&sea);
        let spec = default_spec(&rig, args.azimuths_deg.clone(), args.rpms.clone())?;
        let mut bar = progress_bar(format!("escort polar {v} kn"));
        let mut quiet = |_: usize, _: usize| {};
        let progress: &mut dyn FnMut(usize, usize) = if args.progress { &mut bar } else { &mut quiet };
        let points = direct_polar(&rig, &spec, progress);
        let summary = summarize(&rig, &points);
        let _ = writeln!(
            table,
            "{v},{},{},{},{},{},{},{}",
            summary.bollard_pull_t,
            summary.max_steering_force_t,
            summary.azimuth_at_max_steering_deg,
            summary.max_braking_force_t,
            summary.azimuth_at_max_braking_deg,
            summary.capability,
            summary.unstable
        );
        if k == 0 {
            (hooks.after_first)(&rig, &points, &summary, v)?;
            main = Some((rig, points, summary, v));
        }
    }
    let Some((rig, points, summary, v)) = main else { bail!("no speed to compute") };
    let mut j = summary_json(&summary, v);
    if let Some(e) = environment {
        j["environment"] = e;
    }
    let speeds_csv = (speeds.len() > 1).then_some(table);
    Ok(Some(PolarOutcome { rig, speed_kn: v, points, summary, summary_json: j, speeds_csv }))
}

/// Runs `escort polar`.
/// Fails with "no equilibrium found" (after writing the files) when no point has one; Ctrl-C
/// between speeds stops with exit 130 and complete files.
pub fn polar(args: PolarArgs) -> Result<std::process::ExitCode> {
    let out = args.out.clone();
    let mut before_speed = |k: usize, v: f64| -> Result<bool> {
        if crate::files::interrupted() {
            eprintln!("interrupted before {v} kn; the files written so far are complete");
            return Ok(false);
        }
        if k == 0 {
            std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
        }
        Ok(true)
    };
    let mut after_first = |rig: &EscortRig, points: &[EscortPoint], summary: &PolarSummary, v: f64| -> Result<()> {
        crate::files::write_atomic(&out.join("polar.csv"), polar_csv(points).as_bytes())?;
        let title = format!("{}: escort mimic at {v} kn", rig.tug.type_name);
        save_png(&polar_figure(&title, rig, points, summary, v), &out.join("polar.png"))
    };
    let hooks = PolarHooks { before_speed: &mut before_speed, after_first: &mut after_first };
    let Some(outcome) = compute_polar(&args, hooks)? else {
        return Ok(std::process::ExitCode::from(130));
    };
    let mut j = outcome.summary_json.clone();
    if let Some(table) = &outcome.speeds_csv {
        crate::files::write_atomic(&out.join("speeds.csv"), table.as_bytes())?;
        j["speeds_table"] = json!(out.join("speeds.csv").display().to_string());
    }
    crate::files::write_atomic(&out.join("summary.json"), (serde_json::to_string_pretty(&j)? + "\n").as_bytes())?;
    if let Some(e) = outcome.no_equilibrium() {
        bail!("{e} (files in {})", out.display());
    }
    let (summary, v) = (&outcome.summary, outcome.speed_kn);
    println!(
        "escort polar at {v} kn: max steering {:.1} t ({:.2} BP) at {:.0}°, max braking {:.1} t ({:.2} BP) at {:.0}°; {} equilibria in the capability, {} unstable; outputs in {}",
        summary.max_steering_force_t,
        summary.max_steering_force_t / summary.bollard_pull_t,
        summary.azimuth_at_max_steering_deg,
        summary.max_braking_force_t,
        summary.max_braking_force_t / summary.bollard_pull_t,
        summary.azimuth_at_max_braking_deg,
        summary.capability,
        summary.unstable,
        out.display()
    );
    if let Some(table) = &outcome.speeds_csv {
        print!("{table}");
    }
    Ok(std::process::ExitCode::SUCCESS)
}

/// The ship and line files of an escort rig when none are given: the shipped KVLCC2 and HMPE
/// 80 mm line in the assets folder (as `escort polar` takes them).
pub fn default_ship_and_line() -> (PathBuf, PathBuf) {
    let assets = crate::assets::assets_dir().unwrap_or_else(|| PathBuf::from("assets"));
    (assets.join("vessels/kvlcc2.toml"), assets.join("towlines/hmpe_80mm.toml"))
}

/// Default output folder.
pub fn default_out(tug: &Path, speed_kn: f64) -> PathBuf {
    PathBuf::from("runs")
        .join(format!("polar_{}_{speed_kn}kn", tug.file_stem().map_or_else(|| "tug".into(), |s| s.to_string_lossy().to_string())))
}
