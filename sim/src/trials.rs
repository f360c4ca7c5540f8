//! Tug trials, the numbers a naval architect expects from a new design, computed with the same
//! model the simulator runs (models.md §5.10: the model bollard pull that normalises every escort
//! ratio is the one this bollard trial produces).
//!
//! * **Bollard pull**: both units at full power ahead (azimuth 0°), towing over the stern on a
//!   horizontal line to a fixed bollard. The tug is held at zero velocity (a horizontal line of
//!   negligible compliance) and the propulsion chain runs to steady state; the pull is the
//!   surge force of the units with the bollard thrust deduction t_0 applied.
//! * **Free-running speed**: full power ahead, azimuth 0°, from rest until steady.
//! * **Drift**: steady hull force and moment against drift angle β at a given speed (u = V cos β,
//!   v = −V sin β, r = 0), 0–180°.
//! * **Crash stop**: from steady full ahead, both units slewed outward to 180° at full power; time,
//!   head reach and lateral deviation until the forward speed u reaches zero.

use crate::command::Command;
use crate::tug::Tug;
use crate::tug::asd::{ENGINE, SHAFT};
use crate::vessel::{Vessel, VesselModel};
use crate::world::{Motion, SimError, World};

/// Step of the trials [s].
pub const TRIAL_DT_S: f64 = 0.02;

/// Result of the bollard-pull trial.
#[derive(Clone, Debug, PartialEq)]
pub struct BollardPull {
    /// Steady pull [N].
    pub pull_n: f64,
    /// Engine speed [rpm].
    pub engine_rpm: f64,
    /// Propeller speed [rpm].
    pub propeller_rpm: f64,
    /// Delivered shaft power, both units [W].
    pub shaft_power_w: f64,
    /// Engine brake power, both units [W].
    pub brake_power_w: f64,
    /// Fuel index (governor output) of unit 0 at the steady state.
    pub fuel_index: f64,
    /// Gear ratio used [-].
    pub gear_ratio: f64,
    /// Time to reach the steady state [s].
    pub settle_time_s: f64,
}

/// Result of the speed trial.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedTrial {
    /// Steady speed [m/s].
    pub speed_m_s: f64,
    /// Engine speed [rpm].
    pub engine_rpm: f64,
    /// Propeller speed [rpm].
    pub propeller_rpm: f64,
    /// Time to steady [s].
    pub settle_time_s: f64,
}

/// One drift-trial point.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftPoint {
    /// Drift angle β [deg].
    pub drift_deg: f64,
    /// Hull loads at that drift.
    pub x_n: f64,
    /// Side force [N].
    pub y_n: f64,
    /// Yaw moment about CO [N·m].
    pub n_nm: f64,
    /// Roll moment about CO [N·m].
    pub k_nm: f64,
    /// Lift part of the side force [N].
    pub y_lift_n: f64,
    /// Cross-flow part of the side force [N].
    pub y_cross_flow_n: f64,
    /// Resistance [N].
    pub resistance_n: f64,
}

/// Result of the crash stop.
#[derive(Clone, Debug, PartialEq)]
pub struct CrashStop {
    /// Approach speed [m/s].
    pub approach_speed_m_s: f64,
    /// Time from the order until u = 0 [s].
    pub time_to_stop_s: f64,
    /// Distance along the approach heading until u = 0 [m].
    pub head_reach_m: f64,
    /// Lateral deviation at the stop [m].
    pub lateral_m: f64,
    /// Heading change at the stop [deg].
    pub heading_change_deg: f64,
}

/// The tug at full power ahead (azimuth 0°, lever 1) with its shafts at idle speed.
fn full_ahead_from_idle(tug: &Tug) -> (Tug, Vec<f64>) {
    let mut t = tug.clone();
    let mut x = vec![0.0; t.state_len()];
    t.set_shaft_speed(&mut x, t.units[0].engine.idle_rad_s / t.units[0].shaft.gear_ratio, 0.0);
    for c in &mut t.controls {
        c.azimuth_cmd_rad = 0.0;
        c.throttle = 1.0;
    }
    (t, x)
}

fn world_for(tug: &Tug, x: Vec<f64>) -> World {
    World::new(TRIAL_DT_S, vec![(Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(tug.clone())) }, x)])
}

