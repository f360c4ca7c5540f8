//! The world: vessels, towlines and time, advanced only by [`World::step`].
//!
//! All continuous states of all vessels live in one flat vector integrated by RK4 with a fixed
//! step (models.md §2.4). Couplings (towlines) are evaluated inside the derivative from the
//! stage states, so the coupled system is integrated as one. Commands are applied at step
//! boundaries: each is stamped with the step index it applies at, and every applied command is
//! recorded in the journal, so a run is reproduced bit-identically by replaying the journal.

use crate::kinematics::world_from_body;
use serde::{Deserialize, Serialize};

use crate::command::{Command, Fault, WinchAction};
use crate::contact::{ContactHull, PairContact, monitor::ContactMonitor};
use crate::integrator::{OdeSystem, Rk4};
use crate::linalg::Vec6;
use crate::towline::coupling::{EndKinematics, LineState, Towline};
use crate::towline::winch::WinchCommand;
use crate::vessel::{CommandError, Vessel};
use crate::waves::motion::WfMotion;

/// A command together with the step index at which it was (or will be) applied.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StampedCommand {
    /// Step index: the command takes effect before step `step` is integrated.
    pub step: u64,
    /// The command.
    pub command: Command,
}

/// How a vessel's rigid-body motion is determined.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Motion {
    /// Integrated from the forces (the normal case).
    #[default]
    Free,
    /// Restrained: the body velocities ν stay at their current values (all DOFs), the position
    /// follows from them; actuators and engines still evolve. ν = 0 holds a vessel fixed (bollard
    /// trial); a constant forward speed gives the towing-tank "captive" ship of the escort mimic.
    Prescribed,
}

/// An escort controller driving a tug, with the indices of what it watches.
#[derive(Clone, Debug)]
pub struct ControllerSlot {
    /// The tug it drives.
    pub tug: usize,
    /// The ship it escorts.
    pub ship: usize,
    /// The line between them.
    pub line: usize,
    /// The controller.
    pub controller: crate::escort::driver::EscortDriver,
}

/// Something that happened during a step and deserves a line in the event log.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldEvent {
    /// Simulated time [s].
    pub time_s: f64,
    /// What happened.
    pub message: String,
}

/// Why the world could not advance.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A state became NaN or infinite.
    #[error("state {state} of vessel {vessel} became {value} at t = {time_s:.3} s (step {step}); the previous state was {previous:?}")]
    NonFinite {
        /// Simulated time.
        time_s: f64,
        /// Step index.
        step: u64,
        /// Vessel name.
        vessel: String,
        /// State index within the vessel.
        state: usize,
        /// The offending value.
        value: f64,
        /// The vessel's state before the step.
        previous: Vec<f64>,
    },
    /// Pitch approached the Euler singularity.
    #[error("vessel {vessel} pitched to {theta_deg:.1}° at t = {time_s:.3} s; the Euler-angle kinematics are only valid well below 90°")]
    Attitude {
        /// Vessel name.
        vessel: String,
        /// Pitch angle.
        theta_deg: f64,
        /// Simulated time.
        time_s: f64,
    },
}

/// The simulated world.
#[derive(Clone, Debug)]
pub struct World {
    time_s: f64,
    step_index: u64,
    dt_s: f64,
    vessels: Vec<Vessel>,
    motions: Vec<Motion>,
    offsets: Vec<usize>,
    towlines: Vec<Towline>,
    line_states: Vec<LineState>,
    controllers: Vec<ControllerSlot>,
    /// The pilot's last order to each vessel (tugs only).
    orders: Vec<Option<crate::escort::order::TugOrder>>,
    /// The tug a person drives (the trainer's console; the first tug until the instructor
    /// gives the trainee another one).
    trainee: Option<usize>,
    /// The current: uniform, or a field in space and time (`current_field.rs`).
    current: crate::current_field::Current,
    relative_scratch: Vec<f64>,
    /// The wind: mean speed, the direction it comes from, its gusts (`None`: calm air).
    wind: Option<crate::wind::Wind>,
    /// The gusts of the scenario, kept through calm air for the next `set_wind`.
    gust_conditions: Option<crate::wind::GustConditions>,
    /// Each vessel's windage (none: no wind loads on it).
    windages: Vec<Option<crate::wind::Windage>>,
    /// The sea (calm: no components), and each vessel's wave-frequency model.
    sea: crate::waves::WaveField,
    vessel_waves: Vec<crate::waves::motion::VesselWaves>,
    /// The vessels' wave-frequency motions at this step's Runge–Kutta stage times (t, t + dt/2,
    /// t + dt), and at the present time.
    wf_stages: [Vec<WfMotion>; 3],
    wf_now: Vec<WfMotion>,
    ext: Vec<Vec6>,
    state: Vec<f64>,
    previous: Vec<f64>,
    rk: Rk4,
    /// Commands not yet applied, in step order (a deque: scripts submit in order at the back,
    /// the step takes from the front, both O(1)).
    pending: std::collections::VecDeque<StampedCommand>,
    journal: Vec<StampedCommand>,
    events: Vec<WorldEvent>,
    hulls: Vec<Option<ContactHull>>,
    contact_enabled: bool,
    contact_monitor: ContactMonitor,
    /// Contacts evaluated after the last step, at the state the next step's first RK stage
    /// starts from: that stage takes them instead of evaluating the same state again.
    contact_cache: Vec<CachedContact>,
    stats: RunStats,
    tension_record: TensionRecord,
}

/// One pair's contact at a given state (both vessels' positions, attitudes and velocities).
#[derive(Clone, Debug)]
struct CachedContact {
    pair: (usize, usize),
    xa: [f64; 12],
    xb: [f64; 12],
    contact: PairContact,
    on_i: Vec6,
    on_j: Vec6,
}

impl CachedContact {
    /// True when the cache was formed at exactly these states (bit for bit: the cached result is
    /// then the one an evaluation would give).
    fn holds_for(&self, pair: (usize, usize), xa: &[f64], xb: &[f64]) -> bool {
        let same = |a: &[f64; 12], b: &[f64]| a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits());
        self.pair == pair && same(&self.xa, xa) && same(&self.xb, xb)
    }
}

/// The first 12 state values of a vessel (what contact depends on).
fn kinematic_state(x: &[f64]) -> [f64; 12] {
    let mut k = [0.0; 12];
    k.copy_from_slice(&x[..12]);
    k
}

/// The record of the largest line tension at every step, for its statistics in a seaway: the
/// mean, and the peaks (local maxima) whose highest third gives the significant tension (as the
/// significant wave height is the mean of the highest third of the wave heights).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TensionRecord {
    sum_n: f64,
    samples: u64,
    last: [f64; 2],
    peaks: Vec<f64>,
}

impl TensionRecord {
    fn observe(&mut self, t: f64) {
        self.sum_n += t;
        self.samples += 1;
        let [before, middle] = self.last;
        if self.samples >= 3 && middle > before && middle >= t && middle > 0.0 {
            self.peaks.push(middle);
        }
        self.last = [middle, t];
    }

    /// Mean tension over the run [N] (`None` before a step).
    pub fn mean_n(&self) -> Option<f64> {
        (self.samples > 0).then(|| self.sum_n / self.samples as f64)
    }

    /// Mean of the highest third of the tension peaks [N] (`None` without peaks).
    pub fn significant_n(&self) -> Option<f64> {
        let mut p = self.peaks.clone();
        p.sort_by(|a, b| b.total_cmp(a));
        let n = p.len().div_ceil(3);
        (n > 0).then(|| p[..n].iter().sum::<f64>() / n as f64)
    }

    /// The number of tension peaks.
    pub fn peaks(&self) -> usize {
        self.peaks.len()
    }
}

