//! A towline in the world: its ends on the vessels (or a fixed point), its model (quasi-static
//! catenary or lumped mass), its winch, its limits, and the projection of the end forces into
//! both vessels' body frames (models.md §6.1, §6.6, §6.7, paper eq. 3).
//!
//! ```text
//! p_A = p_CO,ship + R(Θ_ship)·r_TPS,   p_B = p_CO,tug + R(Θ_tug)·r_TPT,   Δ = p_B − p_A (NED)
//! l = |Δ_xy|,  h = −Δ_z (B above A positive),  α_H = atan2(Δ_y, Δ_x)  (kept when l < 1e-6 m)
//! F_A^c = ( H, 0, −V_A ),  F_B^c = ( −H, 0, V )          (c1 towards B horizontally, c3 down)
//! F^n = Rz(α_H)·F^c,   F^b = R(Θ)ᵀ·F^n,   τ = [F^b; r_TP × F^b]
//! ```
//! Limits (§6.6): T_max = max(T_A, T_B) ≥ MBL, or a strain T_max/EA beyond the line's maximum
//! elongation, parts the line: the forces vanish and the run goes on uncoupled. Crossing the SWL
//! and the warning fraction of MBL raise events. The winch (on the tug, end B) changes the
//! unstretched length L(t); nothing else does.

use glam::DVec3;

use super::catenary::{CatenaryBranch, CatenaryInput, CatenarySolution, TangentStiffness, solve, solve_next};
use super::lumped::LumpedLine;
use super::properties::LineProperties;
use super::winch::Winch;
use crate::kinematics::{point_in_world, point_velocity_in_world, world_from_body};
use crate::linalg::Vec6;

/// Slack given to a line reconnected across a chord longer than its length: the winch pays out
/// to chord × (1 + this) so that the line is made fast hanging, not taut (1 % leaves an 80 m HMPE
/// line sagging about 5 m at about 0.5 t) [A].
pub const RECONNECT_SLACK: f64 = 0.01;

/// Where an end of the line is attached.
#[derive(Clone, Debug, PartialEq)]
pub enum LineEnd {
    /// A towing point of a vessel (index in the world, point in the body frame).
    Vessel {
        /// Vessel index.
        index: usize,
        /// Towing point in the vessel's body frame [m].
        point_in_body: DVec3,
    },
    /// A fixed point (a bollard) in the NED frame.
    Fixed {
        /// Position [m].
        point_ned: DVec3,
    },
}

/// The line model.
#[derive(Clone, Debug)]
pub enum LineModel {
    /// Quasi-static elastic catenary, solved inside every derivative evaluation.
    Catenary,
    /// Lumped-mass line, advanced once per vessel step with its own sub-steps.
    Lumped(Box<LumpedLine>),
}

/// The line's state at one evaluation (everything an output or instrument needs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineState {
    /// Horizontal tension H [N].
    pub h_n: f64,
    /// Vertical tension at B, V [N] (positive when the line rises into B).
    pub v_b_n: f64,
    /// Vertical force on A, V_A [N] (positive up).
    pub v_a_n: f64,
    /// Tension at A [N].
    pub tension_a_n: f64,
    /// Tension at B [N].
    pub tension_b_n: f64,
    /// Horizontal span l [m].
    pub span_m: f64,
    /// Height of B above A [m].
    pub height_m: f64,
    /// Azimuth of the line's vertical plane in NED [rad].
    pub alpha_h_rad: f64,
    /// Force of the line on end A in NED [N].
    pub force_a_ned: DVec3,
    /// Force of the line on end B in NED [N].
    pub force_b_ned: DVec3,
    /// Catenary branch used (None for the lumped model).
    pub branch: Option<CatenaryBranch>,
    /// Newton iterations.
    pub iterations: u32,
}

impl LineState {
    /// Largest tension along the line [N].
    pub fn max_tension_n(&self) -> f64 {
        self.tension_a_n.max(self.tension_b_n)
    }

    /// Vertical angle at A, atan2(V_A, H) (line leaves A upwards if > 0) [rad].
    pub fn alpha_v_a_rad(&self) -> f64 {
        self.v_a_n.atan2(self.h_n)
    }

    /// Vertical angle at B, atan2(V, H) (line rises into B if > 0) [rad].
    pub fn alpha_v_b_rad(&self) -> f64 {
        self.v_b_n.atan2(self.h_n)
    }

    /// The state of a slack or parted line.
    pub fn zero() -> Self {
        Self {
            h_n: 0.0,
            v_b_n: 0.0,
            v_a_n: 0.0,
            tension_a_n: 0.0,
            tension_b_n: 0.0,
            span_m: 0.0,
            height_m: 0.0,
            alpha_h_rad: 0.0,
            force_a_ned: DVec3::ZERO,
            force_b_ned: DVec3::ZERO,
            branch: None,
            iterations: 0,
        }
    }
}

