//! Command-line interface.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, bail};
use clap::{Parser, Subcommand};

use crate::{assets, bench, escort_cli, escort_report, headless, loads_cli, records, towline_cli, trainer, trial, waves_cli};

/// Real-time escort-tug handling trainer and fast-time escort simulator.
#[derive(Parser, Debug)]
#[command(name = "tugsim", version, about, long_about = None, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand: the options of `tugsim run`, for the default scenario.
    #[command(flatten)]
    run: RunArgs,
}

/// The options of `tugsim run` (also taken by the bare `tugsim`).
#[derive(clap::Args, Debug, Default)]
struct RunArgs {
    /// Run without a window, in fast time.
    #[arg(long)]
    headless: bool,
    /// Output folder (default: runs/<scenario name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Prints the peak resident memory of the process at the end (Linux), for memory checks.
    #[arg(long, hide = true)]
    print_peak_memory: bool,
    /// Trainer benchmark: closes after N frames and prints frames per second, frame times,
    /// physics step jitter (p50/p99) and resident memory.
    #[arg(long, value_name = "N")]
    bench_frames: Option<u32>,
    /// Records the run for the Rerun viewer to FILE.rrd.
    #[arg(long, value_name = "FILE.rrd")]
    record: Option<PathBuf>,
    /// Streams the run to a Rerun viewer (connects to a running one or starts `rerun`).
    #[arg(long)]
    rerun: bool,
    #[command(flatten)]
    nmea: crate::nmea::NmeaArgs,
    #[command(flatten)]
    quality: QualityArgs,
}

/// The trainer's drawing quality (README "Performance check").
#[derive(clap::Args, Debug, Clone, Copy)]
struct QualityArgs {
    /// The 3D view's render scale: `auto` (full, lowered in steps to 0.5 while frames are
    /// slower than 30 fps) or a fraction 0.25–1 of the view's size (also as a percentage).
    #[arg(long, value_name = "auto|SCALE", default_value = "auto", value_parser = |s: &str| s.parse::<trainer::quality::RenderScale>())]
    render_scale: trainer::quality::RenderScale,
    /// How often the instruments are redrawn [Hz]; 0 = every frame. The 3D view is drawn every
    /// frame; input redraws the instruments at once.
    #[arg(long, value_name = "HZ", default_value_t = trainer::quality::DEFAULT_INSTRUMENTS_HZ, value_parser = |s: &str| trainer::quality::parse_instruments_hz(s))]
    instruments_hz: f64,
}

impl Default for QualityArgs {
    fn default() -> Self {
        let q = trainer::quality::Quality::default();
        Self { render_scale: q.render_scale, instruments_hz: q.instruments_hz }
    }
}