/// Manoeuvre-independent extremes of a run, updated after every step (summary keys).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunStats {
    /// Largest tension in any towline [N].
    pub max_tension_n: f64,
    /// Largest tension as a fraction of that line's MBL.
    pub max_tension_frac_mbl: f64,
    /// Largest |heel| of any tug [rad].
    pub max_tug_heel_rad: f64,
    /// A towline has parted.
    pub line_broken: bool,
}

/// A vessel's nearest other hull at the current state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Proximity {
    /// Index of the other vessel.
    pub other: usize,
    /// Closest distance between the outlines [m]; negative while a fender is compressed.
    pub clearance_m: f64,
    /// Speed at which that distance shrinks [m/s] (positive closing).
    pub closing_speed_m_s: f64,
}

struct Dynamics<'a> {
    vessels: &'a [Vessel],
    motions: &'a [Motion],
    offsets: &'a [usize],
    towlines: &'a mut [Towline],
    ext: &'a mut [Vec6],
    hulls: &'a [Option<ContactHull>],
    contact_cache: &'a [CachedContact],
    contact_enabled: bool,
    /// The current, sampled at each vessel's CO at each stage's position and time.
    current: &'a crate::current_field::Current,
    /// One vessel's state with its velocity through the water (scratch).
    relative: &'a mut Vec<f64>,
    /// The wind (its speed a function of time with gusts).
    wind: Option<&'a crate::wind::Wind>,
    /// The wind speed at the step's stage times t, t + dt/2, t + dt [m/s].
    wind_stages: [f64; 3],
    /// Each vessel's windage.
    windages: &'a [Option<crate::wind::Windage>],
    /// The wave-frequency motions of the step's stages (`None` in calm water).
    waves: Option<&'a [Vec<WfMotion>; 3]>,
    /// The step's start and size [s].
    t0: f64,
    dt: f64,
}

/// Moves the ends of `line` by the wave-frequency motion of the vessels they are made fast to.
fn shift_ends(ends: &mut EndKinematics, line: &Towline, x_all: &[f64], offsets: &[usize], wf: &[WfMotion]) {
    for (end, (p, v)) in [(&line.a, (&mut ends.a, &mut ends.a_vel)), (&line.b, (&mut ends.b, &mut ends.b_vel))] {
        if let crate::towline::coupling::LineEnd::Vessel { index, point_in_body } = end
            && let Some(m) = wf.get(*index).filter(|m| m.kinematic)
        {
            let (dp, dv) = m.of_point(&x_all[offsets[*index]..offsets[*index + 1]], *point_in_body);
            *p += dp;
            *v += dv;
        }
    }
}

/// Broad-phase margin: pairs whose bounding circles are farther apart than this are skipped [m].
const CONTACT_MARGIN_M: f64 = 1.0;

/// Calls `f(i, j, contact)` for every pair (i < j) whose bounding circles meet, with the
/// contact of the tested direction already mapped to (wrench on i, wrench on j).
/// A pair found in `cache` at the same states is taken from it.
fn for_each_contact(
    hulls: &[Option<ContactHull>],
    x: &[f64],
    offsets: &[usize],
    cache: &[CachedContact],
    mut f: impl FnMut(usize, usize, &PairContact, Vec6, Vec6),
) {
    for i in 0..hulls.len() {
        let Some(a) = &hulls[i] else { continue };
        let xa = &x[offsets[i]..offsets[i + 1]];
        for j in i + 1..hulls.len() {
            let Some(b) = &hulls[j] else { continue };
            let xb = &x[offsets[j]..offsets[j + 1]];
            if !crate::contact::near(a, xa, b, xb, CONTACT_MARGIN_M) {
                continue;
            }
            if let Some(hit) = cache.iter().find(|c| c.holds_for((i, j), xa, xb)) {
                f(i, j, &hit.contact, hit.on_i, hit.on_j);
                continue;
            }
            let (c, on_i, on_j) = pair_contact(a, xa, b, xb);
            f(i, j, &c, on_i, on_j);
        }
    }
}

/// The contact of a near pair (i < j) in the tested direction, with its wrenches mapped to
/// (on i, on j).
fn pair_contact(a: &ContactHull, xa: &[f64], b: &ContactHull, xb: &[f64]) -> (PairContact, Vec6, Vec6) {
    if crate::contact::points_of_first(a, b) {
        let c = a.against(xa, b, xb);
        (c, c.on_points, c.on_outline)
    } else {
        let c = b.against(xb, a, xa);
        (c, c.on_outline, c.on_points)
    }
}

impl OdeSystem for Dynamics<'_> {
    fn derivative(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        for e in self.ext.iter_mut() {
            *e = [0.0; 6];
        }
        // The stage this time is (t, t + dt/2 or t + dt of the step).
        let stage = (((t - self.t0) / (0.5 * self.dt)).round().clamp(0.0, 2.0)) as usize;
        let wf = self.waves.map(|stages| &stages[stage]);
        if let Some(wf) = wf {
            for (e, m) in self.ext.iter_mut().zip(wf) {
                for (e, f) in e.iter_mut().zip(m.force) {
                    *e += f;
                }
            }
        }
        for line in self.towlines.iter_mut() {
            let mut ends = line.ends(x, self.offsets);
            if let Some(wf) = wf {
                shift_ends(&mut ends, line, x, self.offsets, wf);
            }
            let state = line.evaluate(&ends, true);
            line.add_wrenches(&state, x, self.offsets, self.ext);
        }
        if self.contact_enabled {
            let ext = &mut *self.ext;
            for_each_contact(self.hulls, x, self.offsets, self.contact_cache, |i, j, _, wi, wj| {
                for k in 0..6 {
                    ext[i][k] += wi[k];
                    ext[j][k] += wj[k];
                }
            });
        }
        if let Some(wind) = self.wind {
            // The gusts are a function of time only: the speed at this stage's time.
            let (speed, from) = (self.wind_stages[stage], wind.from_rad);
            for (i, w) in self.windages.iter().enumerate() {
                if let Some(w) = w {
                    let (wrench, _) = crate::wind::wind_wrench(w, speed, from, &x[self.offsets[i]..self.offsets[i + 1]]);
                    for (e, f) in self.ext[i].iter_mut().zip(wrench) {
                        *e += f;
                    }
                }
            }
        }
        for (i, v) in self.vessels.iter().enumerate() {
            let (a, b) = (self.offsets[i], self.offsets[i + 1]);
            if self.current.is_still() {
                v.derivative(&x[a..b], &self.ext[i], &mut dx[a..b]);
            } else {
                // In a current every hydrodynamic term sees the velocity through the water
                // ν_r = ν − Rᵀv_c, v_c the current at the vessel's CO at this stage's position
                // and time: the vessel's own dynamics are evaluated at ν_r (they give ν̇_r, the
                // acceleration relative to the water, and η̇ = J·ν_r), then η̇ = J·ν = J·ν_r + v_c
                // and ν̇ = ν̇_r − ω × Rᵀv_c + Rᵀa_c: the rate of Rᵀv_c for v_c fixed in NED
                // (Fossen 2011, §10.3, uniform and steady: a_c = 0), and the water's own
                // acceleration a_c = Dv_c/Dt of a field, which carries a vessel at rest in the
                // water along with it ([A], `current_field.rs`). [A] One point, the CO: the MMG
                // hull forces take one ν_r, so a current varying along a hull (the shear's yaw
                // moment on a 320 m tanker) is not resolved.
                let xi = &x[a..b];
                let c = self.current.sample(xi[0], xi[1], t);
                let body_from_world = world_from_body(xi[3], xi[4], xi[5]).transpose();
                let vc = body_from_world * c.velocity_ned;
                self.relative.clear();
                self.relative.extend_from_slice(xi);
                self.relative[6] -= vc.x;
                self.relative[7] -= vc.y;
                self.relative[8] -= vc.z;
                v.derivative(self.relative, &self.ext[i], &mut dx[a..b]);
                let turn = glam::DVec3::new(xi[9], xi[10], xi[11]).cross(vc);
                for k in 0..3 {
                    dx[a + k] += c.velocity_ned[k];
                    dx[a + 6 + k] -= turn[k];
                }
                if c.acceleration_ned != glam::DVec3::ZERO {
                    let carried = body_from_world * c.acceleration_ned;
                    for k in 0..3 {
                        dx[a + 6 + k] += carried[k];
                    }
                }
            }
            if self.motions[i] == Motion::Prescribed {
                dx[a + 6..a + 12].fill(0.0);
            }
        }
    }
}

