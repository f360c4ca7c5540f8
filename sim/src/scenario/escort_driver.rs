//! Turning an `[[escort_controller]]` into the controller a tug carries: the baseline one as
//! it is, the model-based one with the escort capability of the scenario's own ship, tug and
//! line (the direct polar on the controller's speed grid, `escort::capability`).
//!
//! The capability is computed from when the world is built, off the building thread and one
//! thread per grid speed (the speeds are independent; the result does not depend on the threads
//! or on when it is ready: a controller that needs it first waits for it), and kept for the
//! process: a rewind, a retake or a second build of the same scenario reuses it.

use std::sync::{Arc, Mutex, OnceLock};

use super::controller::{ControllerKind, ControllerSpec};
use super::towline::{EndSpec, TowlineSpec};
use super::{BuildError, VesselSpec};
use crate::escort::capability::{CapabilityTable, Margins};
use crate::escort::driver::EscortDriver;
use crate::escort::model_based::{LeverMap, ModelBasedController, ModelBasedParams};
use crate::escort::pending::PendingTable;
use crate::escort::polar::PolarSpec;
use crate::vessel::VesselModel;

/// The capability tables computed in this process, by the description of what they were
/// computed from.
type TableCache = Mutex<Vec<(String, Arc<PendingTable>)>>;

fn cache() -> &'static TableCache {
    static CACHE: OnceLock<TableCache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(Vec::new()))
}

/// The controller for `c`, between `ship` and `tug` on `line`.
pub fn build_driver(c: &ControllerSpec, ship: &VesselSpec, tug: &VesselSpec, line: &TowlineSpec) -> Result<EscortDriver, BuildError> {
    let params = match &c.kind {
        ControllerKind::Baseline(p) => {
            let mut b = crate::escort::controller::EscortController::new(p.clone());
            b.enabled = c.enabled;
            return Ok(EscortDriver::Baseline(Box::new(b)));
        }
        ControllerKind::ModelBased(p) => p,
    };
    let fail = |reason: String| BuildError::Controller { tug: c.tug.clone(), reason };
    let (VesselModel::Tanker(s), VesselModel::Tug(t)) = (&ship.vessel.model, &tug.vessel.model) else {
        return Err(fail(format!(
            "the model-based escort controller needs a ship and a tug ({} and {})",
            ship.vessel.name, tug.vessel.name
        )));
    };
    let point = |end: &EndSpec| match end {
        EndSpec::Vessel { point_in_body, .. } => Some(*point_in_body),
        EndSpec::Fixed { .. } => None,
    };
    let (Some(ship_point), Some(tug_point)) = (point(&line.from), point(&line.to)) else {
        return Err(fail(format!("towline {} must run from the ship to the tug", line.name)));
    };
    let rig = crate::escort::rig_from_parts(
        (**s).clone(),
        (**t).clone(),
        ship_point,
        tug_point,
        line.props.clone(),
        line.length_m,
        line.props.weight(line.weight),
    )
    .map_err(|e| fail(e.to_string()))?;
    let table = capability(&rig, params);
    let unit = &t.units[0];
    let levers = LeverMap { idle_rad_s: unit.engine.idle_rad_s, rated_rad_s: unit.engine.rated_rad_s, gear_ratio: unit.shaft.gear_ratio };
    let mut m = ModelBasedController::new(params.clone(), table, levers);
    m.enabled = c.enabled;
    Ok(EscortDriver::ModelBased(Box::new(m)))
}

/// The sweep the controller's capability uses: as `tugsim escort polar` (azimuth 0–180° by 5°,
/// eight rpm levels from idle to rated).
pub fn controller_spec(rig: &crate::escort::EscortRig) -> PolarSpec {
    let (lo, hi) = (rig.idle_propeller_rpm(), rig.max_propeller_rpm());
    PolarSpec {
        azimuths_deg: (0..=36).map(|i| f64::from(i) * 5.0).collect(),
        propeller_rpms: (0..8).map(|i| lo + (hi - lo) * f64::from(i) / 7.0).collect(),
    }
}

