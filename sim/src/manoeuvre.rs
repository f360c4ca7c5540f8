//! Standard manoeuvres: drivers that issue the rudder/engine commands of the test, and streaming
//! analysers that extract the IMO quantities (IMO MSC.137(76) / MSC/Circ.1053 definitions) as the
//! run goes, in constant memory.
//!
//! * **Turning circle**: rudder hard over at `start_s`; advance and transfer at 90° heading
//!   change, tactical diameter (transfer at 180°), steady turning diameter from the positions at
//!   360° and 540° (half a steady circle apart).
//! * **Zig-zag δ/ψ**: rudder to ±δ, reversed each time the heading change reaches ∓ψ; first and
//!   second overshoot angles.
//! * **Coast-down**: propulsion fails at `start_s`; time and track distance until the speed falls
//!   below the target.
//! * **Roll decay**: from an initial heel; roll period from successive zero up-crossings and the
//!   damping ratio from the logarithmic decrement of successive peaks.
//! * **Escort after propulsion failure** (models.md §7.2): at `start_s` the ship loses propulsion
//!   (shaft locked) and steering (rudder frozen where it is) and the tug's escort controller takes
//!   over; time until the ship falls below 1 kn and 0.5 kn, heading change, the largest line
//!   tension, tug heel, steering and braking forces, and whether the line parted.
//!
//! Crossings are located by linear interpolation between steps.

use serde::Serialize;

use crate::command::{Command, Fault};
use crate::config::{Check, Table};
use crate::tanker::ShaftFailureMode;
use crate::world::World;

/// A value in a run summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SummaryValue {
    /// A number.
    Number(f64),
    /// A count (written as a JSON integer).
    Integer(u64),
    /// A flag.
    Bool(bool),
    /// Text.
    Text(String),
    /// Not reached / not applicable.
    Null,
}

impl From<f64> for SummaryValue {
    fn from(x: f64) -> Self {
        if x.is_finite() { SummaryValue::Number(x) } else { SummaryValue::Null }
    }
}

impl From<Option<f64>> for SummaryValue {
    fn from(x: Option<f64>) -> Self {
        x.map_or(SummaryValue::Null, SummaryValue::from)
    }
}

impl SummaryValue {
    /// The value as a number (counts included).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            SummaryValue::Number(x) => Some(*x),
            SummaryValue::Integer(n) => Some(*n as f64),
            _ => None,
        }
    }
}

/// Ordered key/value summary of a run.
pub type Summary = Vec<(String, SummaryValue)>;

/// Which manoeuvre a scenario declares.
#[derive(Clone, Debug, PartialEq)]
pub enum ManoeuvreSpec {
    /// Turning circle.
    Turning {
        /// Vessel name.
        vessel: String,
        /// Time of rudder execute [s].
        start_s: f64,
        /// Rudder angle [deg] (+ starboard).
        rudder_deg: f64,
    },
    /// Zig-zag.
    ZigZag {
        /// Vessel name.
        vessel: String,
        /// Time of first rudder execute [s].
        start_s: f64,
        /// Rudder angle [deg] (sign of the first execute).
        rudder_deg: f64,
        /// Heading change that triggers each reversal [deg].
        heading_deg: f64,
    },
    /// Coast-down after a propulsion failure.
    Coastdown {
        /// Vessel name.
        vessel: String,
        /// Time of the failure [s].
        start_s: f64,
        /// Speed to reach [kn].
        target_speed_kn: f64,
        /// Shaft behaviour after the failure.
        mode: ShaftFailureMode,
    },
    /// Roll decay from the initial heel.
    RollDecay {
        /// Vessel name.
        vessel: String,
    },
    /// Escort after a total loss of the ship's propulsion (models.md §7.2).
    EscortFailure {
        /// The ship.
        vessel: String,
        /// The tug.
        tug: String,
        /// The towline.
        line: String,
        /// Time of the failure [s].
        start_s: f64,
    },
}

