//! The physics snapshot: plain data copied out of the [`World`] by the physics thread and read
//! by the UI thread through a triple buffer (latest wins, neither side waits).
//!
//! Everything is in SI and the model's conventions (NED earth frame, body x forward, y starboard,
//! z down, zyx Euler angles, rad, m/s, N), except where a field name carries another unit. The UI
//! converts to sailor's units in [`super::view`]. [`Snapshot::fill`] overwrites every field and
//! reuses the vectors' storage, so publishing does not allocate once the buffers have grown.

use std::f64::consts::TAU;

use tugsim_sim::tanker::{PROPELLER, RUDDER, ShaftState};
use tugsim_sim::towline::coupling::LineEnd;
use tugsim_sim::towline::winch::WinchMode;
use tugsim_sim::tug::Tug;
use tugsim_sim::tug::asd::{AZIMUTH, ENGINE, SHAFT};
use tugsim_sim::vessel::VesselModel;
use tugsim_sim::world::World;
use tugsim_ui::LogLine;

/// Number of points along the towline's drawn shape.
pub const LINE_SHAPE_POINTS: usize = 24;
/// Number of event-log lines kept in a snapshot.
pub const EVENT_TAIL: usize = 120;

/// A command held by the physics thread until its step (the instructor can cancel it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PendingCommand {
    /// Id returned by [`super::PhysicsHandle::send`].
    pub id: u64,
    /// Step it applies at.
    pub step: u64,
    /// Sim time of that step [s].
    pub time_s: f64,
    /// The command in words.
    pub text: String,
}

/// What kind of vessel a snapshot entry is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum VesselKind {
    /// The escorted ship (MMG tanker model).
    #[default]
    Tanker,
    /// An ASD tug.
    Tug,
}

/// One vessel's rigid-body state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VesselSnap {
    /// Name in the scenario.
    pub name: String,
    /// Model family.
    pub kind: VesselKind,
    /// η = [x, y, z, φ, θ, ψ]: NED position of the body origin [m] and zyx Euler angles [rad].
    pub eta: [f64; 6],
    /// ν = [u, v, w, p, q, r]: body-frame velocities [m/s, rad/s].
    pub nu: [f64; 6],
    /// Principal dimensions for drawing: (length overall, beam, depth, draught) [m].
    pub dims_m: [f64; 4],
}

/// One azimuth stern drive and its engine.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UnitSnap {
    /// Unit name in the tug file.
    pub name: String,
    /// Actual azimuth [rad] (direction of the thrust on the hull, 0 = ahead, + = to starboard).
    pub azimuth_rad: f64,
    /// Commanded azimuth [rad].
    pub azimuth_cmd_rad: f64,
    /// Actual propeller speed [rpm].
    pub prop_rpm: f64,
    /// Propeller speed the engine set-point leads to while clutched [rpm].
    pub prop_rpm_cmd: f64,
    /// Propeller speed at rated engine speed [rpm].
    pub prop_rpm_max: f64,
    /// Actual engine speed [rpm].
    pub engine_rpm: f64,
    /// Engine speed set-point from the throttle [rpm].
    pub engine_rpm_cmd: f64,
    /// Rated engine speed [rpm].
    pub engine_rpm_rated: f64,
    /// Brake power as a percentage of rated power [%].
    pub engine_load_pct: f64,
    /// Throttle lever in the model, 0 … 1.
    pub throttle: f64,
    /// Clutch engaged.
    pub clutched: bool,
    /// Engine running.
    pub engine_running: bool,
    /// Position of the unit in NED [m].
    pub position_ned_m: [f64; 3],
    /// Force of the unit on the hull in NED [N].
    pub force_ned_n: [f64; 3],
}