/// The capability for `rig` on the controller's grid, both sides of the ship: the port side's
/// table, and, for a towing point off the centreline, the starboard side's from the mirrored
/// rig (each computed once per process and shared).
fn capability(rig: &crate::escort::EscortRig, p: &ModelBasedParams) -> Arc<PendingTable> {
    let port = port_side_table(rig, p);
    if !rig.is_asymmetric() {
        return port;
    }
    let twin = port_side_table(&rig.mirrored(), p);
    let key = format!("both sides|{rig:?}|{:?}|{:?}", p.speeds_kn, p.gains);
    let Ok(mut cache) = cache().lock() else {
        return PendingTable::ready(CapabilityTable::empty());
    };
    if let Some((_, t)) = cache.iter().find(|(k, _)| *k == key) {
        return t.clone();
    }
    let table = PendingTable::spawn(move || port.get().clone().with_starboard(twin.get().clone()));
    cache.push((key, table.clone()));
    table
}

/// The port side's capability for `rig` on the controller's grid, computed off this thread
/// (one thread per grid speed), from the cache when computed before in this process.
fn port_side_table(rig: &crate::escort::EscortRig, p: &ModelBasedParams) -> Arc<PendingTable> {
    let spec = controller_spec(rig);
    let margins = Margins { heel_fraction: p.gains.heel_margin, tension_fraction: p.gains.tension_margin };
    let key = format!("{rig:?}|{spec:?}|{:?}|{margins:?}", p.speeds_kn);
    let Ok(mut cache) = cache().lock() else {
        return PendingTable::ready(CapabilityTable::empty());
    };
    if let Some((_, t)) = cache.iter().find(|(k, _)| *k == key) {
        return t.clone();
    }
    let (rig, speeds) = (rig.clone(), p.speeds_kn.clone());
    let table = PendingTable::spawn(move || {
        let (rig, spec) = (&rig, &spec);
        let parts: Vec<CapabilityTable> = std::thread::scope(|s| {
            let jobs: Vec<_> = speeds.iter().map(|&v| s.spawn(move || CapabilityTable::compute(rig, spec, &[v], margins))).collect();
            jobs.into_iter().filter_map(|j| j.join().ok()).collect()
        });
        CapabilityTable::merge(parts)
    });
    cache.push((key, table.clone()));
    table
}

/// Waits until every capability table this process has started is computed (benchmarks time
/// what follows without the tables' threads running beside it).
pub fn wait_for_capabilities() {
    let tables: Vec<Arc<PendingTable>> = cache().lock().map(|c| c.iter().map(|(_, t)| t.clone()).collect()).unwrap_or_default();
    for t in tables {
        t.get();
    }
}

/// The escort capability of tug `tug` on its line to a ship in `scenario` (the first such line),
/// on the default controller grid and margins, computed off this thread (shared with a default
/// model-based controller of the same set-up): what the trainer's capability display draws.
/// `None` when the tug has no line from a ship.
pub fn capability_for(scenario: &super::Scenario, tug: &str) -> Option<Arc<PendingTable>> {
    let tug_spec = scenario.vessels.iter().find(|v| v.vessel.name == tug)?;
    let VesselModel::Tug(t) = &tug_spec.vessel.model else { return None };
    scenario.towlines.iter().find_map(|line| {
        let (EndSpec::Vessel { vessel: a, point_in_body: pa, .. }, EndSpec::Vessel { vessel: b, point_in_body: pb, .. }) =
            (&line.from, &line.to)
        else {
            return None;
        };
        if b != tug {
            return None;
        }
        let ship = scenario.vessels.iter().find(|v| &v.vessel.name == a)?;
        let VesselModel::Tanker(s) = &ship.vessel.model else { return None };
        let rig = crate::escort::rig_from_parts(
            (**s).clone(),
            (**t).clone(),
            *pa,
            *pb,
            line.props.clone(),
            line.length_m,
            line.props.weight(line.weight),
        )
        .ok()?;
        Some(capability(&rig, &ModelBasedParams::default()))
    })
}