impl ManoeuvreSpec {
    /// The vessel the manoeuvre concerns.
    pub fn vessel(&self) -> &str {
        match self {
            ManoeuvreSpec::Turning { vessel, .. }
            | ManoeuvreSpec::ZigZag { vessel, .. }
            | ManoeuvreSpec::Coastdown { vessel, .. }
            | ManoeuvreSpec::RollDecay { vessel }
            | ManoeuvreSpec::EscortFailure { vessel, .. } => vessel,
        }
    }
}

/// Reads the `[manoeuvre]` table.
pub fn read_manoeuvre(t: &Table<'_>) -> Option<ManoeuvreSpec> {
    let kind = t.choice("kind", &["turning", "zigzag", "coastdown", "roll_decay", "escort_failure"], None)?;
    let vessel = t.string("vessel")?.to_string();
    Some(match kind {
        "turning" => ManoeuvreSpec::Turning {
            vessel,
            start_s: t.number("start_s", Check::NonNegative)?,
            rudder_deg: t.number("rudder_deg", Check::Range(-90.0, 90.0))?,
        },
        "zigzag" => ManoeuvreSpec::ZigZag {
            vessel,
            start_s: t.number("start_s", Check::NonNegative)?,
            rudder_deg: t.number("rudder_deg", Check::Range(-90.0, 90.0))?,
            heading_deg: t.number("heading_deg", Check::Range(0.1, 90.0))?,
        },
        "coastdown" => ManoeuvreSpec::Coastdown {
            vessel,
            start_s: t.number("start_s", Check::NonNegative)?,
            target_speed_kn: t.number("target_speed_kn", Check::Positive)?,
            mode: match t.choice("mode", &["locked", "windmilling"], Some("locked"))? {
                "windmilling" => ShaftFailureMode::Windmilling,
                _ => ShaftFailureMode::Locked,
            },
        },
        "escort_failure" => ManoeuvreSpec::EscortFailure {
            vessel,
            tug: t.string("tug")?.to_string(),
            line: t.string("line")?.to_string(),
            start_s: t.number("start_s", Check::NonNegative)?,
        },
        _ => ManoeuvreSpec::RollDecay { vessel },
    })
}

#[derive(Clone, Copy, Debug, Default)]
struct Sample {
    t: f64,
    x: f64,
    y: f64,
    psi: f64,
    phi: f64,
    speed: f64,
    r: f64,
}

fn lerp(a: f64, b: f64, s: f64) -> f64 {
    a + (b - a) * s
}

/// Streaming state of a running manoeuvre.
#[derive(Clone, Debug)]
pub struct Manoeuvre {
    spec: ManoeuvreSpec,
    vessel: usize,
    lpp_m: f64,
    start_step: u64,
    reference: Option<Sample>,
    previous: Option<Sample>,
    // turning
    advance: Option<f64>,
    transfer: Option<f64>,
    time_to_90: Option<f64>,
    tactical: Option<f64>,
    time_to_180: Option<f64>,
    at_360: Option<(f64, f64)>,
    steady_diameter: Option<f64>,
    steady_speed: Option<f64>,
    steady_rate: Option<f64>,
    max_advance: f64,
    // zig-zag
    phase: u32,
    extreme: f64,
    overshoots: Vec<f64>,
    reversal_times: Vec<f64>,
    // coast-down
    track_m: f64,
    time_to_target: Option<f64>,
    distance_to_target: Option<f64>,
    reach_to_target: Option<f64>,
    // roll decay
    up_crossings: Vec<f64>,
    peaks: Vec<f64>,
    last_dphi: f64,
    // escort
    escort: EscortTrack,
}