/// The tug.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TugSnap {
    /// Index into [`Snapshot::vessels`].
    pub vessel: usize,
    /// Drives, in the tug file's order (0 = port, 1 = starboard).
    pub units: Vec<UnitSnap>,
    /// Heel at which the deck edge immerses [rad].
    pub deck_edge_rad: f64,
    /// Escort heel limit [rad].
    pub heel_limit_rad: f64,
    /// Hull force in NED (planar) [N].
    pub hull_force_ned_n: [f64; 3],
    /// Wheelhouse eye point in the body frame [m] (for the wheelhouse camera).
    pub wheelhouse_in_body_m: [f64; 3],
    /// Clearance between the tug's hull and the ship's [m], when the world computes it.
    pub clearance_m: Option<f64>,
    /// Closing speed of the two hulls [m/s], positive when closing, when the world computes it.
    pub closing_speed_m_s: Option<f64>,
    /// When the tug capsized [s], if it did.
    pub capsized_at_s: Option<f64>,
    /// Its escort controller drives it (an AI tug).
    pub ai: bool,
    /// The order it carries out: the pilot's last, else, while its model-based controller
    /// drives it, the controller's own (the scenario's, e.g. "stand by astern").
    pub order_text: Option<String>,
    /// Its towline (index into [`Snapshot::lines`]), if one is made fast to it.
    pub line: Option<usize>,
}

/// The escorted ship's steering and propulsion.
#[derive(Clone, Debug, PartialEq)]
pub struct TankerSnap {
    /// Index into [`Snapshot::vessels`].
    pub vessel: usize,
    /// Actual rudder angle [rad], positive to starboard.
    pub rudder_rad: f64,
    /// Ordered rudder angle [rad].
    pub rudder_cmd_rad: f64,
    /// Rudder limit [rad].
    pub rudder_max_rad: f64,
    /// Rudder jammed (steering failure).
    pub rudder_jammed: bool,
    /// Propeller speed [rpm].
    pub prop_rpm: f64,
    /// Ordered propeller speed [rpm].
    pub prop_rpm_cmd: f64,
    /// Shaft state.
    pub shaft: ShaftState,
}

/// The towing winch.
#[derive(Clone, Debug, PartialEq)]
pub struct WinchSnap {
    /// Deployed (unstretched) line length [m].
    pub line_out_m: f64,
    /// Effective mode.
    pub mode: WinchMode,
    /// Brake applied.
    pub brake_on: bool,
    /// Brake failure active.
    pub brake_failed: bool,
    /// Brake slipping now.
    pub brake_slipping: bool,
    /// Line speed [m/s], positive paying out.
    pub speed_m_s: f64,
    /// Largest pay-out speed [m/s].
    pub max_speed_m_s: f64,
}

/// The towline.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineSnap {
    /// Name in the scenario.
    pub name: String,
    /// Tension at end A (ship) [N].
    pub tension_a_n: f64,
    /// Tension at end B (tug, winch) [N].
    pub tension_b_n: f64,
    /// Larger of the two [N].
    pub tension_max_n: f64,
    /// Minimum breaking load [N].
    pub mbl_n: f64,
    /// Safe working load [N].
    pub swl_n: f64,
    /// The line has parted.
    pub broken: bool,
    /// Points along the line in NED from A to B [m]; empty when parted or released.
    pub shape_ned_m: Vec<[f64; 3]>,
    /// Force of the line on the vessel at A, in NED [N].
    pub force_a_ned_n: [f64; 3],
    /// Position of end A in NED [m].
    pub a_ned_m: [f64; 3],
    /// Position of end B in NED [m].
    pub b_ned_m: [f64; 3],
    /// Vessel at end A, if any (index into [`Snapshot::vessels`]).
    pub a_vessel: Option<usize>,
    /// Steering force on the vessel at A, in its axes (F_y) [N].
    pub steering_n: f64,
    /// Braking force on the vessel at A (−F_x) [N].
    pub braking_n: f64,
    /// The winch, if the line has one.
    pub winch: Option<WinchSnap>,
    /// Horizontal direction of the line from end A relative to the heading of A's vessel [rad],
    /// −π … π, 0 = ahead, +π/2 = to starboard, ±π = straight astern (the output channel
    /// `bearing_from_A_deg`).
    pub bearing_from_a_rad: f64,
    /// Vertical angle of the line at end B (the tug) [rad] (the output channel `alpha_v_B_deg`).
    pub alpha_v_b_rad: f64,
}

