//! `tugsim bench`: speeds that matter, measured in one run, printed as ratios.
//!
//! * real-time factor of the default coupled scenario (KVLCC2 + RAstar 3200-W on the HMPE line,
//!   escort stand-by, dt = 0.02 s) — simulated seconds per wall-clock second, one core;
//! * the slowdown of its headless run (`tugsim run --headless`, all outputs) when it also records
//!   Rerun telemetry to an `.rrd` file;
//! * the tanker alone (the full-scale turning test) and one tug step / a 600 s free-running tug;
//! * catenary solves over a fixed random set, the solve alone (inputs and seeds prepared before the
//!   timed loop), cold, warm-started from the previous (H, V) and by `solve_next` from the previous
//!   solution (first-order prediction, curvature from its Jacobian),
//!   with the Newton iterations per solve, the latency of one evaluation and Newton step, and
//!   the latency floor of one (the square root, divisions and `ln` it cannot do without);
//! * one 36-azimuth × 8-rpm escort polar at 10 kn by the direct solver and by time-domain
//!   marching, and their ratio.

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};
use serde_json::json;
use tugsim_sim::escort::marching::{MarchOptions, marching_polar};
use tugsim_sim::escort::polar::{PolarSpec, direct_polar};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::towline::catenary::{CatenaryInput, CatenarySolution, chained_newton_steps, solve, solve_next};
use tugsim_sim::towline::random_cases::{SplitMix64, property_case};

use crate::headless::{TelemetryOptions, run_scenario_quietly};

fn run_rtf(path: &Path, seconds: Option<f64>) -> Result<(f64, f64)> {
    run_rtf_with(path, seconds, true)
}