/// Running extremes of the escort manoeuvre.
#[derive(Clone, Debug, Default)]
struct EscortTrack {
    tug: usize,
    line: usize,
    time_to_1kn: Option<f64>,
    time_to_half_kn: Option<f64>,
    max_tension_n: f64,
    max_heel_rad: f64,
    max_steering_n: f64,
    max_braking_n: f64,
    broken_at: Option<f64>,
    heading_change_at_1kn: Option<f64>,
    last_speed: f64,
    last_heading_change: f64,
    track_m: f64,
}

impl Manoeuvre {
    /// Prepares the manoeuvre for `world` and schedules its first command.
    pub fn new(spec: ManoeuvreSpec, world: &mut World) -> Option<Self> {
        let vessel = world.vessel_index(spec.vessel())?;
        let lpp_m = world.vessels()[vessel].length_m();
        let start_s = match &spec {
            ManoeuvreSpec::Turning { start_s, .. } | ManoeuvreSpec::ZigZag { start_s, .. } | ManoeuvreSpec::Coastdown { start_s, .. } => {
                *start_s
            }
            ManoeuvreSpec::RollDecay { .. } => 0.0,
            ManoeuvreSpec::EscortFailure { start_s, .. } => *start_s,
        };
        let start_step = (start_s / world.dt_s()).round() as u64;
        let name = spec.vessel().to_string();
        match &spec {
            ManoeuvreSpec::Turning { rudder_deg, .. } | ManoeuvreSpec::ZigZag { rudder_deg, .. } => {
                world.submit(start_step, Command::SetRudder { vessel: name, deg: *rudder_deg });
            }
            ManoeuvreSpec::Coastdown { mode, .. } => {
                world.submit(start_step, Command::Fail { fault: Fault::TankerPropulsion { vessel: name, mode: *mode } });
            }
            ManoeuvreSpec::RollDecay { .. } => {}
            ManoeuvreSpec::EscortFailure { tug, .. } => {
                // Total loss of propulsion and control means: the shaft locks, the rudder freezes.
                world.submit(
                    start_step,
                    Command::Fail { fault: Fault::TankerPropulsion { vessel: name.clone(), mode: ShaftFailureMode::Locked } },
                );
                world.submit(start_step, Command::Fail { fault: Fault::TankerSteering { vessel: name.clone() } });
                world.submit(start_step, Command::SetEscortController { vessel: tug.clone(), enabled: true });
            }
        }
        let escort = match &spec {
            ManoeuvreSpec::EscortFailure { tug, line, .. } => {
                EscortTrack { tug: world.vessel_index(tug)?, line: world.towline_index(line)?, ..EscortTrack::default() }
            }
            _ => EscortTrack::default(),
        };
        let mut m = Self {
            spec,
            vessel,
            lpp_m,
            start_step,
            reference: None,
            previous: None,
            advance: None,
            transfer: None,
            time_to_90: None,
            tactical: None,
            time_to_180: None,
            at_360: None,
            steady_diameter: None,
            steady_speed: None,
            steady_rate: None,
            max_advance: 0.0,
            phase: 0,
            extreme: 0.0,
            overshoots: Vec::new(),
            reversal_times: Vec::new(),
            track_m: 0.0,
            time_to_target: None,
            distance_to_target: None,
            reach_to_target: None,
            up_crossings: Vec::new(),
            peaks: Vec::new(),
            last_dphi: 0.0,
            escort,
        };
        m.observe(world);
        Some(m)
    }

    fn sample(&self, world: &World) -> Sample {
        let x = world.vessel_state(self.vessel);
        Sample { t: world.time_s(), x: x[0], y: x[1], psi: x[5], phi: x[3], speed: x[6].hypot(x[7]), r: x[11] }
    }