/// Pacing statistics of the physics thread.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PacingStats {
    /// Requested time scale (1 = real time).
    pub time_scale: f64,
    /// Achieved sim speed over requested, over the last few wall seconds (1 = keeping up).
    pub speed_ratio: f64,
    /// Median wake-up lateness of the paced loop [ms].
    pub jitter_p50_ms: f64,
    /// 99th-percentile wake-up lateness [ms].
    pub jitter_p99_ms: f64,
    /// Number of lateness samples behind the percentiles.
    pub jitter_samples: usize,
    /// Steps dropped because the catch-up bound was hit (since start).
    pub dropped_steps: u64,
    /// Paced to wall time (false: unpaced or stepped by hand, where "slow" means nothing).
    pub paced: bool,
}

impl PacingStats {
    /// The achieved/requested ratio when the paced loop cannot keep up, for the UI.
    pub fn running_slow(&self) -> Option<f32> {
        (self.paced && self.speed_ratio < super::physics::SLOW_RATIO).then_some(self.speed_ratio as f32)
    }
}

/// Everything the UI reads from the physics thread in one frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Publication counter (increases with every snapshot published).
    pub seq: u64,
    /// Exercise counter: 0 at start, +1 at every reset.
    pub attempt: u32,
    /// Scenario name.
    pub scenario: String,
    /// Index of the next step to integrate.
    pub step: u64,
    /// Simulated time [s].
    pub time_s: f64,
    /// Step size [s].
    pub dt_s: f64,
    /// Number of steps of the whole scenario.
    pub total_steps: u64,
    /// Paused.
    pub paused: bool,
    /// The scenario's duration has been simulated (the run is complete).
    pub finished: bool,
    /// Why the simulation stopped, if it failed.
    pub failure: Option<String>,
    /// Pacing.
    pub pacing: PacingStats,
    /// Vessels in scenario order.
    pub vessels: Vec<VesselSnap>,
    /// The trainee's tug, if any (the first tug until the instructor gives the trainee another).
    pub tug: Option<TugSnap>,
    /// Every tug, in scenario order (the trainee's among them).
    pub fleet: Vec<TugSnap>,
    /// The first tanker, if any.
    pub tanker: Option<TankerSnap>,
    /// The trainee's tug's towline (else the first towline), if any.
    pub line: Option<LineSnap>,
    /// Every towline, in scenario order.
    pub lines: Vec<LineSnap>,
    /// Where the trainee's tug would lie at the equilibrium that delivers its present order:
    /// `[north m, east m, heading rad]` (none without an order a single equilibrium delivers,
    /// or before the capability is computed).
    pub ghost: Option<[f64; 3]>,
    /// Number of commands in the journal.
    pub journal_len: usize,
    /// Latest event-log lines, oldest first, lever movements coalesced (the run folder's
    /// `events.log` and the journal keep every command).
    pub events: Vec<LogLine>,
    /// Revision of the event tail in this attempt (grows with every line added or updated).
    pub events_total: u64,
    /// Commands scheduled for a later step and not applied yet, soonest first.
    pub pending: Vec<PendingCommand>,
    /// Where this attempt's run folder is.
    pub out_dir: std::path::PathBuf,
    /// The exercise's brief, live criteria and verdict (an exercise run).
    pub exercise: Option<tugsim_ui::ExerciseView>,
    /// Every tug's name.
    pub tugs: Vec<String>,
    /// The pilot's orders in force: one per tug given one.
    pub orders: Vec<tugsim_ui::view::OrderView>,
    /// The trainee's tug's escort envelope at the ship's present speed, with its operating point.
    pub capability: Option<tugsim_ui::view::CapabilityView>,
    /// Wind and current.
    pub environment: EnvironmentSnap,
}