/// Bollard-pull trial.
pub fn bollard_pull(tug: &Tug) -> Result<BollardPull, SimError> {
    let (t, x) = full_ahead_from_idle(tug);
    let mut w = world_for(&t, x);
    w.set_motion(0, Motion::Prescribed);
    let mut last = f64::NAN;
    let mut settle = 0.0;
    let window = (5.0 / TRIAL_DT_S) as u64;
    for step in 0..(600.0 / TRIAL_DT_S) as u64 {
        w.step()?;
        if step % window == 0 {
            let pull = t.propulsor_surge_force(w.vessel_state(0));
            if (pull - last).abs() < 1e-6 * pull.abs() {
                break;
            }
            last = pull;
            settle = w.time_s();
        }
    }
    let x = w.vessel_state(0).to_vec();
    let l = t.loads(&x, &[0.0; 6]);
    let un = &t.units[0];
    let r = Tug::unit_range(0);
    let rpm = 60.0 / std::f64::consts::TAU;
    let shaft_power: f64 = l.units.iter().enumerate().map(|(k, ul)| ul.demanded_torque_nm * x[Tug::unit_range(k)][SHAFT]).sum();
    let brake_power: f64 = l.units.iter().enumerate().map(|(k, ul)| ul.engine_torque_nm * x[Tug::unit_range(k)][ENGINE]).sum();
    Ok(BollardPull {
        pull_n: l.units.iter().map(|u| u.force_n.x).sum(),
        engine_rpm: x[r.clone()][ENGINE] * rpm,
        propeller_rpm: x[r][SHAFT] * rpm,
        shaft_power_w: shaft_power,
        brake_power_w: brake_power,
        fuel_index: l.units[0].fuel_index,
        gear_ratio: un.shaft.gear_ratio,
        settle_time_s: settle,
    })
}

/// Free-running speed trial.
pub fn speed_trial(tug: &Tug) -> Result<SpeedTrial, SimError> {
    let (t, x) = full_ahead_from_idle(tug);
    let mut w = world_for(&t, x);
    let mut last = f64::NAN;
    let mut settle = 0.0;
    let window = (20.0 / TRIAL_DT_S) as u64;
    for step in 0..(1800.0 / TRIAL_DT_S) as u64 {
        w.step()?;
        if step % window == 0 {
            let u = w.vessel_state(0)[6];
            if (u - last).abs() < 1e-5 * u.abs().max(1e-3) {
                break;
            }
            last = u;
            settle = w.time_s();
        }
    }
    let x = w.vessel_state(0);
    let r = Tug::unit_range(0);
    let rpm = 60.0 / std::f64::consts::TAU;
    Ok(SpeedTrial { speed_m_s: x[6], engine_rpm: x[r.clone()][ENGINE] * rpm, propeller_rpm: x[r][SHAFT] * rpm, settle_time_s: settle })
}

/// Drift trial at speed `speed_m_s` for drift angles `drifts_deg`.
pub fn drift_trial(tug: &Tug, speed_m_s: f64, drifts_deg: &[f64]) -> Vec<DriftPoint> {
    drifts_deg
        .iter()
        .map(|&b| {
            let br = b.to_radians();
            let f = tug.hull.forces(speed_m_s * br.cos(), -speed_m_s * br.sin(), 0.0, 0.0);
            DriftPoint {
                drift_deg: b,
                x_n: f.total[0],
                y_n: f.total[1],
                n_nm: f.total[5],
                k_nm: f.total[3],
                y_lift_n: f.lift[0],
                y_cross_flow_n: f.cross_flow[0],
                resistance_n: f.resistance_n,
            }
        })
        .collect()
}

/// Crash-stop trial from full ahead.
pub fn crash_stop(tug: &Tug) -> Result<CrashStop, SimError> {
    let approach = speed_trial(tug)?;
    let (mut t, mut x) = full_ahead_from_idle(tug);
    t.set_shaft_speed(&mut x, approach.propeller_rpm / 60.0 * std::f64::consts::TAU, approach.speed_m_s);
    for c in &mut t.controls {
        c.throttle = 1.0;
    }
    let mut w = world_for(&t, x);
    // Settle the approach at full ahead for 60 s, then order both units outward to 180°.
    for _ in 0..(60.0 / TRIAL_DT_S) as u64 {
        w.step()?;
    }
    let x0 = w.vessel_state(0).to_vec();
    let t0 = w.time_s();
    let n = tug.units.len();
    for k in 0..n {
        let outward = if tug.units[k].position_m.y < 0.0 { -179.9 } else { 179.9 };
        w.submit(w.step_index(), Command::SetAzimuth { vessel: "tug".into(), unit: k, deg: outward });
    }
    let (c, s) = (x0[5].cos(), x0[5].sin());
    let mut prev = w.vessel_state(0).to_vec();
    for _ in 0..(600.0 / TRIAL_DT_S) as u64 {
        w.step()?;
        let x = w.vessel_state(0);
        if x[6] <= 0.0 {
            let f = prev[6] / (prev[6] - x[6]);
            let px = prev[0] + f * (x[0] - prev[0]) - x0[0];
            let py = prev[1] + f * (x[1] - prev[1]) - x0[1];
            return Ok(CrashStop {
                approach_speed_m_s: x0[6],
                time_to_stop_s: w.time_s() - TRIAL_DT_S * (1.0 - f) - t0,
                head_reach_m: px * c + py * s,
                lateral_m: -px * s + py * c,
                heading_change_deg: (x[5] - x0[5]).to_degrees(),
            });
        }
        prev.copy_from_slice(x);
    }
    Ok(CrashStop {
        approach_speed_m_s: x0[6],
        time_to_stop_s: f64::NAN,
        head_reach_m: f64::NAN,
        lateral_m: f64::NAN,
        heading_change_deg: f64::NAN,
    })
}