impl World {
    /// A world with the given vessels and their initial states, stepping at `dt_s`.
    pub fn new(dt_s: f64, vessels: Vec<(Vessel, Vec<f64>)>) -> Self {
        Self::with_towlines(dt_s, vessels, Vec::new())
    }

    /// A world with vessels and towlines between them.
    pub fn with_towlines(dt_s: f64, vessels: Vec<(Vessel, Vec<f64>)>, towlines: Vec<Towline>) -> Self {
        let mut offsets = vec![0];
        let mut state = Vec::new();
        let mut vs = Vec::new();
        for (v, x0) in vessels {
            state.extend_from_slice(&x0);
            offsets.push(state.len());
            vs.push(v);
        }
        let rk = Rk4::new(state.len());
        let previous = state.clone();
        let motions = vec![Motion::Free; vs.len()];
        let ext = vec![[0.0; 6]; vs.len()];
        let line_states = vec![LineState::zero(); towlines.len()];
        let hulls = vec![None; vs.len()];
        let mut w = Self {
            time_s: 0.0,
            step_index: 0,
            dt_s,
            vessels: vs,
            motions,
            offsets,
            towlines,
            line_states,
            controllers: Vec::new(),
            orders: vec![None; ext.len()],
            trainee: None,
            current: crate::current_field::Current::default(),
            relative_scratch: Vec::new(),
            wind: None,
            gust_conditions: None,
            windages: vec![None; ext.len()],
            sea: crate::waves::WaveField::calm(),
            vessel_waves: Vec::new(),
            wf_stages: Default::default(),
            wf_now: Vec::new(),
            ext,
            state,
            previous,
            rk,
            pending: std::collections::VecDeque::new(),
            journal: Vec::new(),
            events: Vec::new(),
            hulls,
            contact_enabled: true,
            contact_monitor: ContactMonitor::default(),
            contact_cache: Vec::new(),
            stats: RunStats::default(),
            tension_record: TensionRecord::default(),
        };
        w.refresh_line_states();
        w
    }

    /// Gives vessel `i` a hull for contact with the others (without one it touches nothing).
    pub fn set_contact_hull(&mut self, i: usize, hull: ContactHull) {
        self.contact_cache.clear();
        self.hulls[i] = Some(hull);
    }

    /// Vessel `i`'s contact hull, if it has one.
    pub fn contact_hull(&self, i: usize) -> Option<&ContactHull> {
        self.hulls.get(i).and_then(Option::as_ref)
    }

    /// Switches contact forces on or off (benchmarks compare the two; on by default).
    pub fn set_contact_enabled(&mut self, on: bool) {
        self.contact_enabled = on;
    }

    /// Contact statistics so far.
    pub fn contact_stats(&self) -> crate::contact::monitor::ContactStats {
        self.contact_monitor.stats
    }

    /// Manoeuvre-independent extremes so far.
    pub fn run_stats(&self) -> RunStats {
        self.stats
    }

    /// The largest line tension's record over the run (mean, peaks).
    pub fn tension_record(&self) -> &TensionRecord {
        &self.tension_record
    }

    /// Sum of the contact normal forces on vessel `i` at the current state [N].
    pub fn contact_force_n(&self, i: usize) -> f64 {
        let mut total = 0.0;
        if self.contact_enabled {
            for_each_contact(&self.hulls, &self.state, &self.offsets, &self.contact_cache, |a, b, c, _, _| {
                if a == i || b == i {
                    total += c.normal_force_n;
                }
            });
        }
        total
    }

    /// Vessel `i`'s nearest other hull: clearance and closing speed (None without hulls).
    pub fn proximity(&self, i: usize) -> Option<Proximity> {
        let a = self.contact_hull(i)?;
        let xa = self.vessel_state(i);
        let mut best: Option<Proximity> = None;
        for (j, b) in self.hulls.iter().enumerate() {
            let Some(b) = b else { continue };
            if j == i {
                continue;
            }
            let xb = self.vessel_state(j);
            let (clearance_m, closing_speed_m_s) = a.clearance_and_closing(xa, b, xb);
            if best.is_none_or(|p| clearance_m < p.clearance_m) {
                best = Some(Proximity { other: j, clearance_m, closing_speed_m_s });
            }
        }
        best
    }

    /// After a step: contact episodes and events, and the run's extremes.
    fn observe_step(&mut self) {
        self.contact_cache.clear();
        if self.contact_enabled {
            for i in 0..self.hulls.len() {
                for j in i + 1..self.hulls.len() {
                    let (Some(a), Some(b)) = (&self.hulls[i], &self.hulls[j]) else { continue };
                    let (xa, xb) = (&self.state[self.offsets[i]..self.offsets[i + 1]], &self.state[self.offsets[j]..self.offsets[j + 1]]);
                    let c = if crate::contact::near(a, xa, b, xb, CONTACT_MARGIN_M) {
                        let (c, on_i, on_j) = pair_contact(a, xa, b, xb);
                        let (xa, xb) = (kinematic_state(xa), kinematic_state(xb));
                        self.contact_cache.push(CachedContact { pair: (i, j), xa, xb, contact: c, on_i, on_j });
                        c
                    } else {
                        PairContact::default()
                    };
                    let names = (self.vessels[i].name.as_str(), self.vessels[j].name.as_str());
                    for m in self.contact_monitor.observe((i, j), names, &c) {
                        self.events.push(WorldEvent { time_s: self.time_s, message: m });
                    }
                }
            }
        }
        if !self.towlines.is_empty() {
            let largest = self.line_states.iter().map(LineState::max_tension_n).fold(0.0, f64::max);
            self.tension_record.observe(largest);
        }
        for (k, line) in self.towlines.iter().enumerate() {
            let t = self.line_states[k].max_tension_n();
            self.stats.max_tension_n = self.stats.max_tension_n.max(t);
            self.stats.max_tension_frac_mbl = self.stats.max_tension_frac_mbl.max(t / line.props.mbl_n);
            self.stats.line_broken |= line.broken;
        }
        for (i, v) in self.vessels.iter().enumerate() {
            if matches!(v.model, crate::vessel::VesselModel::Tug(_)) {
                let heel = self.state[self.offsets[i] + 3].abs();
                self.stats.max_tug_heel_rad = self.stats.max_tug_heel_rad.max(heel);
            }
        }
    }

    /// Re-evaluates every towline at the current state (and keeps the warm starts).
    fn refresh_line_states(&mut self) {
        for (k, line) in self.towlines.iter_mut().enumerate() {
            let mut ends = line.ends(&self.state, &self.offsets);
            shift_ends(&mut ends, line, &self.state, &self.offsets, &self.wf_now);
            self.line_states[k] = line.evaluate(&ends, true);
        }
    }

    /// Sets the sea (calm: [`crate::waves::WaveField::calm`]): every vessel moves with its
    /// wave-frequency motion from the next step.
    pub fn set_sea(&mut self, sea: crate::waves::WaveField) {
        self.sea = sea;
        if self.vessel_waves.len() != self.vessels.len() {
            self.vessel_waves =
                self.vessels.iter().map(|v| crate::waves::motion::VesselWaves::new(v.wave_hull(), v.wave_coupling())).collect();
        }
        for w in &mut self.vessel_waves {
            w.reset();
        }
        if self.sea.is_calm() {
            self.wf_now.clear();
            for s in &mut self.wf_stages {
                s.clear();
            }
        }
    }