/// Wind and current, and the wind and water as the trainee's tug meets them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnvironmentSnap {
    /// Mean wind: speed [m/s], the direction it comes from [rad] (`None`: calm air).
    pub wind: Option<(f64, f64)>,
    /// Wind speed now, gusts included [m/s].
    pub wind_now_m_s: f64,
    /// The current at the trainee's tug (the uniform current, or a field where the tug is;
    /// without a tug, at the earth frame's origin), NED [m/s].
    pub current_ned: [f64; 3],
    /// Apparent wind over the trainee's tug: speed [m/s], angle it comes from off the bow [rad].
    pub apparent_wind: Option<(f64, f64)>,
    /// The trainee's tug's speed through the water [m/s].
    pub tug_through_water_m_s: f64,
    /// The sea: Hs [m], Tp [s], the direction it comes from [deg] (`None`: calm).
    pub waves: Option<(f64, f64, f64)>,
    /// The sea's largest components for the scene: (k_north, k_east [rad/m], amplitude [m],
    /// phase at the origin now [rad]), η = a cos(phase − k·x).
    pub sea: Vec<[f64; 4]>,
}

fn rpm(rad_s: f64) -> f64 {
    rad_s * 60.0 / TAU
}

/// The pose drawn of a vessel whose wave-frequency motion is superposed on her manoeuvring state
/// (the ship; a tug's is in its own state already): the body-axis surge and sway turned into
/// north and east, heave (down), roll and pitch added to `eta`.
fn add_superposed_wave_motion(eta: &mut [f64; 6], m: &tugsim_sim::waves::motion::WfMotion) {
    if !m.kinematic {
        return;
    }
    let [surge, sway, heave, roll, pitch] = m.disp;
    let (s, c) = eta[5].sin_cos();
    eta[0] += surge * c - sway * s;
    eta[1] += surge * s + sway * c;
    eta[2] += heave;
    eta[3] += roll;
    eta[4] += pitch;
}