/// Real-time factor and wall time per step of a scenario, with hull contact checking on or off.
fn run_rtf_with(path: &Path, seconds: Option<f64>, contact: bool) -> Result<(f64, f64)> {
    let mut scenario = read_scenario(path).map_err(|p| anyhow::anyhow!("{p}"))?;
    if let Some(s) = seconds {
        scenario.duration_s = s;
    }
    let mut run = Run::new(&scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    run.world.set_contact_enabled(contact);
    let t0 = Instant::now();
    while !run.done() {
        run.step().map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    let wall = t0.elapsed().as_secs_f64();
    Ok((scenario.duration_s / wall, wall / run.world.step_index() as f64))
}

/// The default coupled scenario in an environment: a 30 kn NPD-gusty wind from 045°, a 1.5 kn
/// current setting 120° and a JONSWAP sea of Hs 2 m, Tp 8 s from ahead in 100 components
/// (the scenario's text with an `[environment]`, read as a file).
fn environment_scenario(coupled: &Path) -> Result<tugsim_sim::scenario::Scenario> {
    let text = std::fs::read_to_string(coupled).with_context(|| format!("cannot read {}", coupled.display()))?;
    let dir = coupled.parent().and_then(Path::parent).unwrap_or(Path::new("."));
    let dir = dir.canonicalize().with_context(|| format!("cannot resolve {}", dir.display()))?;
    let text = text
        .replace("../vessels/", &format!("{}/vessels/", dir.display()))
        .replace("../towlines/", &format!("{}/towlines/", dir.display()));
    let text = format!(
        "{text}\n[environment]\nwind = {{ speed_kn = 30.0, from_deg = 45.0, gusts = \"npd\", seed = 7 }}\ncurrent = {{ speed_kn = 1.5, towards_deg = 120.0 }}\nwaves = {{ hs_m = 2.0, tp_s = 8.0, from_deg = 0.0, components = 100, seed = 3 }}\n"
    );
    let path = std::env::temp_dir().join(format!("tugsim-bench-environment-{}.toml", std::process::id()));
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    let scenario = read_scenario(&path).map_err(|p| anyhow::anyhow!("{p}"));
    let _ = std::fs::remove_file(&path);
    scenario
}

/// Real-time factor of a scenario run for `seconds`.
fn scenario_rtf(mut scenario: tugsim_sim::scenario::Scenario, seconds: f64) -> Result<f64> {
    scenario.duration_s = seconds;
    let mut run = Run::new(&scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    let t0 = Instant::now();
    while !run.done() {
        run.step().map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    Ok(seconds / t0.elapsed().as_secs_f64())
}

/// The journal-cost runs: a 1-hour headless run of the tanker (outputs written) without
/// commands, and with 10⁵ scripted rudder orders as `[[event]]` tables and as an events file.
struct JournalTimes {
    none_s: f64,
    tables_s: f64,
    events_file_s: f64,
}

/// Wall times of the journal-cost runs, each the median of five taken in turn: the cost of
/// reading, scheduling, applying, logging and journaling commands (appended, never rewritten)
/// must stay linear.
fn journal_times(assets: &Path) -> Result<JournalTimes> {
    let dir = std::env::temp_dir().join(format!("tugsim-bench-journal-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    // The scenario lives in a temporary folder: its vessel file must be named absolutely.
    let ship = std::fs::canonicalize(assets.join("vessels/kvlcc2.toml")).context("the KVLCC2 vessel file")?;
    let base = |events_file: &str| {
        format!(
            "[scenario]\nname = \"journal cost\"\nduration_s = 3600.0\ndt_s = 0.02\noutput_interval_s = 1.0\n{events_file}[[vessel]]\nname = \"tanker\"\nfile = \"{}\"\n[vessel.initial]\nspeed_kn = 10.0\npropeller = \"self_propulsion\"\n",
            ship.display()
        )
    };
    let order = |k: u32| (f64::from(k) * 0.036, if k.is_multiple_of(2) { 2 } else { -2 });
    let mut tables = base("");
    let mut lines = String::new();
    for k in 0..100_000u32 {
        let (t, deg) = order(k);
        let _ = writeln!(tables, "[[event]]\nt_s = {t}\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = {deg}");
        let _ = writeln!(lines, "{{\"t_s\": {t}, \"command\": {{\"type\": \"set_rudder\", \"vessel\": \"tanker\", \"deg\": {deg}}}}}");
    }
    std::fs::write(dir.join("orders.jsonl"), lines)?;
    let texts = [base(""), tables, base("events_file = \"orders.jsonl\"\n")];
    let mut times: [Vec<f64>; 3] = Default::default();
    for _ in 0..5 {
        for (k, text) in texts.iter().enumerate() {
            let p = dir.join(format!("s{k}.toml"));
            std::fs::write(&p, text)?;
            let t0 = Instant::now();
            run_scenario_quietly(&p, &dir.join(format!("out{k}")), &TelemetryOptions::default())?;
            times[k].push(t0.elapsed().as_secs_f64());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let [mut none, mut tables, mut file] = times;
    Ok(JournalTimes { none_s: median(&mut none), tables_s: median(&mut tables), events_file_s: median(&mut file) })
}

/// Longest `tugsim check` (read, build, 10 s pre-run) over the shipped scenarios [s].
fn check_time(assets: &Path) -> Result<f64> {
    let mut worst: f64 = 0.0;
    for e in std::fs::read_dir(assets.join("scenarios"))?.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "toml") {
            let t0 = Instant::now();
            let s = read_scenario(&p).map_err(|e| anyhow::anyhow!("{e}"))?;
            Run::preflight(&s).map_err(|e| anyhow::anyhow!(e))?;
            worst = worst.max(t0.elapsed().as_secs_f64());
            // The escort capabilities it started go on off the thread: let them finish before the
            // next scenario's check (or the next benchmark) is timed.
            tugsim_sim::scenario::wait_for_capabilities();
        }
    }
    Ok(worst)
}

/// Wall time of the headless run of the default coupled scenario (the whole hour, outputs
/// written as `tugsim run --headless` writes them), without and with a Rerun `.rrd` recording.
fn recording_times(path: &Path) -> Result<(f64, f64)> {
    let dir = std::env::temp_dir().join(format!("tugsim-bench-{}", std::process::id()));
    let mut times = [0.0; 2];
    for (k, record) in [false, true].into_iter().enumerate() {
        let telemetry = TelemetryOptions { record: record.then(|| dir.join("run.rrd")), viewer: false, ..Default::default() };
        let t0 = Instant::now();
        run_scenario_quietly(path, &dir, &telemetry)?;
        times[k] = t0.elapsed().as_secs_f64();
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok((times[0], times[1]))
}

/// Catenary timings: ns per solve (fastest of the passes) and mean Newton iterations per solve.
struct CatenaryTimes {
    cold_ns: f64,
    warm_ns: f64,
    predicted_ns: f64,
    cold_iterations: f64,
    warm_iterations: f64,
    predicted_iterations: f64,
    not_converged: usize,
    /// Latency of one Newton evaluation and step (each waiting for the last), ns.
    evaluation_ns: f64,
    /// Latency of the operations an evaluation cannot do without, in one chain, ns.
    floor_ns: f64,
}

/// The timed loop: the solves alone (inputs and seeds prepared before), each result consumed by
/// `black_box` of a reference to it (written once to memory, not copied again) and dropped.
#[inline(never)]
fn solve_all(cases: &[CatenaryInput], seeds: &[Option<(f64, f64)>]) {
    for (c, w) in cases.iter().zip(seeds) {
        black_box(&solve(black_box(c), black_box(*w)));
    }
}

/// The timed loop of `solve_next` from the previous solutions.
#[inline(never)]
fn solve_next_all(cases: &[CatenaryInput], prev: &[CatenarySolution]) {
    for (c, p) in cases.iter().zip(prev) {
        black_box(&solve_next(black_box(c), black_box(p)));
    }
}

/// Passes of each catenary timing; the fastest is kept (on a shared machine the others measure
/// its neighbours).
const CATENARY_PASSES: usize = 101;

/// Fastest over [`CATENARY_PASSES`] passes of `pass`, s per solve of `n` solves.
fn fastest_per_solve(n: usize, pass: impl FnMut()) -> f64 {
    fastest_per_item(CATENARY_PASSES, n, pass)
}

/// Fastest over `passes` runs of `pass`, s per item of the `n` it does.
fn fastest_per_item(passes: usize, n: usize, mut pass: impl FnMut()) -> f64 {
    (0..passes)
        .map(|_| {
            let t0 = Instant::now();
            pass();
            t0.elapsed().as_secs_f64() / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn catenary_times() -> CatenaryTimes {
    // A fixed pseudo-random set over the solver's specified domain (the property test's).
    let mut rng = SplitMix64(0x9E37_79B9_7F4A_7C15);
    let previous: Vec<CatenaryInput> = (0..20_000).map(|_| property_case(&mut rng)).collect();
    // Each case is re-solved after a 1 cm move of B: cold, seeded by the previous (H, V) (warm), or
    // by `solve_next` from the previous solution (predicted: its first-order prediction and the
    // curvature from its Jacobian, inside the timing); seeds and solutions are prepared before.
    let prev: Vec<_> = previous.iter().map(|c| solve(c, None).ok()).collect();
    let moved: Vec<CatenaryInput> = previous.iter().map(|c| CatenaryInput { span: c.span + 0.01, ..*c }).collect();
    let cold: Vec<Option<(f64, f64)>> = vec![None; moved.len()];
    let warm: Vec<_> = prev.iter().map(|s| s.as_ref().and_then(CatenarySolution::warm_start)).collect();
    let previous_solutions: Vec<CatenarySolution> = prev.iter().flatten().copied().collect();
    let mut not_converged = 0;
    let mut count = |sols: Vec<Result<CatenarySolution, _>>| {
        let mut n = 0u64;
        for s in &sols {
            match s {
                Ok(s) => {
                    n += u64::from(s.iterations);
                    not_converged += usize::from(!s.converged);
                }
                Err(_) => not_converged += 1,
            }
        }
        n as f64 / sols.len() as f64
    };
    let cold_iterations = count(moved.iter().zip(&cold).map(|(c, w)| solve(c, *w)).collect());
    let warm_iterations = count(moved.iter().zip(&warm).map(|(c, w)| solve(c, *w)).collect());
    let predicted_iterations = count(moved.iter().zip(&previous_solutions).map(|(c, p)| solve_next(c, p)).collect());
    let n = moved.len();
    CatenaryTimes {
        cold_ns: fastest_per_solve(n, || solve_all(&moved, &cold)) * 1e9,
        warm_ns: fastest_per_solve(n, || solve_all(&moved, &warm)) * 1e9,
        predicted_ns: fastest_per_solve(n, || solve_next_all(&moved, &previous_solutions)) * 1e9,
        cold_iterations,
        warm_iterations,
        predicted_iterations,
        not_converged,
        evaluation_ns: evaluation_latency_ns(),
        floor_ns: evaluation_floor_ns(),
    }
}

/// Latency of one Newton evaluation and step of the catenary, ns: a chain of 10^6 of them at the
/// default escort line's solution (80 m of the 80 mm HMPE line in air, B 6.6 m below A at 79 m),
/// each waiting for the last ([`chained_newton_steps`]); the fastest of 5 chains. What a solve's
/// time is made of: cold solves need two evaluations after the seed, warm ones two, predicted ones one.
fn evaluation_latency_ns() -> f64 {
    let line = CatenaryInput { span: 79.0, height: -6.6, length: 80.0, weight: 31.13, ea: 2.265e8 };
    let Ok(sol) = solve(&line, None) else { return f64::NAN };
    let n = 1_000_000;
    fastest_per_item(5, n, || {
        let _ = black_box(chained_newton_steps(black_box(&line), sol.horizontal_tension, sol.vertical_tension_b, n));
    }) * 1e9
}

/// The latency floor of one evaluation and Newton step on this machine, ns: the operations of
/// the chain that no form of the catenary equations avoids — sqrt(1 + a^2) for the tension's
/// direction, the division for the ratio whose `ln` gives asinh a - asinh b, the `ln`, and the
/// step's division — each waiting for the last, with one multiply back to the next `a` and no
/// other arithmetic. A solve's latency is at least this times its evaluations (two for a warm
/// start from the bare previous (H, V)). The fastest of 5 chains of 10^6.
fn evaluation_floor_ns() -> f64 {
    let (c, d, e, f, g) = black_box((0.3, 1.0, 0.7, 1.1, 1.3));
    let n = 1_000_000;
    let mut a = black_box(0.5f64);
    let s_per = fastest_per_item(5, n, || {
        for _ in 0..n {
            let s = (1.0 + a * a).sqrt();
            let y = c / (s + d);
            let q = 1.0 / ((1.0 + y).ln() * e + f);
            a = q * g;
        }
    });
    black_box(a);
    s_per * 1e9
}

/// Runs the benchmarks; prints text or one JSON object.
pub fn bench(assets: &Path, json_out: bool) -> Result<()> {
    let coupled = assets.join("scenarios/escort_standby_10kn.toml");
    let pushing = assets.join("scenarios/ship_assist_push.toml");
    // Each configuration run three times, interleaved, keeping the fastest: the contact costs
    // are differences of a few microseconds per step and must not carry the machine's noise.
    let (mut rtf, mut step_coupled, mut rtf_no_contact) = (0.0f64, f64::INFINITY, 0.0f64);
    let (mut rtf_push, mut step_push, mut rtf_push_off, mut step_push_off) = (0.0f64, f64::INFINITY, 0.0f64, f64::INFINITY);
    let environment = environment_scenario(&coupled).context("coupled scenario in wind, current and waves")?;
    let mut rtf_environment = 0.0f64;
    for _ in 0..3 {
        rtf_environment = rtf_environment.max(scenario_rtf(environment.clone(), 600.0).context("coupled scenario in an environment")?);
        let (r, s) = run_rtf(&coupled, Some(600.0)).context("coupled scenario")?;
        (rtf, step_coupled) = (rtf.max(r), step_coupled.min(s));
        rtf_no_contact = rtf_no_contact.max(run_rtf_with(&coupled, Some(600.0), false).context("coupled scenario without contact")?.0);
        let (r, s) = run_rtf_with(&pushing, Some(120.0), true).context("pushing scenario")?;
        (rtf_push, step_push) = (rtf_push.max(r), step_push.min(s));
        let (r, s) = run_rtf_with(&pushing, Some(120.0), false).context("pushing scenario without contact")?;
        (rtf_push_off, step_push_off) = (rtf_push_off.max(r), step_push_off.min(s));
    }
    // In contact: the time contact adds to a step, as a fraction of the coupled step.
    let contact_in_contact = (step_push - step_push_off) / step_coupled;
    let (plain_s, recorded_s) = recording_times(&coupled).context("recording overhead")?;
    let journal = journal_times(assets).context("journal cost")?;
    let check_s = check_time(assets).context("check time")?;
    let (rtf_tanker, step_tanker) = run_rtf(&assets.join("scenarios/kvlcc2_turning_stbd35.toml"), None).context("tanker scenario")?;
    // The tug alone, free running for 600 s: full power, both units at 20° (a steady turn).
    let mut tug = crate::trial::load_tug(&assets.join("vessels/tugs/rastar_3200w.toml"))?;
    let mut x = vec![0.0; tug.state_len()];
    if !tug.initial_state(&mut x, 5.0, 0.0) {
        anyhow::bail!("the tug has no self-propulsion point at 5 m/s");
    }
    for c in &mut tug.controls {
        c.throttle = 1.0;
        c.azimuth_cmd_rad = 20f64.to_radians();
    }
    let vessel = tugsim_sim::vessel::Vessel { name: "tug".into(), model: tugsim_sim::vessel::VesselModel::Tug(Box::new(tug)) };
    let mut world = tugsim_sim::world::World::new(0.02, vec![(vessel, x)]);
    let t0 = Instant::now();
    for _ in 0..30_000 {
        world.step().map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    let tug_wall = t0.elapsed().as_secs_f64();
    let cat = catenary_times();
    let rig = crate::control_bench::default_rig(assets)?;
    let (lo, hi) = (rig.idle_propeller_rpm(), rig.max_propeller_rpm());
    let spec = PolarSpec {
        azimuths_deg: (0..36).map(|i| f64::from(i) * 5.0).collect(),
        propeller_rpms: (0..8).map(|i| lo + (hi - lo) * f64::from(i) / 7.0).collect(),
    };
    let t0 = Instant::now();
    let direct = direct_polar(&rig, &spec, &mut |_, _| {});
    let direct_s = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let marching =
        marching_polar(&rig, &spec, Some(&direct), MarchOptions::default(), &mut |_, _| {}).map_err(|e| anyhow::anyhow!("{e}"))?;
    let marching_s = t0.elapsed().as_secs_f64();
    let deb = crate::debrief::bench::debrief_times(assets).context("debrief and assessment")?;
    let ctl = crate::control_bench::control_times(assets).context("escort control")?;
    let mut value = json!({
        "assessment_30min_ms": deb.assess_s * 1e3,
        "debrief_open_s": deb.open_s,
        "debrief_seek_ms_max": deb.seek_max_s * 1e3,
        "debrief_seek_ms_p50": deb.seek_p50_s * 1e3,
        "realtime_factor": rtf,
        "environment_realtime_factor": rtf_environment,
        "two_tugs_realtime_factor": ctl.two_tugs_realtime_factor,
        "capability_build_s": ctl.capability_build_s,
        "capability_choice_us": ctl.choice_s * 1e6,
        "capability_lookup_fraction_of_step": ctl.lookup_fraction_of_step,
        "model_based_failure_step_us": ctl.failure_step_s * 1e6,
        "realtime_factor_no_contact": rtf_no_contact,
        "contact_cost_apart": rtf_no_contact / rtf - 1.0,
        "pushing_realtime_factor": rtf_push,
        "pushing_realtime_factor_no_contact": rtf_push_off,
        "contact_cost_in_contact": contact_in_contact,
        "contact_in_contact_us": (step_push - step_push_off) * 1e6,
        "contact_cost_in_contact_of_pushing_step": rtf_push_off / rtf_push - 1.0,
        "coupled_step_us": step_coupled * 1e6,
        "journal_1e5_events_slowdown": journal.tables_s / journal.none_s,
        "journal_1e5_events_file_slowdown": journal.events_file_s / journal.none_s,
        "check_max_s": check_s,
        "recording_slowdown": recorded_s / plain_s,
        "tanker_realtime_factor": rtf_tanker,
        "tanker_step_us": step_tanker * 1e6,
        "tug_realtime_factor": 600.0 / tug_wall,
        "tug_step_us": tug_wall / 30_000.0 * 1e6,
        "catenary_cold_ns": cat.cold_ns,
        "catenary_warm_ns": cat.warm_ns,
        "catenary_predicted_ns": cat.predicted_ns,
        "catenary_cold_iterations": cat.cold_iterations,
        "catenary_warm_iterations": cat.warm_iterations,
        "catenary_predicted_iterations": cat.predicted_iterations,
        "catenary_iterations_cold": cat.cold_iterations,
        "catenary_not_converged": cat.not_converged,
        "polar_points": spec.azimuths_deg.len() * spec.propeller_rpms.len(),
        "polar_direct_s": direct_s,
        "polar_marching_s": marching_s,
        "polar_speedup": marching_s / direct_s,
        "polar_direct_equilibria": direct.iter().filter(|p| p.converged).count(),
        "polar_marching_converged": marching.iter().filter(|p| p.converged).count(),
    });
    // (beyond the json! macro's recursion limit)
    value["catenary_evaluation_ns"] = json!(cat.evaluation_ns);
    value["catenary_evaluation_floor_ns"] = json!(cat.floor_ns);
    if json_out {
        println!("{value}");
    } else {
        println!(
            "coupled escort stand-by (KVLCC2 + RAstar 3200-W + HMPE line, dt 0.02 s): {rtf:.0}x real time ({:.2} µs per step)",
            step_coupled * 1e6
        );
        println!(
            "  the same without hull contact checking: {rtf_no_contact:.0}x (contact costs {:+.1} % with the vessels apart)",
            100.0 * (rtf_no_contact / rtf - 1.0)
        );
        println!(
            "ship assist, tug pushing on the tanker (in contact): {rtf_push:.0}x real time, {rtf_push_off:.0}x without contact checking: contact adds {:.2} µs per step, {:.1} % of the coupled step ({:+.1} % of the pushing step)",
            (step_push - step_push_off) * 1e6,
            100.0 * contact_in_contact,
            100.0 * (rtf_push_off / rtf_push - 1.0)
        );
        println!(
            "1-hour tanker run with 10^5 scripted commands (journal appended): {:.2}x the time without as an events file, {:.2}x as [[event]] tables ({:.2} s, {:.2} s vs {:.2} s; medians of 5)",
            journal.events_file_s / journal.none_s,
            journal.tables_s / journal.none_s,
            journal.events_file_s,
            journal.tables_s,
            journal.none_s
        );
        println!("tugsim check (read, build, 10 s pre-run), slowest shipped scenario: {check_s:.3} s");
        println!(
            "headless run of it (1 h, CSV etc.) with a Rerun .rrd recording:           {:.2}x the time without ({plain_s:.2} s vs {recorded_s:.2} s)",
            recorded_s / plain_s
        );
        println!(
            "tanker alone (KVLCC2 turning test, dt 0.02 s):                          {rtf_tanker:.0}x real time ({:.2} µs per step)",
            step_tanker * 1e6
        );
        println!(
            "tug alone (RAstar 3200-W, 600 s free-running turn, dt 0.02 s):           {:.0}x real time ({:.2} µs per step)",
            600.0 / tug_wall,
            tug_wall / 30_000.0 * 1e6
        );
        println!(
            "catenary solve alone, 20 000 random cases: {:.0} ns cold ({:.2} iterations), {:.0} ns warm-started ({:.2}), {:.0} ns from the prediction ({:.2}), {} not converged; one evaluation and step {:.0} ns (latency; its sqrt, division, ln, division alone {:.0} ns)",
            cat.cold_ns,
            cat.cold_iterations,
            cat.warm_ns,
            cat.warm_iterations,
            cat.predicted_ns,
            cat.predicted_iterations,
            cat.not_converged,
            cat.evaluation_ns,
            cat.floor_ns
        );
        println!(
            "escort polar 36 x 8 at 10 kn: direct {direct_s:.2} s, marching {marching_s:.1} s: direct solver {:.0}x faster",
            marching_s / direct_s
        );
        println!(
            "default coupled scenario in a 30 kn gusty wind, a 1.5 kn current and Hs 2 m waves (100 components): {rtf_environment:.0}x real time (calm {rtf:.0}x)"
        );
        println!(
            "two tugs on the quarters (KVLCC2 + 2 RAstar 3200-W, model-based controllers): {:.0}x real time; one tug's capability (6 speeds x 296 points) {:.2} s on one thread, off the physics thread",
            ctl.two_tugs_realtime_factor, ctl.capability_build_s
        );
        println!(
            "model-based controller: one choice {:.1} µs (once a second), {:.2} % of the {:.2} µs physics step on average",
            ctl.choice_s * 1e6,
            100.0 * ctl.lookup_fraction_of_step,
            ctl.failure_step_s * 1e6
        );
        println!(
            "exercise attempt of {:.0} min: assessment from the folder {:.1} ms; debrief opened in {:.2} s, scrubbing to any moment {:.1} ms at most ({:.1} ms median, 200 moves)",
            deb.run_s / 60.0,
            deb.assess_s * 1e3,
            deb.open_s,
            deb.seek_max_s * 1e3,
            deb.seek_p50_s * 1e3
        );
    }
    Ok(())
}