    /// The sea.
    pub fn sea(&self) -> &crate::waves::WaveField {
        &self.sea
    }

    /// The sea's elevation (up) at vessel `i`'s CO now [m] (zero in calm water).
    pub fn wave_elevation_m(&self, i: usize) -> f64 {
        if self.sea.is_calm() {
            return 0.0;
        }
        let x = self.vessel_state(i);
        self.sea.elevation(x[0], x[1], self.time_s)
    }

    /// Vessel `i`'s wave-frequency motion now (zero in calm water).
    pub fn wave_motion(&self, i: usize) -> WfMotion {
        self.wf_now.get(i).copied().unwrap_or_default()
    }

    /// The vessels' wave-frequency motions at the step's stage times, from the state now.
    fn wave_stages(&mut self) {
        let (t0, dt) = (self.time_s, self.dt_s);
        for s in &mut self.wf_stages {
            s.clear();
        }
        for (i, w) in self.vessel_waves.iter_mut().enumerate() {
            let x = &self.state[self.offsets[i]..self.offsets[i + 1]];
            let m = w.stage_motions(&self.sea, x, t0, dt);
            for (s, m) in self.wf_stages.iter_mut().zip(m) {
                s.push(m);
            }
        }
    }

    /// Adds an escort controller (off until enabled by a command, unless `enabled`).
    pub fn add_controller(&mut self, slot: ControllerSlot) {
        self.controllers.push(slot);
    }

    /// Sets the wind: mean speed [m/s] and the direction it comes from, NED [rad] (`None` or a
    /// zero speed: calm). With gusts ([`World::set_gusts`]) they are rebuilt about the new mean:
    /// the same spectrum and seed, so the same frequencies and phases, with the amplitudes of the
    /// spectrum at the new mean (a `set_wind` during a run keeps the scenario's gust model, scaled
    /// to the new wind, and its gusts keep their timing).
    pub fn set_wind(&mut self, wind: Option<(f64, f64)>) {
        self.wind = wind.filter(|(v, _)| *v > 0.0).map(|(v, from)| crate::wind::Wind::new(v, from, self.gust_conditions));
    }

    /// Sets the gusts (`None`: a steady wind), for the present wind and every later `set_wind`.
    pub fn set_gusts(&mut self, gusts: Option<crate::wind::GustConditions>) {
        self.gust_conditions = gusts;
        let mean = self.wind();
        self.set_wind(mean);
    }

    /// The mean wind: speed [m/s], the direction it comes from [rad].
    pub fn wind(&self) -> Option<(f64, f64)> {
        self.wind.as_ref().map(|w| (w.mean_m_s, w.from_rad))
    }

    /// The gusts of the present wind (`None`: calm or steady).
    pub fn gusts(&self) -> Option<&crate::wind::Gusts> {
        self.wind.as_ref().and_then(|w| w.gusts.as_ref())
    }

    /// The wind speed at the present time, gusts included [m/s] (zero in calm air).
    pub fn wind_speed_m_s(&self) -> f64 {
        self.wind.as_ref().map_or(0.0, |w| w.speed_m_s(self.time_s))
    }

    /// Gives vessel `i` its windage (the wind loads on it).
    pub fn set_windage(&mut self, i: usize, windage: Option<crate::wind::Windage>) {
        if let Some(w) = self.windages.get_mut(i) {
            *w = windage;
        }
    }

    /// The wind's wrench on vessel `i` at the present state, body axes (zero in calm air or
    /// without windage).
    pub fn wind_wrench(&self, i: usize) -> Vec6 {
        match (&self.wind, self.windages.get(i).and_then(Option::as_ref)) {
            (Some(wind), Some(w)) => crate::wind::wind_wrench(w, wind.speed_m_s(self.time_s), wind.from_rad, self.vessel_state(i)).0,
            _ => [0.0; 6],
        }
    }

    /// Sets a uniform current, NED [m/s] (the horizontal part is used); it replaces a field.
    pub fn set_current_ned(&mut self, current: glam::DVec3) {
        self.set_current(crate::current_field::Current::Uniform(glam::DVec3::new(current.x, current.y, 0.0)));
    }

    /// Sets the current, uniform or a field: each vessel sees it at its CO, the lumped line's
    /// drag at each node.
    pub fn set_current(&mut self, current: crate::current_field::Current) {
        self.current = current;
        for line in &mut self.towlines {
            if let crate::towline::coupling::LineModel::Lumped(l) = &mut line.model {
                l.set_current_model(self.current.clone(), self.time_s);
            }
        }
    }

    /// The current (uniform or a field).
    pub fn current(&self) -> &crate::current_field::Current {
        &self.current
    }

    /// The current at the earth frame's origin now, NED [m/s]: the uniform current (with a
    /// field, [`World::current_at_vessel`] gives what a vessel meets).
    pub fn current_ned(&self) -> glam::DVec3 {
        self.current.velocity_ned(0.0, 0.0, self.time_s)
    }

    /// The current at vessel `i`'s CO now, NED [m/s].
    pub fn current_at_vessel(&self, i: usize) -> glam::DVec3 {
        let x = self.vessel_state(i);
        self.current.velocity_ned(x[0], x[1], self.time_s)
    }

    /// Takes a time-varying field at the step's start for the lumped lines' drag.
    fn time_line_currents(&mut self) {
        if self.current.field().is_some_and(|f| !f.is_steady()) {
            for line in &mut self.towlines {
                if let crate::towline::coupling::LineModel::Lumped(l) = &mut line.model {
                    l.set_current_time(self.time_s);
                }
            }
        }
    }

    /// Vessel `i`'s state with its velocity through the water (ν − Rᵀv_c, the current at its CO)
    /// in place of the one over the ground: what its hydrodynamic loads are evaluated at.
    pub fn relative_state(&self, i: usize) -> Vec<f64> {
        let mut x = self.vessel_state(i).to_vec();
        let vc = world_from_body(x[3], x[4], x[5]).transpose() * self.current_at_vessel(i);
        for k in 0..3 {
            x[6 + k] -= vc[k];
        }
        x
    }

    /// Vessel `i`'s velocity over the ground (NED) and through the water (NED, the current at
    /// its CO) [m/s].
    pub fn velocities_ned(&self, i: usize) -> (glam::DVec3, glam::DVec3) {
        let x = self.vessel_state(i);
        let over = world_from_body(x[3], x[4], x[5]) * glam::DVec3::new(x[6], x[7], x[8]);
        (over, over - self.current_at_vessel(i))
    }

    /// The tug the trainee drives: the first tug until a [`Command::SetTraineeTug`] gives the
    /// trainee another (`None` without tugs).
    pub fn trainee_tug(&self) -> Option<usize> {
        self.trainee.or_else(|| self.vessels.iter().position(|v| matches!(v.model, crate::vessel::VesselModel::Tug(_))))
    }

    /// The pilot's last order to vessel `i` (none given: `None`).
    pub fn tug_order(&self, i: usize) -> Option<&crate::escort::order::TugOrder> {
        self.orders.get(i).and_then(Option::as_ref)
    }

    /// The set-point the escort controller of tug `i` chooses for its order at the escorted
    /// ship's present speed (the hint shown to a trainee given the order); `None` without a
    /// model-based controller, an order with a force or outside the capability's speeds.
    pub fn order_hint(&self, i: usize) -> Option<crate::escort::capability::SetPoint> {
        let slot = self.controllers.iter().find(|c| c.tug == i)?;
        let crate::escort::driver::EscortDriver::ModelBased(c) = &slot.controller else { return None };
        let (_, through) = self.velocities_ned(slot.ship);
        c.hint(crate::units::m_s_to_kn(through.x.hypot(through.y)))
    }