impl From<QualityArgs> for trainer::quality::Quality {
    fn from(a: QualityArgs) -> Self {
        Self { render_scale: a.render_scale, instruments_hz: a.instruments_hz }
    }
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Runs a scenario (headless with --headless; otherwise in the trainer).
    Run {
        /// Scenario file (TOML).
        scenario: PathBuf,
        #[command(flatten)]
        args: RunArgs,
    },
    /// Checks a scenario file (and the vessel files it names) and prints every problem.
    Check {
        /// Scenario file (TOML).
        scenario: PathBuf,
    },
    /// Tug trials: bollard pull, free-running speed, drift forces, crash stop, righting arm.
    Trial {
        #[command(subcommand)]
        trial: Trial,
    },
    /// Towline tools.
    Towline {
        #[command(subcommand)]
        tool: TowlineTool,
    },
    /// Environmental loads on a vessel.
    Loads {
        #[command(subcommand)]
        load: LoadKind,
    },
    /// Realises a sea from its spectrum: the realised Hs and Tp of the elevation at the origin,
    /// and the target and realised spectra in a PNG.
    Waves(waves_cli::WavesArgs),
    /// Escort analyses.
    Escort {
        #[command(subcommand)]
        analysis: EscortAnalysis,
    },
    /// Parameter sweeps: every case of a sweep file in parallel (resumable), one case (--case,
    /// for a batch system's job array), or the gathering of the cases' rows (--collect).
    Sweep {
        /// Sweep file (TOML, e.g. assets/sweeps/escort_envelope.toml).
        file: PathBuf,
        /// Worker threads (default: the machine's available parallelism).
        #[arg(long, value_name = "N")]
        jobs: Option<usize>,
        /// Output folder (default runs/sweeps/<sweep name>).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Runs only case I (0-based) into DIR/cases/NNNN/ (I with four digits at least).
        #[arg(long, value_name = "I", conflicts_with = "collect")]
        case: Option<usize>,
        /// Gathers every DIR/cases/*/row.json into DIR/sweep.csv, reporting the missing cases.
        #[arg(long, value_name = "DIR", conflicts_with_all = ["out", "jobs"])]
        collect: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Runs again the cases whose row holds an error (otherwise done cases are skipped).
        #[arg(long)]
        retry_failed: bool,
    },
    /// Benchmarks: real-time factors, catenary solves, the escort polar by both methods.
    Bench {
        /// One JSON object on stdout.
        #[arg(long)]
        json: bool,
    },
    /// Exercises: list, brief, run.
    Exercise {
        #[command(subcommand)]
        action: ExerciseAction,
    },
    /// Recomputes the assessment of a run folder against an exercise (from its recorded outputs);
    /// with --override, records an instructor's verdict on a criterion.
    Assess {
        /// The run folder.
        run_dir: PathBuf,
        /// The exercise file.
        #[arg(long)]
        exercise: PathBuf,
        /// One JSON object (the assessment.json) on stdout.
        #[arg(long)]
        json: bool,
        /// Instructor override: ID=pass:REMARK or ID=fail:REMARK (repeatable); rewrites
        /// assessment.json, keeping the automatic verdict beside the final one.
        #[arg(long = "override", value_name = "ID=pass|fail:REMARK")]
        overrides: Vec<String>,
        /// Who overrides.
        #[arg(long)]
        by: Option<String>,
    },
    /// A new run branching from a recorded one at a moment: the world restored bit for bit,
    /// then the original's later commands (keep) or none (drop: take control here).
    Rewind {
        /// The run folder to branch from.
        run_dir: PathBuf,
        /// Simulated time to branch at [s].
        #[arg(long = "at", value_name = "T_S")]
        at_s: f64,
        /// The branch's folder.
        #[arg(long)]
        out: PathBuf,
        /// What follows the rewind point.
        #[arg(long, value_enum, default_value = "drop")]
        then: crate::rewind::Then,
        /// The records database a branched exercise attempt is recorded in.
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
    },
    /// Opens a recorded run folder (headless or trainer) in the trainer's debrief: one timeline
    /// with a scrubber, markers, the 3D scene and the instruments at the cursor, and "take
    /// control here".
    Debrief {
        /// The run folder.
        run_dir: PathBuf,
        /// The records database an attempt taken from the debrief is recorded in.
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
    },
    /// Replays a recorded run folder headless, with the same commands at the same steps.
    Replay {
        /// A run folder written by `tugsim run` (contains run.json).
        run_dir: PathBuf,
        /// Output folder (default: <run_dir>/replay).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Records the replay for the Rerun viewer to FILE.rrd.
        #[arg(long, value_name = "FILE.rrd")]
        record: Option<PathBuf>,
        /// Streams the replay to a Rerun viewer.
        #[arg(long)]
        rerun: bool,
        #[command(flatten)]
        nmea: crate::nmea::NmeaArgs,
    },
    /// Writes the exercise report RUN_DIR/report.html (one self-contained file to mail).
    Report {
        /// An exercise's run folder (contains assessment.json and timeseries.csv).
        run_dir: PathBuf,
    },
    /// Trainee records: the attempts, and per trainee and exercise the best and latest score.
    History {
        /// Only this trainee's attempts (the exact name).
        #[arg(long)]
        trainee: Option<String>,
        /// Only the attempts on this exercise file as it is now (matched by its SHA-256).
        #[arg(long, value_name = "FILE")]
        exercise: Option<PathBuf>,
        /// One JSON object on stdout: `attempts` and `summary`.
        #[arg(long)]
        json: bool,
        /// The records database.
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
    },
    /// Records (or updates) the attempt of a run folder from its assessment.json.
    Record {
        /// A run folder with an assessment.json.
        run_dir: PathBuf,
        /// The records database.
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
    },
    /// Marks an exercise file (its exact content, by SHA-256) as validated by an instructor.
    ValidateExercise {
        /// Exercise file.
        file: PathBuf,
        /// The instructor's name.
        #[arg(long, value_name = "NAME")]
        by: String,
        /// The records database.
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
    },
}