/// A towline between two ends.
#[derive(Clone, Debug)]
pub struct Towline {
    /// Name used in commands and outputs.
    pub name: String,
    /// Line properties.
    pub props: LineProperties,
    /// End A (the ship's towing point).
    pub a: LineEnd,
    /// End B (the tug's towing point, where the winch is).
    pub b: LineEnd,
    /// Weight per unit length used by the catenary [N/m].
    pub weight_n_m: f64,
    /// The line model.
    pub model: LineModel,
    /// The winch at end B, if any (otherwise L is fixed).
    pub winch: Option<Winch>,
    /// Unstretched length L when there is no winch [m].
    pub fixed_length_m: f64,
    /// True once the line has parted.
    pub broken: bool,
    /// Last solution, for warm starts.
    warm: Option<CatenarySolution>,
    /// Last α_H, kept when the line is vertical.
    alpha_h: f64,
    /// Lumped model: forces on A and B (NED) averaged over the current step.
    lumped_forces: (DVec3, DVec3),
    /// Above SWL at the last check.
    over_swl: bool,
    /// Above the warning fraction of MBL at the last check.
    over_warning: bool,
}

/// Kinematics of the two ends: positions and velocities in NED.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndKinematics {
    /// Position of A [m].
    pub a: DVec3,
    /// Velocity of A [m/s].
    pub a_vel: DVec3,
    /// Position of B [m].
    pub b: DVec3,
    /// Velocity of B [m/s].
    pub b_vel: DVec3,
}

fn end_kinematics(end: &LineEnd, x_all: &[f64], offsets: &[usize]) -> (DVec3, DVec3) {
    match end {
        LineEnd::Fixed { point_ned } => (*point_ned, DVec3::ZERO),
        LineEnd::Vessel { index, point_in_body } => {
            let x = &x_all[offsets[*index]..offsets[*index + 1]];
            let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
            let nu = [x[6], x[7], x[8], x[9], x[10], x[11]];
            (point_in_world(&eta, *point_in_body), point_velocity_in_world(&eta, &nu, *point_in_body))
        }
    }
}

/// Generalised force of an NED force applied at an end, in the vessel's body frame about CO.
pub fn body_wrench(x: &[f64], point_in_body: DVec3, force_ned: DVec3) -> Vec6 {
    let r = world_from_body(x[3], x[4], x[5]);
    let f = r.transpose() * force_ned;
    let m = point_in_body.cross(f);
    [f.x, f.y, f.z, m.x, m.y, m.z]
}

impl Towline {
    /// A new, intact line.
    #[allow(clippy::too_many_arguments)] // the eight values that define a line; a builder would only rename them
    pub fn new(
        name: String,
        props: LineProperties,
        a: LineEnd,
        b: LineEnd,
        weight_n_m: f64,
        length_m: f64,
        model: LineModel,
        winch: Option<Winch>,
    ) -> Self {
        Self {
            name,
            props,
            a,
            b,
            weight_n_m,
            model,
            winch,
            fixed_length_m: length_m,
            broken: false,
            warm: None,
            alpha_h: 0.0,
            lumped_forces: (DVec3::ZERO, DVec3::ZERO),
            over_swl: false,
            over_warning: false,
        }
    }

    /// Current unstretched length L [m].
    pub fn length_m(&self) -> f64 {
        self.winch.as_ref().map_or(self.fixed_length_m, Winch::length)
    }

    /// Positions and velocities of both ends for the world state `x_all` (vessel `i` at
    /// `offsets[i]..offsets[i + 1]`).
    pub fn ends(&self, x_all: &[f64], offsets: &[usize]) -> EndKinematics {
        let (a, a_vel) = end_kinematics(&self.a, x_all, offsets);
        let (b, b_vel) = end_kinematics(&self.b, x_all, offsets);
        EndKinematics { a, a_vel, b, b_vel }
    }

    fn geometry(&self, ends: &EndKinematics) -> (f64, f64, f64) {
        let d = ends.b - ends.a;
        let l = d.x.hypot(d.y);
        let alpha = if l < 1e-6 { self.alpha_h } else { crate::trig::atan2(d.y, d.x) };
        (l, -d.z, alpha)
    }