    /// Tug `i`'s first unit's lever and azimuth command (`None` for a vessel that is no tug):
    /// where an escort controller takes over from.
    fn tug_levers(&self, i: usize) -> Option<(f64, f64)> {
        match &self.vessels[i].model {
            crate::vessel::VesselModel::Tug(t) => Some(t.controls.first().map_or((0.0, 0.0), |c| (c.throttle, c.azimuth_cmd_rad))),
            crate::vessel::VesselModel::Tanker(_) => None,
        }
    }

    /// The escort controllers.
    pub fn controllers(&self) -> &[ControllerSlot] {
        &self.controllers
    }

    fn run_controllers(&mut self) {
        use crate::vessel::VesselModel;
        for (i, v) in self.vessels.iter_mut().enumerate() {
            if let VesselModel::Tanker(t) = &mut v.model
                && !t.rudder_jammed
            {
                let x = &self.state[self.offsets[i]..self.offsets[i + 1]];
                if let Some(d) = t.autopilot.rudder_order_rad(x[5], x[11]) {
                    t.rudder_cmd_rad = d;
                }
            }
        }
        for c in self.controllers.iter_mut().filter(|c| c.controller.enabled()) {
            let ship = &self.state[self.offsets[c.ship]..self.offsets[c.ship + 1]];
            let tug = &self.state[self.offsets[c.tug]..self.offsets[c.tug + 1]];
            let line = &self.line_states[c.line];
            let (heel_limit, design) = match &self.vessels[c.tug].model {
                VesselModel::Tug(t) => (t.particulars.heel_limit_rad, self.towlines[c.line].props.design_force_n),
                VesselModel::Tanker(_) => continue,
            };
            let ship_axes = crate::kinematics::world_from_body(ship[3], ship[4], ship[5]);
            // Through the water: the capability is for the water-relative speed.
            let water = self.current.velocity_ned(ship[0], ship[1], self.time_s);
            let ship_ned = ship_axes * glam::DVec3::new(ship[6], ship[7], ship[8]) - water;
            let on_ship = ship_axes.transpose() * line.force_a_ned;
            let inputs = crate::escort::controller::EscortInputs {
                ship_speed_m_s: ship_ned.x.hypot(ship_ned.y),
                ship_heading_rad: ship[5],
                ship_yaw_rate_rad_s: ship[11],
                tug_heading_rad: tug[5],
                tug_yaw_rate_rad_s: tug[11],
                tug_heel_rad: tug[3],
                line_azimuth_rad: line.alpha_h_rad,
                tension_n: line.max_tension_n(),
                design_force_n: design,
                heel_limit_rad: heel_limit,
                ship_position_ne_m: (ship[0], ship[1]),
                steering_n: on_ship.y,
                braking_n: -on_ship.x,
                line_chord_over_length: line.span_m.hypot(line.height_m) / self.towlines[c.line].length_m().max(1e-9),
            };
            let out = c.controller.update(&inputs, self.dt_s);
            for message in c.controller.take_events() {
                self.events.push(WorldEvent { time_s: self.time_s, message: format!("{}: {message}", self.vessels[c.tug].name) });
            }
            if let (Some(req), Some(w)) = (out.winch, self.towlines[c.line].winch.as_mut()) {
                use crate::escort::controller::WinchRequest;
                w.command(match req {
                    WinchRequest::Hold => WinchCommand::Hold,
                    WinchRequest::Render { set_n, band_n } => WinchCommand::Render { set_tension_n: set_n, dead_band_n: band_n },
                });
                self.events.push(WorldEvent {
                    time_s: self.time_s,
                    message: format!("{}: escort controller sets the winch to {req:?}", self.vessels[c.tug].name),
                });
            }
            if let VesselModel::Tug(t) = &mut self.vessels[c.tug].model {
                for u in &mut t.controls {
                    u.azimuth_cmd_rad = out.azimuth_rad;
                    u.throttle = out.lever;
                }
            }
        }
    }

    /// The towlines.
    pub fn towlines(&self) -> &[Towline] {
        &self.towlines
    }

    /// The towlines' states at the current world state.
    pub fn line_states(&self) -> &[LineState] {
        &self.line_states
    }

    /// Shape of towline `k` in NED at the current state (`n` points; empty when parted).
    pub fn line_shape_ned(&self, k: usize, n: usize) -> Vec<glam::DVec3> {
        let line = &self.towlines[k];
        let mut ends = line.ends(&self.state, &self.offsets);
        shift_ends(&mut ends, line, &self.state, &self.offsets, &self.wf_now);
        line.shape_ned(&ends, n)
    }

    /// Where each propulsor of vessel `i` is and the force it puts on the hull, both in NED
    /// (thrust arrows for displays): (name, position, force).
    pub fn propulsor_forces_ned(&self, i: usize) -> Vec<(String, glam::DVec3, glam::DVec3)> {
        use crate::vessel::VesselModel;
        let relative = self.relative_state(i);
        let x = &relative[..];
        let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let r = crate::kinematics::world_from_body(x[3], x[4], x[5]);
        match &self.vessels[i].model {
            VesselModel::Tug(t) => {
                let loads = t.loads(x, &[0.0; 6]);
                t.units
                    .iter()
                    .zip(loads.units.iter())
                    .map(|(u, l)| (u.name.clone(), crate::kinematics::point_in_world(&eta, u.position_m), r * l.force_n))
                    .collect()
            }
            VesselModel::Tanker(t) => {
                let loads = t.loads(x, &[0.0; 6]);
                let at = glam::DVec3::new(t.rudder.x_r_m, 0.0, 0.5 * t.particulars.draught_m);
                vec![("propeller".into(), crate::kinematics::point_in_world(&eta, at), r * glam::DVec3::new(loads.propeller.x_n, 0.0, 0.0))]
            }
        }
    }

    /// Hull force on vessel `i` in NED (planar force of the hydrodynamic hull model).
    pub fn hull_force_ned(&self, i: usize) -> glam::DVec3 {
        use crate::vessel::VesselModel;
        let relative = self.relative_state(i);
        let x = &relative[..];
        let r = crate::kinematics::world_from_body(x[3], x[4], x[5]);
        match &self.vessels[i].model {
            VesselModel::Tug(t) => {
                let h = t.hull.forces(x[6], x[7], x[11], x[3]);
                r * glam::DVec3::new(h.total[0], h.total[1], 0.0)
            }
            VesselModel::Tanker(t) => {
                let h = t.hull.forces(x[6], x[7], x[11]);
                r * glam::DVec3::new(h.x_n, h.y_n, 0.0)
            }
        }
    }

    /// Index of a towline by name.
    pub fn towline_index(&self, name: &str) -> Option<usize> {
        self.towlines.iter().position(|l| l.name == name)
    }

    /// The whole world state vector and the offsets of each vessel's slice in it.
    pub fn state_and_offsets(&self) -> (&[f64], &[usize]) {
        (&self.state, &self.offsets)
    }

    /// Simulated time [s].
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Index of the next step to integrate.
    pub fn step_index(&self) -> u64 {
        self.step_index
    }

    /// Step size [s].
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The vessels.
    pub fn vessels(&self) -> &[Vessel] {
        &self.vessels
    }

    /// Sets how vessel `i` moves (free or prescribed).
    pub fn set_motion(&mut self, i: usize, motion: Motion) {
        self.motions[i] = motion;
    }

    /// Mutable access to vessel `i`'s model and state together (for tools that set up trials).
    pub fn vessel_mut(&mut self, i: usize) -> (&mut Vessel, &mut [f64]) {
        let (a, b) = (self.offsets[i], self.offsets[i + 1]);
        (&mut self.vessels[i], &mut self.state[a..b])
    }

    /// Index of a vessel by name.
    pub fn vessel_index(&self, name: &str) -> Option<usize> {
        self.vessels.iter().position(|v| v.name == name)
    }