#[derive(Subcommand, Debug)]
enum ExerciseAction {
    /// The exercises in assets/exercises (or --dir): name and file, one line each.
    List {
        /// Folder to list.
        #[arg(long)]
        dir: Option<PathBuf>,
    },
    /// The candidate's start card: the brief and every criterion with its threshold.
    Brief {
        /// Exercise file.
        file: PathBuf,
    },
    /// Runs an exercise (in the trainer; headless with --headless).
    Run {
        /// Exercise file.
        file: PathBuf,
        /// Trainee name (recorded in the assessment).
        #[arg(long)]
        trainee: Option<String>,
        /// Output folder (default runs/<exercise>/<UTC time>[-<trainee>]).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Without a window, in fast time, with no trainee input unless --autopilot.
        #[arg(long)]
        headless: bool,
        /// The tug's escort controller acts as the trainee (a demonstration run).
        #[arg(long)]
        autopilot: bool,
        /// The records database (the attempt is recorded there; the run folder is written even
        /// when the database cannot be).
        #[arg(long, value_name = "PATH", default_value = records::DEFAULT_DB)]
        db: PathBuf,
        #[command(flatten)]
        quality: QualityArgs,
    },
}

#[derive(Subcommand, Debug)]
enum LoadKind {
    /// Wind loads for a relative wind: X_N, Y_N, N_Nm, K_Nm and the coefficients.
    Wind {
        /// Vessel file (with a [windage] table).
        #[arg(long)]
        vessel: PathBuf,
        /// Relative wind speed [kn].
        #[arg(long, allow_negative_numbers = true)]
        speed_kn: f64,
        /// Angle the relative wind comes from, off the bow [deg] (0 head wind, 90 from starboard).
        #[arg(long, allow_negative_numbers = true)]
        angle_deg: f64,
        /// JSON output.
        #[arg(long)]
        json: bool,
    },
}

/// The files of an escort set-up (the escort analyses' common options).
#[derive(clap::Args, Debug)]
struct EscortRigFiles {
    /// Tug file.
    #[arg(long)]
    tug: PathBuf,
    /// Ship file (default assets/vessels/kvlcc2.toml).
    #[arg(long)]
    ship: Option<PathBuf>,
    /// Towline file (default assets/towlines/hmpe_80mm.toml).
    #[arg(long)]
    line: Option<PathBuf>,
    /// Line length [m] (default: the line file's).
    #[arg(long, allow_negative_numbers = true)]
    line_length_m: Option<f64>,
}

impl EscortRigFiles {
    /// The ship and line files, the shipped ones where not given.
    fn ship_and_line(&self) -> (PathBuf, PathBuf) {
        let asset = |rel: &str| assets::assets_dir().unwrap_or_else(|| PathBuf::from("assets")).join(rel);
        (
            self.ship.clone().unwrap_or_else(|| asset("vessels/kvlcc2.toml")),
            self.line.clone().unwrap_or_else(|| asset("towlines/hmpe_80mm.toml")),
        )
    }
}

#[derive(Subcommand, Debug)]
enum EscortAnalysis {
    /// The escort mimic over azimuth and rpm: polar.csv, polar.png, summary.json.
    Polar {
        #[command(flatten)]
        rig: EscortRigFiles,
        /// Escort speed [kn].
        #[arg(long, allow_negative_numbers = true)]
        speed_kn: f64,
        /// Azimuths [deg], comma separated (default 0,5,…,180).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, num_args = 1)]
        azimuths: Option<Vec<f64>>,
        /// Propeller speeds [rpm], comma separated (default 8 levels from idle to rated).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, num_args = 1)]
        rpm: Option<Vec<f64>>,
        /// More speeds [kn] for the envelope-against-speed table, comma separated.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, num_args = 1)]
        speeds: Option<Vec<f64>>,
        /// Output folder (default runs/polar_<tug>_<speed>kn).
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// A file (a scenario) whose [environment] the polar is computed in: its mean wind and
        /// current, the ship heading north.
        #[arg(long, value_name = "FILE")]
        environment: Option<PathBuf>,
    },
    /// The escort capability for class: report.html (self-contained) and report.json, per speed.
    Report {
        #[command(flatten)]
        rig: EscortRigFiles,
        /// Escort speeds [kn], comma separated (default 8,10).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, num_args = 1)]
        speeds: Option<Vec<f64>>,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Subcommand, Debug)]