    /// The catenary at the given ends, warm-started from the previous solution; `commit` keeps it
    /// as the next warm start. A slack, parted or released line gives the zero state.
    pub fn evaluate(&mut self, ends: &EndKinematics, commit: bool) -> LineState {
        if self.broken || self.winch.as_ref().is_some_and(Winch::is_released) {
            return LineState::zero();
        }
        let (span, height, alpha) = self.geometry(ends);
        match &self.model {
            LineModel::Lumped(_) => {
                let (fa, fb) = self.lumped_forces;
                LineState {
                    h_n: fa.x.hypot(fa.y),
                    v_b_n: fb.z,
                    v_a_n: -fa.z,
                    tension_a_n: fa.length(),
                    tension_b_n: fb.length(),
                    span_m: span,
                    height_m: height,
                    alpha_h_rad: alpha,
                    force_a_ned: fa,
                    force_b_ned: fb,
                    branch: None,
                    iterations: 0,
                }
            }
            LineModel::Catenary => {
                let input = CatenaryInput { span, height, length: self.length_m(), weight: self.weight_n_m, ea: self.props.ea_n };
                // From the previous solution: predicted (one evaluation when well predicted), or cold.
                let solved = match self.warm.as_ref() {
                    Some(previous) => solve_next(&input, previous),
                    None => solve(&input, None),
                };
                let sol = match solved {
                    Ok(s) => s,
                    // Inputs outside the domain (cannot happen for a finite world state): no force.
                    Err(_) => return LineState::zero(),
                };
                let (ca, sa) = (alpha.cos(), alpha.sin());
                let h = sol.horizontal_tension;
                let fa = DVec3::new(h * ca, h * sa, -sol.vertical_force_a);
                let fb = DVec3::new(-h * ca, -h * sa, sol.vertical_tension_b);
                let state = LineState {
                    h_n: h,
                    v_b_n: sol.vertical_tension_b,
                    v_a_n: sol.vertical_force_a,
                    tension_a_n: sol.tension_a,
                    tension_b_n: sol.tension_b,
                    span_m: span,
                    height_m: height,
                    alpha_h_rad: alpha,
                    force_a_ned: fa,
                    force_b_ned: fb,
                    branch: Some(sol.branch),
                    iterations: sol.iterations,
                };
                if commit {
                    self.warm = Some(sol);
                    self.alpha_h = alpha;
                }
                state
            }
        }
    }

    /// Tangent stiffness of the line at B from the last solution (models.md §6.3).
    pub fn tangent_stiffness(&self) -> Option<TangentStiffness> {
        self.warm.as_ref().map(CatenarySolution::tangent_stiffness)
    }

    /// Lumped model: advances the line over the step [t, t + dt] with the ends moving from
    /// `start` to the first-order prediction start + velocity·dt, and keeps the step-averaged end
    /// forces for the vessels (explicit coupling; the line's own sub-step resolves its axial
    /// waves). No effect for the catenary.
    pub fn advance_dynamic_line(&mut self, dt: f64, start: &EndKinematics) -> Result<(), super::lumped::LumpedError> {
        let length = self.length_m();
        let broken = self.broken;
        if let LineModel::Lumped(line) = &mut self.model {
            if broken {
                self.lumped_forces = (DVec3::ZERO, DVec3::ZERO);
                return Ok(());
            }
            if (line.length() - length).abs() > 1e-12 {
                line.set_length(length)?;
            }
            let a1 = (start.a + start.a_vel * dt, start.a_vel);
            let b1 = (start.b + start.b_vel * dt, start.b_vel);
            let f = line.advance(dt, (start.a, start.a_vel), a1, (start.b, start.b_vel), b1)?;
            self.lumped_forces = (f.on_a, f.on_b);
        }
        Ok(())
    }

    /// Adds this line's end forces to the vessels' external forces `ext` (one 6-vector per vessel).
    pub fn add_wrenches(&self, state: &LineState, x_all: &[f64], offsets: &[usize], ext: &mut [Vec6]) {
        for (end, f) in [(&self.a, state.force_a_ned), (&self.b, state.force_b_ned)] {
            if let LineEnd::Vessel { index, point_in_body } = end {
                let x = &x_all[offsets[*index]..offsets[*index + 1]];
                let w = body_wrench(x, *point_in_body, f);
                for k in 0..6 {
                    ext[*index][k] += w[k];
                }
            }
        }
    }

    /// The line's shape in NED from A to B (`n` points along the catenary, or the lumped line's
    /// nodes), for drawing; empty when parted or released.
    pub fn shape_ned(&self, ends: &EndKinematics, n: usize) -> Vec<DVec3> {
        if self.broken || self.winch.as_ref().is_some_and(Winch::is_released) {
            return Vec::new();
        }
        match &self.model {
            LineModel::Lumped(line) => line.node_positions().to_vec(),
            LineModel::Catenary => {
                let (_, _, alpha) = self.geometry(ends);
                let dir = DVec3::new(alpha.cos(), alpha.sin(), 0.0);
                match &self.warm {
                    Some(sol) => {
                        let mut pts = vec![(0.0, 0.0); n.max(2)];
                        sol.sample_shape(&mut pts);
                        pts.iter().map(|(x, z)| ends.a + dir * *x - DVec3::Z * *z).collect()
                    }
                    None => vec![ends.a, ends.b],
                }
            }
        }
    }