    /// The state slice of vessel `i`.
    pub fn vessel_state(&self, i: usize) -> &[f64] {
        &self.state[self.offsets[i]..self.offsets[i + 1]]
    }

    /// External forces on vessel `i` (towlines) about CO in its body frame, at the current state.
    pub fn external_forces(&self, i: usize) -> Vec6 {
        let mut ext = vec![[0.0; 6]; self.vessels.len()];
        for (line, state) in self.towlines.iter().zip(&self.line_states) {
            line.add_wrenches(state, &self.state, &self.offsets, &mut ext);
        }
        if self.contact_enabled {
            for_each_contact(&self.hulls, &self.state, &self.offsets, &self.contact_cache, |a, b, _, wa, wb| {
                for k in 0..6 {
                    ext[a][k] += wa[k];
                    ext[b][k] += wb[k];
                }
            });
        }
        let wind = self.wind_wrench(i);
        for k in 0..6 {
            ext[i][k] += wind[k];
        }
        ext[i]
    }

    /// Commands applied so far, with their steps.
    pub fn journal(&self) -> &[StampedCommand] {
        &self.journal
    }

    /// Takes the events logged since the last call.
    pub fn drain_events(&mut self) -> Vec<WorldEvent> {
        std::mem::take(&mut self.events)
    }

    /// Makes room for `n` more scheduled commands (and their journal entries), so that a script
    /// of 10⁵ commands is not copied as its queue and journal grow.
    pub fn reserve_commands(&mut self, n: usize) {
        self.pending.reserve(n);
        self.journal.reserve(n);
    }

    /// Schedules a command to apply before step `step` (now, if `step` is in the past).
    pub fn submit(&mut self, step: u64, command: Command) {
        let step = step.max(self.step_index);
        let c = StampedCommand { step, command };
        // A script comes in time order: then the command goes at the back.
        if self.pending.back().is_none_or(|last| last.step <= step) {
            self.pending.push_back(c);
        } else {
            let at = self.pending.partition_point(|c| c.step <= step);
            self.pending.insert(at, c);
        }
    }

    /// Applies a command immediately (at the current step boundary) and journals it.
    pub fn apply_now(&mut self, command: Command) -> Result<(), CommandError> {
        self.apply(&command)?;
        self.events.push(WorldEvent { time_s: self.time_s, message: command.describe() });
        self.journal.push(StampedCommand { step: self.step_index, command });
        Ok(())
    }

    fn apply(&mut self, command: &Command) -> Result<(), CommandError> {
        let vessel_name = match command {
            Command::SetRudder { vessel, .. }
            | Command::SetPropellerRpm { vessel, .. }
            | Command::SetEngineOrder { vessel, .. }
            | Command::SetAzimuth { vessel, .. }
            | Command::SetThrottle { vessel, .. }
            | Command::SetClutch { vessel, .. }
            | Command::SetAutopilot { vessel, .. } => Some(vessel.as_str()),
            Command::SetEscortController { vessel, enabled } => {
                let i = self.vessel_index(vessel).ok_or_else(|| CommandError::UnknownTarget { what: "vessel", name: vessel.clone() })?;
                // Take over from the current lever and azimuth.
                let (lever, azimuth) = self.tug_levers(i).unwrap_or((0.0, 0.0));
                let slot = self.controllers.iter_mut().find(|c| c.tug == i).ok_or_else(|| {
                    CommandError::BadValue(format!("{vessel} has no escort controller (add an [[escort_controller]] to the scenario)"))
                })?;
                slot.controller.set_enabled(*enabled, lever, azimuth);
                return Ok(());
            }
            Command::SetTraineeTug { vessel } => return self.hand_con_to(vessel),
            Command::TugOrder { vessel, .. } => {
                let order = command.tug_order().ok_or_else(|| CommandError::BadValue(command.describe()))?;
                let i = self.vessel_index(vessel).ok_or_else(|| CommandError::UnknownTarget { what: "vessel", name: vessel.clone() })?;
                let lever_azimuth =
                    self.tug_levers(i).ok_or_else(|| CommandError::BadValue(format!("{vessel} is not a tug: it takes no tug orders")))?;
                self.orders[i] = Some(order.clone());
                let take_over = matches!(command, Command::TugOrder { take_over: true, .. });
                match self.controllers.iter_mut().find(|c| c.tug == i) {
                    // An order puts the AI tug to work; the trainee's tug (take_over = false) is
                    // only told, its controller kept for the hint.
                    Some(slot) => {
                        slot.controller.order(order).map_err(|e| CommandError::BadValue(format!("{vessel}: {e}")))?;
                        if take_over {
                            slot.controller.set_enabled(true, lever_azimuth.0, lever_azimuth.1);
                        }
                    }
                    None if take_over => {
                        return Err(CommandError::BadValue(format!(
                            "{vessel} has no escort controller to carry out \"{}\" (add an [[escort_controller]] with controller = \"model_based\", or give the order with take_over = false for a tug a person drives)",
                            order.text
                        )));
                    }
                    None => {}
                }
                return Ok(());
            }
            Command::Fail { fault } | Command::Restore { fault } => match fault {
                crate::command::Fault::TankerPropulsion { vessel, .. }
                | crate::command::Fault::TankerSteering { vessel }
                | crate::command::Fault::TugEngine { vessel, .. } => Some(vessel.as_str()),
                Fault::WinchBrake { line } | Fault::TowlineBreak { line } => return self.apply_to_line(line, command),
            },
            Command::Winch { line, .. } => return self.apply_to_line(line, command),
            Command::SetWind { speed_kn, from_deg } => {
                self.set_wind(Some((crate::units::kn_to_m_s(*speed_kn), from_deg.to_radians())));
                return Ok(());
            }
            Command::SetWaves { hs_m, tp_s, from_deg, spectrum, gamma, seed } => {
                if *hs_m <= 0.0 {
                    self.set_sea(crate::waves::WaveField::calm());
                    return Ok(());
                }
                let kind = crate::waves::SpectrumKind::from_name(spectrum)
                    .ok_or_else(|| CommandError::BadValue(format!("wave spectrum \"{spectrum}\" is not known")))?;
                let conditions = crate::waves::WaveConditions {
                    gamma: *gamma,
                    from_deg: *from_deg,
                    seed: *seed,
                    ..crate::waves::WaveConditions::new(kind, *hs_m, *tp_s)
                };
                let sea = crate::waves::WaveField::new(&conditions).map_err(|e| CommandError::BadValue(e.to_string()))?;
                self.set_sea(sea);
                return Ok(());
            }
            Command::SetCurrent { speed_kn, towards_deg } => {
                let v = crate::units::kn_to_m_s(*speed_kn);
                let a = towards_deg.to_radians();
                // A uniform current from now on: it replaces a field.
                if let Some(f) = self.current.field() {
                    let message = format!("the current field of {} is replaced by a uniform current", f.label());
                    self.events.push(WorldEvent { time_s: self.time_s, message });
                }
                self.set_current_ned(glam::DVec3::new(v * a.cos(), v * a.sin(), 0.0));
                return Ok(());
            }
        };
        let name = vessel_name.unwrap_or_default();
        let i = self.vessel_index(name).ok_or_else(|| CommandError::UnknownTarget { what: "vessel", name: name.to_string() })?;
        // A person taking the levers of a tug its escort controller drives takes over from it.
        if matches!(command, Command::SetAzimuth { .. } | Command::SetThrottle { .. } | Command::SetClutch { .. })
            && let Some(slot) = self.controllers.iter_mut().find(|c| c.tug == i && c.controller.enabled())
        {
            slot.controller.set_enabled(false, 0.0, 0.0);
            self.events.push(WorldEvent { time_s: self.time_s, message: format!("{name}: levers taken, escort controller off") });
        }
        let (a, b) = (self.offsets[i], self.offsets[i + 1]);
        self.vessels[i].apply(command, &mut self.state[a..b])
    }