enum TowlineTool {
    /// Solves the elastic catenary: one case from the options, or a CSV of cases.
    Solve {
        /// Horizontal distance from A to B, l ≥ 0 [m].
        #[arg(long, allow_hyphen_values = true)]
        span: Option<f64>,
        /// Height of B above A, h = z_B − z_A (up positive) [m].
        #[arg(long, allow_hyphen_values = true)]
        height: Option<f64>,
        /// Unstretched length L [m].
        #[arg(long, allow_hyphen_values = true)]
        length: Option<f64>,
        /// Weight per unit length W [N/m] (> 0 sinks, < 0 buoyant).
        #[arg(long, allow_hyphen_values = true)]
        weight: Option<f64>,
        /// Axial stiffness EA [N].
        #[arg(long, allow_hyphen_values = true)]
        ea: Option<f64>,
        /// A CSV with columns l_m,h_m,L_m,W_N_per_m,EA_N (any order; other columns passed through).
        #[arg(long, conflicts_with_all = ["span", "height", "length", "weight", "ea"])]
        cases: Option<PathBuf>,
        /// Output CSV for --cases (default: stdout).
        #[arg(long, requires = "cases")]
        out: Option<PathBuf>,
        /// One JSON object on stdout (single case).
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand, Debug)]
enum Trial {
    /// Steady pull on a fixed bollard, both units full ahead, towing over the stern.
    Bollard {
        /// Tug file (TOML).
        #[arg(long)]
        tug: PathBuf,
        /// One JSON object on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Free-running speed at full power ahead.
    Speed {
        /// Tug file (TOML).
        #[arg(long)]
        tug: PathBuf,
        /// One JSON object on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Steady hull force and moment against drift 0–180° (CSV and PNG).
    Drift {
        /// Tug file (TOML).
        #[arg(long)]
        tug: PathBuf,
        /// Speed through the water [kn].
        #[arg(long, allow_negative_numbers = true)]
        speed_kn: f64,
        /// Output folder for drift.csv and drift.png (default runs/drift_<tug>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// One JSON object on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Righting arm GZ over 0–180°, GM, deck-edge, downflooding and vanishing angles.
    Gz {
        /// Tug file (TOML).
        #[arg(long)]
        tug: PathBuf,
        /// One JSON object on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Full ahead to full astern by azimuth rotation: time and distance to stop.
    CrashStop {
        /// Tug file (TOML).
        #[arg(long)]
        tug: PathBuf,
        /// One JSON object on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

fn default_out(scenario: &std::path::Path) -> PathBuf {
    PathBuf::from("runs").join(scenario.file_stem().map_or_else(|| "run".into(), |s| s.to_string_lossy().to_string()))
}

/// Runs the parsed command line.
pub fn dispatch(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        None => {
            let Some(scenario) = assets::default_scenario().filter(|p| p.exists()) else {
                bail!(
                    "cannot find the default scenario assets/scenarios/escort_standby_10kn.toml (set TUGSIM_ASSETS to the assets folder)"
                );
            };
            run_scenario(&scenario, cli.run)
        }
        Some(Command::Run { scenario, args }) => run_scenario(&scenario, args),
        Some(Command::Check { scenario }) => match tugsim_sim::scenario::read_scenario(&scenario) {
            Ok(s) => {
                if let Err(e) = tugsim_sim::run::Run::preflight(&s) {
                    // Located at the vessel's or line's table when the message names one.
                    let located = e.split(": ").next().is_some_and(|head| head.rsplit(':').take(2).all(|n| n.parse::<usize>().is_ok()));
                    if located {
                        println!("{e}")
                    } else {
                        println!("{}:1:1: scenario: {e}", scenario.display())
                    }
                    println!("1 problem(s) found");
                    return Ok(ExitCode::from(2));
                }
                println!(
                    "{}: ok ({}: {} vessel(s), {} event(s), {:.0} s at dt = {} s)",
                    scenario.display(),
                    s.name,
                    s.vessels.len(),
                    s.events.len(),
                    s.duration_s,
                    s.dt_s
                );
                Ok(ExitCode::SUCCESS)
            }
            Err(problems) => {
                for p in &problems.0 {
                    println!("{p}");
                }
                println!("{} problem(s) found", problems.0.len());
                Ok(ExitCode::from(2))
            }
        },
        Some(Command::Exercise { action }) => exercise_command(action),
        Some(Command::Assess { run_dir, exercise, json, overrides, by }) => {
            crate::exercise::runner::assess_command(&run_dir, &exercise, json, &overrides, by.as_deref()).map(|()| ExitCode::SUCCESS)
        }
        Some(Command::Rewind { run_dir, at_s, out, then, db }) => crate::rewind::rewind(&run_dir, at_s, &out, then, Some(&db)),
        Some(Command::Debrief { run_dir, db }) => {
            if !trainer::display_available() {
                bail!("no display found (DISPLAY/WAYLAND_DISPLAY unset): the debrief needs a window");
            }
            trainer::runtime_dir::ensure()?;
            trainer::debrief(&run_dir, Some(db))
        }
        Some(Command::Replay { run_dir, out, record, rerun, nmea }) => {
            headless::replay(&run_dir, out.as_deref(), &headless::TelemetryOptions { record, viewer: rerun, nmea })
        }
        Some(Command::Report { run_dir }) => {
            println!("{}", crate::report::write_report(&run_dir)?.display());
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Towline { tool: TowlineTool::Solve { span, height, length, weight, ea, cases, out, json } }) => match cases {
            Some(c) => towline_cli::solve_cases(&c, out.as_deref()),
            None => {
                let (Some(span), Some(height), Some(length), Some(weight), Some(ea)) = (span, height, length, weight, ea) else {
                    bail!("give --span, --height, --length, --weight and --ea (or --cases FILE)");
                };
                towline_cli::solve_one(tugsim_sim::towline::catenary::CatenaryInput { span, height, length, weight, ea }, json)
            }
        },
        Some(Command::Escort { analysis: EscortAnalysis::Polar { rig, speed_kn, azimuths, rpm, speeds, out, quiet, environment } }) => {
            let out = out.unwrap_or_else(|| escort_cli::default_out(&rig.tug, speed_kn));
            let (ship, line) = rig.ship_and_line();
            escort_cli::polar(escort_cli::PolarArgs {
                ship,
                line,
                tug: rig.tug,
                line_length_m: rig.line_length_m,
                speed_kn,
                speeds_kn: speeds.unwrap_or_default(),
                azimuths_deg: azimuths,
                rpms: rpm,
                out,
                progress: !quiet,
                environment,
            })
        }
        Some(Command::Escort { analysis: EscortAnalysis::Report { rig, speeds, out } }) => {
            let (ship, line) = rig.ship_and_line();
            escort_report::report(&escort_report::ReportArgs {
                ship,
                line,
                tug: rig.tug,
                line_length_m: rig.line_length_m,
                speeds_kn: speeds.unwrap_or_else(|| vec![8.0, 10.0]),
                out,
            })
        }
        Some(Command::Loads { load: LoadKind::Wind { vessel, speed_kn, angle_deg, json } }) => {
            loads_cli::wind(&vessel, speed_kn, angle_deg, json)?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Waves(args)) => {
            waves_cli::waves(&args)?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Bench { json }) => {
            let dir = assets::assets_dir().ok_or_else(|| anyhow::anyhow!("cannot find the assets folder (set TUGSIM_ASSETS)"))?;
            bench::bench(&dir, json)?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Sweep { file, jobs, out, case, collect, quiet, retry_failed }) => {
            crate::sweep::runner::sweep_command(&crate::sweep::runner::SweepCommand { file, jobs, out, case, collect, quiet, retry_failed })
        }
        Some(Command::History { trainee, exercise, json, db }) => {
            records::report::history(&db, trainee.as_deref(), exercise.as_deref(), json)
        }
        Some(Command::Record { run_dir, db }) => records::report::record(&db, &run_dir),
        Some(Command::ValidateExercise { file, by, db }) => records::report::validate(&db, &file, &by),
        Some(Command::Trial { trial }) => {
            match trial {
                Trial::Bollard { tug, json } => trial::bollard(&tug, json)?,
                Trial::Speed { tug, json } => trial::speed(&tug, json)?,
                Trial::Drift { tug, speed_kn, out, json } => {
                    let out = out.unwrap_or_else(|| trial::default_drift_out(&tug));
                    trial::drift(&tug, speed_kn, &out, json)?
                }
                Trial::CrashStop { tug, json } => trial::crash_stop(&tug, json)?,
                Trial::Gz { tug, json } => trial::gz(&tug, json)?,
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// `tugsim run SCENARIO ...` (and the bare `tugsim` on the default scenario).
fn run_scenario(scenario: &std::path::Path, args: RunArgs) -> Result<ExitCode> {
    let RunArgs { headless, out, print_peak_memory, bench_frames, record, rerun, nmea, quality } = args;
    nmea.check()?;
    let telemetry = headless::TelemetryOptions { record, viewer: rerun, nmea };
    let code = if headless {
        let out = out.unwrap_or_else(|| default_out(scenario));
        headless::run_scenario(scenario, &out, &telemetry)
    } else {
        open_or_headless(scenario, out, &telemetry, bench_frames, quality.into())
    };
    if print_peak_memory {
        println!("peak_rss_kb {}", peak_rss_kb().map_or_else(|| "unknown".to_string(), |k| k.to_string()));
    }
    code
}

/// The trainer on `scenario`, or, with no display, the same scenario headless (said in one line).
fn open_or_headless(
    scenario: &std::path::Path,
    out: Option<PathBuf>,
    telemetry: &headless::TelemetryOptions,
    bench_frames: Option<u32>,
    quality: trainer::quality::Quality,
) -> Result<ExitCode> {
    let out = out.unwrap_or_else(|| default_out(scenario));
    if !trainer::display_available() {
        println!("no display found (DISPLAY/WAYLAND_DISPLAY unset): running {} headless into {}", scenario.display(), out.display());
        return headless::run_scenario(scenario, &out, telemetry);
    }
    trainer::runtime_dir::ensure()?;
    trainer::run(scenario, trainer::TrainerOptions { out_dir: out, telemetry: telemetry.clone(), bench_frames, quality })
}

/// Peak resident set size of this process [kB], from /proc/self/status (Linux only).
fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn exercise_command(action: ExerciseAction) -> Result<ExitCode> {
    use crate::exercise::runner;
    match action {
        ExerciseAction::List { dir } => {
            let dir = dir.unwrap_or_else(|| assets::assets_dir().unwrap_or_else(|| PathBuf::from("assets")).join("exercises"));
            runner::list(&dir).map(|()| ExitCode::SUCCESS)
        }
        ExerciseAction::Brief { file } => runner::brief(&file).map(|()| ExitCode::SUCCESS),
        ExerciseAction::Run { file, trainee, out, headless, autopilot, db, quality } => {
            let db = Some(db);
            if !headless {
                let exercise = runner::load(&file)?;
                let out = out.unwrap_or_else(|| runner::default_out(&exercise, trainee.as_deref()));
                if !trainer::display_available() {
                    bail!("no display found (DISPLAY/WAYLAND_DISPLAY unset): run the exercise with --headless");
                }
                let setup = trainer::ExerciseSetup { exercise, trainee, autopilot, db };
                let opts = trainer::TrainerOptions { out_dir: out, quality: quality.into(), ..Default::default() };
                return trainer::run_exercise(setup, opts);
            }
            let (a, out, code) = runner::run_headless(&file, &runner::ExerciseRunOptions { trainee, out, autopilot, db })?;
            runner::print_verdict(&a, &out);
            Ok(code)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bare_command_takes_the_run_options() {
        let cli = Cli::try_parse_from(["tugsim", "--out", "runs/x", "--headless"]).unwrap();
        assert!(cli.command.is_none());
        assert_eq!(cli.run.out, Some(PathBuf::from("runs/x")));
        assert!(cli.run.headless);
        let cli = Cli::try_parse_from(["tugsim", "run", "s.toml", "--out", "runs/y", "--bench-frames", "3"]).unwrap();
        match cli.command {
            Some(Command::Run { scenario, args }) => {
                assert_eq!(scenario, PathBuf::from("s.toml"));
                assert_eq!(args.out, Some(PathBuf::from("runs/y")));
                assert_eq!(args.bench_frames, Some(3));
            }
            other => panic!("{other:?}"),
        }
        assert!(Cli::try_parse_from(["tugsim", "--out", "x", "check", "s.toml"]).is_err(), "run options do not mix with subcommands");
    }
}