    /// Observes the world after a step; returns commands for the next step (zig-zag reversals).
    pub fn observe(&mut self, world: &World) -> Vec<Command> {
        let s = self.sample(world);
        let mut out = Vec::new();
        if world.step_index() == self.start_step {
            self.reference = Some(s);
        }
        if let (Some(r), Some(p)) = (self.reference, self.previous)
            && s.t > r.t
        {
            match self.spec.clone() {
                ManoeuvreSpec::Turning { rudder_deg, .. } => self.observe_turning(r, p, s, rudder_deg),
                ManoeuvreSpec::ZigZag { rudder_deg, heading_deg, vessel, .. } => {
                    out.extend(self.observe_zigzag(r, p, s, rudder_deg, heading_deg, &vessel));
                }
                ManoeuvreSpec::Coastdown { target_speed_kn, .. } => self.observe_coastdown(r, p, s, target_speed_kn),
                ManoeuvreSpec::RollDecay { .. } => self.observe_roll(p, s),
                ManoeuvreSpec::EscortFailure { .. } => self.observe_escort(world, r, p, s),
            }
        }
        self.previous = Some(s);
        out
    }

    fn observe_turning(&mut self, r: Sample, p: Sample, s: Sample, rudder_deg: f64) {
        let side = if rudder_deg >= 0.0 { 1.0 } else { -1.0 };
        let (c, sn) = (r.psi.cos(), r.psi.sin());
        let frame = |q: &Sample| {
            let (dx, dy) = (q.x - r.x, q.y - r.y);
            (dx * c + dy * sn, side * (-dx * sn + dy * c), side * (q.psi - r.psi))
        };
        let (a0, c0, h0) = frame(&p);
        let (a1, c1, h1) = frame(&s);
        self.max_advance = self.max_advance.max(a1);
        let cross = |target: f64| {
            if h0 < target && h1 >= target { Some((target - h0) / (h1 - h0)) } else { None }
        };
        if let Some(f) = cross(90f64.to_radians()) {
            self.advance = Some(lerp(a0, a1, f));
            self.transfer = Some(lerp(c0, c1, f));
            self.time_to_90 = Some(lerp(p.t, s.t, f) - r.t);
        }
        if let Some(f) = cross(180f64.to_radians()) {
            self.tactical = Some(lerp(c0, c1, f));
            self.time_to_180 = Some(lerp(p.t, s.t, f) - r.t);
        }
        if let Some(f) = cross(360f64.to_radians()) {
            self.at_360 = Some((lerp(p.x, s.x, f), lerp(p.y, s.y, f)));
        }
        if let (Some(f), Some((x3, y3))) = (cross(540f64.to_radians()), self.at_360) {
            self.steady_diameter = Some((lerp(p.x, s.x, f) - x3).hypot(lerp(p.y, s.y, f) - y3));
            self.steady_speed = Some(lerp(p.speed, s.speed, f));
            self.steady_rate = Some(lerp(p.r, s.r, f).abs());
        }
    }

    fn observe_zigzag(&mut self, r: Sample, _p: Sample, s: Sample, rudder_deg: f64, heading_deg: f64, vessel: &str) -> Vec<Command> {
        let side = if rudder_deg >= 0.0 { 1.0 } else { -1.0 };
        let h = side * (s.psi - r.psi).to_degrees();
        // Phases: 0 = first swing towards +ψ; odd = after a reversal towards −ψ; even ≥ 2 towards +ψ.
        let towards_positive = self.phase.is_multiple_of(2);
        if self.phase > 0 {
            // Track the extreme heading of the swing that follows each reversal.
            self.extreme = if towards_positive { self.extreme.min(h) } else { self.extreme.max(h) };
        }
        let reached = if towards_positive { h >= heading_deg } else { h <= -heading_deg };
        if reached && self.overshoots.len() < 8 {
            if self.phase > 0 {
                let overshoot = if towards_positive { -heading_deg - self.extreme } else { self.extreme - heading_deg };
                self.overshoots.push(overshoot);
            }
            self.phase += 1;
            self.extreme = h;
            self.reversal_times.push(s.t - r.t);
            let deg = if self.phase % 2 == 1 { -rudder_deg } else { rudder_deg };
            return vec![Command::SetRudder { vessel: vessel.to_string(), deg }];
        }
        Vec::new()
    }