    /// Reconnects a parted line (instructor restore).
    /// Reconnects the line at the present end positions without a tension spike (the trainer's
    /// "Restore towline"): when the ends are farther apart than the line's length, a line on a
    /// winch is paid out to the chord plus [`RECONNECT_SLACK`] first; a line without a winch, or
    /// a winch whose drum is too short, is refused with the distance and the length.
    pub fn reconnect_safely(&mut self, ends: &EndKinematics) -> Result<(), String> {
        let chord = (ends.b - ends.a).length();
        let length = self.length_m();
        let needed = chord * (1.0 + RECONNECT_SLACK);
        let new_length = if chord <= length { length } else { needed };
        if new_length > length {
            let Some(w) = self.winch.as_mut() else {
                return Err(format!(
                    "cannot reconnect {}: the towing points are {chord:.1} m apart and the line is {length:.1} m long with no winch to pay out; close to within {length:.0} m first",
                    self.name
                ));
            };
            if let Err(e) = w.reattach_at(new_length) {
                return Err(format!(
                    "cannot reconnect {}: the towing points are {chord:.1} m apart and the line is {length:.1} m long; the winch cannot pay out to {new_length:.1} m ({e}); close in first",
                    self.name
                ));
            }
        } else if let Some(w) = &mut self.winch {
            w.reattach();
        }
        if let LineModel::Lumped(line) = &mut self.model {
            // The chain is laid anew between the present ends (its nodes stayed where it parted).
            let mut fresh =
                LumpedLine::new(*line.params(), new_length, ends.a, ends.b).map_err(|e| format!("cannot reconnect {}: {e}", self.name))?;
            // It lies in the same water.
            let (current, t_s) = line.current_model();
            fresh.set_current_model(current.clone(), t_s);
            **line = fresh;
        }
        self.fixed_length_m = if self.winch.is_some() { self.fixed_length_m } else { new_length };
        self.broken = false;
        self.warm = None;
        Ok(())
    }

    /// Reconnects the line as it is (no length change), for tools that set up trials.
    pub fn reconnect(&mut self) {
        self.broken = false;
        self.warm = None;
        if let Some(w) = &mut self.winch {
            w.reattach();
        }
    }

    /// After a completed step: winch update, limit checks. Returns event messages.
    pub fn after_step(&mut self, dt: f64, state: &LineState) -> Vec<String> {
        let mut events = Vec::new();
        if self.broken {
            return events;
        }
        let t_max = state.max_tension_n();
        let mbl = self.props.mbl_n;
        let strain = t_max / self.props.ea_n;
        if t_max >= mbl || strain >= self.props.max_elongation {
            self.broken = true;
            self.warm = None;
            events.push(format!(
                "TOWLINE PARTED at {:.1} t ({:.0} % MBL, strain {:.2} %)",
                crate::units::n_to_tonnes(t_max),
                100.0 * t_max / mbl,
                100.0 * strain
            ));
            return events;
        }
        let over_warning = t_max >= self.props.warning_fraction * mbl;
        if over_warning && !self.over_warning {
            events.push(format!("towline {:.0} % MBL ({:.1} t)", 100.0 * t_max / mbl, crate::units::n_to_tonnes(t_max)));
        }
        self.over_warning = over_warning;
        let over_swl = t_max >= self.props.swl_n;
        if over_swl && !self.over_swl {
            events.push(format!(
                "towline above SWL ({:.1} t ≥ {:.1} t)",
                crate::units::n_to_tonnes(t_max),
                crate::units::n_to_tonnes(self.props.swl_n)
            ));
        }
        self.over_swl = over_swl;
        if let Some(w) = &mut self.winch {
            let ev = w.step(dt, state.tension_b_n);
            if ev.brake_slip_started {
                events.push("winch brake slipping".into());
            }
            if ev.overload_engaged {
                events.push("winch overload protection: rendering at the design force".into());
            }
            if ev.haul_stalled {
                events.push("winch stalled heaving in".into());
            }
            if ev.length_limit_reached {
                events.push(format!("winch at its length limit ({:.1} m)", w.length()));
            }
            if ev.released {
                events.push("towline released from the winch".into());
            }
        }
        events
    }

    /// Parts the line now (instructor fault).
    pub fn part(&mut self) {
        self.broken = true;
        self.warm = None;
    }

    /// True above SWL at the last check.
    pub fn over_swl(&self) -> bool {
        self.over_swl
    }

    /// True above the warning fraction of MBL at the last check.
    pub fn over_warning(&self) -> bool {
        self.over_warning
    }
}