    /// The trainee takes tug `name`: its escort controller goes off (kept for the order hint),
    /// and the tug the trainee leaves is handed to its escort controller, if it has one, which
    /// carries out the order in force from the levers as they are.
    fn hand_con_to(&mut self, name: &str) -> Result<(), CommandError> {
        let i = self.vessel_index(name).ok_or_else(|| CommandError::UnknownTarget { what: "vessel", name: name.to_string() })?;
        if self.tug_levers(i).is_none() {
            return Err(CommandError::BadValue(format!("{name} is not a tug: the trainee drives tugs")));
        }
        let left = self.trainee_tug().filter(|&k| k != i);
        self.trainee = Some(i);
        if let Some(slot) = self.controllers.iter_mut().find(|c| c.tug == i && c.controller.enabled()) {
            slot.controller.set_enabled(false, 0.0, 0.0);
            self.events
                .push(WorldEvent { time_s: self.time_s, message: format!("{name}: escort controller off, the trainee has the con") });
        }
        let Some(k) = left else { return Ok(()) };
        let left_name = self.vessels[k].name.clone();
        let (lever, azimuth) = self.tug_levers(k).unwrap_or((0.0, 0.0));
        let message = match self.controllers.iter_mut().find(|c| c.tug == k) {
            Some(slot) => {
                slot.controller.set_enabled(true, lever, azimuth);
                format!("{left_name}: AI tug, escort controller on")
            }
            None => format!("{left_name}: no escort controller, its levers stay where the trainee left them"),
        };
        self.events.push(WorldEvent { time_s: self.time_s, message });
        Ok(())
    }

    fn apply_to_line(&mut self, name: &str, command: &Command) -> Result<(), CommandError> {
        let k = self.towline_index(name).ok_or_else(|| CommandError::UnknownTarget { what: "towline", name: name.to_string() })?;
        let line = &mut self.towlines[k];
        match command {
            Command::Winch { action, .. } => {
                let w = line.winch.as_mut().ok_or_else(|| CommandError::BadValue(format!("towline {name} has no winch")))?;
                let t = crate::units::TONNE_FORCE;
                w.command(match action {
                    WinchAction::PayOut { speed_m_s } => WinchCommand::PayOut { speed_m_s: *speed_m_s },
                    WinchAction::HeaveIn { speed_m_s } => WinchCommand::HeaveIn { speed_m_s: *speed_m_s },
                    WinchAction::Hold => WinchCommand::Hold,
                    WinchAction::Render { set_tension_t, dead_band_t } => {
                        WinchCommand::Render { set_tension_n: set_tension_t * t, dead_band_n: dead_band_t * t }
                    }
                    WinchAction::EmergencyRelease => WinchCommand::EmergencyRelease,
                });
            }
            Command::Fail { fault: Fault::WinchBrake { .. } } => {
                line.winch.as_mut().ok_or_else(|| CommandError::BadValue(format!("towline {name} has no winch")))?.fail_brake();
            }
            Command::Restore { fault: Fault::WinchBrake { .. } } => {
                line.winch.as_mut().ok_or_else(|| CommandError::BadValue(format!("towline {name} has no winch")))?.restore_brake();
            }
            Command::Fail { fault: Fault::TowlineBreak { .. } } => line.part(),
            Command::Restore { fault: Fault::TowlineBreak { .. } } => {
                let ends = line.ends(&self.state, &self.offsets);
                line.reconnect_safely(&ends).map_err(CommandError::BadValue)?;
            }
            _ => return Err(CommandError::BadValue(format!("{} does not apply to a towline", command.describe()))),
        }
        Ok(())
    }

    /// Advances the world by one step: applies the commands due, integrates, applies discrete
    /// updates, and checks the state. On error the state is left as it was before the step.
    pub fn step(&mut self) -> Result<(), SimError> {
        while self.pending.front().is_some_and(|c| c.step <= self.step_index) {
            let Some(c) = self.pending.pop_front() else { break };
            if let Err(e) = self.apply_now(c.command.clone()) {
                self.events.push(WorldEvent { time_s: self.time_s, message: format!("command ignored: {} ({e})", c.command.describe()) });
            }
        }
        self.run_controllers();
        self.previous.copy_from_slice(&self.state);
        self.time_line_currents();
        let waves = !self.sea.is_calm();
        if waves {
            self.wave_stages();
        }
        for line in self.towlines.iter_mut() {
            let mut ends = line.ends(&self.state, &self.offsets);
            if waves {
                shift_ends(&mut ends, line, &self.state, &self.offsets, &self.wf_stages[0]);
            }
            if let Err(e) = line.advance_dynamic_line(self.dt_s, &ends) {
                self.events.push(WorldEvent {
                    time_s: self.time_s,
                    message: format!("{}: lumped line failed ({e}); the line is treated as parted", line.name),
                });
                line.part();
            }
        }
        let (t0, dt) = (self.time_s, self.dt_s);
        let wind_stages = self.wind.as_mut().map_or([0.0; 3], |w| w.stage_speeds_m_s(t0, dt));
        let mut dynamics = Dynamics {
            vessels: &self.vessels,
            motions: &self.motions,
            offsets: &self.offsets,
            towlines: &mut self.towlines,
            ext: &mut self.ext,
            hulls: &self.hulls,
            contact_cache: &self.contact_cache,
            contact_enabled: self.contact_enabled,
            current: &self.current,
            relative: &mut self.relative_scratch,
            wind: self.wind.as_ref(),
            windages: &self.windages,
            waves: waves.then_some(&self.wf_stages),
            wind_stages,
            t0: self.time_s,
            dt: self.dt_s,
        };
        self.rk.step(&mut dynamics, self.time_s, self.dt_s, &mut self.state);
        if waves {
            self.wf_now.clone_from(&self.wf_stages[2]);
        }
        for (i, v) in self.vessels.iter_mut().enumerate() {
            let (a, b) = (self.offsets[i], self.offsets[i + 1]);
            for m in v.after_step(&mut self.state[a..b]) {
                self.events.push(WorldEvent { time_s: self.time_s + self.dt_s, message: format!("{}: {m}", v.name) });
            }
        }
        for (i, v) in self.vessels.iter().enumerate() {
            let (a, b) = (self.offsets[i], self.offsets[i + 1]);
            if let Some(k) = self.state[a..b].iter().position(|x| !x.is_finite()) {
                let value = self.state[a + k];
                self.state.copy_from_slice(&self.previous);
                return Err(SimError::NonFinite {
                    time_s: self.time_s,
                    step: self.step_index,
                    vessel: v.name.clone(),
                    state: k,
                    value,
                    previous: self.previous[a..b].to_vec(),
                });
            }
            let theta = self.state[a + 4];
            if theta.abs() > 80f64.to_radians() {
                self.state.copy_from_slice(&self.previous);
                return Err(SimError::Attitude { vessel: v.name.clone(), theta_deg: theta.to_degrees(), time_s: self.time_s });
            }
        }
        self.step_index += 1;
        self.time_s = self.step_index as f64 * self.dt_s;
        self.watch_stability();
        self.refresh_line_states();
        for (k, line) in self.towlines.iter_mut().enumerate() {
            for m in line.after_step(self.dt_s, &self.line_states[k]) {
                self.events.push(WorldEvent { time_s: self.time_s, message: format!("{}: {m}", line.name) });
            }
            if line.broken && self.line_states[k].max_tension_n() > 0.0 {
                self.line_states[k] = LineState::zero();
            }
        }
        self.observe_step();
        Ok(())
    }

