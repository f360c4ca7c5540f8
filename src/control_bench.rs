//! `tugsim bench`'s escort-control figures: the two-tug scenario's real-time factor, the time to
//! compute a model-based controller's capability (off the physics thread in a run), and the cost
//! of its capability look-ups against the physics step.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use tugsim_sim::escort::capability::{CapabilityTable, Demand, Margins, Side};
use tugsim_sim::escort::driver::EscortDriver;
use tugsim_sim::escort::model_based::ModelBasedParams;
use tugsim_sim::escort::rig_from_files;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;

/// The measured figures.
pub struct ControlTimes {
    /// Computing one tug's capability on the default grid (5–10 kn), on one thread [s].
    pub capability_build_s: f64,
    /// The two-tug scenario's real-time factor (stepping, the world built).
    pub two_tugs_realtime_factor: f64,
    /// Wall time per step of the model-based failure scenario [s].
    pub failure_step_s: f64,
    /// The look-ups of one choice (once per `choose_interval_s`) [s].
    pub choice_s: f64,
    /// Their cost spread over the steps of a choice interval, as a fraction of the step.
    pub lookup_fraction_of_step: f64,
}

/// The escort rig the benchmarks time: KVLCC2, the RAstar 3200-W and the 80 mm HMPE line at 10 kn.
pub fn default_rig(assets: &Path) -> Result<tugsim_sim::escort::EscortRig> {
    rig_from_files(
        &assets.join("vessels/kvlcc2.toml"),
        &assets.join("vessels/tugs/rastar_3200w.toml"),
        &assets.join("towlines/hmpe_80mm.toml"),
        10.0,
        None,
    )
    .map_err(|e| anyhow!("{e}"))
}

/// Measures the escort-control figures on the shipped scenarios.
pub fn control_times(assets: &Path) -> Result<ControlTimes> {
    let read = |name: &str| read_scenario(&assets.join("scenarios").join(name)).map_err(|p| anyhow!("{p}"));
    let rig = default_rig(assets)?;
    let spec = crate::escort_cli::default_spec(&rig, None, None)?;
    let defaults = ModelBasedParams::default();
    let margins = Margins { heel_fraction: defaults.gains.heel_margin, tension_fraction: defaults.gains.tension_margin };
    let t0 = Instant::now();
    black_box(CapabilityTable::compute(&rig, &spec, &defaults.speeds_kn, margins));
    let capability_build_s = t0.elapsed().as_secs_f64();
    // The two-tug run's stepping, its tables ready (they are computed off the physics thread).
    // The fastest of three runs, as the other real-time factors (a run is half a second: one
    // spell of other work on the machine moves a single run by 5-10 %).
    let two = read("escort_two_tugs_10kn.toml")?;
    let mut two_tugs_realtime_factor: f64 = 0.0;
    for _ in 0..3 {
        let mut run = Run::new(&two).map_err(|e| anyhow!("{e}"))?;
        for slot in run.world.controllers() {
            if let EscortDriver::ModelBased(c) = &slot.controller {
                black_box(c.table());
            }
        }
        let t0 = Instant::now();
        while !run.done() {
            run.step().map_err(|e| anyhow!("{e}")).context("two-tug scenario")?;
        }
        two_tugs_realtime_factor = two_tugs_realtime_factor.max(two.duration_s / t0.elapsed().as_secs_f64());
    }

    let failure = read("escort_propulsion_failure_10kn.toml")?;
    let mut run = Run::new(&failure).map_err(|e| anyhow!("{e}"))?;
    let t0 = Instant::now();
    while !run.done() {
        run.step().map_err(|e| anyhow!("{e}")).context("failure scenario")?;
    }
    let failure_step_s = t0.elapsed().as_secs_f64() / run.world.step_index() as f64;
    let Some(EscortDriver::ModelBased(c)) = run.world.controllers().first().map(|s| &s.controller) else {
        anyhow::bail!("the failure scenario has no model-based controller");
    };
    let (table, interval_s) = (c.table(), c.params.gains.choose_interval_s);
    // One choice of each kind at speeds across the grid: the choice, the step of the walk, the slope.
    let speeds: Vec<f64> = (0..100).map(|k| 5.0 + 0.05 * f64::from(k)).collect();
    let t0 = Instant::now();
    let mut n = 0u32;
    for _ in 0..20 {
        for &v in &speeds {
            let c = table.choose(v, Side::Port, Demand::Brake(None));
            let b = table.brake_steering(v, Side::Port, 10.0, 10.0);
            let p = table.nearest_step(v, Side::Port, 60.0, -20.0, 150.0, 10.0);
            if let Some(p) = p {
                black_box(table.heading_slope(v, Side::Port, &p));
            }
            black_box((c, b));
            n += 1;
        }
    }
    let choice_s = t0.elapsed().as_secs_f64() / f64::from(n);
    let steps_per_choice = interval_s / failure.dt_s;
    Ok(ControlTimes {
        capability_build_s,
        two_tugs_realtime_factor,
        failure_step_s,
        choice_s,
        lookup_fraction_of_step: choice_s / steps_per_choice / failure_step_s,
    })
}