    fn observe_coastdown(&mut self, r: Sample, p: Sample, s: Sample, target_kn: f64) {
        let target = crate::units::kn_to_m_s(target_kn);
        let ds = (s.x - p.x).hypot(s.y - p.y);
        if self.time_to_target.is_none() && p.speed >= target && s.speed < target {
            let f = (p.speed - target) / (p.speed - s.speed);
            self.time_to_target = Some(lerp(p.t, s.t, f) - r.t);
            self.distance_to_target = Some(self.track_m + f * ds);
            self.reach_to_target = Some((lerp(p.x, s.x, f) - r.x).hypot(lerp(p.y, s.y, f) - r.y));
        }
        self.track_m += ds;
    }

    fn observe_escort(&mut self, world: &World, r: Sample, p: Sample, s: Sample) {
        let e = &mut self.escort;
        let line = &world.line_states()[e.line];
        let tug = world.vessel_state(e.tug);
        e.max_tension_n = e.max_tension_n.max(line.max_tension_n());
        e.max_heel_rad = e.max_heel_rad.max(tug[3].abs());
        let (steer, brake) = world.steering_braking_n(e.line);
        e.max_steering_n = e.max_steering_n.max(steer.abs());
        e.max_braking_n = e.max_braking_n.max(brake);
        if e.broken_at.is_none() && world.towlines()[e.line].broken {
            e.broken_at = Some(s.t - r.t);
        }
        let cross = |target: f64| {
            if p.speed >= target && s.speed < target { Some(lerp(p.t, s.t, (p.speed - target) / (p.speed - s.speed)) - r.t) } else { None }
        };
        if e.time_to_1kn.is_none()
            && let Some(t) = cross(crate::units::kn_to_m_s(1.0))
        {
            e.time_to_1kn = Some(t);
            e.heading_change_at_1kn = Some((s.psi - r.psi).to_degrees());
        }
        if e.time_to_half_kn.is_none() {
            e.time_to_half_kn = cross(crate::units::kn_to_m_s(0.5));
        }
        e.last_speed = s.speed;
        e.last_heading_change = (s.psi - r.psi).to_degrees();
        e.track_m += (s.x - p.x).hypot(s.y - p.y);
    }

    fn observe_roll(&mut self, p: Sample, s: Sample) {
        if p.phi < 0.0 && s.phi >= 0.0 {
            let f = -p.phi / (s.phi - p.phi);
            self.up_crossings.push(lerp(p.t, s.t, f));
        }
        let dphi = s.phi - p.phi;
        if self.last_dphi != 0.0 && dphi.signum() != self.last_dphi.signum() {
            self.peaks.push(p.phi.abs());
        }
        if dphi != 0.0 {
            self.last_dphi = dphi;
        }
    }