    /// Heel alarms and capsize of every tug after a step (`tug::gz`): events, and on capsize
    /// every towline attached to the tug is released (its engines are stopped by the tug).
    fn watch_stability(&mut self) {
        for i in 0..self.vessels.len() {
            let (a, b) = (self.offsets[i], self.offsets[i + 1]);
            let p_before = self.previous[a + 9];
            let v = &mut self.vessels[i];
            let crate::vessel::VesselModel::Tug(t) = &mut v.model else { continue };
            let report = t.watch_stability(&mut self.state[a..b], p_before, self.dt_s, self.time_s);
            for m in report.messages {
                self.events.push(WorldEvent { time_s: self.time_s, message: format!("{}: {m}", v.name) });
            }
            if report.capsized_now {
                use crate::towline::coupling::LineEnd;
                let attached = |e: &LineEnd| matches!(e, LineEnd::Vessel { index, .. } if *index == i);
                for line in self.towlines.iter_mut().filter(|l| !l.broken && (attached(&l.a) || attached(&l.b))) {
                    line.part();
                    self.events
                        .push(WorldEvent { time_s: self.time_s, message: format!("{}: released (tug {} capsized)", line.name, v.name) });
                }
            }
        }
    }

    /// Time [s] at which vessel `i` (a tug) capsized, if it did.
    pub fn capsized(&self, vessel_index: usize) -> Option<f64> {
        match self.vessels.get(vessel_index).map(|v| &v.model) {
            Some(crate::vessel::VesselModel::Tug(t)) => t.stability_watch.capsized_at_s,
            _ => None,
        }
    }

    /// Column names of all output channels, prefixed by vessel or towline name (`tanker_u_m_s`).
    pub fn channel_names(&self) -> Vec<String> {
        let mut names = vec!["t_s".to_string()];
        for v in &self.vessels {
            for c in crate::vessel::BODY_CHANNELS.iter().map(|s| s.to_string()).chain(v.channel_names()) {
                names.push(format!("{}_{c}", v.name));
            }
        }
        for l in &self.towlines {
            for c in LINE_CHANNELS {
                names.push(format!("{}_{c}", l.name));
            }
        }
        for (v, _) in self.fendered_vessels() {
            for c in PROXIMITY_CHANNELS {
                names.push(format!("{}_{c}", v.name));
            }
        }
        names.extend(["wind_speed_kn".to_string(), "wind_from_deg".to_string()]);
        for v in &self.vessels {
            for c in WIND_CHANNELS {
                names.push(format!("{}_{c}", v.name));
            }
        }
        for v in &self.vessels {
            for c in WAVE_CHANNELS {
                names.push(format!("{}_{c}", v.name));
            }
        }
        names
    }

    /// The vessels with fendered hulls (tugs), with their indices.
    /// (Only in a world with another hull to be near to.)
    fn fendered_vessels(&self) -> impl Iterator<Item = (&Vessel, usize)> {
        let others = self.hulls.iter().filter(|h| h.is_some()).count() >= 2;
        self.vessels
            .iter()
            .enumerate()
            .filter(move |(i, _)| others && self.hulls[*i].as_ref().is_some_and(|h| h.fendered))
            .map(|(i, v)| (v, i))
    }

    /// Steering and braking force of line `k` on the vessel at its end A, in that vessel's axes:
    /// (F_y, −F_x) [N] (models.md §7.1: F_steer = F_A,y, F_brake = −F_A,x).
    pub fn steering_braking_n(&self, k: usize) -> (f64, f64) {
        let line = &self.towlines[k];
        match &line.a {
            crate::towline::coupling::LineEnd::Vessel { index, point_in_body } => {
                let w = crate::towline::coupling::body_wrench(self.vessel_state(*index), *point_in_body, self.line_states[k].force_a_ned);
                (w[1], -w[0])
            }
            crate::towline::coupling::LineEnd::Fixed { .. } => (0.0, 0.0),
        }
    }

    /// Values of all output channels at the current state, in `channel_names` order.
    pub fn channel_values(&self, out: &mut Vec<f64>) {
        out.clear();
        out.push(self.time_s);
        for (i, v) in self.vessels.iter().enumerate() {
            let tau = self.external_forces(i);
            let x = self.vessel_state(i);
            let current_body = world_from_body(x[3], x[4], x[5]).transpose() * self.current_at_vessel(i);
            v.channel_values(x, &tau, current_body, out);
        }
        for (k, l) in self.towlines.iter().enumerate() {
            let st = &self.line_states[k];
            let (steer, brake) = self.steering_braking_n(k);
            let heading_a = match &l.a {
                crate::towline::coupling::LineEnd::Vessel { index, .. } => self.vessel_state(*index)[5],
                crate::towline::coupling::LineEnd::Fixed { .. } => 0.0,
            };
            out.extend_from_slice(&[
                st.tension_a_n,
                st.tension_b_n,
                crate::units::n_to_tonnes(st.max_tension_n()),
                100.0 * st.max_tension_n() / l.props.mbl_n,
                st.h_n,
                st.v_b_n,
                st.v_a_n,
                l.length_m(),
                st.span_m,
                st.height_m,
                crate::units::wrap_to_pi(st.alpha_h_rad - heading_a).to_degrees(),
                st.alpha_v_a_rad().to_degrees(),
                st.alpha_v_b_rad().to_degrees(),
                steer,
                brake,
                l.winch.as_ref().map_or(0.0, crate::towline::winch::Winch::speed),
                if l.broken { 1.0 } else { 0.0 },
                f64::from(st.iterations),
                crate::units::wrap_to_pi(std::f64::consts::PI - (st.alpha_h_rad - heading_a)).to_degrees(),
            ]);
        }
        for (_, i) in self.fendered_vessels() {
            let p = self.proximity(i).unwrap_or(Proximity { other: i, clearance_m: 0.0, closing_speed_m_s: 0.0 });
            out.extend_from_slice(&[p.clearance_m, p.closing_speed_m_s, self.contact_force_n(i)]);
        }
        let from = self.wind.as_ref().map_or(0.0, |w| w.from_rad);
        out.extend_from_slice(&[crate::units::m_s_to_kn(self.wind_speed_m_s()), from.to_degrees().rem_euclid(360.0)]);
        for i in 0..self.vessels.len() {
            let w = self.wind_wrench(i);
            out.extend_from_slice(&[w[0], w[1], w[5]]);
        }
        for i in 0..self.vessels.len() {
            let m = self.wave_motion(i);
            let d = &m.disp;
            out.extend_from_slice(&[self.wave_elevation_m(i), d[0], d[1], -d[2], d[3].to_degrees(), d[4].to_degrees()]);
            out.extend_from_slice(&m.drift);
        }
    }
}

/// Wave channels of every vessel (after its name), at the end of the row: the elevation of the
/// sea at its CO (up), its wave-frequency surge, sway, heave (up), roll and pitch, and the mean
/// drift force on it.
const WAVE_CHANNELS: [&str; 9] =
    ["wave_elevation_m", "surge_wf_m", "sway_wf_m", "heave_wf_m", "roll_wf_deg", "pitch_wf_deg", "X_drift_N", "Y_drift_N", "N_drift_Nm"];

/// Wind-load channels of every vessel (after its name), at the end of the row.
const WIND_CHANNELS: [&str; 3] = ["X_wind_N", "Y_wind_N", "N_wind_Nm"];

/// Output channels of a vessel with fenders (after its name): the clearance to the nearest other
/// hull (negative while a fender is compressed), the closing speed, the contact normal force.
pub const PROXIMITY_CHANNELS: &[&str] = &["clearance_m", "closing_speed_m_s", "contact_force_N"];

/// Output channels of a towline (after its name).
pub const LINE_CHANNELS: &[&str] = &[
    "tension_A_N",
    "tension_B_N",
    "tension_max_t",
    "tension_pct_mbl",
    "H_N",
    "V_B_N",
    "V_A_N",
    "length_m",
    "span_m",
    "height_m",
    "bearing_from_A_deg",
    "alpha_v_A_deg",
    "alpha_v_B_deg",
    "steering_N",
    "braking_N",
    "winch_speed_m_s",
    "broken",
    "iterations",
    "angle_off_stern_deg",
];