/// NED position of a body-frame point of a vessel at pose `eta` (zyx Euler angles).
pub fn body_to_ned(eta: &[f64; 6], p: [f64; 3]) -> [f64; 3] {
    let (sf, cf) = eta[3].sin_cos();
    let (st, ct) = eta[4].sin_cos();
    let (sp, cp) = eta[5].sin_cos();
    let r = [
        [cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
        [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
        [-st, ct * sf, ct * cf],
    ];
    let mut out = [eta[0], eta[1], eta[2]];
    for (i, row) in r.iter().enumerate() {
        out[i] += row[0] * p[0] + row[1] * p[1] + row[2] * p[2];
    }
    out
}

impl Snapshot {
    /// Overwrites the world-derived fields from `world`, keeping the vectors' storage. The
    /// thread-side fields (counters, pacing, pause, events, folder) are set by the caller.
    pub fn fill(&mut self, world: &World) {
        self.step = world.step_index();
        self.time_s = world.time_s();
        self.dt_s = world.dt_s();
        self.journal_len = world.journal().len();
        let n = world.vessels().len();
        self.vessels.resize_with(n, VesselSnap::default);
        let mut tanker = None;
        let mut fleet = 0;
        for (i, v) in world.vessels().iter().enumerate() {
            let x = world.vessel_state(i);
            let s = &mut self.vessels[i];
            s.name.clone_from(&v.name);
            s.eta.copy_from_slice(&x[0..6]);
            s.nu.copy_from_slice(&x[6..12]);
            add_superposed_wave_motion(&mut s.eta, &world.wave_motion(i));
            let (l, b, d, t) = v.dimensions();
            s.dims_m = [l, b, d, t];
            match &v.model {
                VesselModel::Tanker(tk) => {
                    s.kind = VesselKind::Tanker;
                    if tanker.is_none() {
                        tanker = Some(TankerSnap {
                            vessel: i,
                            rudder_rad: x[RUDDER],
                            rudder_cmd_rad: tk.rudder_cmd_rad,
                            rudder_max_rad: tk.steering.limit_rad,
                            rudder_jammed: tk.rudder_jammed,
                            prop_rpm: x[PROPELLER] * 60.0,
                            prop_rpm_cmd: tk.rps_cmd * 60.0,
                            shaft: tk.shaft,
                        });
                    }
                }
                VesselModel::Tug(tg) => {
                    s.kind = VesselKind::Tug;
                    if self.fleet.len() <= fleet {
                        self.fleet.push(TugSnap::default());
                    }
                    fill_tug(&mut self.fleet[fleet], world, i, tg);
                    fleet += 1;
                }
            }
        }
        self.fleet.truncate(fleet);
        self.tanker = tanker;
        self.fill_lines(world);
        let trainee = world.trainee_tug();
        self.tug = self.fleet.iter().find(|t| Some(t.vessel) == trainee).cloned();
        let line = self.tug.as_ref().and_then(|t| t.line).unwrap_or(0);
        self.line = self.lines.get(line).cloned();
        self.fill_orders(world);
        self.fill_environment(world, trainee);
    }

    /// Wind and current, with the apparent wind and the speed through the water of tug `tug`.
    fn fill_environment(&mut self, world: &World, tug: Option<usize>) {
        let wind = world.wind();
        let now = world.wind_speed_m_s();
        let apparent = match (wind, tug) {
            (Some((_, from)), Some(i)) => Some(tugsim_sim::wind::relative_wind(now, from, world.vessel_state(i))),
            _ => None,
        };
        let through = tug.map_or(0.0, |i| {
            let (_, w) = world.velocities_ned(i);
            w.x.hypot(w.y)
        });
        self.environment = EnvironmentSnap {
            wind,
            wind_now_m_s: now,
            current_ned: tug.map_or_else(|| world.current_ned(), |i| world.current_at_vessel(i)).to_array(),
            apparent_wind: apparent,
            tug_through_water_m_s: through,
            waves: world.sea().conditions().map(|c| (c.hs_m, c.tp_s, c.from_deg)),
            sea: largest_components(world),
        };
    }

    /// The envelope of `table` (the trainee's tug's capability) at the ship's speed through the
    /// water, on the side the line leads to, with the tug's operating point and its margins to
    /// the heel and line limits; none while the table is being computed or below its speeds.
    pub fn fill_capability(&mut self, world: &World, table: Option<&tugsim_sim::escort::pending::PendingTable>) {
        use tugsim_sim::escort::capability::Side;
        use tugsim_ui::view::{CapabilityView, EnvelopeDot};
        self.capability = None;
        let (Some(table), Some(tug), Some(tanker), Some(line)) = (table.filter(|t| t.is_ready()), &self.tug, &self.tanker, &self.line)
        else {
            return;
        };
        let Some(k) = world.towlines().iter().position(|l| l.name == line.name) else { return };
        if line.broken {
            return;
        }
        let table = table.get();
        let speed_kn = speed_through_water_kn(world, tanker.vessel);
        let side = if line.bearing_from_a_rad >= 0.0 { Side::Starboard } else { Side::Port };
        let Some((grid_speed_kn, points)) = table.envelope_at(speed_kn, side) else { return };
        let (steer, brake) = world.steering_braking_n(k);
        let heel = world.vessel_state(tug.vessel)[3].abs().to_degrees();
        let t = tugsim_sim::units::n_to_tonnes;
        self.capability = Some(CapabilityView {
            grid_speed_kn,
            dots: points
                .iter()
                .map(|p| EnvelopeDot {
                    steering_t: p.steering_t,
                    braking_t: p.braking_t,
                    usable: p.stable && !p.heel_limited && !p.line_limited,
                    unstable: !p.stable,
                })
                .collect(),
            operating: (t(steer), t(brake)),
            heel_margin_deg: tug.heel_limit_rad.to_degrees() - heel,
            line_margin_t: table.swl_t - t(world.line_states()[k].max_tension_n()),
        });
    }

    /// Every tug, and the orders in force with the escort controller's hint for each.
    fn fill_orders(&mut self, world: &World) {
        self.tugs.clear();
        self.orders.clear();
        for t in &self.fleet {
            let name = &world.vessels()[t.vessel].name;
            self.tugs.push(name.clone());
            let Some(order) = world.tug_order(t.vessel) else { continue };
            let hint = world.order_hint(t.vessel).as_ref().map(hint_text);
            self.orders.push(tugsim_ui::view::OrderView { tug: name.clone(), text: order.text.clone(), hint, ai: t.ai });
        }
    }

    /// The ghost of the trainee's tug at the equilibrium that delivers its order (from its
    /// escort controller's choice, else from `table`, the trainee's tug's capability), and the
    /// order's hint from the same equilibrium when the controller gave none.
    pub fn fill_ghost(&mut self, world: &World, table: Option<&tugsim_sim::escort::pending::PendingTable>) {
        self.ghost = None;
        let (Some(tug), Some(tanker)) = (&self.tug, &self.tanker) else { return };
        let (i, ship) = (tug.vessel, tanker.vessel);
        let speed_kn = speed_through_water_kn(world, ship);
        let from_table = || {
            let table = table.filter(|t| t.is_ready())?;
            world.tug_order(i)?.set_point(table.get(), speed_kn)
        };
        let Some(p) = world.order_hint(i).or_else(from_table) else { return };
        let x = world.vessel_state(ship);
        let (sp, cp) = x[5].sin_cos();
        self.ghost =
            Some([x[0] + cp * p.x_rel_m - sp * p.y_rel_m, x[1] + sp * p.x_rel_m + cp * p.y_rel_m, x[5] + p.heading_rel_deg.to_radians()]);
        let name = &world.vessels()[i].name;
        if let Some(o) = self.orders.iter_mut().find(|o| &o.tug == name && o.hint.is_none()) {
            o.hint = Some(hint_text(&p));
        }
    }

    /// Every towline, and each tug's line.
    fn fill_lines(&mut self, world: &World) {
        let n = world.towlines().len();
        self.lines.resize_with(n, LineSnap::default);
        for k in 0..n {
            fill_line(&mut self.lines[k], world, k);
        }
        let ends_at = |line: &tugsim_sim::towline::coupling::Towline, i: usize| {
            [&line.a, &line.b].into_iter().any(|e| matches!(e, LineEnd::Vessel { index, .. } if index == &i))
        };
        for t in &mut self.fleet {
            t.line = world.towlines().iter().position(|l| ends_at(l, t.vessel));
        }
    }
}

/// The sea's largest components (by amplitude, at most the renderer's), their phases now.
fn largest_components(world: &World) -> Vec<[f64; 4]> {
    let mut c: Vec<&tugsim_sim::waves::WaveComponent> = world.sea().components().iter().collect();
    c.sort_by(|a, b| b.amplitude_m.total_cmp(&a.amplitude_m));
    let t = world.time_s();
    c.iter().take(tugsim_render::MAX_SEA_WAVES).map(|w| [w.kx, w.ky, w.amplitude_m, w.omega * t + w.phase]).collect()
}

/// Vessel `i`'s horizontal speed through the water [kn] (the escort capability's speed).
fn speed_through_water_kn(world: &World, i: usize) -> f64 {
    let (_, through) = world.velocities_ned(i);
    tugsim_sim::units::m_s_to_kn(through.x.hypot(through.y))
}

/// A set-point in words, as the trainee reads it: "az 35°, 195 rpm, bow 32° to port".
fn hint_text(p: &tugsim_sim::escort::capability::SetPoint) -> String {
    let side = if p.heading_rel_deg < 0.0 { "port" } else { "starboard" };
    format!("az {:.0}°, {:.0} rpm, bow {:.0}° to {side}", p.azimuth_deg, p.propeller_rpm, p.heading_rel_deg.abs())
}

/// Tug `i` of `world` into `snap`.
fn fill_tug(snap: &mut TugSnap, world: &World, i: usize, t: &Tug) {
    let x = world.vessel_state(i);
    let loads = t.loads(x, &[0.0; 6]);
    let forces = world.propulsor_forces_ned(i);
    snap.vessel = i;
    let driving = world.controllers().iter().find(|c| c.tug == i && c.controller.enabled());
    snap.ai = driving.is_some();
    let own = driving.and_then(|c| match &c.controller {
        tugsim_sim::escort::driver::EscortDriver::ModelBased(m) => Some(m.order().text.clone()),
        tugsim_sim::escort::driver::EscortDriver::Baseline(_) => None,
    });
    snap.order_text = world.tug_order(i).map(|o| o.text.clone()).or(own);
    snap.deck_edge_rad = t.particulars.deck_edge_rad;
    snap.heel_limit_rad = t.particulars.heel_limit_rad;
    snap.hull_force_ned_n = world.hull_force_ned(i).to_array();
    // Hull proximity from the world's contact model (None without another hull).
    (snap.clearance_m, snap.closing_speed_m_s) =
        world.proximity(i).map_or((None, None), |p| (Some(p.clearance_m), Some(p.closing_speed_m_s)));
    snap.capsized_at_s = world.capsized(i);
    // Eye height: the wheelhouse deck some 6 m above the main deck, a little forward of midships.
    let deck_z = -(t.particulars.depth_m - t.particulars.draught_m);
    snap.wheelhouse_in_body_m = [0.12 * t.particulars.loa_m, 0.0, deck_z - 6.0];
    snap.units.resize_with(t.units.len(), UnitSnap::default);
    for (k, ((unit, ctl), u)) in t.units.iter().zip(&t.controls).zip(snap.units.iter_mut()).enumerate() {
        let ux = &x[Tug::unit_range(k)];
        let gear = unit.shaft.gear_ratio.max(f64::EPSILON);
        let e = &unit.engine;
        u.name.clone_from(&unit.name);
        u.azimuth_rad = ux[AZIMUTH];
        u.azimuth_cmd_rad = ctl.azimuth_cmd_rad;
        u.prop_rpm = rpm(ux[SHAFT]);
        u.engine_rpm = rpm(ux[ENGINE]);
        u.engine_rpm_cmd = if ctl.engine_running { rpm(e.set_point_rad_s(ctl.throttle)) } else { 0.0 };
        u.engine_rpm_rated = rpm(e.rated_rad_s);
        u.prop_rpm_cmd = if ctl.clutched { u.engine_rpm_cmd / gear } else { 0.0 };
        u.prop_rpm_max = u.engine_rpm_rated / gear;
        let torque = loads.units.get(k).map_or(0.0, |l| l.engine_torque_nm);
        u.engine_load_pct = if e.rated_power_w > 0.0 { 100.0 * torque * ux[ENGINE] / e.rated_power_w } else { 0.0 };
        u.throttle = ctl.throttle;
        u.clutched = ctl.clutched;
        u.engine_running = ctl.engine_running;
        match forces.get(k) {
            Some((_, at, f)) => {
                u.position_ned_m = at.to_array();
                u.force_ned_n = f.to_array();
            }
            None => {
                u.position_ned_m = [x[0], x[1], x[2]];
                u.force_ned_n = [0.0; 3];
            }
        }
    }
}

/// Towline `k` of `world` into `s`.
fn fill_line(s: &mut LineSnap, world: &World, k: usize) {
    let (line, st) = (&world.towlines()[k], &world.line_states()[k]);
    s.name.clone_from(&line.name);
    s.tension_a_n = st.tension_a_n;
    s.tension_b_n = st.tension_b_n;
    s.tension_max_n = st.max_tension_n();
    s.mbl_n = line.props.mbl_n;
    s.swl_n = line.props.swl_n;
    s.broken = line.broken;
    s.force_a_ned_n = st.force_a_ned.to_array();
    s.shape_ned_m.clear();
    s.shape_ned_m.extend(world.line_shape_ned(k, LINE_SHAPE_POINTS).iter().map(|p| p.to_array()));
    let end = |e: &LineEnd| -> ([f64; 3], Option<usize>) {
        match e {
            LineEnd::Vessel { index, point_in_body } => {
                let x = world.vessel_state(*index);
                let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
                (body_to_ned(&eta, point_in_body.to_array()), Some(*index))
            }
            LineEnd::Fixed { point_ned } => (point_ned.to_array(), None),
        }
    };
    let heading_a = match &line.a {
        LineEnd::Vessel { index, .. } => world.vessel_state(*index)[5],
        LineEnd::Fixed { .. } => 0.0,
    };
    s.bearing_from_a_rad = tugsim_sim::units::wrap_to_pi(st.alpha_h_rad - heading_a);
    s.alpha_v_b_rad = st.alpha_v_b_rad();
    let (a, a_vessel) = end(&line.a);
    s.a_ned_m = a;
    s.a_vessel = a_vessel;
    s.b_ned_m = end(&line.b).0;
    let (steer, brake) = world.steering_braking_n(k);
    s.steering_n = steer;
    s.braking_n = brake;
    s.winch = line.winch.as_ref().map(|w| WinchSnap {
        line_out_m: w.length(),
        mode: w.mode(),
        brake_on: w.brake_engaged(),
        brake_failed: w.brake_failed(),
        brake_slipping: w.brake_slipping(),
        speed_m_s: w.speed(),
        max_speed_m_s: w.params().max_pay_out_speed,
    });
}

impl Snapshot {
    /// The tug's vessel entry.
    pub fn tug_vessel(&self) -> Option<&VesselSnap> {
        self.tug.as_ref().and_then(|t| self.vessels.get(t.vessel))
    }

    /// The tanker's vessel entry.
    pub fn tanker_vessel(&self) -> Option<&VesselSnap> {
        self.tanker.as_ref().and_then(|t| self.vessels.get(t.vessel))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ship_is_drawn_with_her_wave_motion_and_a_forced_tug_with_its_own_state() {
        use tugsim_sim::waves::motion::WfMotion;
        let heading_east = [100.0, 200.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2];
        let m = WfMotion { disp: [1.0, 0.5, -0.3, 0.02, -0.01], kinematic: true, ..WfMotion::default() };
        let mut eta = heading_east;
        add_superposed_wave_motion(&mut eta, &m);
        // Surge along the heading (east), sway to starboard (south), heave up, roll and pitch.
        let expected = [99.5, 201.0, -0.3, 0.02, -0.01, std::f64::consts::FRAC_PI_2];
        for (a, b) in eta.iter().zip(expected) {
            assert!((a - b).abs() < 1e-12, "{eta:?}");
        }
        let mut tug = heading_east;
        add_superposed_wave_motion(&mut tug, &WfMotion { kinematic: false, ..m });
        assert_eq!(tug, heading_east);
    }

    #[test]
    fn body_to_ned_rotates_by_heading() {
        let eta = [10.0, 20.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2];
        let p = body_to_ned(&eta, [1.0, 0.0, 0.0]);
        assert!((p[0] - 10.0).abs() < 1e-12 && (p[1] - 21.0).abs() < 1e-12, "{p:?}");
        let eta = [0.0, 0.0, 0.0, 0.3, 0.0, 0.0];
        let p = body_to_ned(&eta, [0.0, 0.0, -1.0]);
        // Heel to starboard moves a point above the deck to starboard.
        assert!(p[1] > 0.0 && p[2] < 0.0, "{p:?}");
    }
}