    /// The IMO quantities measured so far (null where not reached).
    pub fn summary(&self) -> Summary {
        let mut s: Summary = Vec::new();
        let mut put = |k: &str, v: SummaryValue| s.push((k.to_string(), v));
        match &self.spec {
            ManoeuvreSpec::Turning { rudder_deg, .. } => {
                put("manoeuvre", SummaryValue::Text("turning".into()));
                put("rudder_deg", (*rudder_deg).into());
                put("lpp_m", self.lpp_m.into());
                put("advance_m", self.advance.into());
                put("transfer_m", self.transfer.into());
                put("tactical_diameter_m", self.tactical.into());
                put("steady_turning_diameter_m", self.steady_diameter.into());
                put("advance_over_lpp", self.advance.map(|a| a / self.lpp_m).into());
                put("tactical_diameter_over_lpp", self.tactical.map(|a| a / self.lpp_m).into());
                put("steady_turning_diameter_over_lpp", self.steady_diameter.map(|a| a / self.lpp_m).into());
                put("max_advance_m", self.max_advance.into());
                put("time_to_90deg_s", self.time_to_90.into());
                put("time_to_180deg_s", self.time_to_180.into());
                put("steady_speed_m_s", self.steady_speed.into());
                put("steady_rate_of_turn_deg_s", self.steady_rate.map(f64::to_degrees).into());
            }
            ManoeuvreSpec::ZigZag { rudder_deg, heading_deg, .. } => {
                put("manoeuvre", SummaryValue::Text("zigzag".into()));
                put("rudder_deg", (*rudder_deg).into());
                put("heading_deg", (*heading_deg).into());
                put("first_overshoot_deg", self.overshoots.first().copied().into());
                put("second_overshoot_deg", self.overshoots.get(1).copied().into());
                put("third_overshoot_deg", self.overshoots.get(2).copied().into());
                put("initial_turning_time_s", self.reversal_times.first().copied().into());
                put(
                    "period_s",
                    match (self.reversal_times.first(), self.reversal_times.get(2)) {
                        (Some(a), Some(b)) => SummaryValue::from(b - a),
                        _ => SummaryValue::Null,
                    },
                );
                put("lpp_m", self.lpp_m.into());
            }
            ManoeuvreSpec::Coastdown { target_speed_kn, .. } => {
                let tag = format!("{target_speed_kn}").replace('.', "_");
                put("manoeuvre", SummaryValue::Text("coastdown".into()));
                put(&format!("time_to_{tag}kn_s"), self.time_to_target.into());
                put(&format!("distance_to_{tag}kn_m"), self.distance_to_target.into());
                put(&format!("head_reach_to_{tag}kn_m"), self.reach_to_target.into());
                put("lpp_m", self.lpp_m.into());
            }
            ManoeuvreSpec::EscortFailure { .. } => {
                let e = &self.escort;
                let t = crate::units::n_to_tonnes;
                put("manoeuvre", SummaryValue::Text("escort_failure".into()));
                put("time_to_1kn_s", e.time_to_1kn.into());
                put("time_to_0_5kn_s", e.time_to_half_kn.into());
                put("heading_change_deg", e.heading_change_at_1kn.unwrap_or(e.last_heading_change).into());
                put("final_heading_change_deg", e.last_heading_change.into());
                put("final_speed_kn", crate::units::m_s_to_kn(e.last_speed).into());
                put("max_tension_t", t(e.max_tension_n).into());
                put("max_tug_heel_deg", e.max_heel_rad.to_degrees().into());
                put("max_steering_force_t", t(e.max_steering_n).into());
                put("max_braking_force_t", t(e.max_braking_n).into());
                put("line_broken", SummaryValue::Bool(e.broken_at.is_some()));
                put("line_broken_at_s", e.broken_at.into());
                put("ship_track_m", e.track_m.into());
                put("lpp_m", self.lpp_m.into());
            }
            ManoeuvreSpec::RollDecay { .. } => {
                put("manoeuvre", SummaryValue::Text("roll_decay".into()));
                let periods: Vec<f64> = self.up_crossings.windows(2).map(|w| w[1] - w[0]).collect();
                let period = if periods.is_empty() { None } else { Some(periods.iter().sum::<f64>() / periods.len() as f64) };
                put("roll_period_s", period.into());
                put("roll_cycles_measured", (periods.len() as f64).into());
                // Logarithmic decrement between peaks one full period apart (every second extreme).
                let decrements: Vec<f64> =
                    self.peaks.windows(3).filter(|w| w[0] > 0.0 && w[2] > 0.0).map(|w| (w[0] / w[2]).ln()).take(3).collect();
                let zeta = if decrements.is_empty() {
                    None
                } else {
                    let d = decrements.iter().sum::<f64>() / decrements.len() as f64;
                    Some(d / (4.0 * std::f64::consts::PI * std::f64::consts::PI + d * d).sqrt())
                };
                put("roll_damping_ratio", zeta.into());
                put("first_peak_deg", self.peaks.first().map(|p| p.to_degrees()).into());
            }
        }
        s
    }
}
